//! Exact uniform sampling of V_N by rejection, for Monte Carlo percentage
//! stability in any dimension n_z.
//!
//! Samples are drawn uniformly in a bounding box of V_N in a chart f_z and
//! kept when the solved forces are ≥ 0: every kept sample is exactly uniform
//! on V_N (a chart is affine, so uniform in f_z is uniform on V_N), unlike
//! hit-and-run, which is only asymptotically uniform. The chart is the one
//! that maximises the acceptance rate |det A_D| · Π_{j∈D} range_j (the box's
//! volume is Π_{j∈J} range_j, V_N's volume in the chart ∝ 1/|det A_D|). The
//! generator is xoshiro256++ seeded through SplitMix64, written out here so
//! that a seed gives the same samples on every platform and crate version.
//!
//! Rejection's acceptance falls like a simplex's share of its box as n_z
//! grows (below 10⁻³ from n_z ≈ 7). There [`HitAndRun`] takes over:
//! coordinate hit-and-run in the same chart, a Markov chain whose stationary
//! law is uniform on V_N, with burn-in and thinning; its samples are only
//! asymptotically uniform and correlated, which the caller's interval must
//! account for (batch means).
//!
//! [`rng`] is the generator, [`rejection`] the rejection sampler and its
//! chart, [`hit_and_run`] the chain that moves in that chart.

pub(crate) mod hit_and_run;
pub(crate) mod rejection;
pub(crate) mod rng;

pub use hit_and_run::{run_lanes, HitAndRun};
pub use rejection::Sampler;
pub use rng::Rng;

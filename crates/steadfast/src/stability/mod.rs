//! Stability of a body on its contacts: potential (§4.1–4.3), percentage
//! and guaranteed (§4.3), μ_min (Fig. 4.11) and the robustness margin.
//!
//! # One entry point per question
//!
//! | question | call this | the others, and what they add |
//! |---|---|---|
//! | all of them, one load | [`analyze_static`](crate::analysis::analyze_static) | [`analyze_static_with_progress`](crate::analysis::analyze_static_with_progress): a progress callback |
//! | potentially stable? | [`potential_stability`] | [`potential_stability_with`]: another [`PotentialSolver`]; [`potential_stability_fast`](crate::fast::potential_stability_fast) and [`EdgeSimplex::verdict`](crate::fast::EdgeSimplex::verdict): the fast simplex (a workspace kept across calls); [`RepeatedChecker`](crate::fast::RepeatedChecker): repeated loads on fixed contacts; [`check_many`](crate::fast::check_many) / [`query_many`](crate::fast::query_many) / [`stable_many`](crate::fast::stable_many): batches; [`EdgeSimplex::check`](crate::fast::EdgeSimplex::check): the raw fast answer, no fallback |
//! | percentage stability PS | [`percentage_stability`] | [`percentage_stability_with_progress`]: a progress callback |
//! | guaranteed (PS = 100 %)? | [`guaranteed_stability()`] | — |
//! | robustness margin | [`robustness_margin`] (given the verdict) | [`measured_margin`]: without a verdict, both sides measured (the boundary band) |
//! | where may the CoM go? | [`equilibrium_region()`] | [`guaranteed_region()`]: where PS = 100 %; [`robust_region()`]: where the margin is ≥ ε |
//! | μ_min | [`mu_min()`] | [`mu_min_general`]: the decoupled LP by clarabel, the reference |
//! | a motion instant | [`assess_instant`](crate::motion::assess_instant) | the [`InstantAssessor`](crate::motion::InstantAssessor)s it runs |
//!
//! Every answer that is not known is written one way: an
//! [`UnknownReason`].

pub mod equilibrium_region;
pub mod guaranteed;
pub mod guaranteed_region;
pub mod margin;
pub mod mu_min;
pub mod percentage;
pub mod potential;
pub mod ps_contours;
pub mod robust_region;
pub mod statical_equivalence;
pub mod unknown;

pub use equilibrium_region::{
    equilibrium_region, percentage_map, EquilibriumRegion, MapMethod, PercentageMap, Region,
};
pub use guaranteed::{guaranteed_stability, Counterexample, Guaranteed, GuaranteedMethod};
pub use guaranteed_region::{guaranteed_rays, guaranteed_region, GuaranteedRay, GuaranteedRegion};
pub use margin::{measured_margin, robustness_margin, Margin};
pub use mu_min::{mu_min, mu_min_general, MuMin, MuMinStatus};
pub use percentage::{
    percentage_stability, percentage_stability_with_progress, segment as percentage_segment,
    Method, MethodName, Percentage, PercentageMethod, PercentageOptions, PercentageOptionsBuilder,
    Progress, SamplerKind, Sampling, Segment,
};
pub use potential::{
    potential_stability, potential_stability_with, Certificate, Clarabel, PotentialSolver,
    RawOutcome, Verdict, TOLERANCE,
};
pub use ps_contours::ps_contour;
pub use robust_region::{robust_region, RobustRegion};
pub use unknown::UnknownReason;

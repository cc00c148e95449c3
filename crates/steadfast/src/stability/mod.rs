//! Stability of a body on its contacts: potential (§4.1–4.3), percentage
//! and guaranteed (§4.3), μ_min (Fig. 4.11) and the robustness margin.

pub mod guaranteed;
pub mod margin;
pub mod mu_min;
pub mod percentage;
pub mod potential;
pub mod statical_equivalence;

pub use guaranteed::{guaranteed_stability, Counterexample, Guaranteed, GuaranteedMethod};
pub use margin::{measured_margin, robustness_margin, Margin};
pub use mu_min::{mu_min, MuMin, MuMinStatus};
pub use percentage::{
    percentage_stability, percentage_stability_with_progress, segment as percentage_segment,
    Method, Percentage, PercentageMethod, PercentageOptions, Progress, SamplerKind, Sampling,
    Segment,
};
pub use potential::{
    potential_stability, potential_stability_with, Certificate, Clarabel, PotentialSolver,
    RawOutcome, Verdict, TOLERANCE,
};

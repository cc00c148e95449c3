//! Stability of a motion (thesis Fig. 6.1, §5.4–5.6): the scenario schema,
//! the motion model, the per-instant assessment and the intervals of each
//! stability class with bisection-refined boundaries.

pub mod analysis;
pub mod assessment;
pub mod intervals;
pub mod model;
pub mod report;
pub mod scenario;
pub mod stance;

pub use analysis::{AnalysisOptions, InstantRecord, MotionAnalysis};
pub use assessment::{
    assess_instant, unjudgeable_load, Assessment, AssessorKind, Complete, InstantAssessor,
    InstantClass, PotentialOnly,
};
pub use intervals::{class_intervals, refine_boundary, ClassInterval, DEFAULT_TOLERANCE};
#[cfg(feature = "urdf")]
pub use model::{LinkPose, PosedBox};
pub use model::{MotionModel, MotionWorkspace, RobotDynamics, GROUND_ORIGIN};
pub use report::{InstantReport, IntervalReport, MotionReport, StanceReport};
pub use scenario::{ContactsSpec, DiscretisationSpec, MotionScenario};
pub use stance::{
    GroundPenetration, Stance, StanceContact, StanceFeature, StanceSlip, DEFAULT_STANCE_TOLERANCE,
};

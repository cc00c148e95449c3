//! Dynamics of the I-Cubes (thesis chapter 5): D-H frames, the passive and
//! active body systems, the recursive Newton–Euler ground loads, the joint
//! motion (quintic or sampled) and its time discretisation; with feature
//! `urdf`, the same Newton–Euler recursion over a kinematic tree.

pub mod body_poses;
pub mod body_system_chain;
pub mod denavit_hartenberg;
pub mod discretisation;
#[cfg(feature = "urdf")]
pub mod kinematic_tree;
pub mod trajectory;

pub use body_poses::{BodyPose, BodySystemId};
pub use body_system_chain::{
    ActiveBodySystem, BodySystemChain, BodySystemChainSpec, ChainLink, LinkState,
    NewtonEulerWorkspace, PassiveBodySystem, THESIS_GRAVITY,
};
pub use denavit_hartenberg::{dh_rotation, DhJoint};
pub use discretisation::{Discretisation, TimeGrid};
pub use trajectory::{
    Interpolation, JointState, Quintic, SampledTrajectory, Trajectory, TrajectorySpec,
};

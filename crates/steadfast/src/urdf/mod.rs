//! Any robot from URDF (feature `urdf`): the thesis notes that its
//! algorithm "could also be used for other types of modular robots by
//! slight modifications" (chapter 7). A URDF kinematic tree takes the place
//! of the I-Cubes body systems of chapter 5: its ground loads by the
//! recursive Newton–Euler formulation of §5.2–5.3 over the tree, its ground
//! contacts from the base link's collision geometry (§5.6) or from the
//! links it stands on, its base at rest or moving, and the same
//! motion analysis of Fig. 6.1 ([`crate::motion`]).
//!
//! The tree's Newton–Euler dynamics live with the chain's in
//! [`crate::dynamics::kinematic_tree`], below the motion analysis; this folder
//! is the URDF format (parsing, contacts from collision shapes, the URDF
//! motion scenario), above it.
//!
//! The library reads no files: [`UrdfMotionScenario::build`] takes the URDF
//! text.

mod floating_base;
pub mod ground_contacts;
pub mod parse;
pub mod scenario;

pub use crate::dynamics::kinematic_tree::{
    rpy_from_quaternion, rpy_rotation, JointKind, KinematicTree, TreeJoint, TreeLink, TreeWorkspace,
};
pub use ground_contacts::{ground_contacts, ground_features, lowest_features, CIRCLE_VERTICES};
pub use parse::{line_of, CollisionShape, Shape, UrdfRobot, MAX_LINKS, MAX_URDF_BYTES};
pub use scenario::{
    BaseKind, BaseSpec, UrdfContactsSpec, UrdfMotionScenario, UrdfRobotSpec, BASE_COORDINATES,
    DEFAULT_CONTACT_TOLERANCE,
};

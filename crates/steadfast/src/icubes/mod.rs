//! The I-Cubes module catalogue (thesis §5.1.2): cubes, links made of two
//! sub-links, their inertias, and the combination of modules into the rigid
//! body systems of chapter 5 (eqs. 5.1–5.9); contact selection (§5.6).

pub mod body;
pub mod body_system;
pub mod contact_selection;
pub mod cube;
pub mod homogeneous_box;
pub mod link;

pub use body::{Body, BodyInertia};
pub use body_system::RigidBody;
pub use contact_selection::{
    contact_points, contact_points_turned, convex_hull, ground_plane, support_polygon,
};
pub use cube::{cube_inertia, CUBE_EDGE, CUBE_MASS};
pub use homogeneous_box::box_centroidal_inertia;
pub use link::{sub_link_inertia, LINK_MASS, SUB_LINK_DIMS, SUB_LINK_MASS};

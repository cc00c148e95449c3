//! The normal-force polytope V_N (eq. 4.22) of a body on the ground, the
//! stable set S ⊆ V_N (§4.3, Fig. 4.12) as an explicit H-polytope through the
//! tangential zonotope, exact low-dimensional volumes and uniform sampling.

pub(crate) mod cone_stable_set;
pub(crate) mod containing_triangles;
pub(crate) mod lowest_vertex;
pub(crate) mod membership;
pub mod problem;
pub(crate) mod sampling;
pub mod stable_set;
pub(crate) mod tangential;
pub mod valid_normal_forces;
pub(crate) mod volume;

pub use problem::GroundProblem;
pub use stable_set::StableSet;
pub use valid_normal_forces::{Chart, Vertex};

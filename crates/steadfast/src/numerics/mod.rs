//! The bottom room: plain numerics that know nothing of contacts or of the
//! thesis' quantities: 3-vectors, small dense solves, a six-row dense simplex, the 2-D convex hull and
//! the conic builder over clarabel. Everything else builds on it; it imports
//! nothing from the crate.

pub(crate) mod conic;
pub(crate) mod dense_lp;
pub(crate) mod hull;
pub(crate) mod solve;
pub(crate) mod vec3;

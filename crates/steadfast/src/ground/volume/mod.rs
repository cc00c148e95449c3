//! Exact volumes of the low-dimensional polytopes of PS = vol(S)/vol(V_N)
//! (thesis eq. 4.23) in a chart of V_N (eq. 4.24): [`clip`] clips a box by
//! half-spaces for n_z ≤ 3 (the thesis' cases), [`polytope`] enumerates the
//! vertices and triangulates for n_z ≤ 7. `polytope` uses `clip`'s
//! half-spaces.

pub(crate) mod clip;
pub(crate) mod polytope;

pub(crate) use clip::{clip_all, Clipped, Halfspace};

//! Fast potential-stability checks that exploit the problem's structure
//! (thesis §4.2, eq. 4.7): the linearised cones written by their edges make (4.7) an
//! LP with only 6 equality rows.
//!
//! - [`EdgeSimplex`]: one-shot checks (new contacts and load each call), a
//!   dense revised simplex on the 6-row phase-1 LP; its dual is the Farkas
//!   certificate. Pyramids (inscribed and outer) price their N edges, the
//!   exact cone prices its best generator in closed form (column generation).
//! - [`FaceMatrix`] / [`RepeatedChecker`]: fixed contacts, many loads: the
//!   contact wrench cone's face matrix is computed once (double description),
//!   then each load is one mat-vec.
//! - [`check_many`] / [`query_many`]: rayon-parallel batches of loads on one
//!   problem, with re-checked verdicts or with fast face-matrix answers.
//! - [`BatchQuery`] / [`stable_many`]: plain wrenches in, `&mut [bool]` out,
//!   screened in f32 with a proven error bound, the f64 face test deciding
//!   the loads within it.
//!
//! Every answer carries evidence that is re-checked in plain arithmetic by
//! the one re-checker behind
//! [`check_witness`](crate::stability::potential::check_witness) and
//! [`check_certificate`](crate::stability::potential::check_certificate)
//! (with the model's facets cached, so without allocation); when the fast
//! path stumbles, the general solver
//! ([`Clarabel`](crate::stability::Clarabel)) answers.

mod batch;
mod faces;
mod repeated;
mod screen;
mod simplex;

pub use batch::{check_many, query_many};
pub use faces::{FaceMatrix, FaceMatrixError};
pub use repeated::{CheckPath, Query, RepeatedChecker};
pub use screen::{stable_many, BatchQuery, MAX_FOLD};
pub use simplex::{EdgeSimplex, FastAnswer, FastLp};

use crate::contact::ContactProblem;
use crate::loads::GroundReaction;
use crate::stability::Verdict;

/// Potential stability by the fast path ([`EdgeSimplex`]), falling back to
/// clarabel when its evidence does not survive the re-check. Allocates a
/// workspace per call; keep an [`EdgeSimplex`] for hot loops.
pub fn potential_stability_fast(problem: &ContactProblem, reaction: &GroundReaction) -> Verdict {
    EdgeSimplex::new().verdict(problem, reaction)
}

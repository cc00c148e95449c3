//! Many loads on one problem, in parallel.

use rayon::prelude::*;

use crate::contact::ContactProblem;
use crate::loads::GroundReaction;
use crate::stability::Verdict;

use super::faces::FaceMatrix;
use super::repeated::{loaded_simplex, Query};
use super::simplex::FastAnswer;
use crate::contact::generating::generating_contacts;

/// Loads per rayon task: enough that a task's overhead is small next to
/// its mat-vecs.
const CHUNK: usize = 4096;

/// Verdicts for every load in `reactions` (in order), computed on rayon's
/// pool with one loaded [`EdgeSimplex`](super::EdgeSimplex) per worker task (holding only the
/// contacts that generate the wrench cone, so interior contacts cost
/// nothing per load); each verdict's
/// evidence is re-checked, and clarabel answers where the simplex cannot.
/// For fast yes/no answers use [`query_many`].
pub fn check_many(problem: &ContactProblem, reactions: &[GroundReaction]) -> Vec<Verdict> {
    let used = generating_contacts(problem);
    reactions
        .par_iter()
        .with_min_len(64)
        .map_init(
            || loaded_simplex(problem, &used),
            |lp, r| lp.verdict_loaded(problem, r),
        )
        .collect()
}

/// The fast answer for every load in `reactions` (in order), as
/// [`RepeatedChecker::query`](super::RepeatedChecker::query) gives it: the
/// face matrix is built once and each load costs one mat-vec, on rayon's
/// pool. No evidence is built; a rejecting face's negated row is the
/// certificate, and [`RepeatedChecker::verdict`](super::RepeatedChecker::verdict)
/// gives the re-checked verdict of any load on demand. Without a face
/// matrix (exact cone, μ = 0, too many faces) each worker runs the simplex,
/// loaded once, and an `Unknown` answer counts as not stable.
pub fn query_many(problem: &ContactProblem, reactions: &[GroundReaction]) -> Vec<Query> {
    match FaceMatrix::new(problem) {
        Ok(faces) => {
            let mut out = vec![
                Query {
                    stable: false,
                    face: None,
                };
                reactions.len()
            ];
            // One plain loop per chunk of loads: no per-load task overhead.
            out.par_chunks_mut(CHUNK)
                .zip(reactions.par_chunks(CHUNK))
                .for_each(|(out, loads)| {
                    faces.violated_faces(loads, |i, face| {
                        out[i] = Query {
                            stable: face.is_none(),
                            face,
                        }
                    });
                });
            out
        }
        Err(_) => {
            let used = generating_contacts(problem);
            reactions
                .par_iter()
                .with_min_len(64)
                .map_init(
                    || loaded_simplex(problem, &used),
                    |lp, r| Query {
                        stable: lp.solve_loaded(problem, r) == FastAnswer::Stable,
                        face: None,
                    },
                )
                .collect()
        }
    }
}

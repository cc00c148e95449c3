//! Fixed contacts, many loads: the face matrix answers each load with one
//! mat-vec; the evidence is produced on demand.

use std::borrow::Cow;

use crate::contact::ContactProblem;
use crate::loads::GroundReaction;
use crate::stability::Verdict;

use super::faces::{FaceMatrix, FaceMatrixError};
use super::simplex::{EdgeSimplex, FastAnswer};
use crate::contact::generating::generating_contacts;
use crate::stability::potential::evidence::{self as recheck, ModelCache};

/// The fast boolean answer for one load.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Query {
    /// Potentially stable (up to the re-check's tolerance).
    pub stable: bool,
    /// The face that rejects the load, when the face matrix decided; its
    /// negated row is the Farkas certificate
    /// ([`FaceMatrix::certificate_direction`]).
    pub face: Option<usize>,
}

/// Checks many loads against one fixed problem.
///
/// [`RepeatedChecker::query`] is the hot path: a mat-vec with the face
/// matrix, no evidence. [`RepeatedChecker::verdict`] gives the full,
/// re-checked verdict: the violated face is re-checked as a certificate, and
/// for "stable" the simplex (then clarabel) produces the witness lazily.
/// Without a face matrix (exact cone, μ = 0, too many faces) both go through
/// the simplex, loaded once with only the contacts that generate the cone
/// (the hull vertices of a uniform planar set).
#[derive(Clone, Debug)]
pub struct RepeatedChecker<'p> {
    problem: Cow<'p, ContactProblem>,
    faces: Result<FaceMatrix, FaceMatrixError>,
    /// Loaded on first use: with a face matrix, queries never need it and
    /// verdicts only for a witness.
    lp: Option<EdgeSimplex>,
    /// The model's facets for the re-check, filled by the first verdict.
    cache: ModelCache,
}

/// The method a [`RepeatedChecker`] answers queries with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum CheckPath {
    /// The precomputed face matrix: one mat-vec per query.
    FaceMatrix,
    /// The warm-started edge simplex.
    EdgeSimplex,
}

impl CheckPath {
    /// "face-matrix" or "edge-simplex".
    pub fn label(&self) -> &'static str {
        match self {
            CheckPath::FaceMatrix => "face-matrix",
            CheckPath::EdgeSimplex => "edge-simplex",
        }
    }
}

impl std::fmt::Display for CheckPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

impl<'p> RepeatedChecker<'p> {
    /// Set-up: builds the face matrix when there is one and loads the simplex.
    pub fn new(problem: &'p ContactProblem) -> Self {
        Self::set_up(Cow::Borrowed(problem))
    }

    /// A checker that owns its problem (e.g. one kept across the instants
    /// of a motion).
    pub fn owned(problem: ContactProblem) -> RepeatedChecker<'static> {
        RepeatedChecker::set_up(Cow::Owned(problem))
    }

    fn set_up(problem: Cow<'p, ContactProblem>) -> Self {
        let faces = FaceMatrix::new(&problem);
        // Without a face matrix every query runs the simplex: load it now,
        // so that queries allocate nothing.
        let mut slot = None;
        if faces.is_err() {
            lp(&mut slot, &problem);
        }
        Self {
            problem,
            faces,
            lp: slot,
            cache: ModelCache::default(),
        }
    }

    /// The problem being checked.
    pub fn problem(&self) -> &ContactProblem {
        &self.problem
    }

    /// The face matrix, or why there is none.
    pub fn face_matrix(&self) -> Result<&FaceMatrix, &FaceMatrixError> {
        self.faces.as_ref()
    }

    /// Which method answers queries.
    pub fn path(&self) -> CheckPath {
        if self.faces.is_ok() {
            CheckPath::FaceMatrix
        } else {
            CheckPath::EdgeSimplex
        }
    }

    /// The fast answer. With a face matrix it is a mat-vec; otherwise the
    /// simplex runs (an `Unknown` simplex answer counts as not stable).
    pub fn query(&mut self, reaction: &GroundReaction) -> Query {
        match &self.faces {
            Ok(f) => {
                let face = f.violated_face(reaction);
                Query {
                    stable: face.is_none(),
                    face,
                }
            }
            Err(_) => Query {
                stable: lp(&mut self.lp, &self.problem).solve_loaded(&self.problem, reaction)
                    == FastAnswer::Stable,
                face: None,
            },
        }
    }

    /// The full verdict with re-checked evidence (allocates the witness).
    pub fn verdict(&mut self, reaction: &GroundReaction) -> Verdict {
        // Filled here, not at set-up: queries never need it.
        self.cache.set(self.problem.model());
        if let Ok(f) = &self.faces {
            if let Some(face) = f.violated_face(reaction) {
                let dir = f.certificate_direction(face);
                if let Ok(certificate) = recheck::certificate(
                    &self.cache,
                    &self.problem,
                    f.lever(),
                    &self.problem.about_pivot(reaction),
                    dir,
                ) {
                    return Verdict::Unstable { certificate };
                }
            }
        }
        lp(&mut self.lp, &self.problem).verdict_loaded(&self.problem, reaction)
    }
}

/// The simplex, loaded with only the contacts that generate the cone (the
/// hull vertices of a uniform planar set) the first time it is needed.
fn lp<'a>(slot: &'a mut Option<EdgeSimplex>, problem: &ContactProblem) -> &'a mut EdgeSimplex {
    slot.get_or_insert_with(|| loaded_simplex(problem, &generating_contacts(problem)))
}

/// A simplex loaded with the contacts `used` of `problem`.
pub(super) fn loaded_simplex(problem: &ContactProblem, used: &[usize]) -> EdgeSimplex {
    let mut lp = EdgeSimplex::new();
    lp.load_subset(problem, used.iter().copied());
    lp
}

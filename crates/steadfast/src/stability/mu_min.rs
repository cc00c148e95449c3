//! μ_min (thesis Fig. 4.11): the smallest common friction coefficient for
//! which the body is potentially stable under a given load and model.
//!
//! For contacts on one plane the equations decouple (§4.1): the normal
//! forces meet (F_Rz, M_Ox, M_Oy) alone and the tangential forces
//! (F_Rx, F_Ry, M_Oz) alone. Writing λₜ' = λₜ/μ and σ = 1/μ turns the
//! bilinear friction constraints into linear ones, so μ_min = 1/σ_max from a
//! single LP (SOCP for the cone). With general normals, bisection on μ over
//! certified verdicts.
//!
//! The decoupled LP poses only the contacts that generate the wrench cone
//! (the hull vertices of a coplanar set with one frame and one μ): for every
//! common μ the cone of all contacts equals the cone of those, so the
//! smallest μ at which the load enters it is the same. Its value is
//! accepted only after a certified verdict on the full problem (all
//! contacts) just above it.

use serde::Serialize;

use crate::contact::constraints::wrench_block;
use crate::contact::generating::generating_contacts;
use crate::contact::ContactProblem;
use crate::error::MAX_MU;
use crate::loads::GroundReaction;
use crate::numerics::conic::Conic;
use crate::numerics::dense_lp::{self, LpOutcome};
use crate::numerics::vec3::{dot, norm};
use crate::stability::potential::fast::EdgeSimplex;
use crate::stability::potential::Verdict;
use crate::stability::unknown::UnknownReason;

/// The answer of [`mu_min`].
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", content = "value", rename_all = "lowercase")]
pub enum MuMin {
    /// The smallest μ (to about 1e-9 of itself) for which the body is
    /// potentially stable.
    Value(f64),
    /// No μ (up to [`MAX_MU`], the largest accepted) makes it stable: the
    /// normal forces alone cannot balance the load (the body tips), or
    /// there is no normal load for friction to act with.
    Never,
    /// The solver could not decide.
    Unknown {
        /// What went wrong.
        reason: UnknownReason,
    },
}

/// Which [`MuMin`] answer it is (`mu_min_status` in the JSON of `check`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum MuMinStatus {
    /// A value was found.
    Value,
    /// No μ suffices.
    Never,
    /// The solver could not decide.
    Unknown,
}

impl MuMinStatus {
    /// "value", "never" or "unknown".
    pub fn label(&self) -> &'static str {
        match self {
            MuMinStatus::Value => "value",
            MuMinStatus::Never => "never",
            MuMinStatus::Unknown => "unknown",
        }
    }
}

impl MuMin {
    /// Which answer this is.
    pub fn status(&self) -> MuMinStatus {
        match self {
            MuMin::Value(_) => MuMinStatus::Value,
            MuMin::Never => MuMinStatus::Never,
            MuMin::Unknown { .. } => MuMinStatus::Unknown,
        }
    }

    /// The value, for [`MuMin::Value`].
    pub fn value(&self) -> Option<f64> {
        match self {
            MuMin::Value(v) => Some(*v),
            _ => None,
        }
    }
}

/// Largest μ tried before answering [`MuMin::Never`]: the largest μ a
/// contact set accepts.
const MU_CEILING: f64 = MAX_MU;

/// μ_min for the problem's friction model; per-contact μ values are replaced
/// by the common μ being sought.
pub fn mu_min(problem: &ContactProblem, reaction: &GroundReaction) -> MuMin {
    mu_min_with(problem, reaction, false)
}

/// [`mu_min`] with the decoupled LP posed to the general solver (clarabel)
/// for every friction model, not to the crate's dense simplex: the
/// reference the fast path is checked against.
pub fn mu_min_general(problem: &ContactProblem, reaction: &GroundReaction) -> MuMin {
    mu_min_with(problem, reaction, true)
}

fn mu_min_with(problem: &ContactProblem, reaction: &GroundReaction, general: bool) -> MuMin {
    // Certified verdicts by the fast path (its evidence re-checked, clarabel
    // behind it), whose witnesses are exact to rounding even for μ = 1e-9.
    let mut lp = EdgeSimplex::new();
    let mut at = |mu: f64| {
        let p = ContactProblem::new(problem.contacts().with_common_mu(mu), problem.model())
            .with_origin(problem.origin())
            .expect("origin already validated");
        lp.verdict(&p, reaction)
    };
    let zero = at(0.0);
    if zero.is_stable() {
        return MuMin::Value(0.0);
    }
    if problem.contacts().is_planar_ground() {
        // The decoupled LP's value is accepted only with evidence: the
        // problem is stable just above it (and then μ_min is within 1e-9 of
        // it, an LP optimum), or certified unstable at the ceiling (Never).
        // Otherwise the certified bisection below answers.
        match decoupled(problem, reaction, general) {
            MuMin::Value(v) if v <= MU_CEILING && at(v * (1.0 + 1e-9)).is_stable() => {
                return MuMin::Value(v * (1.0 + 1e-9))
            }
            MuMin::Never if at(MU_CEILING).is_unstable() => return MuMin::Never,
            MuMin::Value(v) if v > MU_CEILING && at(MU_CEILING).is_unstable() => {
                return MuMin::Never
            }
            _ => {}
        }
    }
    // Bisection over certified verdicts; an unknown verdict counts as not
    // (yet) stable, so the reported μ is one where stability was shown.
    let mut hi = 1.0;
    while !at(hi).is_stable() {
        hi *= 4.0;
        if hi > MU_CEILING {
            return match at(MU_CEILING) {
                Verdict::Unstable { .. } => MuMin::Never,
                Verdict::Stable { .. } => break,
                Verdict::Unknown { reason } => MuMin::Unknown { reason },
            };
        }
    }
    let hi = hi.min(MU_CEILING);
    let mut hi = hi;
    let mut lo = 0.0;
    // Relative precision, so that μ_min = 1e-9 is found to 1e-10 of itself.
    while hi - lo > 1e-10 * hi {
        let mid = 0.5 * (lo + hi);
        if at(mid).is_stable() {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    MuMin::Value(hi)
}

/// μ_min = 1/σ_max for contacts on one plane.
///
/// With the friction pyramids' edges written as unit-μ generators
/// (e_k, 1) of weight α_ik ≥ 0, the normal rows read Σ α N = ŵ_n and the
/// tangential rows Σ α T = σ ŵ_t: an LP with six equality rows, solved by
/// the crate's dense simplex. The exact cone (and `general`) keeps
/// clarabel.
fn decoupled(problem: &ContactProblem, reaction: &GroundReaction, general: bool) -> MuMin {
    let d = Decoupled::new(problem, reaction);
    let edges = problem.model().edges();
    if edges.is_empty() || general {
        return d.socp(problem.model());
    }
    // Columns: every (contact, edge) pair, then σ.
    let mut cols = Vec::with_capacity(d.blocks.len() * edges.len() + 1);
    for b in &d.blocks {
        for e in &edges {
            let mut col = [0.0; dense_lp::ROWS];
            for (r, &row) in NORMAL_ROWS.iter().enumerate() {
                col[r] = d.entry(row, b, 2);
            }
            for (r, &row) in TANGENTIAL_ROWS.iter().enumerate() {
                col[3 + r] = e[0] * d.entry(row, b, 0) + e[1] * d.entry(row, b, 1);
            }
            cols.push(col);
        }
    }
    let mut sigma = [0.0; dense_lp::ROWS];
    let mut rhs = [0.0; dense_lp::ROWS];
    for (r, &row) in NORMAL_ROWS.iter().enumerate() {
        rhs[r] = d.load(row);
    }
    for (r, &row) in TANGENTIAL_ROWS.iter().enumerate() {
        sigma[3 + r] = -d.load(row);
    }
    cols.push(sigma);
    let mut cost = vec![0.0; cols.len()];
    cost[cols.len() - 1] = -1.0;
    match dense_lp::solve(&cols, &cost, rhs) {
        LpOutcome::Optimal { value, .. } if value < 0.0 => MuMin::Value(-1.0 / value),
        LpOutcome::Infeasible => MuMin::Never,
        // σ = 0 at the optimum or unbounded: the caller's certified checks
        // (μ = 0 was already tried) or its bisection answer.
        LpOutcome::Optimal { .. } | LpOutcome::Unbounded => MuMin::Unknown {
            reason: UnknownReason::Numerical("the μ_min LP has no positive optimum"),
        },
        LpOutcome::Failed(why) => MuMin::Unknown {
            reason: UnknownReason::Numerical(why),
        },
    }
}

/// A row direction (force part, moment part) of the decoupled problem.
type Row = ([f64; 3], [f64; 3]);
/// Which directions of the contacts' frame make the rows: (n·F, e1·M,
/// e2·M) and (e1·F, e2·F, n·M), as indices (force or moment, axis) into
/// (e1, e2, n).
const NORMAL_ROWS: [(bool, usize); 3] = [(false, 2), (true, 0), (true, 1)];
const TANGENTIAL_ROWS: [(bool, usize); 3] = [(false, 0), (false, 1), (true, 2)];

/// The decoupled problem's data: each generating contact's wrench block
/// (moments about the centroid over L) and the load in the same units.
struct Decoupled {
    blocks: Vec<[[f64; 3]; 6]>,
    axes: [[f64; 3]; 3],
    force: [f64; 3],
    moment: [f64; 3],
    lever: f64,
    scale: f64,
}

impl Decoupled {
    fn new(problem: &ContactProblem, reaction: &GroundReaction) -> Self {
        let set = problem.contacts();
        // The hull's vertices generate the wrench cone of a uniform coplanar
        // set (every μ is the common one here), so only they enter the LP.
        let all = set.frames();
        let frames: Vec<_> = generating_contacts(problem)
            .into_iter()
            .map(|i| all[i])
            .collect();
        let c = set.centroid();
        let l = problem.lever();
        let w = reaction.about(problem.origin(), c);
        let scale = norm(w.force).max(norm(w.moment) / l);
        let blocks = frames.iter().map(|f| wrench_block(f, c, l)).collect();
        let f0 = frames[0];
        Self {
            blocks,
            axes: [f0.t1, f0.t2, f0.normal],
            force: w.force,
            moment: w.moment,
            lever: l,
            scale,
        }
    }

    fn row(&self, (moment, axis): (bool, usize)) -> Row {
        let a = self.axes[axis];
        if moment {
            ([0.0; 3], a)
        } else {
            (a, [0.0; 3])
        }
    }

    /// The row's value of the load, per unit of the load's scale.
    fn load(&self, row: (bool, usize)) -> f64 {
        let (df, dm) = self.row(row);
        (dot(df, self.force) + dot(dm, self.moment) / self.lever) / self.scale
    }

    /// The row's coefficient of local force component `j` in block `b`.
    fn entry(&self, row: (bool, usize), b: &[[f64; 3]; 6], j: usize) -> f64 {
        let (df, dm) = self.row(row);
        (0..3).map(|k| df[k] * b[k][j] + dm[k] * b[3 + k][j]).sum()
    }

    /// The same LP with the exact cone, as an SOCP over clarabel.
    fn socp(&self, model: crate::contact::FrictionModel) -> MuMin {
        let nv = 3 * self.blocks.len() + 1;
        let sigma = nv - 1;
        let mut lp = Conic::new(nv);
        lp.q[sigma] = -1.0;
        let coeffs = |row, cols: std::ops::Range<usize>| {
            let mut v = Vec::new();
            for (i, b) in self.blocks.iter().enumerate() {
                for j in cols.clone() {
                    v.push((3 * i + j, self.entry(row, b, j)));
                }
            }
            v
        };
        for row in NORMAL_ROWS {
            lp.zero.push((coeffs(row, 2..3), self.load(row)));
        }
        for row in TANGENTIAL_ROWS {
            let mut a = coeffs(row, 0..2);
            a.push((sigma, -self.load(row)));
            lp.zero.push((a, 0.0));
        }
        lp.nonneg.push((vec![(sigma, -1.0)], 0.0));
        for i in 0..self.blocks.len() {
            lp.push_friction(model, 1.0, 3 * i);
        }
        use clarabel::solver::SolverStatus as S;
        match lp.solve(true) {
            Ok(sol) => match sol.status {
                S::Solved | S::AlmostSolved if sol.x[sigma] > 0.0 => {
                    MuMin::Value(1.0 / sol.x[sigma])
                }
                S::PrimalInfeasible | S::AlmostPrimalInfeasible => MuMin::Never,
                other => MuMin::Unknown {
                    reason: UnknownReason::status(other),
                },
            },
            Err(e) => MuMin::Unknown {
                reason: UnknownReason::SolverSetup(e),
            },
        }
    }
}

//! Robustness margin: how far the load may move before potential stability
//! is lost (in the spirit of the equilibrium robustness of
//! hpp-centroidal-dynamics, measured here in wrench space).
//!
//! The norm: moments are taken about the contacts' centroid C and divided by
//! their size L, and everything per unit reference force W = ‖F_R‖ (for a
//! pure moment, F_R = 0: W = ‖M_C‖/L; 1 N for no load at all): ‖δw‖ = max(|δF_x|, |δF_y|, |δF_z|, |δM_x|/L, |δM_y|/L,
//! |δM_z|/L) / W. The margin ε ≥ 0 is the largest radius of such a box
//! around the load that stays potentially stable (all 64 corners, since the
//! stable set is a convex cone); for an unstable load it is −(distance to the
//! nearest stable load). Zero on the boundary.
//!
//! Only the contacts that generate the contact wrench cone enter the LP
//! (for contacts on one plane with one frame and one μ, the vertices of
//! their convex hull, `numerics::hull`). That is exact, not an approximation:
//! the margin is a function of the set of potentially stable loads alone,
//! which is that cone, and a contact inside the hull adds only wrenches that
//! are convex combinations of the hull vertices' (a contact wrench is linear
//! in the contact point). So the reduced LP has the same optimum ε.

use serde::Serialize;

use crate::contact::constraints::wrench_block;
use crate::contact::friction::{edge_force, wrench};
use crate::contact::generating::generating_contacts;
use crate::contact::ContactProblem;
use crate::fast::FaceMatrix;
use crate::loads::GroundReaction;
use crate::numerics::conic::Conic;
use crate::numerics::vec3::norm;
use crate::stability::potential::Verdict;
use crate::stability::unknown::UnknownReason;

/// Margins are capped here (a load that can be changed by 1000 times its
/// own size in every component is robust enough to say so).
pub const MARGIN_CAP: f64 = 1e3;

/// The answer of [`robustness_margin`].
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", content = "value", rename_all = "lowercase")]
pub enum Margin {
    /// Signed margin ε in the norm of the module docs (capped at
    /// [`MARGIN_CAP`]).
    Value(f64),
    /// The solver could not decide.
    Unknown {
        /// What went wrong.
        reason: UnknownReason,
    },
}

impl Margin {
    /// The value, for [`Margin::Value`].
    pub fn value(&self) -> Option<f64> {
        match self {
            Margin::Value(v) => Some(*v),
            Margin::Unknown { .. } => None,
        }
    }
}

/// The margin of `reaction`, whose verdict is `verdict` (its sign comes from
/// the verdict: no margin for an unknown one; [`measured_margin`] measures
/// one without a verdict).
pub fn robustness_margin(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    verdict: &Verdict,
) -> Margin {
    match verdict {
        Verdict::Unknown { reason } => Margin::Unknown {
            reason: reason.clone(),
        },
        Verdict::Stable { .. } => side_margin(problem, reaction, Side::Inside),
        Verdict::Unstable { .. } => side_margin(problem, reaction, Side::Outside),
    }
}

/// The signed margin of a load without a verdict (one the re-check could
/// not decide, typically because it lies within tolerance of the
/// boundary): minus the distance to the nearest stable load when that
/// distance exceeds `band`; otherwise the inner margin ε ≥ 0 when a box of
/// radius ε fits in the stable set, else minus the distance. Both come
/// from the LPs of [`robustness_margin`] (solver accuracy about 1e-9 in
/// this norm), without evidence: a measurement, not a verdict.
pub fn measured_margin(problem: &ContactProblem, reaction: &GroundReaction, band: f64) -> Margin {
    match side_margin(problem, reaction, Side::Outside) {
        Margin::Value(d) if d < -band => Margin::Value(d),
        Margin::Value(d) => match side_margin(problem, reaction, Side::Inside) {
            Margin::Value(e) => Margin::Value(e),
            // Infeasible: no box at all fits, the load is (just) outside.
            Margin::Unknown { .. } => Margin::Value(d),
        },
        unknown => unknown,
    }
}

/// Which side of the boundary a margin LP measures.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    /// The largest box around the load inside the stable set.
    Inside,
    /// The distance to the nearest stable load.
    Outside,
}

fn side_margin(problem: &ContactProblem, reaction: &GroundReaction, side: Side) -> Margin {
    side_margin_by(problem, reaction, side, true)
}

/// The inner margin by the 64-corner LP alone (the tests' reference).
#[cfg(test)]
fn general_inside(problem: &ContactProblem, reaction: &GroundReaction) -> Margin {
    side_margin_by(problem, reaction, Side::Inside, false)
}

fn side_margin_by(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    side: Side,
    faces: bool,
) -> Margin {
    let set = problem.contacts();
    let (c, l) = (set.centroid(), problem.lever());
    let w = reaction.about(problem.origin(), c);
    let wref = match (norm(w.force), norm(w.moment) / l) {
        (f, _) if f > 0.0 => f,
        (_, m) if m > 0.0 => m,
        _ => 1.0,
    };
    let target = [
        w.force[0] / wref,
        w.force[1] / wref,
        w.force[2] / wref,
        w.moment[0] / (l * wref),
        w.moment[1] / (l * wref),
        w.moment[2] / (l * wref),
    ];
    // Only the contacts that generate the wrench cone matter (the hull's
    // vertices of a uniform coplanar set): the margin is the cone's.
    let all = set.frames();
    let frames: Vec<_> = generating_contacts(problem)
        .into_iter()
        .map(|i| all[i])
        .collect();
    let blocks: Vec<_> = frames.iter().map(|f| wrench_block(f, c, l)).collect();
    let nx = 3 * frames.len();
    let row = |k: usize, off: usize| -> Vec<(usize, f64)> {
        blocks
            .iter()
            .enumerate()
            .flat_map(|(i, b)| (0..3).map(move |j| (off + 3 * i + j, b[k][j])))
            .collect()
    };
    if faces && side == Side::Inside {
        if let Some(e) = inside_by_faces(problem, &target) {
            return Margin::Value(e);
        }
    }
    let (lp, eps) = match side {
        Side::Inside => {
            // One copy of the contact forces per corner of the box.
            let eps = 64 * nx;
            let mut lp = Conic::new(eps + 1);
            for corner in 0..64usize {
                let off = corner * nx;
                for (k, &t) in target.iter().enumerate() {
                    let sign = if corner >> k & 1 == 1 { 1.0 } else { -1.0 };
                    let mut a = row(k, off);
                    a.push((eps, -sign));
                    lp.zero.push((a, t));
                }
                for (i, f) in frames.iter().enumerate() {
                    lp.push_friction(problem.model(), f.mu, off + 3 * i);
                }
            }
            lp.nonneg.push((vec![(eps, 1.0)], MARGIN_CAP));
            lp.q[eps] = -1.0;
            (lp, eps)
        }
        Side::Outside => {
            let eps = nx;
            let mut lp = Conic::new(eps + 1);
            for (k, &t) in target.iter().enumerate() {
                let mut a = row(k, 0);
                a.push((eps, -1.0));
                lp.nonneg.push((a, t));
                let mut a: Vec<_> = row(k, 0).into_iter().map(|(j, v)| (j, -v)).collect();
                a.push((eps, -1.0));
                lp.nonneg.push((a, -t));
            }
            for (i, f) in frames.iter().enumerate() {
                lp.push_friction(problem.model(), f.mu, 3 * i);
            }
            lp.q[eps] = 1.0;
            (lp, eps)
        }
    };
    use clarabel::solver::SolverStatus as S;
    match lp.solve(false) {
        Ok(sol) => match sol.status {
            S::Solved | S::AlmostSolved => {
                let e = sol.x[eps].max(0.0);
                Margin::Value(if side == Side::Inside { e } else { -e })
            }
            other => Margin::Unknown {
                reason: UnknownReason::status(other),
            },
        },
        Err(e) => Margin::Unknown {
            reason: UnknownReason::SolverSetup(e),
        },
    }
}

/// The inner margin of a polyhedral model from the face matrix of the
/// contact wrench cone, {ŵ : h_f·ŵ ≤ 0 ∀f} in the margin's scaled
/// coordinates: a box of radius ε about t lies in it iff h_f·t + ε‖h_f‖₁ ≤ 0
/// for every face (the box's worst corner per face), so ε = min_f
/// (−h_f·t)/‖h_f‖₁, the optimum of the 64-corner LP without solving it.
///
/// Each face is re-checked in plain arithmetic against every generator of
/// the cone (ĝ·h ≤ 1e-9·‖ĝ‖‖h‖): then every face is a valid inequality and
/// ε cannot exceed the true margin by more than that. `None` (the LP
/// answers) for the exact cone, a degenerate cone, or a face that fails.
fn inside_by_faces(problem: &ContactProblem, target: &[f64; 6]) -> Option<f64> {
    let fm = FaceMatrix::new(problem).ok()?;
    let l = fm.lever();
    let frames = problem.contacts().frames();
    let edges = &problem.friction_geometry().edges;
    let gens: Vec<[f64; 6]> = generating_contacts(problem)
        .into_iter()
        .flat_map(|i| {
            let f = &frames[i];
            let r = problem.lever_arm(f.position);
            let axes = [f.t1, f.t2, f.normal];
            edges
                .iter()
                .map(move |&e| wrench(r, edge_force(&axes, f.mu, e)))
        })
        .collect();
    let dot6 = |a: &[f64; 6], b: &[f64; 6]| -> f64 { (0..6).map(|k| a[k] * b[k]).sum() };
    let norm6 = |a: &[f64; 6]| dot6(a, a).sqrt();
    let mut best = f64::INFINITY;
    for f in 0..fm.faces() {
        let q = fm.row(f);
        // q takes world moments; the scaled coordinates divide them by L.
        let h = [q[0], q[1], q[2], l * q[3], l * q[4], l * q[5]];
        let hn = norm6(&h);
        if hn.is_nan() || hn <= 0.0 || gens.iter().any(|g| dot6(&h, g) > 1e-9 * hn * norm6(g)) {
            return None;
        }
        let n1: f64 = h.iter().map(|x| x.abs()).sum();
        best = best.min(-dot6(&h, target) / n1);
    }
    best.is_finite().then(|| best.clamp(0.0, MARGIN_CAP))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{ContactSet, FrictionModel};
    use rand::{Rng, SeedableRng};

    /// The face-matrix margin against the 64-corner LP on random contact
    /// sets and loads, to 1e-6 in the margin's own (scale-free) norm: the
    /// LP's accuracy, not the faces', sets the tolerance.
    #[test]
    fn face_margin_matches_the_corner_lp() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let (mut compared, mut stable) = (0, 0);
        for _ in 0..2000 {
            let n = rng.random_range(3..=8);
            let scale = 10f64.powf(rng.random_range(-2.0..2.0));
            let pts: Vec<[f64; 3]> = (0..n)
                .map(|_| {
                    [
                        scale * rng.random_range(-1.0..1.0),
                        scale * rng.random_range(-1.0..1.0),
                        0.0,
                    ]
                })
                .collect();
            let mu = rng.random_range(0.05..1.0);
            let faces = [4, 6, 8][rng.random_range(0..3)];
            let model = if rng.random_bool(0.5) {
                FrictionModel::Pyramid { faces }
            } else {
                FrictionModel::Outer { faces }
            };
            let Ok(set) = ContactSet::on_ground(&pts, mu) else {
                continue;
            };
            let Ok(p) = ContactProblem::new(set, model).with_origin([0.0; 3]) else {
                continue;
            };
            // A centre of pressure among the contacts and a push within
            // friction, so that most loads are stable and the LP answers.
            let w = 10f64.powf(rng.random_range(-1.0..2.0));
            let weights: Vec<f64> = pts.iter().map(|_| rng.random_range(0.0..1.0)).collect();
            let total: f64 = weights.iter().sum::<f64>().max(1e-12);
            let cop = pts.iter().zip(&weights).fold([0.0; 3], |a, (q, k)| {
                [a[0] + q[0] * k / total, a[1] + q[1] * k / total, 0.0]
            });
            let force = [
                w * mu * rng.random_range(-0.6..0.6),
                w * mu * rng.random_range(-0.6..0.6),
                w,
            ];
            let tz = w * mu * scale * rng.random_range(-0.05..0.05);
            let m = crate::numerics::vec3::cross(cop, force);
            let r = GroundReaction {
                force,
                moment: [m[0], m[1], m[2] + tz],
            };
            let set = p.contacts();
            let (c, l) = (set.centroid(), p.lever());
            let wc = r.about(p.origin(), c);
            let wref = norm(wc.force);
            let t = [
                wc.force[0] / wref,
                wc.force[1] / wref,
                wc.force[2] / wref,
                wc.moment[0] / (l * wref),
                wc.moment[1] / (l * wref),
                wc.moment[2] / (l * wref),
            ];
            let Some(fast) = inside_by_faces(&p, &t) else {
                continue;
            };
            let lp = match general_inside(&p, &r) {
                Margin::Value(v) => v,
                Margin::Unknown { .. } => continue,
            };
            compared += 1;
            if lp > 1e-6 {
                stable += 1;
            }
            assert!(
                (fast - lp).abs() <= 1e-6 * (1.0 + lp.abs()),
                "faces {fast} vs LP {lp} on {pts:?}, μ = {mu}, {model}, {r:?}"
            );
        }
        eprintln!("face margin: {compared} instances compared, {stable} with a positive margin");
        assert!(compared >= 1000, "only {compared} instances compared");
        assert!(stable >= 660, "only {stable} stable instances");
    }
}

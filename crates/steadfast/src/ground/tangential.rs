//! The tangential problem (4.9) with the normal forces fixed: friction forces
//! balancing (F_Rx, F_Ry, M_Oz) under the friction model, found by a small
//! clarabel LP (SOCP for the cone) and re-checked in plain arithmetic. It
//! gives the witness forces of Table 6.1 and settles the cone's membership
//! where the inner and outer pyramids disagree.
//!
//! Where the solver finds (4.9) infeasible, its Farkas direction is a
//! certificate that can be re-checked the same way: a unit a in
//! (F_x, F_y, M_z/L) with a·w_t > Σ_i F_zi μ_i h_P((B_i R_i)ᵀa), h_P the
//! support function of the friction polygon (the unit disc for the cone).
//! Every wrench friction can supply has a·w ≤ that sum, so w_t is not one.

use crate::contact::constraints::friction_excess;
use crate::contact::FrictionModel;
use crate::ground::GroundProblem;
use crate::numerics::conic::Conic;
use crate::numerics::vec3::norm;

/// Re-check tolerance (scaled units).
const CHECK: f64 = 1e-7;

/// Local tangential forces (λ₁, λ₂) per contact (scaled units) that satisfy
/// (4.9) and the friction model with normal forces `fz` (scaled), or `None`
/// when the solver finds none that survives the re-check.
pub(crate) fn tangential_witness(
    g: &GroundProblem,
    model: FrictionModel,
    fz: &[f64],
) -> Option<Vec<[f64; 2]>> {
    match solve(g, model, fz, g.wt) {
        Some(Solved::Feasible(lam)) => check(g, model, fz, &lam).then_some(lam),
        _ => None,
    }
}

/// A decided tangential problem (4.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Tangential {
    /// Friction balances w_t (a witness passed its re-check).
    Held,
    /// It cannot: the unit direction `a` with its positive
    /// [`separation`] (scaled units), re-checked.
    Separated { a: [f64; 3], by: f64 },
}

/// Whether friction can balance the tangential load with normal forces
/// `fz` (scaled), with re-checked evidence either way; `None` when the
/// solver gives neither a witness nor a separating direction that passes.
///
/// A load that the solver finds just outside, by less than the re-check's
/// tolerance along its direction, is solved again moved inward by half
/// that tolerance: its forces then balance w_t to within the tolerance, as
/// any witness must. For the cone, where the SOCP stalls, the LPs of finer
/// pyramids are tried: forces within an inscribed polygon lie in the disc,
/// and a direction that separates w_t from the outer polygons' sum
/// separates it from the discs' too; each answer is re-checked against the
/// cone itself.
pub(crate) fn tangential_decision(
    g: &GroundProblem,
    model: FrictionModel,
    fz: &[f64],
) -> Option<Tangential> {
    let first = decide_by(g, model, model, fz);
    if first.is_some() || model != FrictionModel::Cone {
        return first;
    }
    FINER.iter().find_map(|&(faces, outer)| {
        let by = if outer {
            FrictionModel::Outer { faces }
        } else {
            FrictionModel::Pyramid { faces }
        };
        decide_by(g, by, model, fz)
    })
}

/// The cone's fallbacks, in order: (faces, outer).
const FINER: [(usize, bool); 4] = [(64, false), (64, true), (256, false), (256, true)];

/// The problem solved under `solved`, its answer re-checked under `model`.
fn decide_by(
    g: &GroundProblem,
    solved: FrictionModel,
    model: FrictionModel,
    fz: &[f64],
) -> Option<Tangential> {
    let held = |lam: &[[f64; 2]]| check(g, model, fz, lam).then_some(Tangential::Held);
    match solve(g, solved, fz, g.wt)? {
        Solved::Feasible(lam) => held(&lam),
        Solved::Infeasible(y) => {
            // The sign of a Farkas vector depends on the solver's
            // convention; the re-check decides, so both are tried.
            let (by, a) = [y, y.map(|v| -v)]
                .into_iter()
                .map(|a| (separation(g, model, fz, a), a.map(|v| v / norm(a))))
                .fold(
                    (f64::NEG_INFINITY, [0.0; 3]),
                    |b, c| if c.0 > b.0 { c } else { b },
                );
            if by > CHECK {
                return Some(Tangential::Separated { a, by });
            }
            if !by.is_finite() {
                return None;
            }
            // Within the re-check's tolerance of the boundary: forces for
            // the load moved inward along a by half that tolerance balance
            // w_t itself to within it (the re-check decides).
            let w = std::array::from_fn(|k| g.wt[k] - 0.5 * CHECK * a[k]);
            match solve(g, solved, fz, w)? {
                Solved::Feasible(lam) => held(&lam),
                Solved::Infeasible(_) => None,
            }
        }
    }
}

/// [`tangential_decision`] as membership of F_z in S.
pub(crate) fn tangential_membership(
    g: &GroundProblem,
    model: FrictionModel,
    fz: &[f64],
) -> Option<bool> {
    tangential_decision(g, model, fz).map(|t| t == Tangential::Held)
}

/// The solver's answer to (4.9): local tangential forces, or the dual of
/// the three tangential rows when it finds them infeasible.
enum Solved {
    Feasible(Vec<[f64; 2]>),
    Infeasible([f64; 3]),
}

/// (4.9) for the tangential load `w` (scaled).
fn solve(g: &GroundProblem, model: FrictionModel, fz: &[f64], w: [f64; 3]) -> Option<Solved> {
    let nc = g.len();
    // Only contacts that can carry friction get variables: a cone
    // ‖λ‖ ≤ μ·F_z = 0 would pin λ to zero on the cone's apex, where the
    // interior-point method stalls (and λ = 0 is what they carry).
    let active: Vec<usize> = (0..nc).filter(|&i| g.mu[i] * fz[i] > 0.0).collect();
    if active.is_empty() {
        return Some(if w.iter().all(|x| *x == 0.0) {
            Solved::Feasible(vec![[0.0; 2]; nc])
        } else {
            Solved::Infeasible(w)
        });
    }
    let mut lp = Conic::new(2 * active.len());
    for (row, w) in w.iter().enumerate() {
        let mut coeffs = Vec::with_capacity(2 * active.len());
        for (v, &i) in active.iter().enumerate() {
            coeffs.push((2 * v, g.tangential_wrench(i, [1.0, 0.0])[row]));
            coeffs.push((2 * v + 1, g.tangential_wrench(i, [0.0, 1.0])[row]));
        }
        lp.zero.push((coeffs, *w));
    }
    for (v, &i) in active.iter().enumerate() {
        lp.push_tangential_friction(model, g.mu[i] * fz[i], 2 * v);
    }
    let sol = lp.solve(true).ok()?;
    use clarabel::solver::SolverStatus as S;
    match sol.status {
        S::Solved | S::AlmostSolved => {
            let mut lam = vec![[0.0; 2]; nc];
            for (v, &i) in active.iter().enumerate() {
                lam[i] = [sol.x[2 * v], sol.x[2 * v + 1]];
            }
            Some(Solved::Feasible(lam))
        }
        // The three rows of (4.9) come first.
        S::PrimalInfeasible | S::AlmostPrimalInfeasible => {
            Some(Solved::Infeasible(std::array::from_fn(|k| {
                sol.z.get(k).copied().unwrap_or(0.0)
            })))
        }
        _ => None,
    }
}

/// a·w_t − Σ_i F_zi μ_i h_P((B_i R_i)ᵀa) for a scaled to unit length (scaled
/// units; −∞ for a zero or non-finite a): positive proves that no admissible
/// friction forces balance w_t.
pub(crate) fn separation(g: &GroundProblem, model: FrictionModel, fz: &[f64], a: [f64; 3]) -> f64 {
    let n = norm(a);
    if !(n.is_finite() && n > 0.0) {
        return f64::NEG_INFINITY;
    }
    let a = a.map(|v| v / n);
    let dot = |u: [f64; 3]| u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
    let edges = model.edges(); // the polygon's vertices; empty for the cone
    let mut supply = 0.0;
    for (i, f) in fz.iter().enumerate() {
        let u = [
            dot(g.tangential_wrench(i, [1.0, 0.0])),
            dot(g.tangential_wrench(i, [0.0, 1.0])),
        ];
        let h = if edges.is_empty() {
            u[0].hypot(u[1])
        } else {
            edges
                .iter()
                .fold(f64::NEG_INFINITY, |m, e| m.max(e[0] * u[0] + e[1] * u[1]))
        };
        supply += f.max(0.0) * g.mu[i] * h;
    }
    dot(g.wt) - supply
}

/// Re-checks (4.9) and the friction model for local tangential forces.
pub(crate) fn check(g: &GroundProblem, model: FrictionModel, fz: &[f64], lam: &[[f64; 2]]) -> bool {
    let facets = model.facet_normals(); // empty for the cone
    let mut w = [0.0; 3];
    for (i, l) in lam.iter().enumerate() {
        let t = g.tangential_wrench(i, *l);
        for k in 0..3 {
            w[k] += t[k];
        }
        if friction_excess(&facets, model.apothem(), g.mu[i], [l[0], l[1], fz[i]]) > CHECK {
            return false;
        }
    }
    (0..3).all(|k| (w[k] - g.wt[k]).abs() <= CHECK)
}

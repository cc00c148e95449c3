//! Potential stability (thesis §4.1, §4.3): do admissible contact forces
//! exist that are statically equivalent to the ground reaction (eq. 4.4/4.7)
//! and satisfy the friction model (4.5/4.16–4.20) and F_zi ≥ 0 (4.6)?
//!
//! Every answer carries its evidence, re-checked here in plain arithmetic:
//! witness forces for "stable", a Farkas certificate for "unstable". A
//! solver failure, or evidence that does not survive the re-check, is
//! "unknown", never a verdict.

pub(crate) mod evidence;
pub mod fast;

use crate::contact::constraints::wrench_block;
use crate::contact::generating::generating_contacts;
use crate::contact::{ContactProblem, FrictionModel};
use crate::loads::GroundReaction;
use crate::numerics::conic::Conic;
use crate::stability::unknown::UnknownReason;

pub use evidence::{
    check_certificate, check_witness, friction_violation, load_scale, Certificate, RawOutcome,
    Verdict, TOLERANCE,
};
pub(crate) use evidence::{scale_with_lever, verify};

/// A general solver of the potential-stability problem. Its answers are
/// re-checked in plain arithmetic before a verdict is returned (see
/// [`potential_stability_with`]), so an implementation may be approximate.
/// A solver owns its workspace: `solve` takes `&mut self`, so one kept
/// across calls reuses what it allocated.
pub trait PotentialSolver {
    /// A short name for reports ("clarabel", …).
    fn name(&self) -> &'static str;
    /// Looks for contact forces balancing `reaction`, or a certificate.
    fn solve(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> RawOutcome;
}

/// The interior-point conic solver clarabel: LP for the pyramids, SOCP for
/// the exact cone.
///
/// It solves the always-feasible form: maximise the common slack t (≤ 1, in
/// units of the load's scale) of every friction and normal-force constraint
/// subject to (4.7). t* ≥ 0 gives admissible forces; t* < 0 makes the
/// equality rows' optimal dual a Farkas certificate (c·w = t* < 0). Unlike the
/// bare feasibility problem, this never stalls on loads near the boundary.
#[derive(Clone, Copy, Debug, Default)]
pub struct Clarabel;

impl PotentialSolver for Clarabel {
    fn name(&self) -> &'static str {
        "clarabel"
    }

    fn solve(&mut self, problem: &ContactProblem, reaction: &GroundReaction) -> RawOutcome {
        // The normal frame: moments about the centroid C divided by the
        // contact radius L, forces per unit load s, and each contact's
        // tangential force per unit μ_i (λₜ = m_i·λₜ', m_i = min(μ_i, 1)), so
        // that the slack t is relative to μ·f_n and a μ of 1e-9 is as well
        // conditioned as a μ of 1.
        let l = problem.lever();
        let c = problem.pivot();
        let rc = problem.about_pivot(reaction);
        let s = scale_with_lever(&rc, l);
        if s == 0.0 {
            return RawOutcome::Feasible(vec![[0.0; 3]; problem.contacts().len()]);
        }
        if !s.is_finite() {
            return RawOutcome::Failed(UnknownReason::LoadTooLarge);
        }
        // Coplanar contacts with one frame and one μ: the hull's vertices
        // generate the whole wrench cone, so only they enter the LP; the
        // witness gives the others zero force.
        let all = problem.contacts().frames();
        let used = generating_contacts(problem);
        let frames: Vec<_> = used.iter().map(|&i| all[i]).collect();
        let t = 3 * frames.len();
        let mut lp = Conic::new(t + 1);
        lp.q[t] = -1.0;
        lp.nonneg.push((vec![(t, 1.0)], 1.0));
        let w = scaled_load(&rc, s, l);
        let blocks: Vec<_> = frames
            .iter()
            .map(|f| {
                let m = tangential_unit(f.mu);
                let mut b = wrench_block(f, c, l);
                for row in &mut b {
                    row[0] *= m;
                    row[1] *= m;
                }
                b
            })
            .collect();
        for (row, &wr) in w.iter().enumerate() {
            let coeffs = blocks
                .iter()
                .enumerate()
                .flat_map(|(i, b)| (0..3).map(move |j| (3 * i + j, b[row][j])))
                .collect();
            lp.zero.push((coeffs, wr));
        }
        for (i, f) in frames.iter().enumerate() {
            let mu = f.mu / tangential_unit(f.mu);
            lp.push_friction_slack(problem.model(), mu, 3 * i, Some(t));
        }
        let sol = match lp.solve(false) {
            Ok(sol) => sol,
            Err(e) => return RawOutcome::Failed(UnknownReason::SolverSetup(e)),
        };
        use clarabel::solver::SolverStatus as S;
        match sol.status {
            S::Solved | S::AlmostSolved => {
                let mut forces = vec![[0.0; 3]; all.len()];
                for (k, f) in frames.iter().enumerate() {
                    let x = &sol.x[3 * k..3 * k + 3];
                    let m = tangential_unit(f.mu);
                    let local = project(problem.model(), f.mu, [m * x[0], m * x[1], x[2]]);
                    forces[used[k]] = f.force(local.map(|v| v * s));
                }
                // Forces that pass the re-check are a witness even when t* is
                // a hair below zero (a load on the boundary).
                if sol.x[t] >= 0.0 || check_witness(problem, reaction, &forces).is_ok() {
                    RawOutcome::Feasible(forces)
                } else {
                    // At the optimum c·w = t* < 0 for c the equality rows'
                    // dual z (about C); undo the moment scaling.
                    let y = &sol.z[..6];
                    RawOutcome::Infeasible([y[0], y[1], y[2], y[3] / l, y[4] / l, y[5] / l])
                }
            }
            // Inconsistent equality rows (a moment about a line of
            // contacts, or about their one point): the equality rows' part
            // of clarabel's infeasibility ray is the Farkas direction, of a
            // sign its convention fixes; the re-check decides which, if any.
            S::PrimalInfeasible | S::AlmostPrimalInfeasible => {
                let y = &sol.z[..6];
                let dir = [y[0], y[1], y[2], y[3] / l, y[4] / l, y[5] / l];
                let neg = dir.map(|v| -v);
                [neg, dir]
                    .into_iter()
                    .find(|d| check_certificate(problem, reaction, *d).is_ok())
                    .map_or_else(
                        || RawOutcome::Failed(UnknownReason::status(sol.status)),
                        RawOutcome::Infeasible,
                    )
            }
            other => RawOutcome::Failed(UnknownReason::status(other)),
        }
    }
}

/// The unit of a contact's tangential variables in the normal frame:
/// min(μ, 1), or 1 for μ = 0.
fn tangential_unit(mu: f64) -> f64 {
    if mu > 0.0 {
        mu.min(1.0)
    } else {
        1.0
    }
}

/// The nearest point of the friction model to a local force that an
/// interior-point solver left a rounding error outside it: λₙ clipped at 0,
/// λₜ shrunk onto the cone or the pyramid. A witness is re-checked after
/// this, so the projection only removes the solver's tolerance from the
/// friction rows, where a relative test (per unit μ·f_n) would otherwise fail.
fn project(model: FrictionModel, mu: f64, local: [f64; 3]) -> [f64; 3] {
    let [mut l1, mut l2, ln] = local;
    let ln = ln.max(0.0);
    let limit = mu * model.apothem() * ln;
    let k = match model {
        FrictionModel::Cone => {
            let t = l1.hypot(l2);
            if t > limit {
                limit / t
            } else {
                1.0
            }
        }
        _ => model
            .facet_normals()
            .iter()
            .map(|a| a[0] * l1 + a[1] * l2)
            .filter(|&v| v > limit)
            .fold(1.0, |k: f64, v| k.min(limit / v)),
    };
    l1 *= k;
    l2 *= k;
    [l1, l2, ln]
}

/// Potential stability with the default general solver ([`Clarabel`]).
pub fn potential_stability(problem: &ContactProblem, reaction: &GroundReaction) -> Verdict {
    potential_stability_with(problem, reaction, &mut Clarabel)
}

/// Potential stability with a given solver; its evidence is re-checked.
pub fn potential_stability_with(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    solver: &mut dyn PotentialSolver,
) -> Verdict {
    verify(problem, reaction, solver.solve(problem, reaction))
}

fn scaled_load(r: &GroundReaction, s: f64, l: f64) -> [f64; 6] {
    let [fx, fy, fz] = r.force;
    let [mx, my, mz] = r.moment;
    [
        fx / s,
        fy / s,
        fz / s,
        mx / (l * s),
        my / (l * s),
        mz / (l * s),
    ]
}

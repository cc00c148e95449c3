//! How much margin a plan has: the smallest μ and the shortest
//! move duration T per 90° at which every rotation of the plan stays
//! executable, each found by bisection over re-certifying the plan's own
//! motion scenarios (the moves are kept; only μ or T changes).
//!
//! Executability is monotone in μ: a larger μ widens every friction cone
//! of §4.1 (eq. 4.16), so every potentially stable instant stays so. In T
//! it is monotone too when every instant is statically stable: with one
//! joint moving along the quintic of eq. (5.32) on a grid of fixed N_d, the
//! grid's configurations do not depend on T and the inertial loads scale
//! with θ̇² and θ̈, i.e. with 1/T², so the load at an instant moves along a
//! straight segment towards the static load as T grows; the resistible
//! loads form a convex cone, so once inside it stays inside. (An instant
//! the solver cannot decide would break this; the bisection then still
//! reports a T it has certified.)
//!
//! And a margin in metres: how deep the robot's CoM lies in its equilibrium
//! region (the CoM positions at which the group can stand, §4.1) before and
//! after each rotation, where the joints are at rest (eq. 5.32 starts and
//! ends with zero velocity and acceleration), so the region is the static
//! one of that configuration; and how deep it lies in the guaranteed region
//! (PS = 100 %, §4.3) of that configuration too.

use serde::Serialize;
use steadfast::dynamics::TrajectorySpec;
use steadfast::error::Result;
use steadfast::motion::MotionScenario;
use steadfast::stability::{equilibrium_region, guaranteed_region, Region};

use crate::certify::certify;

/// Bisection steps: the interval shrinks by 2⁻²⁴ (≈ 6e-8 relative).
const STEPS: usize = 24;

/// The margins of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Margins {
    /// The smallest μ (at the plan's T) at which every move is executable,
    /// to within `mu_tolerance` above it.
    pub mu_min: f64,
    /// Bisection bracket width of μ_min.
    pub mu_tolerance: f64,
    /// The shortest T per 90° (at the plan's μ) at which every move is
    /// executable, to within `duration_tolerance` above it.
    pub duration_min: f64,
    /// Bisection bracket width of T_min, s.
    pub duration_tolerance: f64,
    /// Motion analyses the two bisections ran.
    pub checks: usize,
}

fn with_mu(sc: &MotionScenario, mu: f64) -> MotionScenario {
    MotionScenario { mu, ..sc.clone() }
}

fn with_duration(sc: &MotionScenario, t: f64, t0: f64) -> MotionScenario {
    let mut out = sc.clone();
    for m in out.motion.iter_mut() {
        if let TrajectorySpec::Quintic { t_f, .. } = m {
            // t_f = T · |turns|: scale by T / T0.
            *t_f *= t / t0;
        }
    }
    out
}

/// Whether every scenario is executable, counting the analyses.
fn all_ok(scs: &[MotionScenario], checks: &mut usize) -> Result<bool> {
    for sc in scs {
        *checks += 1;
        if !certify(sc)?.executable {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The smallest value in [lo, hi] at which `ok` holds, given that it holds
/// at `hi`: (value, bracket width).
fn bisect(mut lo: f64, mut hi: f64, mut ok: impl FnMut(f64) -> Result<bool>) -> Result<(f64, f64)> {
    if ok(lo)? {
        return Ok((lo, 0.0));
    }
    for _ in 0..STEPS {
        let mid = 0.5 * (lo + hi);
        if ok(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok((hi, hi - lo))
}

/// The margins of an executable plan with μ = `mu` and T = `t0` per 90°,
/// given the motion scenarios of its rotations (`PlannedMove::scenario`);
/// `None` when the plan has no rotation.
pub fn margins(scs: &[MotionScenario], mu: f64, t0: f64) -> Result<Option<Margins>> {
    if scs.is_empty() {
        return Ok(None);
    }
    let mut checks = 0;
    let (mu_min, mu_tolerance) = bisect(0.0, mu, |v| {
        let s: Vec<_> = scs.iter().map(|sc| with_mu(sc, v)).collect();
        all_ok(&s, &mut checks)
    })?;
    let (duration_min, duration_tolerance) = bisect(t0 * 1e-3, t0, |v| {
        let s: Vec<_> = scs.iter().map(|sc| with_duration(sc, v, t0)).collect();
        all_ok(&s, &mut checks)
    })?;
    Ok(Some(Margins {
        mu_min,
        mu_tolerance,
        duration_min,
        duration_tolerance,
        checks,
    }))
}

/// How deep the robot's CoM lies in the equilibrium region of its contacts
/// (`EquilibriumRegion::depth`, m) and in their guaranteed region
/// (`GuaranteedRegion::depth`), before and after one rotation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ComDepth {
    /// At the start of the move, m: the distance from the CoM (projected
    /// along gravity) to the region's nearest edge, negative outside; null
    /// when the region is not a polygon (empty, unbounded or unknown).
    pub before: Option<f64>,
    /// At the end of the move, m, as `before`.
    pub after: Option<f64>,
    /// At the start of the move, m: the distance from the CoM to the edge
    /// of the guaranteed region (PS = 100 %), negative outside; null when
    /// there is none to measure: the equilibrium region not a polygon, the
    /// contacts not on one plane, the guaranteed region empty or not known
    /// exactly.
    pub guaranteed_before: Option<f64>,
    /// At the end of the move, m, as `guaranteed_before`.
    pub guaranteed_after: Option<f64>,
}

/// Rays asked of the guaranteed region: its depth is measured only where it
/// is exact, so the bracketing fallback is kept as cheap as it can be.
const FEWEST_RAYS: usize = 3;

/// The CoM depths of one rotation's motion scenario, at t = 0 and t = t_f.
pub fn com_depth(scenario: &MotionScenario) -> Result<ComDepth> {
    let model = scenario.build()?;
    let mut ws = model.workspace();
    let end = model.grid().t_f();
    let planar = model.problem().contacts().is_planar_ground();
    // (equilibrium depth, guaranteed depth) at t.
    let mut at = |t: f64| -> Result<(Option<f64>, Option<f64>)> {
        let loads = model.loads_at(&mut ws, t)?;
        let com = loads.center_of_mass;
        Ok(match equilibrium_region(model.problem(), &loads)? {
            Region::Polygon { region } => {
                let g = if planar {
                    guaranteed_region(model.problem(), &loads, &region, FEWEST_RAYS)?
                        .depth(&region, com)
                } else {
                    None
                };
                (Some(region.depth(com)), g)
            }
            _ => (None, None),
        })
    };
    let (before, guaranteed_before) = at(0.0)?;
    let (after, guaranteed_after) = at(end)?;
    Ok(ComDepth {
        before,
        after,
        guaranteed_before,
        guaranteed_after,
    })
}

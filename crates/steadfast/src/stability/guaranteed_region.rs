//! The guaranteed region (thesis §4.3): the CoM positions across gravity,
//! everything else held, at which the body is guaranteed stable (PS =
//! 100 %: every valid normal-force distribution can be held by friction).
//!
//! Its shape (docs/regions.md has the proofs). By §4.3 (and
//! [`guaranteed_stability`]) the body is guaranteed stable iff every vertex
//! of V_N lies in S, and a vertex of V_N is a distribution on three
//! contacts i, j, k: F_z times the barycentric coordinates, in triangle
//! P_i P_j P_k, of the centre of pressure, which the CoM moves rigidly.
//! On a triangle the vertex is affine in the CoM and S convex, so the CoMs
//! whose vertex on that triangle is in S form a convex set G_T; the region
//! is G = E ∩ ⋂_T (G_T ∪ (plane ∖ T)), E the equilibrium region: in each
//! cell of the arrangement of the lines through two contacts a convex
//! polygon, but not convex (nor even connected) in general. So:
//!
//! - With **no tangential load** (F_R along the normal, no moment about it,
//!   wherever the CoM is) every valid distribution is held by zero friction
//!   forces: G = E exactly ([`GuaranteedRegion::Equilibrium`]).
//! - Otherwise it is bracketed along rays from a guaranteed CoM (the seed):
//!   along each, [`RAY_SAMPLES`] CoMs out to the edge of E are tested with
//!   the exact vertex test; between the last that passes and the first that
//!   fails, bisection gives a CoM that passes and one at most `gap` farther
//!   out that fails with a counterexample (a vertex of V_N outside S). A
//!   ray whose samples all pass reaches the edge of E guaranteed, beyond
//!   which the body is not even potentially stable (E's certificates).
//!   Between samples nothing is claimed: G need not be star-shaped.

use serde::Serialize;

use crate::contact::ContactProblem;
use crate::error::Result;
use crate::ground::GroundProblem;
use crate::loads::Loads;
use crate::stability::equilibrium_region::{
    plane_coordinates, plane_point, reaction_with_com, EquilibriumRegion,
};
use crate::stability::guaranteed::{guaranteed_stability, Counterexample, Guaranteed};

/// How close, per contact radius L, each ray's inside and outside CoMs are.
pub const RAY_GAP: f64 = 1e-6;

/// CoMs tested along each ray, evenly spaced from the seed to the edge of
/// the equilibrium region, before the first failing one is bisected.
pub const RAY_SAMPLES: usize = 32;

/// Grid points per side tried for a seed when neither the CoM as given nor
/// the region's vertex mean is guaranteed (the deepest guaranteed one is
/// taken).
const SEED_GRID: usize = 15;

/// A tangential load below this, per unit of the load's scale, is none.
const NO_TANGENTIAL: f64 = 1e-12;

/// One ray from the seed, with the evidence of where it leaves the region.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct GuaranteedRay {
    /// Its unit direction in the region's plane (along the axes u, v).
    pub direction: [f64; 2],
    /// A CoM along it that passes the exact guaranteed test (every vertex of
    /// V_N in S), as do the samples between it and the seed, m: the edge of
    /// the equilibrium region when every sample passes.
    pub inside: [f64; 3],
    /// A CoM at most `gap` beyond `inside` that is not guaranteed, m (the
    /// first failing sample's bracket); none when every sample passed.
    pub outside: Option<[f64; 3]>,
    /// At `outside`: a vertex of V_N that friction cannot hold (none there
    /// when V_N is empty, the body tipping).
    pub counterexample: Option<Counterexample>,
}

/// What [`guaranteed_region`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum GuaranteedRegion {
    /// No tangential load at any CoM: the guaranteed region is the
    /// equilibrium region, exactly (zero friction forces hold every valid
    /// distribution).
    Equilibrium,
    /// Under a tangential load: the region's boundary bracketed along rays
    /// from a guaranteed CoM.
    Rays {
        /// The guaranteed CoM the rays start from, m.
        seed: [f64; 3],
        /// The rays, evenly spread in angle, counter-clockwise from u.
        rays: Vec<GuaranteedRay>,
        /// The largest distance between a ray's inside and outside CoMs, m.
        gap: f64,
        /// Exact guaranteed tests run.
        tests: usize,
    },
    /// No guaranteed CoM was found among those tried (the CoM as given,
    /// the region's vertex mean, a 15 × 15 grid over it): not a proof that
    /// there is none.
    NoneFound {
        /// CoMs tested.
        tried: usize,
    },
}

/// Is the CoM at `com` guaranteed? The load moved there.
fn test_at(problem: &ContactProblem, loads: &Loads, com: [f64; 3]) -> Result<Guaranteed> {
    let r = reaction_with_com(problem, loads, com)?;
    guaranteed_stability(problem, &r)
}

/// Whether the tangential load (F_Rx, F_Ry, M_Oz in the contacts' plane)
/// is zero at `com`, per unit of the load's scale.
fn no_tangential(problem: &ContactProblem, loads: &Loads, com: [f64; 3]) -> Result<bool> {
    let g = GroundProblem::new(problem, &reaction_with_com(problem, loads, com)?)?;
    let t = g.tangential_load();
    let n = g.normal_load();
    let size = |v: [f64; 3]| v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    Ok(size(t) <= NO_TANGENTIAL * size(n).max(size(t)).max(f64::MIN_POSITIVE))
}

/// The guaranteed region of `loads`' CoM on `problem`, within `region` (its
/// equilibrium region, from
/// [`equilibrium_region`](crate::stability::equilibrium_region())), with
/// `rays` rays (≥ 3) when it has to be bracketed.
///
/// # Errors
/// The contacts not on one plane with one normal (`contacts`: guaranteed
/// stability is defined there only, §4.3), `rays` below 3, and those of
/// [`Loads::ground_reaction`].
pub fn guaranteed_region(
    problem: &ContactProblem,
    loads: &Loads,
    region: &EquilibriumRegion,
    rays: usize,
) -> Result<GuaranteedRegion> {
    if rays < 3 {
        return Err(crate::error::Error::invalid("rays", "at least 3"));
    }
    let l = problem.contacts().length();
    let c0 = loads.center_of_mass;
    let at = |p: [f64; 2]| plane_point(&region.axes, c0, p);
    let verts: Vec<[f64; 2]> = region
        .vertices
        .iter()
        .map(|x| plane_coordinates(&region.axes, c0, x.com))
        .collect();
    // The tangential load is affine in the CoM: zero at three points not on
    // a line is zero everywhere.
    let zero = [[0.0, 0.0], [l, 0.0], [0.0, l]]
        .iter()
        .map(|&p| no_tangential(problem, loads, at(p)))
        .collect::<Result<Vec<bool>>>()?;
    if zero.iter().all(|&z| z) {
        return Ok(GuaranteedRegion::Equilibrium);
    }
    // The seed.
    let mean = {
        let n = verts.len().max(1) as f64;
        [
            verts.iter().map(|p| p[0]).sum::<f64>() / n,
            verts.iter().map(|p| p[1]).sum::<f64>() / n,
        ]
    };
    let inside_e = |p: [f64; 2]| inside_polygon(&verts, region, p);
    let mut tests = 0;
    let mut seed = None;
    for p in [[0.0, 0.0], mean] {
        if inside_e(p) && seed.is_none() {
            tests += 1;
            if test_at(problem, loads, at(p))?.is_guaranteed() {
                seed = Some(p);
            }
        }
    }
    if seed.is_none() {
        // The grid point deepest in the guaranteed ones found: farthest (in
        // grid steps) from every grid point that is not guaranteed or not
        // in E, so that the rays see as much of the region as they can.
        let (lo, hi) = region.bounds(c0);
        let f = |k: usize, a: usize| lo[k] + (hi[k] - lo[k]) * (a as f64 + 0.5) / SEED_GRID as f64;
        let mut good = Vec::with_capacity(SEED_GRID * SEED_GRID);
        for j in 0..SEED_GRID {
            for i in 0..SEED_GRID {
                let p = [f(0, i), f(1, j)];
                let ok = inside_e(p) && {
                    tests += 1;
                    test_at(problem, loads, at(p))?.is_guaranteed()
                };
                good.push(((i, j), p, ok));
            }
        }
        let depth = |(i, j): (usize, usize)| {
            good.iter()
                .filter(|g| !g.2)
                .map(|g| i.abs_diff(g.0 .0).max(j.abs_diff(g.0 .1)))
                .min()
                .unwrap_or(SEED_GRID)
        };
        let mut best: Option<(usize, [f64; 2])> = None;
        for g in good.iter().filter(|g| g.2) {
            let d = depth(g.0);
            if best.is_none_or(|(b, _)| d > b) {
                best = Some((d, g.1));
            }
        }
        seed = best.map(|b| b.1);
    }
    let Some(s) = seed else {
        return Ok(GuaranteedRegion::NoneFound { tried: tests });
    };
    let gap = RAY_GAP * l;
    let mut out = Vec::with_capacity(rays);
    for k in 0..rays {
        let th = 2.0 * std::f64::consts::PI * k as f64 / rays as f64;
        let d = [th.cos(), th.sin()];
        let t_end = ray_exit(&verts, region, s, d);
        let point = |t: f64| [s[0] + t * d[0], s[1] + t * d[1]];
        // The first of RAY_SAMPLES evenly spaced CoMs out to the edge of E
        // that is not guaranteed, if any.
        let mut first_fail = None;
        let mut lo = 0.0;
        for i in 1..=RAY_SAMPLES {
            let t = t_end * i as f64 / RAY_SAMPLES as f64;
            tests += 1;
            let g = test_at(problem, loads, at(point(t)))?;
            if g.is_guaranteed() {
                lo = t;
            } else {
                first_fail = Some((t, g));
                break;
            }
        }
        let Some((hi, end)) = first_fail else {
            out.push(GuaranteedRay {
                direction: d,
                inside: at(point(t_end)),
                outside: None,
                counterexample: None,
            });
            continue;
        };
        // Bisection: lo passes, hi fails.
        let (mut hi, mut fail) = (hi, end);
        while hi - lo > gap {
            let mid = 0.5 * (lo + hi);
            tests += 1;
            let g = test_at(problem, loads, at(point(mid)))?;
            if g.is_guaranteed() {
                lo = mid;
            } else {
                hi = mid;
                fail = g;
            }
        }
        out.push(GuaranteedRay {
            direction: d,
            inside: at(point(lo)),
            outside: Some(at(point(hi))),
            counterexample: fail.counterexample().cloned(),
        });
    }
    Ok(GuaranteedRegion::Rays {
        seed: at(s),
        rays: out,
        gap,
        tests,
    })
}

/// Whether p is inside (or on) the region's polygon: on the inner side of
/// each edge's outward normal.
fn inside_polygon(verts: &[[f64; 2]], region: &EquilibriumRegion, p: [f64; 2]) -> bool {
    region.edges.iter().enumerate().all(|(k, e)| {
        let a = verts[k];
        e.normal[0] * (p[0] - a[0]) + e.normal[1] * (p[1] - a[1]) <= 0.0
    })
}

/// How far from s along d the ray leaves the region's polygon.
fn ray_exit(verts: &[[f64; 2]], region: &EquilibriumRegion, s: [f64; 2], d: [f64; 2]) -> f64 {
    let mut t = f64::INFINITY;
    for (k, e) in region.edges.iter().enumerate() {
        let nd = e.normal[0] * d[0] + e.normal[1] * d[1];
        if nd > 0.0 {
            let a = verts[k];
            let room = e.normal[0] * (a[0] - s[0]) + e.normal[1] * (a[1] - s[1]);
            t = t.min(room.max(0.0) / nd);
        }
    }
    if t.is_finite() {
        t
    } else {
        0.0
    }
}

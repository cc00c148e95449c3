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
//! - With a **pyramid model and a tangential load**, S is a polyhedron
//!   whose rows Σ_i F_zi h_i(a) ≥ |a·w_t| keep their normals a and
//!   supports h_i(a) (the geometry's) wherever the CoM is; F_z is F_R's
//!   and the CoM does not move it; the centre of pressure and w_t move with
//!   the CoM by affine maps (w_t only when gravity is off the contacts'
//!   normal, through M_Oz). So in each cell each row and containing
//!   triangle is one half-plane (w_t fixed) or two (F_z Σ h β ∓ a·w_t ≥ 0,
//!   w_t moving): the region is computed exactly, as convex pieces
//!   ([`GuaranteedRegion::Exact`]; each piece's mean re-checked).
//! - Beyond the exact construction's work bound ([`EXACT_WORK`]), or when a
//!   piece's re-check fails, it is bracketed along rays from a guaranteed
//!   CoM (the seed; [`guaranteed_rays`]):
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
use crate::ground::{GroundProblem, StableSet};
use crate::loads::Loads;
use crate::numerics::hull::convex_hull;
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
    /// Exactly, under a tangential load and a pyramid model (whether the
    /// CoM leaves that load as it is or, gravity off the contacts' normal,
    /// moves it): convex pieces, one per cell of the arrangement of the
    /// lines through two contacts that the region meets (docs/regions.md
    /// proves the shape); no piece when no CoM is guaranteed.
    Exact {
        /// The pieces: convex polygons of CoMs, m, counter-clockwise in the
        /// plane's axes, each one's vertex mean re-checked by the exact
        /// vertex test.
        pieces: Vec<Vec<[f64; 3]>>,
        /// Their total area, m².
        area: f64,
        /// Cells of the arrangement inside the equilibrium region.
        cells: usize,
    },
    /// Otherwise (beyond [`EXACT_WORK`], or a piece whose re-check failed):
    /// the region's boundary bracketed along rays from a guaranteed CoM.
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

impl GuaranteedRegion {
    /// How deep `com` lies in the guaranteed region, m, in the plane across
    /// gravity of `equilibrium` (the region it was computed in; the point
    /// projected along gravity): inside, the distance to the region's
    /// boundary (edges shared by two pieces are not boundary); outside,
    /// minus the distance to the nearest piece. When the region is the
    /// equilibrium region, [`EquilibriumRegion::depth`]. `None` when it is
    /// not known exactly (rays, none found) or is empty: no distance then.
    pub fn depth(&self, equilibrium: &EquilibriumRegion, com: [f64; 3]) -> Option<f64> {
        let pieces = match self {
            GuaranteedRegion::Equilibrium => return Some(equilibrium.depth(com)),
            GuaranteedRegion::Exact { pieces, .. } if !pieces.is_empty() => pieces,
            _ => return None,
        };
        let flat: Vec<Poly> = pieces
            .iter()
            .map(|q| {
                q.iter()
                    .map(|&x| plane_coordinates(&equilibrium.axes, com, x))
                    .collect()
            })
            .collect();
        // Shared edges match to rounding of the region's extent.
        let (lo, hi) = flat.iter().flatten().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1])],
                    [hi[0].max(p[0]), hi[1].max(p[1])],
                )
            },
        );
        let size = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let tol = 1e-9 * size.max(f64::MIN_POSITIVE);
        let inside = flat.iter().any(|q| {
            (0..q.len()).all(|k| {
                let (a, b) = (q[k], q[(k + 1) % q.len()]);
                cross2(sub2(b, a), sub2([0.0, 0.0], a)) >= -tol * norm2(sub2(b, a))
            })
        });
        if !inside {
            let d = flat
                .iter()
                .flat_map(|q| (0..q.len()).map(move |k| (q[k], q[(k + 1) % q.len()])))
                .map(|(a, b)| segment_distance(a, b))
                .fold(f64::INFINITY, f64::min);
            return Some(-d);
        }
        // The boundary: each edge less the parts another piece's edge
        // covers from the other side (collinear, opposite direction).
        let mut depth = f64::INFINITY;
        for (i, q) in flat.iter().enumerate() {
            for k in 0..q.len() {
                let (a, b) = (q[k], q[(k + 1) % q.len()]);
                let e = sub2(b, a);
                let len2 = e[0] * e[0] + e[1] * e[1];
                if len2 == 0.0 {
                    continue;
                }
                let len = len2.sqrt();
                let mut covered: Vec<[f64; 2]> = Vec::new();
                for (m, r) in flat.iter().enumerate() {
                    if m == i {
                        continue;
                    }
                    for h in 0..r.len() {
                        let (c, d) = (r[h], r[(h + 1) % r.len()]);
                        let on = |x: [f64; 2]| cross2(e, sub2(x, a)).abs() <= tol * len;
                        if on(c) && on(d) && e[0] * (d[0] - c[0]) + e[1] * (d[1] - c[1]) < 0.0 {
                            let t =
                                |x: [f64; 2]| (e[0] * (x[0] - a[0]) + e[1] * (x[1] - a[1])) / len2;
                            let (t0, t1) = (t(d).max(0.0), t(c).min(1.0));
                            if t1 > t0 {
                                covered.push([t0, t1]);
                            }
                        }
                    }
                }
                covered.sort_by(|x, y| x[0].total_cmp(&y[0]));
                // The uncovered parts [from, to] of [0, 1].
                let mut from = 0.0;
                let at = |t: f64| [a[0] + t * e[0], a[1] + t * e[1]];
                for c in covered {
                    if c[0] > from + tol / len {
                        depth = depth.min(segment_distance(at(from), at(c[0])));
                    }
                    from = f64::max(from, c[1]);
                }
                if from < 1.0 - tol / len {
                    depth = depth.min(segment_distance(at(from), b));
                }
            }
        }
        Some(depth)
    }
}

fn sub2(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross2(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn norm2(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

/// The distance from the origin to the segment a b.
fn segment_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let e = sub2(b, a);
    let len2 = e[0] * e[0] + e[1] * e[1];
    let t = if len2 > 0.0 {
        (-(a[0] * e[0] + a[1] * e[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm2([a[0] + t * e[0], a[1] + t * e[1]])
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
    if let Some((pieces, cells)) = exact_pieces(problem, loads, &verts, &at)? {
        let area = pieces.iter().map(|q| poly_area(q).abs()).sum();
        return Ok(GuaranteedRegion::Exact {
            pieces: pieces
                .iter()
                .map(|q| q.iter().map(|&x| at(x)).collect())
                .collect(),
            area,
            cells,
        });
    }
    guaranteed_rays(problem, loads, region, rays)
}

/// The guaranteed region bracketed along `rays` rays (≥ 3) from a
/// guaranteed CoM, whatever its shape: what [`guaranteed_region`] answers
/// when the exact construction does not apply (the work bound, or a piece
/// whose re-check fails), and a check on it. [`GuaranteedRegion::Rays`], or
/// [`GuaranteedRegion::NoneFound`] when no CoM tried is guaranteed.
///
/// # Errors
/// As [`guaranteed_region`].
pub fn guaranteed_rays(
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

/// The most (arrangement cells × triangles containing a cell × rows of S)
/// the exact construction visits; beyond it the region is bracketed along
/// rays instead (the work is bounded before anything is allocated for it).
pub const EXACT_WORK: usize = 20_000_000;

/// Pieces thinner than this, per contact radius L (twice the area over the
/// perimeter), are dropped: slivers between the equilibrium region's edges,
/// which its LPs place to their tolerance, and the lines through contacts
/// that bound the support polygon exactly. No CoM in one is farther than
/// that from the rest of the region or from its outside.
const SLIVER: f64 = 1e-9;

/// The normal load F_z and the tangential load count as not moving with the
/// CoM when they differ by less than this, per unit of the load's scale,
/// between CoMs a contact radius apart: far above the rounding of moments
/// taken about a point 10⁷ contact radii away, and a dependence this weak
/// moves the region by no more than the vertex test's own tolerance.
const FIXED_LOAD: f64 = 1e-9;

/// A convex polygon (counter-clockwise) of the plane.
type Poly = Vec<[f64; 2]>;

fn poly_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    0.5 * (0..n)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
}

/// Whether the polygon is thinner than `width` (twice its area over its
/// perimeter; degenerate polygons are).
fn thin(p: &[[f64; 2]], width: f64) -> bool {
    let n = p.len();
    if n < 3 {
        return true;
    }
    let perimeter: f64 = (0..n)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % n]);
            (b[0] - a[0]).hypot(b[1] - a[1])
        })
        .sum();
    2.0 * poly_area(p).abs() <= width * perimeter
}

fn poly_mean(p: &[[f64; 2]]) -> [f64; 2] {
    let n = p.len().max(1) as f64;
    [
        p.iter().map(|q| q[0]).sum::<f64>() / n,
        p.iter().map(|q| q[1]).sum::<f64>() / n,
    ]
}

/// The part of the convex polygon `p` where c + g·x ≥ 0 (Sutherland–Hodgman
/// for one half-plane).
fn clip(p: &[[f64; 2]], c: f64, g: [f64; 2]) -> Poly {
    let f = |x: [f64; 2]| c + g[0] * x[0] + g[1] * x[1];
    let mut out = Vec::with_capacity(p.len() + 1);
    for k in 0..p.len() {
        let (a, b) = (p[k], p[(k + 1) % p.len()]);
        let (fa, fb) = (f(a), f(b));
        if fa >= 0.0 {
            out.push(a);
        }
        if (fa >= 0.0) != (fb >= 0.0) {
            let t = fa / (fa - fb);
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// The exact region, a union of polygons (docs/regions.md, "The guaranteed
/// region: its shape"): a pyramid model, so that S is a polyhedron, and a
/// total normal load that does not depend on the CoM (F_R's), so that the
/// centre of pressure p moves with the CoM by an affine map; the tangential
/// load w_t is affine in p too (constant when gravity is along the
/// contacts' normal). E, in p, is cut by every line through two contacts;
/// in each cell the vertices of V_N are the distributions F_z β_T(p) of the
/// triangles T that contain it, each affine in p, and every row of S on
/// each is one half-plane (w_t fixed) or two (F_z Σ h β ∓ a·w_t(p) ≥ 0):
/// the cell clipped by them all is where the CoM is guaranteed.
/// Each kept piece's mean is re-checked by the exact vertex test; `None`
/// when the conditions do not hold, the work would exceed [`EXACT_WORK`],
/// or a re-check fails (the rays answer then).
fn exact_pieces(
    problem: &ContactProblem,
    loads: &Loads,
    verts: &[[f64; 2]],
    at: &dyn Fn([f64; 2]) -> [f64; 3],
) -> Result<Option<(Vec<Poly>, usize)>> {
    let model = problem.model();
    let l = problem.contacts().length();
    let ground = |q: [f64; 2]| -> Result<GroundProblem> {
        GroundProblem::new(problem, &reaction_with_com(problem, loads, at(q))?)
    };
    let gs = [ground([0.0, 0.0])?, ground([l, 0.0])?, ground([0.0, l])?];
    let Some(s) = StableSet::new(&gs[0], model) else {
        return Ok(None);
    };
    // In newtons (each problem is scaled by its own load scale).
    let unscaled = |g: &GroundProblem| {
        (
            g.normal_load().map(|x| x * g.scale()),
            g.tangential_load().map(|x| x * g.scale()),
        )
    };
    let (b0, t0) = unscaled(&gs[0]);
    let size = b0.iter().chain(&t0).map(|x| x.abs()).fold(0.0, f64::max);
    // F_z is F_R's normal part, which the CoM never moves; checked anyway,
    // since the construction needs it.
    let fz_fixed = gs[1..]
        .iter()
        .all(|g| (unscaled(g).0[0] - b0[0]).abs() <= FIXED_LOAD * size);
    if !fz_fixed || b0[0] <= 0.0 {
        return Ok(None);
    }
    // w_t(q) = t0 + D q in gs[0]'s scaled units (D's columns per metre of
    // u and v): zero when the CoM leaves the tangential load as it is.
    let scale0 = gs[0].scale();
    let mut d = [[0.0; 2]; 3];
    let mut moves = false;
    for (c, g) in gs[1..].iter().enumerate() {
        let t = unscaled(g).1;
        for k in 0..3 {
            if (t[k] - t0[k]).abs() > FIXED_LOAD * size {
                moves = true;
            }
            d[k][c] = (t[k] - t0[k]) / (l * scale0);
        }
    }
    if !moves {
        d = [[0.0; 2]; 3];
    }
    // p(q) = p0 + J q, in the ground problem's coordinates (per L, about P₁).
    let cop = |g: &GroundProblem| {
        let b = g.normal_load();
        [-b[2] / b[0], b[1] / b[0]]
    };
    let p0 = cop(&gs[0]);
    let (pu, pv) = (cop(&gs[1]), cop(&gs[2]));
    let j = [
        [(pu[0] - p0[0]) / l, (pv[0] - p0[0]) / l],
        [(pu[1] - p0[1]) / l, (pv[1] - p0[1]) / l],
    ];
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    // A NaN determinant is refused too.
    if det.is_nan() || det.abs() <= 1e-12 / (l * l) {
        return Ok(None);
    }
    let to_p = |q: [f64; 2]| {
        [
            p0[0] + j[0][0] * q[0] + j[0][1] * q[1],
            p0[1] + j[1][0] * q[0] + j[1][1] * q[1],
        ]
    };
    let to_q = |p: [f64; 2]| {
        let d = [p[0] - p0[0], p[1] - p0[1]];
        [
            (j[1][1] * d[0] - j[0][1] * d[1]) / det,
            (-j[1][0] * d[0] + j[0][0] * d[1]) / det,
        ]
    };
    let g0 = &gs[0];
    let n = g0.len();
    let pts: Vec<[f64; 2]> = (0..n).map(|i| g0.point(i)).collect();
    // The lines through two contacts (coincident contacts give none), as
    // unit normal and offset, each once.
    let mut lines: Vec<([f64; 2], f64)> = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let d = [pts[b][0] - pts[a][0], pts[b][1] - pts[a][1]];
            let len = d[0].hypot(d[1]);
            if len <= 1e-12 {
                continue;
            }
            let normal = [-d[1] / len, d[0] / len];
            let off = normal[0] * pts[a][0] + normal[1] * pts[a][1];
            let same = lines.iter().any(|(m, o)| {
                let sign = m[0] * normal[0] + m[1] * normal[1];
                (m[0] * normal[1] - m[1] * normal[0]).abs() <= 1e-12
                    && (sign * o - off).abs() <= 1e-12
            });
            if !same {
                lines.push((normal, off));
            }
        }
    }
    // The nondegenerate triangles, with β_T(p) = α + γ p.
    let mut triangles: Vec<([usize; 3], [[f64; 3]; 3])> = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                let (x, y) = (pts[a], [pts[b], pts[c]]);
                let m = [
                    [y[0][0] - x[0], y[1][0] - x[0]],
                    [y[0][1] - x[1], y[1][1] - x[1]],
                ];
                let dm = m[0][0] * m[1][1] - m[0][1] * m[1][0];
                if dm.abs() <= 1e-12 {
                    continue;
                }
                // (β_b, β_c) = M⁻¹ (p − P_a), β_a = 1 − β_b − β_c.
                let inv = [[m[1][1] / dm, -m[0][1] / dm], [-m[1][0] / dm, m[0][0] / dm]];
                let row = |r: [f64; 2]| [-(r[0] * x[0] + r[1] * x[1]), r[0], r[1]];
                let bb = row(inv[0]);
                let bc = row(inv[1]);
                let ba = [1.0 - bb[0] - bc[0], -bb[1] - bc[1], -bb[2] - bc[2]];
                triangles.push(([a, b, c], [ba, bb, bc]));
            }
        }
    }
    let cells = 1 + lines.len() + lines.len() * lines.len().saturating_sub(1) / 2;
    // A moving tangential load clips by both signs of each row.
    let sides = if moves { 2 } else { 1 };
    if cells
        .saturating_mul(triangles.len().max(1))
        .saturating_mul(s.rows().max(1))
        .saturating_mul(sides)
        > EXACT_WORK
    {
        return Ok(None);
    }
    // E in p, cut by every line.
    let mut pieces: Vec<Poly> = vec![verts.iter().map(|&q| to_p(q)).collect()];
    if poly_area(&pieces[0]) < 0.0 {
        pieces[0].reverse();
    }
    for (normal, off) in &lines {
        let mut next = Vec::with_capacity(pieces.len() * 2);
        for piece in pieces {
            for sign in [1.0, -1.0] {
                let part = clip(&piece, -sign * off, [sign * normal[0], sign * normal[1]]);
                if !thin(&part, SLIVER) {
                    next.push(part);
                }
            }
        }
        pieces = next;
    }
    let cells = pieces.len();
    let fz = g0.normal_load()[0];
    // a·w_t(p) = ac + ag·p, with q = J⁻¹ (p − p0).
    let t0s = g0.tangential_load();
    let inv = [
        [j[1][1] / det, -j[0][1] / det],
        [-j[1][0] / det, j[0][0] / det],
    ];
    let wt_row = |a: &[f64; 3]| {
        let ad = [
            (0..3).map(|k| a[k] * d[k][0]).sum::<f64>(),
            (0..3).map(|k| a[k] * d[k][1]).sum::<f64>(),
        ];
        let ag = [
            ad[0] * inv[0][0] + ad[1] * inv[1][0],
            ad[0] * inv[0][1] + ad[1] * inv[1][1],
        ];
        let at0 = (0..3).map(|k| a[k] * t0s[k]).sum::<f64>();
        (at0 - ag[0] * p0[0] - ag[1] * p0[1], ag)
    };
    let mut kept = Vec::new();
    for cell in pieces {
        let m = poly_mean(&cell);
        let mut piece = cell;
        // A cell no triangle contains lies outside the support polygon (a
        // sliver of E's tolerance): V_N is empty there.
        let mut contained = false;
        for (idx, beta) in &triangles {
            let inside = beta
                .iter()
                .all(|bt| bt[0] + bt[1] * m[0] + bt[2] * m[1] > 0.0);
            if !inside {
                continue;
            }
            contained = true;
            'rows: for ((h, rhs), a) in s.halfspaces().zip(s.normals()) {
                // F_z Σ_k h_k β_k(p) ≥ |a·w_t|: one half-plane when w_t
                // stays put, else F_z Σ_k h_k β_k(p) ∓ a·w_t(p) ≥ 0, both
                // affine in p.
                let mut c = 0.0;
                let mut g = [0.0, 0.0];
                for (k, &i) in idx.iter().enumerate() {
                    c += fz * h[i] * beta[k][0];
                    g[0] += fz * h[i] * beta[k][1];
                    g[1] += fz * h[i] * beta[k][2];
                }
                let rows = if moves {
                    let (ac, ag) = wt_row(a);
                    [(-ac, [-ag[0], -ag[1]]), (ac, ag)]
                } else {
                    [(-rhs, [0.0, 0.0]); 2]
                };
                for &(rc, rg) in &rows[..sides] {
                    piece = clip(&piece, c + rc, [g[0] + rg[0], g[1] + rg[1]]);
                    if piece.len() < 3 {
                        break 'rows;
                    }
                }
            }
            if thin(&piece, SLIVER) {
                piece.clear();
                break;
            }
        }
        if contained && piece.len() >= 3 {
            kept.push(piece);
        }
    }
    // The evidence: each piece's mean passes the exact vertex test.
    let mut out = Vec::with_capacity(kept.len());
    for piece in kept {
        let q: Poly = piece.iter().map(|&p| to_q(p)).collect();
        // Clipping through a vertex repeats it, up to rounding that can
        // leave a tiny reflex turn: the hull of the vertices (dropping
        // turns within rounding) is the piece, convex and counter-clockwise.
        let mut q: Poly = convex_hull(&q, 1e-12).iter().map(|&k| q[k]).collect();
        let near = |a: &[f64; 2], b: &[f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]) <= 1e-12 * l;
        q.dedup_by(|a, b| near(a, b));
        while q.len() > 1 && near(&q[0], &q[q.len() - 1]) {
            q.pop();
        }
        if thin(&q, SLIVER * l) {
            continue;
        }
        let r = reaction_with_com(problem, loads, at(poly_mean(&q)))?;
        if !guaranteed_stability(problem, &r)?.is_guaranteed() {
            return Ok(None);
        }
        out.push(q);
    }
    Ok(Some((out, cells)))
}

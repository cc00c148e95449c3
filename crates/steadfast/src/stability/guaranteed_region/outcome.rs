//! What [`guaranteed_region`](super::guaranteed_region()) answers, and the
//! CoM's depth in it.

use serde::Serialize;

use crate::stability::equilibrium_region::{plane_coordinates, EquilibriumRegion};
use crate::stability::guaranteed::Counterexample;

use super::pieces::Poly;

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

/// What [`guaranteed_region`](super::guaranteed_region()) found.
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
    /// Otherwise (beyond [`EXACT_WORK`](super::EXACT_WORK), or a piece whose re-check failed):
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
    /// The region as convex pieces of CoM positions (m) when it is known
    /// exactly: its pieces, or `equilibrium`'s polygon when it is the whole
    /// equilibrium region. `None` when bracketed (rays) or none was found.
    pub fn exact_pieces(&self, equilibrium: &EquilibriumRegion) -> Option<Vec<Vec<[f64; 3]>>> {
        match self {
            GuaranteedRegion::Exact { pieces, .. } => Some(pieces.clone()),
            GuaranteedRegion::Equilibrium => {
                Some(vec![equilibrium.vertices.iter().map(|v| v.com).collect()])
            }
            _ => None,
        }
    }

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

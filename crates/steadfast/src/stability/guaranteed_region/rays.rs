//! The guaranteed region bracketed along rays from a guaranteed CoM (the
//! seed): along each ray [`RAY_SAMPLES`] CoMs out to the edge of the
//! equilibrium region are tested with the exact vertex test, and the first
//! that fails is bisected against the last that passes, down to
//! [`RAY_GAP`] contact radii; the outer CoM carries its counterexample.
//! What [`guaranteed_region`](super::guaranteed_region()) answers where its
//! exact pieces do not apply, and a check on them.

use crate::contact::ContactProblem;
use crate::error::Result;
use crate::loads::Loads;
use crate::stability::equilibrium_region::{
    plane_coordinates, plane_point, reaction_with_com, EquilibriumRegion,
};
use crate::stability::guaranteed::{guaranteed_stability, Guaranteed};

use super::outcome::{GuaranteedRay, GuaranteedRegion};

/// How close, per contact radius L, each ray's inside and outside CoMs are.
pub const RAY_GAP: f64 = 1e-6;

/// CoMs tested along each ray, evenly spaced from the seed to the edge of
/// the equilibrium region, before the first failing one is bisected.
pub const RAY_SAMPLES: usize = 32;

/// Grid points per side tried for a seed when neither the CoM as given nor
/// the region's vertex mean is guaranteed (the deepest guaranteed one is
/// taken).
const SEED_GRID: usize = 15;

/// The guaranteed region bracketed along `rays` rays (≥ 3) from a
/// guaranteed CoM, whatever its shape: what
/// [`guaranteed_region`](super::guaranteed_region()) answers
/// when the exact construction does not apply (the work bound, or a piece
/// whose re-check fails), and a check on it. [`GuaranteedRegion::Rays`], or
/// [`GuaranteedRegion::NoneFound`] when no CoM tried is guaranteed.
///
/// # Errors
/// As [`guaranteed_region`](super::guaranteed_region()).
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

/// Is the CoM at `com` guaranteed? The load moved there.
fn test_at(problem: &ContactProblem, loads: &Loads, com: [f64; 3]) -> Result<Guaranteed> {
    let r = reaction_with_com(problem, loads, com)?;
    guaranteed_stability(problem, &r)
}

//! The guaranteed region exactly, as convex pieces (docs/regions.md, "The
//! guaranteed region: its shape"): the equilibrium region, mapped to the
//! centre of pressure, cut by the lines through two contacts, and each cell
//! clipped by the half-planes of every row of S on every triangle that
//! contains it.

use crate::contact::ContactProblem;
use crate::error::Result;
use crate::ground::{GroundProblem, StableSet};
use crate::loads::Loads;
use crate::numerics::hull::convex_hull;
use crate::stability::equilibrium_region::reaction_with_com;
use crate::stability::guaranteed::guaranteed_stability;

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
pub(super) type Poly = Vec<[f64; 2]>;

pub(super) fn poly_area(p: &[[f64; 2]]) -> f64 {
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
pub(super) fn exact_pieces(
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

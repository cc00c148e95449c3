//! Guaranteed stability for many contacts, without listing the vertices of
//! V_N (there are O(n_c³) of them) or tabulating the facet normals of S
//! (O(n_c²k²)).
//!
//! V_N ⊆ S iff every facet inequality of S, Σ_i F_zi h_i(a) ≥ |a·w_t|
//! (h_i the support of contact i's zonotope, a a facet normal), holds at
//! the minimum of its left side over V_N: a 3-row LP
//! ([`LowestVertex`]) whose optimum is a vertex of V_N, the counterexample
//! when the inequality fails.
//!
//! Most normals never need the LP. A tangential generator d of contact i is
//! the wrench of a unit force along a line through P_i, and a facet normal
//! a ⊥ d_ip, d_jq with a_z ≠ 0 reads a·(f, m) = a_z × (moment of f about
//! Q), Q the intersection of those two lines (Q = P_i for contact i's own
//! pairs). Writing ω(P) = (a_x − a_z y, a_y + a_z x), h_i(a) = μ_i N_i(ω(P_i))
//! with N_i(ω) = Σ_j |ω·g_ij| a seminorm, affine ω and Σ F_zi = F_z, Σ F_zi
//! P_i = F_z p (p the centre of pressure) give, by the triangle inequality,
//!
//!   min over V_N ≥ F_z μ N(ω(p))   (one frame and one μ), or
//!   min over V_N ≥ F_z μ_min ρ ‖ω(p)‖   (ρ = min of N on unit vectors),
//!
//! while a·w_t = ω(p)·F_t + a_z M_p (M_p the tangential load's moment about
//! p). With κ = min over unit ω of the bound minus |ω·F_t|, κ > 0 leaves
//! only the normals with κ‖ω(p)‖ < |a_z||M_p|, i.e. ‖Q − p‖ < |M_p|/κ: the
//! lines of generators that pass within that radius of p, and their
//! intersections inside it. A gravity load (w_t = 0) needs no LP at all.
//!
//! Lines that coincide to 1e-12 (scaled by the contact radius) are merged,
//! so a grid's rows count once; the normal of a merged line differs from a
//! member's by that much, far inside the 1e-9 tolerance of the test.
//! Memory is O(n_c·k); candidates are processed in bounded chunks.

use super::outcome::{Counterexample, Guaranteed, GuaranteedMethod};
use crate::contact::friction::ConeBracket;
use crate::contact::FrictionModel;
use crate::ground::lowest_vertex::{LowestVertex, Start};
use crate::ground::membership::MEMBER_TOL;
use crate::ground::valid_normal_forces::{Vertex, FEAS};
use crate::ground::GroundProblem;
use crate::numerics::vec3::{cross, dot, norm};

/// Lines or normals closer than this (scaled units) count as one.
const SAME: f64 = 1e-12;
/// Candidate normals buffered before they are sorted, merged and checked.
const CHUNK: usize = 1 << 16;

/// One pyramid model's answer.
enum Outcome {
    /// Every facet inequality holds on all of V_N; the LPs solved.
    Holds(usize),
    /// This vertex violates the inequality of unit normal `a` by `m` < 0.
    Fails {
        vertex: Vertex,
        a: [f64; 3],
        m: f64,
        checked: usize,
    },
    /// V_N is empty.
    Empty,
}

/// Guaranteed stability by facet LPs; `None` when the LP could not settle
/// (or, for the cone, the bracketing pyramids up to 256 faces disagree), so
/// that the caller falls back to the vertex enumeration.
pub(super) fn guaranteed(g: &GroundProblem, model: FrictionModel) -> Option<Guaranteed> {
    let method = GuaranteedMethod::FacetLps;
    let holds = |vertices_checked| Guaranteed::Yes {
        method,
        vertices_checked,
    };
    let fails = |counterexample, vertices_checked| Guaranteed::No {
        method,
        vertices_checked,
        counterexample,
    };
    let counterexample = |v: &Vertex, a: [f64; 3], shortfall: Option<f64>| {
        let mut f = vec![0.0; g.len()];
        for (t, &i) in v.support.iter().enumerate() {
            f[i] = v.forces[t];
        }
        Counterexample {
            normal_forces: g.newtons(&f),
            support: v.support,
            direction: Some(a),
            shortfall,
        }
    };
    match model {
        FrictionModel::Cone => {
            // pyramid:N ⊂ cone ⊂ outer:N: the inner one proves, the outer
            // one refutes.
            // Every other rung of the ladder: each try is a few LPs.
            for faces in ConeBracket::LADDER.into_iter().skip(1).step_by(2) {
                match check(g, FrictionModel::Pyramid { faces })? {
                    Outcome::Holds(n) => return Some(holds(n)),
                    Outcome::Empty => return Some(Guaranteed::Tips { method }),
                    Outcome::Fails { .. } => {}
                }
                if let Outcome::Fails {
                    vertex, a, checked, ..
                } = check(g, FrictionModel::Outer { faces })?
                {
                    let c = counterexample(&vertex, a, None);
                    return Some(fails(c, checked));
                }
            }
            None
        }
        m => Some(match check(g, m)? {
            Outcome::Holds(n) => holds(n),
            Outcome::Empty => Guaranteed::Tips { method },
            Outcome::Fails {
                vertex,
                a,
                m,
                checked,
            } => {
                let c = counterexample(&vertex, a, Some(-m * g.scale));
                fails(c, checked)
            }
        }),
    }
}

/// A line of action of one generator: unit direction u (canonical sign),
/// offset o = P × u, its angle in [0, π).
#[derive(Clone, Copy)]
struct Line {
    angle: f64,
    o: f64,
    u: [f64; 2],
}

impl Line {
    fn new(p: [f64; 2], d: [f64; 3]) -> Option<Self> {
        let l = d[0].hypot(d[1]);
        if l <= 0.0 || l.is_nan() {
            return None;
        }
        let mut u = [d[0] / l, d[1] / l];
        if u[1] < 0.0 || (u[1] == 0.0 && u[0] < 0.0) {
            u = [-u[0], -u[1]];
        }
        Some(Self {
            angle: u[1].atan2(u[0]),
            o: p[0] * u[1] - p[1] * u[0],
            u,
        })
    }

    /// The wrench direction of a unit force along the line, (u, o).
    fn wrench(&self) -> [f64; 3] {
        [self.u[0], self.u[1], self.o]
    }
}

/// The facet-LP test of one pyramid model (polyhedral).
fn check(g: &GroundProblem, model: FrictionModel) -> Option<Outcome> {
    let nc = g.len();
    let dirs: Vec<[f64; 3]> = (0..nc).flat_map(|i| g.generators(i, model)).collect();
    let k = dirs.len() / nc;
    let support = |i: usize, a: [f64; 3]| -> f64 {
        g.mu[i]
            * dirs[i * k..(i + 1) * k]
                .iter()
                .map(|d| dot(a, *d).abs())
                .sum::<f64>()
    };
    let w = g.wt;
    let [b0, b1, b2] = g.b;
    // No normal load at all: V_N = {0}, in S iff there is no tangential load.
    if b0.abs().max(b1.abs()).max(b2.abs()) <= FEAS {
        let lp = match LowestVertex::start(g) {
            Start::Feasible(lp) => lp,
            Start::Empty => return Some(Outcome::Empty),
            Start::Failed => return None,
        };
        let wn = norm(w);
        return Some(if wn <= MEMBER_TOL {
            Outcome::Holds(0)
        } else {
            Outcome::Fails {
                vertex: lp.vertex(),
                a: w.map(|x| x / wn),
                m: -wn,
                checked: 0,
            }
        });
    }
    let mut lp = match LowestVertex::start(g) {
        Start::Feasible(lp) => lp,
        Start::Empty => return Some(Outcome::Empty),
        Start::Failed => return None,
    };
    let p = [-b2 / b0, b1 / b0];
    let ft = [w[0], w[1]];
    let mp = w[2] - (p[0] * ft[1] - p[1] * ft[0]);
    let common = g.mu.iter().all(|&m| m == g.mu[0]) && g.rot.iter().all(|r| *r == g.rot[0]);
    let mu_lo = g.mu.iter().copied().fold(f64::INFINITY, f64::min);
    let g0: Vec<[f64; 2]> = dirs[..k].iter().map(|d| [d[0], d[1]]).collect();
    let n_of =
        |om: [f64; 2]| -> f64 { g0.iter().map(|d| (om[0] * d[0] + om[1] * d[1]).abs()).sum() };
    // The breakpoints of N (ω ⟂ a generator) and of |ω·F_t|: the minimum of
    // a positively homogeneous piecewise-linear function that is positive
    // there is positive on the whole circle (its pieces span under π).
    let mut breaks: Vec<[f64; 2]> = g0
        .iter()
        .map(|d| {
            let l = d[0].hypot(d[1]);
            [-d[1] / l, d[0] / l]
        })
        .collect();
    let ftn = ft[0].hypot(ft[1]);
    if ftn > 0.0 {
        breaks.push([-ft[1] / ftn, ft[0] / ftn]);
    }
    let rho = breaks[..k]
        .iter()
        .map(|&om| n_of(om))
        .fold(f64::INFINITY, f64::min);
    let kappa = if common {
        breaks
            .iter()
            .map(|&om| b0 * g.mu[0] * n_of(om) - (om[0] * ft[0] + om[1] * ft[1]).abs())
            .fold(f64::INFINITY, f64::min)
    } else {
        b0 * mu_lo * rho - ftn
    } * (1.0 - 1e-9);
    // The cheap lower bound of min over V_N of Σ F h(a) for unit a.
    let bound = |a: [f64; 3]| -> f64 {
        let om = [a[0] - a[2] * p[1], a[1] + a[2] * p[0]];
        if common {
            b0 * g.mu[0] * n_of(om)
        } else {
            b0 * mu_lo * rho * om[0].hypot(om[1])
        }
    };
    // Whether the bound can fail for a: κ‖ω(p)‖ < |a_z||M_p|.
    let needed = |a: [f64; 3]| -> bool {
        if kappa <= 0.0 {
            return true;
        }
        let om = [a[0] - a[2] * p[1], a[1] + a[2] * p[0]];
        kappa * om[0].hypot(om[1]) < a[2].abs() * mp.abs() * (1.0 + 1e-6) + 1e-300
    };
    let radius = if kappa > 0.0 {
        mp.abs() / kappa * (1.0 + 1e-6) + SAME
    } else {
        f64::INFINITY
    };
    let mut costs = vec![0.0; nc];
    let mut checked = 0usize;
    // Decides one unit normal a: None = holds, Some(outcome) = stop.
    let mut test =
        |a: [f64; 3], lp: &mut LowestVertex, checked: &mut usize| -> Option<Option<Outcome>> {
            let aw = dot(a, w).abs();
            if bound(a) - aw >= -MEMBER_TOL {
                return Some(None);
            }
            for (i, c) in costs.iter_mut().enumerate() {
                *c = support(i, a);
            }
            *checked += 1;
            let m = lp.minimise(&costs)?;
            if m.lower - aw >= -MEMBER_TOL {
                Some(None)
            } else if m.value - aw < -MEMBER_TOL {
                Some(Some(Outcome::Fails {
                    vertex: m.vertex,
                    a,
                    m: m.value - aw,
                    checked: *checked,
                }))
            } else {
                None
            }
        };
    // Normals with a_z = 0 (two parallel generators on different lines):
    // ⟂ each generator direction; the bound settles them when κ > 0.
    if kappa <= 0.0 {
        let mut zs: Vec<[f64; 3]> = dirs
            .iter()
            .filter_map(|d| {
                let l = d[0].hypot(d[1]);
                (l > 0.0).then(|| {
                    let a = [-d[1] / l, d[0] / l, 0.0];
                    if a[1] < 0.0 || (a[1] == 0.0 && a[0] < 0.0) {
                        a.map(|x| -x)
                    } else {
                        a
                    }
                })
            })
            .collect();
        merge_normals(&mut zs);
        for a in zs {
            match test(a, &mut lp, &mut checked)? {
                None => {}
                Some(o) => return Some(o),
            }
        }
    }
    // The generator lines within the radius of p, merged.
    let mut lines: Vec<Line> = (0..nc * k)
        .filter_map(|t| Line::new(g.points[t / k], dirs[t]))
        .filter(|l| (l.o - (p[0] * l.u[1] - p[1] * l.u[0])).abs() < radius)
        .collect();
    lines.sort_by(|x, y| x.angle.total_cmp(&y.angle).then(x.o.total_cmp(&y.o)));
    lines.dedup_by(|b, a| (b.angle - a.angle).abs() <= SAME && (b.o - a.o).abs() <= SAME);
    // Groups of one direction.
    let mut groups: Vec<std::ops::Range<usize>> = Vec::new();
    let mut start = 0;
    for i in 1..=lines.len() {
        if i == lines.len() || lines[i].angle - lines[start].angle > SAME {
            groups.push(start..i);
            start = i;
        }
    }
    let mut buf: Vec<[f64; 3]> = Vec::with_capacity(CHUNK.min(lines.len().pow(2)));
    let mut flush = |buf: &mut Vec<[f64; 3]>,
                     lp: &mut LowestVertex,
                     checked: &mut usize|
     -> Option<Option<Outcome>> {
        merge_normals(buf);
        for &a in buf.iter() {
            if let Some(o) = test(a, lp, checked)? {
                return Some(Some(o));
            }
        }
        buf.clear();
        Some(None)
    };
    for (x, ga) in groups.iter().enumerate() {
        for gb in &groups[x + 1..] {
            for l1 in &lines[ga.clone()] {
                for l2 in &lines[gb.clone()] {
                    let a = cross(l1.wrench(), l2.wrench());
                    let an = norm(a);
                    if an <= 1e-10 || an.is_nan() {
                        continue;
                    }
                    let a = a.map(|v| v / an);
                    let a = if a[2] < 0.0 { a.map(|v| -v) } else { a };
                    if !needed(a) {
                        continue;
                    }
                    buf.push(a);
                    if buf.len() >= CHUNK {
                        if let Some(o) = flush(&mut buf, &mut lp, &mut checked)? {
                            return Some(o);
                        }
                    }
                }
            }
        }
    }
    if let Some(o) = flush(&mut buf, &mut lp, &mut checked)? {
        return Some(o);
    }
    Some(Outcome::Holds(checked))
}

/// Sorts unit normals and merges those within [`SAME`] of each other.
fn merge_normals(v: &mut Vec<[f64; 3]>) {
    v.sort_by(|x, y| {
        x[0].total_cmp(&y[0])
            .then(x[1].total_cmp(&y[1]))
            .then(x[2].total_cmp(&y[2]))
    });
    v.dedup_by(|b, a| (0..3).all(|i| (b[i] - a[i]).abs() <= SAME));
}

#[cfg(test)]
mod tests {
    use super::super::by_vertices;
    use super::*;
    use crate::contact::{Contact, ContactProblem, ContactSet};
    use crate::ground::StableSet;
    use crate::loads::GroundReaction;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    fn points(rng: &mut StdRng, n: usize) -> Vec<[f64; 3]> {
        let kind = rng.random_range(0..4);
        let mut pts: Vec<[f64; 3]> = Vec::with_capacity(n);
        for i in 0..n {
            let q = match kind {
                // A coarse grid: collinear triples, repeats, p on lines.
                0 => [
                    rng.random_range(0..5) as f64 * 0.02,
                    rng.random_range(0..5) as f64 * 0.02,
                    0.0,
                ],
                1 if i > 0 && rng.random_bool(0.2) => pts[rng.random_range(0..i)],
                // A regular grid, row by row.
                2 => {
                    let side = (n as f64).sqrt().ceil() as usize;
                    [(i % side) as f64 * 0.01, (i / side) as f64 * 0.01, 0.0]
                }
                _ => [
                    rng.random_range(0.0..0.06),
                    rng.random_range(0.0..0.06),
                    0.0,
                ],
            };
            pts.push(q);
        }
        pts
    }

    fn model(rng: &mut StdRng) -> FrictionModel {
        match rng.random_range(0..12) {
            0..=3 => FrictionModel::Pyramid { faces: 4 },
            4 => FrictionModel::Pyramid { faces: 6 },
            5 | 6 => FrictionModel::Pyramid { faces: 8 },
            7 => FrictionModel::Outer { faces: 4 },
            8 => FrictionModel::Outer { faces: 8 },
            9 => FrictionModel::Pyramid { faces: 12 },
            _ => FrictionModel::Cone,
        }
    }

    /// The facet LPs against the vertex enumeration on random instances:
    /// the same verdict except within 1e-6 (relative, in the tangential
    /// load) of the boundary, and every counterexample a vertex of V_N
    /// outside the full H-polytope S.
    #[test]
    fn facet_lps_agree_with_the_vertex_enumeration() {
        let mut rng = StdRng::seed_from_u64(0x00fa_ce75);
        let (mut compared, mut stable, mut unstable, mut band, mut fallbacks) = (0, 0, 0, 0, 0);
        let mut lps = 0usize;
        while compared < 3000 {
            let n = match rng.random_range(0..10) {
                0..=5 => rng.random_range(4..=10),
                6..=8 => rng.random_range(11..=30),
                _ => rng.random_range(31..=64),
            };
            let pts = points(&mut rng, n);
            let mu = rng.random_range(0.05..1.0);
            let uniform = rng.random_bool(0.7);
            let contacts: Vec<Contact> = pts
                .iter()
                .map(|&q| {
                    let mut c = Contact::ground(q);
                    if !uniform && rng.random_bool(0.3) {
                        c.mu = Some(rng.random_range(0.05..1.0));
                    }
                    if !uniform && rng.random_bool(0.3) {
                        let a: f64 = rng.random_range(0.0..std::f64::consts::PI);
                        c.tangent = Some([a.cos(), a.sin(), 0.0]);
                    }
                    c
                })
                .collect();
            let Ok(set) = ContactSet::new(&contacts, mu) else {
                continue;
            };
            if set.support() != crate::contact::Support::Area {
                continue;
            }
            let m = model(&mut rng);
            let Ok(pr) = ContactProblem::new(set, m).with_origin([0.0; 3]) else {
                continue;
            };
            let mut wt: Vec<f64> = pts.iter().map(|_| rng.random_range(0.0..1.0)).collect();
            if rng.random_bool(0.2) {
                wt.iter_mut().skip(2).for_each(|x| *x = 0.0);
            }
            let sw: f64 = wt.iter().sum();
            let cop = pts.iter().zip(&wt).fold([0.0, 0.0], |a, (q, x)| {
                [a[0] + q[0] * x / sw, a[1] + q[1] * x / sw]
            });
            let fz = rng.random_range(1.0..10.0);
            let dir = [
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-0.05..0.05),
            ];
            let s0 = match rng.random_range(0..6) {
                0 => 0.0,
                _ => fz * 10f64.powf(rng.random_range(-3.0..0.5)),
            };
            let at = |s: f64| {
                let r = GroundReaction::new(
                    [s * dir[0], s * dir[1], fz],
                    [fz * cop[1], -fz * cop[0], s * dir[2]],
                )
                .unwrap();
                GroundProblem::new(&pr, &r).unwrap()
            };
            let g = at(s0);
            let slow = by_vertices(&g, m);
            let Some(fast) = guaranteed(&g, m) else {
                fallbacks += 1;
                compared += 1;
                continue;
            };
            compared += 1;
            lps += fast.vertices_checked();
            assert_eq!(fast.tips(), slow.tips());
            if fast.is_guaranteed() != slow.is_guaranteed() {
                // Only where a change of 1e-6 in the tangential load flips
                // the reference.
                let lo = by_vertices(&at(s0 * (1.0 - 1e-6)), m).is_guaranteed();
                let hi = by_vertices(&at(s0 * (1.0 + 1e-6)), m).is_guaranteed();
                assert!(lo && !hi, "{fast:?} vs {slow:?}, n = {n}, {m}, pts {pts:?}");
                band += 1;
                continue;
            }
            if fast.is_guaranteed() {
                stable += 1;
            } else if let Some(c) = fast.counterexample() {
                unstable += 1;
                let f: Vec<f64> = c.normal_forces.iter().map(|x| x / g.scale()).collect();
                assert!(f.iter().filter(|x| **x != 0.0).count() <= 3);
                assert!(f.iter().all(|x| *x >= 0.0));
                for r in 0..3 {
                    let row: f64 = (0..n).map(|i| g.a_z(i)[r] * f[i]).sum();
                    assert!((row - g.b[r]).abs() <= 1e-9, "{row} vs {}", g.b[r]);
                }
                if let Some(set) = StableSet::new(&g, m) {
                    assert!(set.margin(&f) < 0.0, "{c:?}");
                }
            }
        }
        eprintln!(
            "{compared} compared: {stable} stable, {unstable} unstable, {band} in the 1e-6 band, {fallbacks} fell back, {lps} LPs"
        );
        assert!(stable >= 500 && unstable >= 500, "{stable} / {unstable}");
        assert!(band <= 30 && fallbacks <= 30, "{band} / {fallbacks}");
    }
}

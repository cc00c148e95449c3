//! Exact uniform sampling of V_N (eq. 4.22) by rejection from a bounding
//! box in the chart that maximises the acceptance rate (see the folder's
//! docs).

use super::rng::Rng;
use crate::ground::problem::GroundProblem;
use crate::ground::valid_normal_forces::{best_dependent, for_each_vertex, Chart, FEAS};
use crate::numerics::solve::{det3, solve3};

/// A rejection sampler of V_N.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// J, the independent contacts of the chart (0-based).
    pub(super) independent: Vec<usize>,
    /// D, the three solved contacts.
    pub(super) dependent: [usize; 3],
    pub(super) lo: Vec<f64>,
    pub(super) width: Vec<f64>,
    /// Row i of F_D = F₀_D + M f (the dependent rows of N), per dependent.
    pub(super) dep_rows: [Vec<f64>; 3],
    dep_f0: [f64; 3],
    /// A point of V_N's relative interior (the mean of its vertices, or for
    /// many contacts a point with every f_j equal): where the chain of
    /// [`HitAndRun`] starts.
    pub(super) centre: Vec<f64>,
    /// Per independent force, what a move along it reads (one cache line).
    pub(super) columns: Vec<Column>,
}

/// What a hit-and-run move along f_j needs, packed in one cache line so
/// that a move reads one line instead of seven scattered arrays: column j
/// of the solved rows (F_D = F₀_D + M f), its reciprocals (0 where m = 0)
/// so the chord's ends cost multiplies, not divisions, and the box's upper
/// end.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
pub(super) struct Column {
    pub(super) m: [f64; 3],
    pub(super) inv: [f64; 3],
    pub(super) hi: f64,
}

impl Sampler {
    fn with_columns(mut self) -> Self {
        self.columns = (0..self.lo.len())
            .map(|k| {
                let m = [0, 1, 2].map(|r| self.dep_rows[r][k]);
                Column {
                    m,
                    inv: m.map(|x| if x != 0.0 { 1.0 / x } else { 0.0 }),
                    hi: self.lo[k] + self.width[k],
                }
            })
            .collect();
        self
    }
}

impl Sampler {
    /// The sampler in the best chart; `None` when V_N is empty or has no
    /// vertices to bound it.
    pub fn new(g: &GroundProblem) -> Option<Self> {
        // Streamed, twice (ranges, then the centre in the chart): a list of
        // V_N's vertices grows as n_c³.
        let nc = g.len();
        // A vertex loads 3 contacts and leaves the others at 0: per contact,
        // the extremes over the vertices that load it, and whether some
        // vertex does not (then the lower end is 0).
        let (mut lo, mut hi) = (vec![f64::INFINITY; nc], vec![0.0f64; nc]);
        let mut loaded = vec![0usize; nc];
        let mut count = 0usize;
        for_each_vertex(g, |v| {
            count += 1;
            for (k, &i) in v.support.iter().enumerate() {
                loaded[i] += 1;
                lo[i] = lo[i].min(v.forces[k]);
                hi[i] = hi[i].max(v.forces[k]);
            }
            true
        });
        if count == 0 {
            return None;
        }
        for i in 0..nc {
            if loaded[i] < count {
                lo[i] = 0.0;
            }
        }
        let range: Vec<f64> = (0..nc).map(|i| hi[i] - lo[i]).collect();
        let dep = best_dependent(g, 1e-9, |i| range[i].max(1e-300))?;
        let indep: Vec<usize> = (0..nc).filter(|i| !dep.contains(i)).collect();
        let mut centre = vec![0.0; indep.len()];
        let mut pos = vec![usize::MAX; nc];
        for (k, &j) in indep.iter().enumerate() {
            pos[j] = k;
        }
        for_each_vertex(g, |v| {
            for (k, &i) in v.support.iter().enumerate() {
                if pos[i] != usize::MAX {
                    centre[pos[i]] += v.forces[k] / count as f64;
                }
            }
            true
        });
        let chart = Chart::new(g, Some(&indep)).ok()?;
        let dep_rows = dep.map(|d| chart.cols.iter().map(|c| c[d]).collect());
        let dep_f0 = dep.map(|d| chart.f0[d]);
        Some(
            Self {
                lo: indep.iter().map(|&j| lo[j]).collect(),
                width: indep.iter().map(|&j| range[j]).collect(),
                independent: chart.independent,
                dependent: chart.dependent,
                dep_rows,
                dep_f0,
                centre,
                columns: Vec::new(),
            }
            .with_columns(),
        )
    }

    /// The sampler for many contacts, set up in O(n_c) time and memory
    /// (no vertex of V_N listed, no n_c × n_z chart stored): the solved
    /// contacts D are a triangle around the centre of pressure p, the
    /// contacts reaching furthest along three directions 120° apart (tried
    /// at 16 rotations), kept when its loads at the chart's origin F₀_D are
    /// all ≥ 10⁻⁶ of the total and |det A_D| is largest. F₀ > 0 on D makes
    /// V_N full-dimensional (every small f_z ≥ 0 stays in it). The box is
    /// 0 ≤ F_zj ≤ b₁ (the loads are ≥ 0 and add up to b₁, row 1 of 4.22):
    /// valid for any V_N, loose, so rejection accepts little; hit-and-run
    /// only needs it valid. `None` when no such triangle is found (p on or
    /// near the hull's boundary, or V_N empty): PS is then left unknown.
    pub fn new_large(g: &GroundProblem) -> Option<Self> {
        let nc = g.len();
        let total = g.b[0];
        if nc < 4 || total <= FEAS || !total.is_finite() {
            return None;
        }
        let p = [-g.b[2] / total, g.b[1] / total];
        let pts: Vec<[f64; 2]> = (0..nc).map(|i| g.point(i)).collect();
        // The dependent triangle: contacts far out along three directions
        // 120° apart (16 turns of the three), the best conditioned one
        // whose solved loads are all positive. The farthest contact alone
        // can fail where the centre of pressure lies on a line through
        // contacts (a square grid loaded at its centre: every triangle of
        // corners has it on a diagonal), so the six farthest are tried next.
        let mut best: Option<(f64, [usize; 3], [f64; 3])> = None;
        for k in [1, 6] {
            for rot in 0..16 {
                let t0 = rot as f64 * (2.0 * std::f64::consts::PI / 3.0) / 16.0;
                let cands: [Vec<usize>; 3] = [0, 1, 2].map(|r| {
                    let t = t0 + r as f64 * 2.0 * std::f64::consts::PI / 3.0;
                    let (c, s) = (t.cos(), t.sin());
                    farthest(&pts, k, |q| (q[0] - p[0]) * c + (q[1] - p[1]) * s)
                });
                for &i in &cands[0] {
                    for &j in &cands[1] {
                        for &l in &cands[2] {
                            if i == j || j == l || i == l {
                                continue;
                            }
                            let mut tri = [i, j, l];
                            tri.sort_unstable();
                            let a = tri.map(|i| g.a_z(i));
                            let det = det3(a).abs();
                            let Some(f) = solve3(a, g.b) else { continue };
                            if !f.iter().all(|&x| x >= 1e-6 * total) {
                                continue;
                            }
                            if best.is_none_or(|(d, _, _)| det > d) {
                                best = Some((det, tri, f));
                            }
                        }
                    }
                }
            }
            if best.is_some() {
                break;
            }
        }
        let (_, dep, f0) = best?;
        let a = dep.map(|i| g.a_z(i));
        let independent: Vec<usize> = (0..nc).filter(|i| !dep.contains(i)).collect();
        let nz = independent.len();
        let mut dep_rows = [vec![0.0; nz], vec![0.0; nz], vec![0.0; nz]];
        for (k, &j) in independent.iter().enumerate() {
            let x = solve3(a, g.a_z(j))?;
            for r in 0..3 {
                dep_rows[r][k] = -x[r];
            }
        }
        // Start the chain inside: every f_j = t, with t such that the
        // solved loads keep at least half of F₀_D.
        let mut t = total;
        for r in 0..3 {
            let s: f64 = dep_rows[r].iter().sum();
            if s < 0.0 {
                t = t.min(0.5 * f0[r] / -s);
            }
        }
        Some(
            Self {
                independent,
                dependent: dep,
                lo: vec![0.0; nz],
                width: vec![total; nz],
                dep_rows,
                dep_f0: f0,
                centre: vec![t; nz],
                columns: Vec::new(),
            }
            .with_columns(),
        )
    }

    /// The independent contacts J of the chart sampled in (0-based).
    pub fn independent(&self) -> &[usize] {
        &self.independent
    }

    /// Draws one uniform point of V_N into `fz` (scaled normal forces, n_c
    /// entries); returns the number of draws it took, `None` if `max_draws`
    /// ran out.
    pub fn sample(&self, rng: &mut Rng, fz: &mut [f64], max_draws: u64) -> Option<u64> {
        // Drawn straight into `fz`'s independent entries: no allocation per
        // sample, whatever n_z.
        let indep = &self.independent;
        for draws in 1..=max_draws {
            for ((&j, lo), w) in indep.iter().zip(&self.lo).zip(&self.width) {
                fz[j] = lo + w * rng.uniform();
            }
            let mut ok = true;
            let mut d = [0.0; 3];
            for (r, dr) in d.iter_mut().enumerate() {
                let x = self.dep_f0[r]
                    + self.dep_rows[r]
                        .iter()
                        .zip(indep)
                        .map(|(a, &j)| a * fz[j])
                        .sum::<f64>();
                if x < 0.0 {
                    ok = false;
                    break;
                }
                *dr = x;
            }
            if ok {
                for (r, &i) in self.dependent.iter().enumerate() {
                    fz[i] = d[r];
                }
                return Some(draws);
            }
        }
        None
    }
}

/// The solved forces F_D = F₀_D + M f of the chart point f.
#[inline(never)]
pub(super) fn solved(sampler: &Sampler, f: &[f64]) -> [f64; 3] {
    let mut d = sampler.dep_f0;
    for (c, x) in sampler.columns.iter().zip(f) {
        for (dr, m) in d.iter_mut().zip(c.m) {
            *dr += m * x;
        }
    }
    d
}

/// The indices of the `k` points with the largest `reach` (ties to the
/// later index, as `max_by`), in O(n·k).
fn farthest(pts: &[[f64; 2]], k: usize, reach: impl Fn(&[f64; 2]) -> f64) -> Vec<usize> {
    let mut top: Vec<(f64, usize)> = Vec::with_capacity(k + 1);
    for (i, q) in pts.iter().enumerate() {
        let r = reach(q);
        if top.len() == k && top.last().is_some_and(|&(m, _)| r < m) {
            continue;
        }
        let at = top.iter().position(|&(m, _)| r >= m).unwrap_or(top.len());
        top.insert(at, (r, i));
        top.truncate(k);
    }
    top.into_iter().map(|(_, i)| i).collect()
}

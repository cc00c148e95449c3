//! Exact uniform sampling of V_N by rejection, for Monte Carlo percentage
//! stability in any dimension n_z.
//!
//! Samples are drawn uniformly in a bounding box of V_N in a chart f_z and
//! kept when the solved forces are ≥ 0: every kept sample is exactly uniform
//! on V_N (a chart is affine, so uniform in f_z is uniform on V_N), unlike
//! hit-and-run, which is only asymptotically uniform. The chart is the one
//! that maximises the acceptance rate |det A_D| · Π_{j∈D} range_j (the box's
//! volume is Π_{j∈J} range_j, V_N's volume in the chart ∝ 1/|det A_D|). The
//! generator is xoshiro256++ seeded through SplitMix64, written out here so
//! that a seed gives the same samples on every platform and crate version.
//!
//! Rejection's acceptance falls like a simplex's share of its box as n_z
//! grows (below 10⁻³ from n_z ≈ 7). There [`HitAndRun`] takes over:
//! coordinate hit-and-run in the same chart, a Markov chain whose stationary
//! law is uniform on V_N, with burn-in and thinning; its samples are only
//! asymptotically uniform and correlated, which the caller's interval must
//! account for (batch means).

use crate::ground::problem::GroundProblem;
use crate::ground::valid_normal_forces::{best_dependent, for_each_vertex, Chart, FEAS};
use crate::numerics::solve::{det3, solve3};

/// xoshiro256++, a small fast generator (Blackman & Vigna).
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// Seeds the state from `seed` by SplitMix64.
    pub fn new(seed: u64) -> Self {
        let mut z = seed;
        let mut next = || {
            z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut x = z;
            x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            x ^ (x >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let r = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        r
    }

    /// Uniform in [0, 1) with 53 random bits.
    #[inline]
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0 … n − 1 (n ≤ 2³²) from the top 32 bits, by a multiply
    /// and a shift: no division or float conversion on the chain's hot
    /// path; the bias is under n/2³².
    #[inline]
    pub fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    /// The seed of stream `k` of `seed`: SplitMix64's hash of both, so that
    /// the streams of one seed start far apart in xoshiro's state space
    /// (parallel Monte Carlo chains, one stream each).
    pub fn stream_seed(seed: u64, k: u64) -> u64 {
        let mut h = Rng::new(seed ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
        h.next_u64()
    }
}

/// A rejection sampler of V_N.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// J, the independent contacts of the chart (0-based).
    independent: Vec<usize>,
    /// D, the three solved contacts.
    dependent: [usize; 3],
    lo: Vec<f64>,
    width: Vec<f64>,
    /// Row i of F_D = F₀_D + M f (the dependent rows of N), per dependent.
    dep_rows: [Vec<f64>; 3],
    dep_f0: [f64; 3],
    /// A point of V_N's relative interior (the mean of its vertices, or for
    /// many contacts a point with every f_j equal): where the chain of
    /// [`HitAndRun`] starts.
    centre: Vec<f64>,
    /// Per independent force, what a move along it reads (one cache line).
    columns: Vec<Column>,
}

/// What a hit-and-run move along f_j needs, packed in one cache line so
/// that a move reads one line instead of seven scattered arrays: column j
/// of the solved rows (F_D = F₀_D + M f), its reciprocals (0 where m = 0)
/// so the chord's ends cost multiplies, not divisions, and the box's upper
/// end.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
struct Column {
    m: [f64; 3],
    inv: [f64; 3],
    hi: f64,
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

/// Coordinate hit-and-run over V_N in a [`Sampler`]'s chart: each move picks
/// one independent force and redraws it uniformly on the chord of V_N
/// through the current point along that axis (f_j ≥ 0 and the three solved
/// forces ≥ 0). Uniform on V_N is its stationary law. Moves cost O(1): the
/// solved forces are updated incrementally and recomputed every n_z moves
/// (so that rounding does not drift).
#[derive(Clone, Debug)]
pub struct HitAndRun<'a> {
    sampler: &'a Sampler,
    f: Vec<f64>,
    d: [f64; 3],
    /// Moves left before the solved forces are recomputed.
    until_resolve: usize,
}

impl<'a> HitAndRun<'a> {
    /// A chain started at the sampler's interior point.
    pub fn new(sampler: &'a Sampler) -> Self {
        let mut h = Self {
            sampler,
            f: sampler.centre.clone(),
            d: [0.0; 3],
            until_resolve: sampler.centre.len(),
        };
        h.d = solved(sampler, &h.f);
        h
    }

    /// `moves` coordinate moves.
    pub fn run(&mut self, rng: &mut Rng, moves: u64) {
        run_lanes([(self, rng)], moves);
    }

    /// The current point as normal forces (scaled, n_c entries; J and D
    /// cover every contact, so every entry is written).
    pub fn point(&self, fz: &mut [f64]) {
        for (k, &j) in self.sampler.independent.iter().enumerate() {
            fz[j] = self.f[k];
        }
        for (r, &i) in self.sampler.dependent.iter().enumerate() {
            fz[i] = self.d[r].max(0.0);
        }
    }
}

/// `moves` coordinate moves of each of N chains on one sampler, move by
/// move in lockstep. A move's work is one chain of dependent arithmetic
/// (the solved forces d feed the chord, the chord the new point, the point
/// d); independent chains interleaved let the processor overlap those
/// chains. Each chain makes exactly the moves, with exactly the random
/// numbers, that it makes alone: how chains are grouped changes nothing.
pub fn run_lanes<const N: usize>(lanes: [(&mut HitAndRun<'_>, &mut Rng); N], moves: u64) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the running CPU has AVX2, just checked.
        return unsafe { run_lanes_avx2(lanes, moves) };
    }
    run_lanes_kernel(lanes, moves);
}

/// [`run_lanes`] compiled for AVX2 (one-instruction selects and max/min).
/// No FMA: a fused multiply-add rounds differently, and a seed must give
/// the same chain on every x86-64 machine.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn run_lanes_avx2<const N: usize>(lanes: [(&mut HitAndRun<'_>, &mut Rng); N], moves: u64) {
    run_lanes_kernel(lanes, moves);
}

/// max and min as one compare and select each (the operands are never
/// NaN here), without `f64::max`'s NaN handling.
#[inline(always)]
fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn smaller(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn run_lanes_kernel<const N: usize>(lanes: [(&mut HitAndRun<'_>, &mut Rng); N], moves: u64) {
    let (mut walks, rngs): ([&mut HitAndRun<'_>; N], [&mut Rng; N]) = {
        let mut rngs: [Option<&mut Rng>; N] = std::array::from_fn(|_| None);
        let walks = {
            let mut k = 0;
            lanes.map(|(w, r)| {
                rngs[k] = Some(r);
                k += 1;
                w
            })
        };
        (walks, rngs.map(|r| r.expect("one rng per lane")))
    };
    let Some(first) = walks.first() else { return };
    let sampler = first.sampler;
    let nz = sampler.columns.len();
    assert!(walks
        .iter()
        .all(|w| std::ptr::eq(w.sampler, sampler) && w.f.len() == nz));
    let mut rngs = rngs;
    let mut lanes: [Lane<'_, '_>; N] = {
        let mut it = walks.iter_mut().zip(rngs.iter_mut());
        std::array::from_fn(|_| {
            let (w, r) = it.next().expect("N lanes");
            Lane {
                d: w.d,
                left: w.until_resolve,
                rng: (**r).clone(),
                f: &mut w.f[..],
                sampler,
            }
        })
    };
    // Lanes by name, not by a variable index, so that their state stays in
    // registers; plain loops, as a closure would be compiled apart from
    // this function (without its target features).
    match &mut lanes[..] {
        [a] => {
            for _ in 0..moves {
                a.step();
            }
        }
        [a, b] => {
            for _ in 0..moves {
                a.step();
                b.step();
            }
        }
        all => {
            for _ in 0..moves {
                for l in all.iter_mut() {
                    l.step();
                }
            }
        }
    }
    let state: [([f64; 3], usize, Rng); N] = lanes.map(|l| (l.d, l.left, l.rng));
    for (k, (d, left, rng)) in state.into_iter().enumerate() {
        walks[k].d = d;
        walks[k].until_resolve = left;
        *rngs[k] = rng;
    }
}

/// One chain's state inside [`run_lanes`].
struct Lane<'s, 'f> {
    d: [f64; 3],
    left: usize,
    rng: Rng,
    f: &'f mut [f64],
    sampler: &'s Sampler,
}

impl Lane<'_, '_> {
    #[inline(always)]
    fn step(&mut self) {
        let cols = &self.sampler.columns[..];
        let j = self.rng.below(cols.len());
        let c = &cols[j];
        let fj = self.f[j];
        let d = self.d;
        // The chord's ends relative to f_j: d_r + m_r·δ ≥ 0 is a lower end
        // −d_r/m_r where m_r > 0, an upper end where m_r < 0 (selects, not
        // branches), and f_j + δ ∈ [0, hi].
        let t = [-d[0] * c.inv[0], -d[1] * c.inv[1], -d[2] * c.inv[2]];
        let low = |r: usize| {
            if c.m[r] > 0.0 {
                t[r]
            } else {
                f64::NEG_INFINITY
            }
        };
        let high = |r: usize| if c.m[r] < 0.0 { t[r] } else { f64::INFINITY };
        let lo = larger(larger(-fj, low(0)), larger(low(1), low(2)));
        let hi = smaller(smaller(c.hi - fj, high(0)), smaller(high(1), high(2)));
        let u = self.rng.uniform();
        if hi > lo {
            // ≥ lo by monotone rounding, so f_j + δ ≥ 0 exactly.
            let delta = lo + (hi - lo) * u;
            self.d = [
                d[0] + c.m[0] * delta,
                d[1] + c.m[1] * delta,
                d[2] + c.m[2] * delta,
            ];
            self.f[j] = fj + delta;
        }
        self.left -= 1;
        if self.left == 0 {
            self.d = solved(self.sampler, self.f);
            self.left = cols.len();
        }
    }
}

/// The solved forces F_D = F₀_D + M f of the chart point f.
#[inline(never)]
fn solved(sampler: &Sampler, f: &[f64]) -> [f64; 3] {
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

#[cfg(test)]
mod tests {
    use super::{run_lanes, run_lanes_kernel, HitAndRun, Rng, Sampler};
    use crate::bench_instance::standard;
    use crate::contact::FrictionModel;
    use crate::ground::GroundProblem;
    use crate::GroundReaction;

    /// Square and rectangular grids (3 × 3 … 12 × 13, centred on the origin
    /// or not) loaded at their centre, where every triangle of corners has
    /// the centre of pressure on a diagonal: the many-contact sampler still
    /// finds a chart with all three solved loads positive.
    #[test]
    fn many_contact_chart_exists_for_a_load_at_a_grid_centre() {
        use crate::contact::{ContactProblem, ContactSet};
        for (nx, ny) in (3..=12).flat_map(|n| [(n, n), (n, n + 1)]) {
            for shift in [0.0, 0.37] {
                let hx = (nx - 1) as f64 * 0.5;
                let hy = (ny - 1) as f64 * 0.5;
                let pts: Vec<[f64; 3]> = (0..nx * ny)
                    .map(|k| {
                        [
                            ((k % nx) as f64 - hx) * 0.01 + shift,
                            ((k / nx) as f64 - hy) * 0.01 + shift,
                            0.0,
                        ]
                    })
                    .collect();
                let set = ContactSet::on_ground(&pts, 0.5).unwrap();
                let p = ContactProblem::new(set, FrictionModel::Pyramid { faces: 4 })
                    .with_origin([0.0; 3])
                    .unwrap();
                let r = GroundReaction::new([0.0, 0.0, 10.0], [10.0 * shift, -10.0 * shift, 0.0])
                    .unwrap();
                let g = GroundProblem::new(&p, &r).unwrap();
                assert!(
                    Sampler::new_large(&g).is_some(),
                    "{nx} x {ny}, shift {shift}"
                );
            }
        }
    }

    /// A chain's points after `moves` moves from `seed`, taken every 97
    /// moves (odd, so that resolves and samples fall out of step).
    fn trace(
        sampler: &Sampler,
        seeds: [u64; 2],
        moves: u64,
        mut run: impl FnMut([(&mut HitAndRun<'_>, &mut Rng); 2], u64),
    ) -> Vec<Vec<f64>> {
        let (mut a, mut b) = (HitAndRun::new(sampler), HitAndRun::new(sampler));
        let (mut ra, mut rb) = (Rng::new(seeds[0]), Rng::new(seeds[1]));
        let n = sampler.independent().len() + 3;
        let mut out = Vec::new();
        for _ in 0..moves / 97 {
            run([(&mut a, &mut ra), (&mut b, &mut rb)], 97);
            for w in [&a, &b] {
                let mut fz = vec![0.0; n];
                w.point(&mut fz);
                out.push(fz);
            }
        }
        out
    }

    #[test]
    fn lockstep_lanes_and_the_portable_kernel_repeat_each_chain_exactly() {
        let p = standard(40, FrictionModel::pyramid(4).unwrap()).unwrap();
        // Off the centre, so that the many-contact set-up finds a triangle
        // of corners with all three loads positive.
        let r = GroundReaction::new([0.0, 0.0, 5.0], [0.02, 0.01, 0.02]).unwrap();
        let g = GroundProblem::new(&p, &r).unwrap();
        for sampler in [Sampler::new(&g), Sampler::new_large(&g)] {
            let sampler = sampler.unwrap();
            let solo = trace(&sampler, [1, 2], 20_000, |[a, b], m| {
                a.0.run(a.1, m);
                b.0.run(b.1, m);
            });
            let paired = trace(&sampler, [1, 2], 20_000, run_lanes);
            // The kernel without target features (what a CPU without AVX2
            // runs), one lane at a time.
            let portable = trace(&sampler, [1, 2], 20_000, |[a, b], m| {
                run_lanes_kernel([a], m);
                run_lanes_kernel([b], m);
            });
            assert_eq!(solo, paired);
            assert_eq!(solo, portable);
            assert_ne!(solo[0], solo[1], "two seeds, two chains");
            assert!(solo.iter().flatten().all(|x| *x >= 0.0));
        }
    }
}

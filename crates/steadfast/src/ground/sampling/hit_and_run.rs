//! Coordinate hit-and-run over V_N in a rejection sampler's chart, for n_z
//! where rejection accepts too rarely (see the folder's docs), and its
//! lock-step multi-chain kernel.

use super::rejection::{solved, Sampler};
use super::rng::Rng;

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

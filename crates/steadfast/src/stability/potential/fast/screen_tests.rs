//! Tests of the f32 screen: its error bound, its AVX2 form, its guards.
#![cfg(test)]

use super::*;

struct Rng(u64);
impl Rng {
    /// Uniform in [−1, 1).
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    /// 10^(±e), uniform in the exponent.
    fn scale(&mut self, e: f64) -> f64 {
        10f64.powf(e * self.next())
    }
}

/// Σ a_k w_k with error-free products and sums (two-product by fused
/// multiply-add, two-sum), so the result is within a few f64 ulps of
/// Σ|a_k w_k|.
fn dot_compensated(a: &[f64; 6], w: &[f64; 6]) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for k in 0..6 {
        let p = a[k] * w[k];
        let e = a[k].mul_add(w[k], -p);
        let t = s + p;
        let z = t - s;
        c += (s - (t - z)) + (p - z) + e;
        s = t;
    }
    s + c
}

fn fold(q: &[f64; 6], d: [f64; 3]) -> [f64; 6] {
    let x = crate::numerics::vec3::cross([q[3], q[4], q[5]], d);
    [q[0] + x[0], q[1] + x[1], q[2] + x[2], q[3], q[4], q[5]]
}

/// The screen's forward error bound: |top − max_f v_f| ≤ B, with v_f
/// the folded f64 rows times the load (evaluated compensated; the only
/// slack the test adds is that evaluation's f64 rounding, 10⁹ times
/// smaller than B), on random rows in the face matrix's normalisation
/// (max(‖q_F‖, L‖q_M‖) = 1) with entries over 10^±3 of each other and
/// mixed signs, contact radii over 10^±6, O anywhere within [`MAX_FOLD`]·L of
/// C, loads over 10⁻¹²…10¹², loads with parts 10⁻²⁰ of the others, and
/// loads moved right onto a face (v_f = 0, ±10⁻⁹, ±10⁻⁷ of the load).
/// Both the fused and the plain mat-vec. Every decided load is decided
/// rightly: stable ⇒ every v_f ≤ 0, not stable ⇒ some v_f > 2·TOLERANCE·s.
#[test]
fn f32_screen_error_bound_holds_on_random_rows_and_loads() {
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let (mut stable, mut unstable, mut undecided) = (0, 0, 0);
    for case in 0..300 {
        let l = rng.scale(6.0);
        let faces = 8 * (1 + case % 4) - (case % 3);
        // Half the cases look like a face matrix: every row rejects a
        // downward force (q_Fz ≪ 0), so upward loads are stable.
        let pointed = case % 2 == 0;
        let rows: Vec<[f64; 6]> = (0..faces)
            .map(|_| {
                let mut q: [f64; 6] = std::array::from_fn(|k| {
                    let v = rng.next() * rng.scale(3.0);
                    if k < 3 {
                        v
                    } else {
                        v / l
                    }
                });
                if pointed {
                    q[2] = -(1.0 + rng.next().abs()) * 4.0 * MAX_FOLD * 1e3;
                }
                // The face matrix's normalisation: max(‖q_F‖, L‖q_M‖) = 1.
                let n = |a: f64, b: f64, c: f64| (a * a + b * b + c * c).sqrt();
                let size = n(q[0], q[1], q[2]).max(l * n(q[3], q[4], q[5]));
                q.map(|x| x / size)
            })
            .collect();
        let reach = MAX_FOLD / 3.0 * l * (rng.next() + 1.0) / 2.0;
        let d = [rng.next() * reach, rng.next() * reach, rng.next() * reach];
        let screen = Screen::from_rows(&rows, d, l).expect("within the fold");
        let folded: Vec<[f64; 6]> = rows.iter().map(|q| fold(q, d)).collect();
        let mut loads = [[0.0; 6]; BLOCK];
        for (j, w) in loads.iter_mut().enumerate() {
            let s = rng.scale(12.0);
            *w = std::array::from_fn(|k| {
                let tiny = if rng.next() > 0.8 { 1e-20 } else { 1.0 };
                rng.next() * s * tiny * if k < 3 { 1.0 } else { l }
            });
            if pointed && j % 4 == 0 {
                w[2] = w[2].abs() * 4.0;
            }
            if j % 2 == 1 {
                // Onto face f, then off it by a fraction of the load.
                let a = &folded[j % faces];
                let aa: f64 = a.iter().map(|x| x * x).sum();
                let t = dot_compensated(a, w) / aa;
                for k in 0..6 {
                    w[k] -= t * a[k];
                }
                let off = [0.0, 1e-9, -1e-9, 1e-7, -1e-7][case % 5];
                let n: f64 = w.iter().map(|x| x * x).sum::<f64>().sqrt();
                for k in 0..6 {
                    w[k] += off * n * a[k] / aa.sqrt();
                }
            }
        }
        let x = Screen::convert(&loads);
        let (b, ok, thr) = screen.bounds(&x);
        let avx2 = avx2_decisions(&screen, &loads);
        for fma in [false, true] {
            let top = if fma {
                screen.tops::<true>(&x)
            } else {
                screen.tops::<false>(&x)
            };
            for (j, w) in loads.iter().enumerate() {
                assert!(ok[j], "case {case}: a load in range fails the guard");
                let v: Vec<f64> = folded.iter().map(|a| dot_compensated(a, w)).collect();
                let exact = v.iter().fold(f64::NEG_INFINITY, |m, &x| m.max(x));
                let slack: f64 = folded
                    .iter()
                    .map(|a| (0..6).map(|k| (a[k] * w[k]).abs()).sum::<f64>())
                    .fold(0.0, f64::max)
                    * 1e-15;
                let (t, bj) = (top[j] as f64, b[j] as f64);
                // s about C, in f64.
                let f = [w[0], w[1], w[2]];
                let x = crate::numerics::vec3::cross(d, f);
                let m = [w[3] + x[0], w[4] + x[1], w[5] + x[2]];
                let n = |v: [f64; 3]| v.iter().map(|c| c * c).sum::<f64>().sqrt();
                let s = n(f).max(n(m) / l);
                if let Some((st, un)) = avx2 {
                    if st >> j & 1 != 0 {
                        assert!(exact <= slack, "case {case}, load {j}: AVX2 stable");
                    }
                    if un >> j & 1 != 0 {
                        assert!(
                            exact > 1.99 * TOLERANCE * s - slack,
                            "case {case}, load {j}: AVX2 not stable"
                        );
                    }
                }
                assert!(
                    (t - exact).abs() <= bj + slack,
                    "case {case}, load {j}: |{t} − {exact}| > {bj}"
                );
                if t <= -bj {
                    assert!(exact <= slack);
                    stable += 1;
                } else if top[j] > thr[j] {
                    assert!(
                        exact > 1.99 * TOLERANCE * s - slack,
                        "case {case}, load {j}: {exact} ≤ 1.99·TOLERANCE·{s}"
                    );
                    unstable += 1;
                } else {
                    undecided += 1;
                }
            }
        }
    }
    // The screen decides most loads; some put on a face fall through.
    assert!(stable > 400 && unstable > 2000, "{stable} / {unstable}");
    assert!(undecided > 20 && undecided < 500, "{undecided} undecided");
}

/// The AVX2 screen's masks (stable, not stable), where the CPU has it.
fn avx2_decisions(screen: &Screen, w: &[[f64; 6]; BLOCK]) -> Option<(u32, u32)> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA, just checked.
        return Some(unsafe { screen_avx2(screen, w) });
    }
    let _ = (screen, w);
    None
}

/// The AVX2 screen decides as many loads as the portable one, on a
/// realistic face matrix (the standard instance, O off C).
#[test]
fn avx2_screen_decides_as_the_portable_one() {
    let p = crate::bench_instance::standard(4, crate::contact::FrictionModel::pyramid(4).unwrap())
        .unwrap()
        .with_origin([0.02, 0.01, 0.05])
        .unwrap();
    let faces = FaceMatrix::new(&p).unwrap();
    let screen = Screen::new(&faces).unwrap();
    let mut rng = Rng(7);
    let (mut same, mut all) = (0, 0);
    for _ in 0..2000 {
        let w: [[f64; 6]; BLOCK] = std::array::from_fn(|_| {
            let s = rng.scale(12.0);
            [
                rng.next() * s,
                rng.next() * s,
                (rng.next() + 1.2) * 2.0 * s,
                rng.next() * 0.05 * s,
                rng.next() * 0.05 * s,
                rng.next() * 0.05 * s,
            ]
        });
        let portable = screen.decide::<false>(&w);
        if let Some(fast) = avx2_decisions(&screen, &w) {
            assert_eq!(fast.0 & fast.1, 0);
            same += (portable == fast) as usize;
            all += 1;
        }
    }
    assert!(
        same * 100 >= all * 99,
        "{same} of {all} blocks decided alike"
    );
}

/// Loads the f32 mat-vec cannot take (NaN, infinite, S beyond 2¹²⁰ or
/// below the underflow guard) are not screened: the f64 test takes them.
#[test]
fn loads_beyond_f32_range_are_not_screened() {
    let rows = [[1.0, 0.0, 0.0, 0.0, 0.0, 1.0]];
    let screen = Screen::from_rows(&rows, [0.0; 3], 1.0).unwrap();
    let in_range = |w: [f64; 6]| screen.bounds(&Screen::convert(&[w; BLOCK])).1[0];
    for w in [
        [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 1e37, 0.0],
        [-1e39, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1e-31, 0.0, 0.0, 0.0],
        [0.0; 6],
    ] {
        assert!(!in_range(w), "{w:?}");
    }
    assert!(in_range([1e30, 0.0, 0.0, 0.0, 0.0, 1e30]));
    assert!(in_range([0.0, 0.0, -1e-20, 1e-40, 0.0, 0.0]));
}

/// O farther than [`MAX_FOLD`]·L from C (1-norm) gets no screen.
#[test]
fn no_fold_beyond_max_fold() {
    let rows = [[1.0, 0.0, 0.0, 0.0, 0.0, 1.0]];
    assert!(Screen::from_rows(&rows, [MAX_FOLD * 2.0, 0.0, 0.0], 2.0).is_some());
    assert!(Screen::from_rows(&rows, [MAX_FOLD * 2.0, 1e-9, 0.0], 2.0).is_none());
}

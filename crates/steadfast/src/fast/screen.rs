//! Many plain wrenches on one contact set, answered yes/no into a caller's
//! `&mut [bool]`: the face matrix's test "q_f·w_C ≤ `TOLERANCE`·s for all f"
//! of [`FaceMatrix::violated_face`], screened first in single precision.
//!
//! # The screen and its bound
//!
//! Let q_f = (q_F, q_M) be the stored (f64) rows about the contacts'
//! centroid C and d = O − C (as computed, d̂). A load w = (F, M_O) about O
//! has v_f = q_f·(F, M_O + d̂ × F) = a_f·w with the folded row
//! a_f = (q_F + q_M × d̂, q_M) (H_O = H_C·T(O→C)). Set-up computes â_f in
//! f64 and rounds it to ã_f in f32; per load, w̃ = fl32(w) and
//! ṽ_f = fl32(Σ_k ã_fk w̃_k) (six products, summed in order, with or
//! without fused multiply-adds). With u = 2⁻²⁴ and γ_n = nu/(1 − nu)
//! (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1):
//!
//! - |fl32(Σ ã w̃) − Σ ã w̃| ≤ γ₆ Σ|ã_k||w̃_k| (plus 2⁻¹⁵⁰ per operation that
//!   underflows),
//! - |w̃_k − w_k| ≤ u|w_k| + 2⁻¹⁵⁰, and |w̃_k| ≤ (1 + u)|w_k| + 2⁻¹⁵⁰,
//! - |ã_k − a_k| ≤ |ã_k − â_k| + γ₃ m_k, with m = (|q_F| + |q_M| ⊗ |d̂|, |q_M|)
//!   (⊗: the cross product's pattern with absolute values) bounding the
//!   three roundings of the fold; |ã_k − â_k| is computed exactly in f64.
//!
//! Hence |ṽ_f − v_f| ≤ Σ_k C_k |w_k| + η, with the column constants
//! C_k = max_f [(γ₆(1 + u) + u)|ã_fk| + |ã_fk − â_fk| + γ₃ m_fk] and
//! η = 2⁻¹⁴⁰(1 + Σ_k max_f|ã_fk|) for underflow. The load's bound
//! B = (1 + 10⁻⁶)Σ_k C_k|w_k| + η is evaluated in f64 (the factor covers
//! that evaluation's rounding). No f32 operation overflows when
//! S = Σ_k max(A_k, 1)|w_k| ≤ 2¹²⁰ (A_k = max_f |ã_fk|); a load beyond it,
//! or with a NaN or infinite part, is not screened.
//!
//! With top = max_f ṽ_f:
//!
//! - top ≤ −B ⇒ every v_f ≤ 0: **stable**. The f64 test agrees: its value
//!   differs from v_f by a few f64 ulps of (1 + 2ρ)·s (ρ = |O − C|/L, s the
//!   load's scale about C), far below `TOLERANCE`·s while ρ ≤ [`MAX_FOLD`].
//! - top > B + 2·`TOLERANCE`·s⁺, with s⁺ = (1 + 10⁻⁹)·max(|F|₁,
//!   |M_O|₁/L + |d̂|₁|F|₁/L) ≥ s, ⇒ some v_f > 2·`TOLERANCE`·s: **not stable**,
//!   and the f64 test agrees for the same reason.
//! - otherwise the load is within the bound of the tolerance band and the
//!   f64 test ([`FaceMatrix::violated_face`], moments transported per load)
//!   answers it.
//!
//! So every answer equals [`query_many`](super::query_many)'s. The fold is
//! used while ρ₁ = |O − C|₁/L ≤ [`MAX_FOLD`] (≥ ρ) (scale-invariant: O may be
//! anywhere relative to the contacts' size); beyond it, B would grow like ρ·s
//! and most loads would fall through the screen, so every load takes the
//! f64 path with its moment transported per load.

use rayon::prelude::*;

use crate::contact::generating::generating_contacts;
use crate::contact::ContactProblem;
use crate::error::{Error, Result};
use crate::loads::GroundReaction;
use crate::stability::potential::TOLERANCE;

use super::faces::FaceMatrix;
use super::repeated::loaded_simplex;
use super::simplex::FastAnswer;

/// Largest |O − C|₁/L for which the transport is folded into the screen's
/// rows: beyond it the rows' force part is dominated by q_M × (O − C) and
/// the screen's bound grows with it.
pub const MAX_FOLD: f64 = 8.0;

/// Loads screened together: one AVX2 register of f32 per load component.
const BLOCK: usize = 8;

/// Loads per rayon task at least.
const MIN_TASK: usize = 4096;

/// Yes/no answers for many wrenches on one contact set, with no allocation
/// per call: the face matrix (folded to O and rounded to f32 for the
/// screen), or, without one, the simplex per load.
///
/// ```
/// use steadfast::bench_instance::{standard, standard_load};
/// use steadfast::fast::BatchQuery;
/// use steadfast::FrictionModel;
///
/// let p = standard(4, FrictionModel::pyramid(4).unwrap()).unwrap();
/// let batch = BatchQuery::new(&p);
/// let w = standard_load().as_array();
/// let mut out = [false; 2];
/// batch.stable_into(&[w, [0.0, 0.0, -1.0, 0.0, 0.0, 0.0]], &mut out).unwrap();
/// assert_eq!(out, [true, false]);
/// ```
#[derive(Clone, Debug)]
pub struct BatchQuery<'p> {
    problem: &'p ContactProblem,
    faces: Option<FaceMatrix>,
    screen: Option<Screen>,
}

impl<'p> BatchQuery<'p> {
    /// Set-up: the face matrix when there is one, and its f32 screen when
    /// |O − C|₁/L ≤ [`MAX_FOLD`].
    pub fn new(problem: &'p ContactProblem) -> Self {
        let faces = FaceMatrix::new(problem).ok();
        let screen = faces.as_ref().and_then(Screen::new);
        Self {
            problem,
            faces,
            screen,
        }
    }

    /// Whether the f32 screen is in use (a face matrix exists and
    /// |O − C|₁/L ≤ [`MAX_FOLD`]).
    pub fn screened(&self) -> bool {
        self.screen.is_some()
    }

    /// `out[i]` = whether wrench i, (F_R, M_O) about the problem's O as
    /// [`GroundReaction::as_array`] stacks it, is potentially stable: the
    /// answer of [`query_many`](super::query_many) (with a face matrix,
    /// exactly the same; without one the simplex's, `Unknown` counting as
    /// not stable). On rayon's pool for long batches.
    ///
    /// # Errors
    /// `out` of another length than `wrenches`.
    pub fn stable_into(&self, wrenches: &[[f64; 6]], out: &mut [bool]) -> Result<()> {
        if out.len() != wrenches.len() {
            return Err(Error::invalid(
                "out",
                format!(
                    "holds {} answers for {} wrenches",
                    out.len(),
                    wrenches.len()
                ),
            ));
        }
        let Some(faces) = &self.faces else {
            let used = generating_contacts(self.problem);
            let p = self.problem;
            out.par_iter_mut()
                .zip(wrenches.par_iter())
                .with_min_len(64)
                .for_each_init(
                    || loaded_simplex(p, &used),
                    |lp, (o, w)| *o = lp.solve_loaded(p, &reaction(w)) == FastAnswer::Stable,
                );
            return Ok(());
        };
        let threads = rayon::current_num_threads().max(1);
        let task = wrenches
            .len()
            .div_ceil(2 * threads)
            .max(MIN_TASK)
            .next_multiple_of(BLOCK);
        let serial = |o: &mut [bool], w: &[[f64; 6]]| match &self.screen {
            Some(s) => s.stable_into(faces, w, o),
            None => {
                for (o, w) in o.iter_mut().zip(w) {
                    *o = faces.violated_face(&reaction(w)).is_none();
                }
            }
        };
        if wrenches.len() <= task {
            serial(out, wrenches);
        } else {
            out.par_chunks_mut(task)
                .zip(wrenches.par_chunks(task))
                .for_each(|(o, w)| serial(o, w));
        }
        Ok(())
    }
}

/// [`BatchQuery::stable_into`] with a set-up of its own.
///
/// # Errors
/// `out` of another length than `wrenches`.
pub fn stable_many(
    problem: &ContactProblem,
    wrenches: &[[f64; 6]],
    out: &mut [bool],
) -> Result<()> {
    BatchQuery::new(problem).stable_into(wrenches, out)
}

fn reaction(w: &[f64; 6]) -> GroundReaction {
    GroundReaction {
        force: [w[0], w[1], w[2]],
        moment: [w[3], w[4], w[5]],
    }
}

/// The folded rows in f32 and the constants of the bound (module docs).
#[derive(Clone, Debug)]
struct Screen {
    /// ã_f, padded to a multiple of [`BLOCK`] rows with copies of row 0 (a
    /// zero row would make every top ≥ 0).
    rows: Vec<[f32; 6]>,
    /// C_k ·(1 + 10⁻⁶).
    c: [f64; 6],
    /// max(A_k, 1), for the overflow guard.
    big: [f64; 6],
    eta: f64,
    /// 1/L and |d̂|₁/L, for s⁺.
    inv_l: f64,
    d_l: f64,
}

/// u, the unit roundoff of f32.
const U32: f64 = 1.0 / (1u64 << 24) as f64;
/// u of f64.
const U64: f64 = f64::EPSILON / 2.0;
/// The overflow guard's limit on S.
const GUARD: f64 = (1u128 << 120) as f64;

fn gamma(n: f64, u: f64) -> f64 {
    n * u / (1.0 - n * u)
}

impl Screen {
    fn new(faces: &FaceMatrix) -> Option<Self> {
        let (o, c) = (faces.origin(), faces.pivot());
        let d = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let rows: Vec<[f64; 6]> = (0..faces.faces()).map(|f| faces.row(f)).collect();
        Self::from_rows(&rows, d, faces.lever())
    }

    /// The screen of rows q_f about C, for loads about O = C + `d`, with
    /// contact radius `l`; `None` beyond [`MAX_FOLD`], without rows, or with
    /// a folded coefficient beyond 2¹⁰⁰.
    fn from_rows(q_rows: &[[f64; 6]], d: [f64; 3], l: f64) -> Option<Self> {
        let d1 = d[0].abs() + d[1].abs() + d[2].abs();
        if !(d1 / l <= MAX_FOLD) {
            return None;
        }
        let g6 = gamma(6.0, U32) * (1.0 + U32) + U32;
        let g3 = gamma(3.0, U64);
        let mut rows = Vec::with_capacity(q_rows.len().next_multiple_of(BLOCK));
        let (mut cmax, mut amax) = ([0.0f64; 6], [0.0f64; 6]);
        for q in q_rows {
            let (qf, qm) = ([q[0], q[1], q[2]], [q[3], q[4], q[5]]);
            let fold = crate::numerics::vec3::cross(qm, d);
            let a = [
                qf[0] + fold[0],
                qf[1] + fold[1],
                qf[2] + fold[2],
                qm[0],
                qm[1],
                qm[2],
            ];
            let am = qm.map(f64::abs);
            let ad = d.map(f64::abs);
            let m = [
                qf[0].abs() + am[1] * ad[2] + am[2] * ad[1],
                qf[1].abs() + am[2] * ad[0] + am[0] * ad[2],
                qf[2].abs() + am[0] * ad[1] + am[1] * ad[0],
                am[0],
                am[1],
                am[2],
            ];
            let mut row = [0.0f32; 6];
            for k in 0..6 {
                if !(a[k].abs() <= 2f64.powi(100)) {
                    return None;
                }
                row[k] = a[k] as f32;
                let t = row[k] as f64;
                let ck = g6 * t.abs() + (t - a[k]).abs() + g3 * m[k];
                cmax[k] = cmax[k].max(ck);
                amax[k] = amax[k].max(t.abs());
            }
            rows.push(row);
        }
        let first = *rows.first()?;
        rows.resize(rows.len().next_multiple_of(BLOCK), first);
        Some(Self {
            rows,
            c: cmax.map(|x| x * (1.0 + 1e-6)),
            big: amax.map(|x| x.max(1.0)),
            eta: 2f64.powi(-140) * (1.0 + amax.iter().sum::<f64>()),
            inv_l: 1.0 / l,
            d_l: d1 / l * (1.0 + 1e-12),
        })
    }

    /// Screens `w` into `out` (equal lengths), then answers the undecided
    /// loads by the f64 test of `faces`.
    fn stable_into(&self, faces: &FaceMatrix, w: &[[f64; 6]], out: &mut [bool]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: the running CPU has AVX2 and FMA, just checked.
            return unsafe { self.stable_into_avx2(faces, w, out) };
        }
        self.stable_into_lanes::<false>(faces, w, out);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn stable_into_avx2(&self, faces: &FaceMatrix, w: &[[f64; 6]], out: &mut [bool]) {
        self.stable_into_lanes::<true>(faces, w, out);
    }

    #[inline(always)]
    fn stable_into_lanes<const FMA: bool>(
        &self,
        faces: &FaceMatrix,
        w: &[[f64; 6]],
        out: &mut [bool],
    ) {
        let mut blocks = w.chunks_exact(BLOCK);
        let mut outs = out.chunks_exact_mut(BLOCK);
        for (wb, ob) in (&mut blocks).zip(&mut outs) {
            let wb: &[[f64; 6]; BLOCK] = wb.try_into().expect("a whole block");
            self.block::<FMA>(faces, wb, ob);
        }
        let (wr, or) = (blocks.remainder(), outs.into_remainder());
        if !wr.is_empty() {
            let mut wb = [[0.0; 6]; BLOCK];
            wb[..wr.len()].copy_from_slice(wr);
            let mut ob = [false; BLOCK];
            self.block::<FMA>(faces, &wb, &mut ob);
            or.copy_from_slice(&ob[..wr.len()]);
        }
    }

    /// ṽ's maximum over the faces for each load of a block: converted to
    /// f32 by component, then the rows' mat-vec, no branch per face.
    #[inline(always)]
    fn tops<const FMA: bool>(&self, w: &[[f64; 6]; BLOCK]) -> [f32; BLOCK] {
        let mut x = [[0.0f32; BLOCK]; 6];
        for j in 0..BLOCK {
            for k in 0..6 {
                x[k][j] = w[j][k] as f32;
            }
        }
        let mut top = [f32::NEG_INFINITY; BLOCK];
        for r in &self.rows {
            for j in 0..BLOCK {
                let mut v = r[0] * x[0][j];
                for k in 1..6 {
                    v = if FMA {
                        r[k].mul_add(x[k][j], v)
                    } else {
                        r[k] * x[k][j] + v
                    };
                }
                // A plain comparison, so that it compiles to one `max`.
                top[j] = if v > top[j] { v } else { top[j] };
            }
        }
        top
    }

    /// For one load: B, whether it passes the overflow guard, and s⁺.
    #[inline(always)]
    fn bound(&self, w: &[f64; 6]) -> (f64, bool, f64) {
        let a = w.map(f64::abs);
        let mut b = 0.0;
        let mut s = 0.0;
        for k in 0..6 {
            b += self.c[k] * a[k];
            s += self.big[k] * a[k];
        }
        let f1 = a[0] + a[1] + a[2];
        let m1 = a[3] + a[4] + a[5];
        let s_up = (1.0 + 1e-9) * f1.max(m1 * self.inv_l + self.d_l * f1);
        (b + self.eta, s <= GUARD, s_up)
    }

    /// One block of loads: the screen for all, then the f64 test for the
    /// undecided ones.
    #[inline(always)]
    fn block<const FMA: bool>(&self, faces: &FaceMatrix, w: &[[f64; 6]; BLOCK], out: &mut [bool]) {
        let top = self.tops::<FMA>(w);
        let mut undecided = 0u32;
        for j in 0..BLOCK {
            let (b, ok, s_up) = self.bound(&w[j]);
            let t = top[j] as f64;
            let stable = ok & (t <= -b);
            let unstable = ok & (t > b + 2.0 * TOLERANCE * s_up);
            out[j] = stable;
            undecided |= u32::from(!(stable | unstable)) << j;
        }
        while undecided != 0 {
            let j = undecided.trailing_zeros() as usize;
            undecided &= undecided - 1;
            out[j] = faces.violated_face(&reaction(&w[j])).is_none();
        }
    }
}

#[cfg(test)]
mod tests {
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
            for fma in [false, true] {
                let top = if fma {
                    screen.tops::<true>(&loads)
                } else {
                    screen.tops::<false>(&loads)
                };
                for (j, w) in loads.iter().enumerate() {
                    let (b, ok, s_up) = screen.bound(w);
                    assert!(ok, "case {case}: a load in range fails the guard");
                    let v: Vec<f64> = folded.iter().map(|a| dot_compensated(a, w)).collect();
                    let exact = v.iter().fold(f64::NEG_INFINITY, |m, &x| m.max(x));
                    let slack: f64 = folded
                        .iter()
                        .map(|a| (0..6).map(|k| (a[k] * w[k]).abs()).sum::<f64>())
                        .fold(0.0, f64::max)
                        * 1e-15;
                    let t = top[j] as f64;
                    assert!(
                        (t - exact).abs() <= b + slack,
                        "case {case}, load {j}: |{t} − {exact}| > {b}"
                    );
                    if t <= -b {
                        assert!(exact <= slack);
                        stable += 1;
                    } else if t > b + 2.0 * TOLERANCE * s_up {
                        assert!(exact > 2.0 * TOLERANCE * s_up / (1.0 + 1e-9) - slack);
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

    /// Loads the f32 mat-vec cannot take (NaN, infinite, beyond 2¹²⁰ of the
    /// rows) fail the guard and go to the f64 test.
    #[test]
    fn loads_beyond_f32_range_are_not_screened() {
        let rows = [[1.0, 0.0, 0.0, 0.0, 0.0, 1.0]];
        let screen = Screen::from_rows(&rows, [0.0; 3], 1.0).unwrap();
        for w in [
            [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1e37, 0.0],
            [-1e37, 0.0, 0.0, 0.0, 0.0, 0.0],
        ] {
            assert!(!screen.bound(&w).1, "{w:?}");
        }
        assert!(screen.bound(&[1e30, 0.0, 0.0, 0.0, 0.0, 1e30]).1);
    }

    /// O farther than [`MAX_FOLD`]·L from C (1-norm) gets no screen.
    #[test]
    fn no_fold_beyond_max_fold() {
        let rows = [[1.0, 0.0, 0.0, 0.0, 0.0, 1.0]];
        assert!(Screen::from_rows(&rows, [MAX_FOLD * 2.0, 0.0, 0.0], 2.0).is_some());
        assert!(Screen::from_rows(&rows, [MAX_FOLD * 2.0, 1e-9, 0.0], 2.0).is_none());
    }
}

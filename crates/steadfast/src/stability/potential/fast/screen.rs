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
//! - |fl32(Σ ã w̃) − Σ ã w̃| ≤ γ₆ Σ|ã_k||w̃_k|, plus less than 2⁻¹²⁶ for each
//!   operation that underflows (even with flush-to-zero or
//!   denormals-are-zero set),
//! - |w̃_k − w_k| ≤ u|w_k| + 2⁻¹²⁶, and |w̃_k| ≤ (1 + u)|w_k| + 2⁻¹²⁶,
//! - |ã_k − a_k| ≤ |ã_k − â_k| + γ₃ m_k, with m = (|q_F| + |q_M| ⊗ |d̂|, |q_M|)
//!   (⊗: the cross product's pattern with absolute values) bounding the
//!   three roundings of the fold; |ã_k − â_k| is computed exactly in f64.
//!
//! Hence |ṽ_f − v_f| ≤ Σ_k C_k |w_k| + η, with the column constants
//! C_k = max_f [(γ₆(1 + u) + u)|ã_fk| + |ã_fk − â_fk| + γ₃ m_fk] (rounded up
//! to f32) and η for underflow. The screen evaluates the bound in f32 too,
//! from |w̃_k| (|w_k| ≤ (1 + u)|w̃_k| + 2⁻¹²⁶): B = (1 + 10⁻⁵)·
//! fl32(Σ_k C_k|w̃_k|) + 2⁻³⁰·S, with the range
//! measure S = fl32(Σ_k b_k|w̃_k|), b_k = max(A_k, 1, |d̂|₁/L or 1/L)
//! (A_k = max_f |ã_fk|). The factor 1 + 10⁻⁵ covers the f32 evaluation of
//! B (relative γ₇). The at most 20 underflows of the mat-vec, the
//! conversions and the bound's own sums cost less than
//! 2⁻¹²¹(1 + Σ A_k + 1/L + |d̂|₁/L) in all, below 2⁻³⁰·S as long as
//! 2⁻⁸⁰(1 + Σ A_k + 1/L + |d̂|₁/L) ≤ S ≤ 2¹²⁰ — the guard, under which no
//! f32 operation overflows either. A load outside it, or with a NaN or
//! infinite part, is not screened.
//!
//! With top = max_f ṽ_f:
//!
//! - top ≤ −B ⇒ every v_f ≤ 0: **stable**. The f64 test agrees: its value
//!   differs from v_f by a few f64 ulps of (1 + 2ρ)·s (ρ = |O − C|/L, s the
//!   load's scale about C), far below `TOLERANCE`·s while ρ ≤ [`MAX_FOLD`].
//! - top > fl32(B + 2·`TOLERANCE`·s⁺), with s⁺ = (1 + 10⁻⁵)·fl32(max(|F̃|₁,
//!   |M̃_O|₁/L + |d̂|₁|F̃|₁/L)) + 2⁻³⁰·S ≥ s, ⇒ some v_f > 1.99·`TOLERANCE`·s:
//!   **not stable**, and the f64 test agrees for the same reason.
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
    /// C_k, rounded up to f32.
    c: [f32; 6],
    /// max(A_k, 1), and at least |d̂|₁/L for the force parts and 1/L for
    /// the moment parts, for the range guard.
    big: [f32; 6],
    /// The guard's lower end: S ≥ 2⁻⁸⁰(1 + Σ A_k + 1/L + |d̂|₁/L), so that
    /// the underflows, less than 2⁻¹²¹(1 + Σ A_k + 1/L + |d̂|₁/L) in all,
    /// are below 2⁻³⁰·S.
    low: f32,
    /// 1/L and |d̂|₁/L rounded up, for s⁺.
    inv_l: f32,
    d_l: f32,
}

/// u, the unit roundoff of f32.
const U32: f64 = 1.0 / (1u64 << 24) as f64;
/// u of f64.
const U64: f64 = f64::EPSILON / 2.0;
/// The guard's upper end on S: no f32 operation of the screen overflows.
const HIGH: f32 = (1u128 << 120) as f32;
/// 2⁻³⁰, the share of S that covers every underflow.
const UNDER: f32 = 1.0 / (1u64 << 30) as f32;
/// The relative slack on B and s⁺ that covers their own f32 evaluation.
const SLACK: f32 = 1.0 + 1e-5;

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
        // NaN fails too.
        if d1 / l > MAX_FOLD || (d1 / l).is_nan() {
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
                if a[k].abs() > 2f64.powi(100) || a[k].is_nan() {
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
        let (inv_l, d_l) = (1.0 / l, d1 / l);
        if !(2f64.powi(-100)..=2f64.powi(100)).contains(&l) {
            return None;
        }
        // Rounded up to f32 (two ulps above: `as` rounds to nearest).
        let up = |x: f64| (x * (1.0 + 4.0 * U32)) as f32;
        let mut big = amax.map(|x| x.max(1.0));
        for (k, b) in big.iter_mut().enumerate() {
            *b = b.max(if k < 3 { d_l } else { inv_l });
        }
        let low = 2f64.powi(-80) * (1.0 + amax.iter().sum::<f64>() + inv_l + d_l);
        Some(Self {
            rows,
            c: cmax.map(up),
            big: big.map(up),
            low: up(low),
            inv_l: up(inv_l),
            d_l: up(d_l),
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
        let mut blocks = w.chunks_exact(BLOCK);
        let mut outs = out.chunks_exact_mut(BLOCK);
        for (wb, ob) in (&mut blocks).zip(&mut outs) {
            let wb: &[[f64; 6]; BLOCK] = wb.try_into().expect("a whole block");
            // SAFETY: this function runs only where AVX2 and FMA are.
            let (stable, unstable) = unsafe { screen_avx2(self, wb) };
            self.settle(faces, wb, ob, stable, unstable);
        }
        // The partial last block by the portable code (compiled for AVX2).
        let (wr, or) = (blocks.remainder(), outs.into_remainder());
        if !wr.is_empty() {
            self.stable_into_lanes::<true>(faces, wr, or);
        }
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

    /// A block of loads in f32, by component.
    #[inline(always)]
    fn convert(w: &[[f64; 6]; BLOCK]) -> [[f32; BLOCK]; 6] {
        let mut x = [[0.0f32; BLOCK]; 6];
        for j in 0..BLOCK {
            for k in 0..6 {
                x[k][j] = w[j][k] as f32;
            }
        }
        x
    }

    /// ṽ's maximum over the faces for each load of a block: the rows'
    /// mat-vec, no branch per face (the portable form of [`screen_avx2`]).
    #[inline(always)]
    fn tops<const FMA: bool>(&self, x: &[[f32; BLOCK]; 6]) -> [f32; BLOCK] {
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

    /// For each load of a block, in f32 from the converted load x̃: B, whether
    /// it is in the guard's range, and the threshold B + 2·`TOLERANCE`·s⁺
    /// above which it is not stable (module docs). |w_k| ≤ (1 + u)|x̃_k| +
    /// 2⁻¹²⁶, and the f32 sums lose at most γ₆ and 2⁻¹²⁶ per operation, so
    /// B·`SLACK` + 2⁻³⁰·S bounds Σ C_k|w_k| + η whenever S ≥ `low`;
    /// likewise s⁺ bounds s.
    #[inline(always)]
    fn bounds(&self, x: &[[f32; BLOCK]; 6]) -> ([f32; BLOCK], [bool; BLOCK], [f32; BLOCK]) {
        let mut b = [0.0f32; BLOCK];
        let mut ok = [false; BLOCK];
        let mut thr = [0.0f32; BLOCK];
        for j in 0..BLOCK {
            let a: [f32; 6] = std::array::from_fn(|k| x[k][j].abs());
            let (mut bj, mut sj) = (0.0f32, 0.0f32);
            for ((ak, c), big) in a.iter().zip(&self.c).zip(&self.big) {
                bj += c * ak;
                sj += big * ak;
            }
            let f1 = a[0] + a[1] + a[2];
            let m1 = a[3] + a[4] + a[5];
            let s_up = f1.max(m1 * self.inv_l + self.d_l * f1) * SLACK + UNDER * sj;
            b[j] = bj * SLACK + UNDER * sj;
            // NaN fails both comparisons; an infinite part fails the second.
            ok[j] = (sj >= self.low) & (sj <= HIGH);
            thr[j] = b[j] + (2.0 * TOLERANCE as f32) * s_up;
        }
        (b, ok, thr)
    }

    /// One block of loads: the screen for all, then the f64 test for the
    /// undecided ones.
    #[inline(always)]
    fn block<const FMA: bool>(&self, faces: &FaceMatrix, w: &[[f64; 6]; BLOCK], out: &mut [bool]) {
        let (stable, unstable) = self.decide::<FMA>(w);
        self.settle(faces, w, out, stable, unstable);
    }

    /// The screen's decisions for a block, as bit masks (stable, not stable).
    #[inline(always)]
    fn decide<const FMA: bool>(&self, w: &[[f64; 6]; BLOCK]) -> (u32, u32) {
        let x = Self::convert(w);
        let top = self.tops::<FMA>(&x);
        let (b, ok, thr) = self.bounds(&x);
        let (mut stable, mut unstable) = (0u32, 0u32);
        for j in 0..BLOCK {
            stable |= u32::from(ok[j] & (top[j] <= -b[j])) << j;
            unstable |= u32::from(ok[j] & (top[j] > thr[j])) << j;
        }
        (stable, unstable)
    }

    /// Writes a block's answers: the screen's where it decided, the f64
    /// test's elsewhere.
    #[inline(always)]
    fn settle(
        &self,
        faces: &FaceMatrix,
        w: &[[f64; 6]; BLOCK],
        out: &mut [bool],
        stable: u32,
        unstable: u32,
    ) {
        for (j, o) in out.iter_mut().enumerate() {
            *o = stable >> j & 1 != 0;
        }
        let mut undecided = !(stable | unstable) & ((1 << BLOCK) - 1);
        while undecided != 0 {
            let j = undecided.trailing_zeros() as usize;
            undecided &= undecided - 1;
            out[j] = faces.violated_face(&reaction(&w[j])).is_none();
        }
    }
}

/// [`Screen::decide`] in AVX2 registers: the block is rounded to f32 into
/// a buffer and gathered by component (eight loads a register), the rows
/// are broadcast from memory, two running maxima hide the `max` latency,
/// and the bound and the two tests run on whole registers. Same operations
/// and error bound as the portable code (fused multiply-adds, which round
/// less).
///
/// # Safety
/// The CPU must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn screen_avx2(s: &Screen, w: &[[f64; 6]; BLOCK]) -> (u32, u32) {
    use std::arch::x86_64::*;
    let mut buf = [0.0f32; 6 * BLOCK];
    let src = w.as_flattened();
    for (d, c) in buf.chunks_exact_mut(4).zip(src.chunks_exact(4)) {
        // SAFETY: `c` holds 4 f64 and `d` 4 f32 (unaligned loads/stores).
        unsafe {
            let v = _mm256_cvtpd_ps(_mm256_loadu_pd(c.as_ptr()));
            _mm_storeu_ps(d.as_mut_ptr(), v);
        }
    }
    let index = _mm256_setr_epi32(0, 6, 12, 18, 24, 30, 36, 42);
    // SAFETY: every gathered index, k + 6j with k < 6, j < 8, is in `buf`.
    let x: [__m256; 6] =
        std::array::from_fn(|k| unsafe { _mm256_i32gather_ps::<4>(buf.as_ptr().add(k), index) });
    let mut top = [_mm256_set1_ps(f32::NEG_INFINITY); 2];
    for pair in s.rows.chunks_exact(2) {
        for (t, r) in top.iter_mut().zip(pair) {
            let mut v = _mm256_mul_ps(_mm256_set1_ps(r[0]), x[0]);
            for k in 1..6 {
                v = _mm256_fmadd_ps(_mm256_set1_ps(r[k]), x[k], v);
            }
            // max(v, t) = v > t ? v : t, as the portable comparison.
            *t = _mm256_max_ps(v, *t);
        }
    }
    let top = _mm256_max_ps(top[0], top[1]);
    let sign = _mm256_set1_ps(-0.0);
    let a: [__m256; 6] = std::array::from_fn(|k| _mm256_andnot_ps(sign, x[k]));
    let (mut b, mut g) = (_mm256_setzero_ps(), _mm256_setzero_ps());
    for ((ak, c), big) in a.iter().zip(&s.c).zip(&s.big) {
        b = _mm256_fmadd_ps(_mm256_set1_ps(*c), *ak, b);
        g = _mm256_fmadd_ps(_mm256_set1_ps(*big), *ak, g);
    }
    let f1 = _mm256_add_ps(_mm256_add_ps(a[0], a[1]), a[2]);
    let m1 = _mm256_add_ps(_mm256_add_ps(a[3], a[4]), a[5]);
    let under = _mm256_mul_ps(_mm256_set1_ps(UNDER), g);
    let slack = _mm256_set1_ps(SLACK);
    let moment = _mm256_fmadd_ps(
        m1,
        _mm256_set1_ps(s.inv_l),
        _mm256_mul_ps(_mm256_set1_ps(s.d_l), f1),
    );
    let s_up = _mm256_fmadd_ps(_mm256_max_ps(f1, moment), slack, under);
    let b = _mm256_fmadd_ps(b, slack, under);
    let thr = _mm256_fmadd_ps(_mm256_set1_ps(2.0 * TOLERANCE as f32), s_up, b);
    // Ordered comparisons: NaN fails them all.
    let ok = _mm256_and_ps(
        _mm256_cmp_ps::<_CMP_GE_OQ>(g, _mm256_set1_ps(s.low)),
        _mm256_cmp_ps::<_CMP_LE_OQ>(g, _mm256_set1_ps(HIGH)),
    );
    let stable = _mm256_and_ps(ok, _mm256_cmp_ps::<_CMP_LE_OQ>(top, _mm256_xor_ps(b, sign)));
    let unstable = _mm256_and_ps(ok, _mm256_cmp_ps::<_CMP_GT_OQ>(top, thr));
    (
        _mm256_movemask_ps(stable) as u32,
        _mm256_movemask_ps(unstable) as u32,
    )
}

#[cfg(test)]
#[path = "screen_tests.rs"]
mod tests;

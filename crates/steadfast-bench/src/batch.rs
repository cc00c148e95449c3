//! The batch suite: throughput on every core of the batch entry points
//! of `steadfast::fast`, and at n_c = 4 the bare mat-vec loops (f64, and
//! f32 with an AVX2 kernel) that bound them.

use std::hint::black_box;

use steadfast::bench_instance::standard;
use steadfast::contact::FrictionModel;
use steadfast::GroundReaction;

use crate::row::{err, push, TaskRow};
use crate::timing::median_us;

/// 10⁵ loads around the standard one, at n_c = 4, 64 and 256.
pub fn run(samples: usize) -> Result<Vec<TaskRow>, String> {
    let mut rows = Vec::new();
    let loads: Vec<GroundReaction> = (0..100_000)
        .map(|k| {
            let a = k as f64 / 100_000.0 * std::f64::consts::TAU;
            GroundReaction {
                force: [0.2 + 0.6 * a.cos(), 0.1 + 0.6 * a.sin(), 5.0],
                moment: [
                    0.02 * (3.0 * a).sin(),
                    0.02 * (2.0 * a).cos(),
                    0.05 * a.cos(),
                ],
            }
        })
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let per_second = |t: f64| Some(loads.len() as f64 / (t * 1e-6));
    for n in [4, 64, 256] {
        let p = standard(n, FrictionModel::Pyramid { faces: 4 }).map_err(err)?;
        let t = median_us(samples.min(5), 0.0, || {
            black_box(steadfast::fast::check_many(&p, &loads));
        });
        push(
            &mut rows,
            "batch",
            &format!(
                "check_many (re-checked verdicts), 10^5 loads, standard instance n_c = {n}, {threads} threads"
            ),
            t,
            per_second(t),
        );
        let t = median_us(samples, 0.0, || {
            black_box(steadfast::fast::query_many(&p, &loads));
        });
        push(
            &mut rows,
            "batch",
            &format!(
                "query_many (face matrix), 10^5 loads, standard instance n_c = {n}, {threads} threads"
            ),
            t,
            per_second(t),
        );
        let wrenches: Vec<[f64; 6]> = loads.iter().map(|l| l.as_array()).collect();
        let mut out = vec![false; wrenches.len()];
        let batch = steadfast::fast::BatchQuery::new(&p);
        let screen = if batch.screened() {
            "f32 screen"
        } else {
            "f64"
        };
        let t = median_us(samples, 0.0, || {
            black_box(batch.stable_into(&wrenches, &mut out).is_ok());
        });
        push(
            &mut rows,
            "batch",
            &format!(
                "BatchQuery::stable_into ({screen}, set-up kept, &[[f64; 6]] in, &mut [bool] out), 10^5 loads, standard instance n_c = {n}, {threads} threads"
            ),
            t,
            per_second(t),
        );
        let t = median_us(samples, 0.0, || {
            black_box(steadfast::fast::stable_many(&p, &wrenches, &mut out).is_ok());
        });
        push(
            &mut rows,
            "batch",
            &format!(
                "stable_many (BatchQuery set-up included), 10^5 loads, standard instance n_c = {n}, {threads} threads"
            ),
            t,
            per_second(t),
        );
        if n == 4 {
            let (t, faces) = matvec_limit_f32(&p, &wrenches, threads, samples);
            push(
                &mut rows,
                "batch",
                &format!(
                    "f32 mat-vec limit of stable_into: max_f q_f·w > 0 over the same {faces} faces in f32, loads about O given in f32 by component, AVX2+FMA, 10^5 loads, n_c = {n}, {threads} threads"
                ),
                t,
                per_second(t),
            );
            let (t, faces) = matvec_limit(&p, &loads, threads, samples);
            push(
                &mut rows,
                "batch",
                &format!(
                    "mat-vec limit: q_f·w > 0 for some f, same face matrix ({faces} faces), loads about C given, 10^5 loads, n_c = {n}, {threads} threads"
                ),
                t,
                per_second(t),
            );
        }
    }
    Ok(rows)
}

/// The face-matrix mat-vec limit of `query_many`, µs for all `loads`, and
/// the number of faces: the
/// same rows, by column, and per load only the plain loop "q_f·w > 0 for some f" on
/// loads already taken about C (no scale, no answer written), split over
/// `threads` scoped threads.
fn matvec_limit(
    p: &steadfast::ContactProblem,
    loads: &[steadfast::GroundReaction],
    threads: usize,
    samples: usize,
) -> (f64, usize) {
    let Ok(faces) = steadfast::fast::FaceMatrix::new(p) else {
        return (f64::NAN, 0);
    };
    let rows: Vec<[f64; 6]> = (0..faces.faces()).map(|f| faces.row(f)).collect();
    let cols: [Vec<f64>; 6] = std::array::from_fn(|k| rows.iter().map(|r| r[k]).collect());
    let w: Vec<[f64; 6]> = loads.iter().map(|l| p.about_pivot(l).as_array()).collect();
    let chunk = w.len().div_ceil(threads.max(1));
    let t = median_us(samples, 0.0, || {
        let stable: usize = std::thread::scope(|s| {
            let jobs: Vec<_> = w
                .chunks(chunk)
                .map(|part| {
                    let cols = &cols;
                    s.spawn(move || {
                        part.iter()
                            .filter(|w| {
                                let [c0, c1, c2, c3, c4, c5] = cols;
                                let mut out = false;
                                for (((((a, b), c), d), e), f) in
                                    c0.iter().zip(c1).zip(c2).zip(c3).zip(c4).zip(c5)
                                {
                                    let v = a * w[0]
                                        + b * w[1]
                                        + c * w[2]
                                        + d * w[3]
                                        + e * w[4]
                                        + f * w[5];
                                    out |= v > 0.0;
                                }
                                !out
                            })
                            .count()
                    })
                })
                .collect();
            jobs.into_iter().map(|j| j.join().unwrap_or(0)).sum()
        });
        black_box(stable);
    });
    (t, faces.faces())
}

/// The mat-vec limit of `BatchQuery::stable_into`, µs for all `wrenches`,
/// and the number of faces: the face rows rounded to f32, the loads
/// already in f32 and by component (8 loads a block), and per load only
/// "max_f q_f·w > 0" — no conversion, no error bound, no answer written —
/// split over `threads` scoped threads; compiled for AVX2 and FMA where
/// the CPU has them. The rows are taken about C and the loads about O = C
/// (the standard instance), so no fold is needed.
fn matvec_limit_f32(
    p: &steadfast::ContactProblem,
    wrenches: &[[f64; 6]],
    threads: usize,
    samples: usize,
) -> (f64, usize) {
    let Ok(faces) = steadfast::fast::FaceMatrix::new(p) else {
        return (f64::NAN, 0);
    };
    let rows: Vec<[f32; 6]> = (0..faces.faces())
        .map(|f| faces.row(f).map(|x| x as f32))
        .collect();
    let blocks: Vec<[[f32; 8]; 6]> = wrenches
        .chunks(8)
        .map(|c| {
            std::array::from_fn(|k| std::array::from_fn(|j| c.get(j).map_or(0.0, |w| w[k] as f32)))
        })
        .collect();
    let chunk = blocks.len().div_ceil(threads.max(1));
    let t = median_us(samples, 0.0, || {
        let unstable: usize = std::thread::scope(|s| {
            let jobs: Vec<_> = blocks
                .chunks(chunk)
                .map(|part| {
                    let rows = &rows;
                    s.spawn(move || count_positive(rows, part))
                })
                .collect();
            jobs.into_iter().map(|j| j.join().unwrap_or(0)).sum()
        });
        black_box(unstable);
    });
    (t, faces.faces())
}

/// Loads of `blocks` with max_f q_f·w > 0, by the fastest code the CPU runs.
fn count_positive(rows: &[[f32; 6]], blocks: &[[[f32; 8]; 6]]) -> usize {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the running CPU has AVX2 and FMA, just checked.
        return unsafe { count_positive_avx2(rows, blocks) };
    }
    count_positive_lanes(rows, blocks)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn count_positive_avx2(rows: &[[f32; 6]], blocks: &[[[f32; 8]; 6]]) -> usize {
    count_positive_lanes(rows, blocks)
}

#[inline(always)]
fn count_positive_lanes(rows: &[[f32; 6]], blocks: &[[[f32; 8]; 6]]) -> usize {
    let mut n = 0;
    for x in blocks {
        let mut top = [f32::NEG_INFINITY; 8];
        for r in rows {
            for j in 0..8 {
                let mut v = r[0] * x[0][j];
                for k in 1..6 {
                    v = r[k].mul_add(x[k][j], v);
                }
                top[j] = if v > top[j] { v } else { top[j] };
            }
        }
        n += top.iter().filter(|&&t| t > 0.0).count();
    }
    n
}

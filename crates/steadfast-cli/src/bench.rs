//! `steadfast bench`: in-process timings of the potential-stability check on
//! the standard instance (`steadfast::bench_instance`).

use std::hint::black_box;
use std::time::Instant;

use serde::Serialize;
use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::potential_stability;

pub mod large;
pub mod static_suite;

/// What is timed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// New contacts and load every call: the edge simplex loads the contacts
    /// into its workspace, solves and re-checks its evidence.
    OneShot,
    /// Fixed contacts, many loads: one face-matrix query per load (the
    /// simplex, loaded once, where no face matrix exists).
    Repeated,
    /// The general solver (clarabel) with its re-check, for reference.
    General,
}

impl Mode {
    fn name(self) -> &'static str {
        match self {
            Mode::OneShot => "one-shot",
            Mode::Repeated => "repeated",
            Mode::General => "general",
        }
    }
}

/// Options of `steadfast bench`.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// n_c values of the standard instance.
    pub contacts: Vec<usize>,
    /// Friction models (`pyramid:N`, `outer:N`, `cone`).
    pub friction: Vec<FrictionModel>,
    /// Modes to time.
    pub modes: Vec<Mode>,
    /// Timed samples per row; the median is reported.
    pub samples: usize,
    /// Target wall time of one sample, µs (short checks are repeated within a
    /// sample so that the clock's resolution does not matter).
    pub sample_us: f64,
}

impl Default for BenchOptions {
    fn default() -> Self {
        Self {
            contacts: vec![4, 64, 256, 1024],
            friction: vec![FrictionModel::Pyramid { faces: 4 }],
            modes: vec![Mode::OneShot, Mode::Repeated],
            samples: 31,
            sample_us: 2000.0,
        }
    }
}

/// One timed configuration.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BenchRow {
    /// n_c.
    pub contacts: usize,
    /// The friction model, e.g. `pyramid:4`.
    pub friction: String,
    /// `one-shot`, `repeated` or `general`.
    pub mode: String,
    /// Which method answered: `edge-simplex`, `face-matrix` or `clarabel`
    /// (the fallback, when the fast path could not answer).
    pub path: String,
    /// Median wall time of one check, µs.
    pub median_us: f64,
    /// One-time cost, µs: for `repeated`, building the checker (face matrix);
    /// for the others, building the `ContactProblem` (validation), which the
    /// median excludes.
    pub setup_us: f64,
}

/// The most timed samples per row (`--samples`): a sample lasts at least
/// [`BenchOptions::sample_us`] (2 ms), so 10⁴ is 20 s a row.
pub const MAX_SAMPLES: usize = 10_000;

/// The most values of one list flag (`--contacts`, `--friction`, `--mode`).
pub const MAX_LIST: usize = 64;

/// The flags of `steadfast bench` as given (`None`: not given).
pub struct BenchFlags<'a> {
    /// `--contacts`.
    pub contacts: Option<&'a [usize]>,
    /// `--friction`.
    pub friction: Option<&'a [FrictionModel]>,
    /// `--mode`.
    pub modes: Option<&'a [Mode]>,
    /// `--suite`.
    pub suite: Suite,
    /// `--samples`.
    pub samples: Option<usize>,
}

/// Checks every flag before anything is run or allocated: each within its
/// range, and none that its suite would ignore. The error names the flag
/// and its range (exit 2).
pub fn check_flags(f: &BenchFlags) -> Result<(), String> {
    if let Some(n) = f.samples {
        if !(1..=MAX_SAMPLES).contains(&n) {
            return Err(format!("--samples: must be 1 … {MAX_SAMPLES}, got {n}"));
        }
        if f.suite == Suite::Large {
            return Err(
                "--samples: does not apply to --suite large (each item is timed \
                 in its own process, up to 5 runs)"
                    .into(),
            );
        }
    }
    let potential = f.suite == Suite::Potential;
    for (flag, given, applies, suites) in [
        (
            "--contacts",
            f.contacts.map(<[_]>::len),
            potential || f.suite == Suite::Peers,
            "--suite peers and --suite potential only",
        ),
        (
            "--friction",
            f.friction.map(<[_]>::len),
            potential,
            "--suite potential only",
        ),
        (
            "--mode",
            f.modes.map(<[_]>::len),
            potential,
            "--suite potential only",
        ),
    ] {
        let Some(len) = given else { continue };
        // The other suites time fixed tasks: a flag that would not change
        // them is refused rather than silently ignored.
        if !applies {
            return Err(format!("{flag}: applies to {suites}"));
        }
        if !(1..=MAX_LIST).contains(&len) {
            return Err(format!(
                "{flag}: takes 1 … {MAX_LIST} comma-separated values, got {len}"
            ));
        }
    }
    let max = steadfast::limits::MAX_CONTACTS;
    if let Some(n) = f
        .contacts
        .into_iter()
        .flatten()
        .find(|&&n| !(4..=max).contains(&n))
    {
        return Err(format!(
            "--contacts: the standard instance takes n_c = 4 … {max}, got {n}"
        ));
    }
    Ok(())
}

/// Median time per call of `f`, µs, over `samples` samples: the one timing
/// harness (`bench` and `plot timing`).
pub fn median_us(samples: usize, sample_us: f64, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    f();
    let once = t.elapsed().as_secs_f64() * 1e6;
    let reps = ((sample_us / once.max(1e-3)) as usize).clamp(1, 1_000_000);
    let mut times: Vec<f64> = (0..samples.max(1))
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() * 1e6 / reps as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Runs every configuration; rows in the order contacts × friction × mode.
/// Invalid n_c (< 4) rows are skipped.
pub fn run(opts: &BenchOptions) -> Vec<BenchRow> {
    let mut rows = Vec::new();
    let load = standard_load();
    for &n in &opts.contacts {
        for &model in &opts.friction {
            let Ok(problem) = standard(n, model) else {
                continue;
            };
            let build_us = median_us(5, 0.0, || {
                black_box(standard(n, model).ok());
            });
            for &mode in &opts.modes {
                let (path, median, setup) = match mode {
                    Mode::OneShot => {
                        let mut lp = EdgeSimplex::new();
                        let fast = !matches!(lp.check(&problem, &load), FastAnswer::Unknown(_));
                        let t = median_us(opts.samples, opts.sample_us, || {
                            if fast {
                                black_box(lp.check(black_box(&problem), black_box(&load)));
                            } else {
                                black_box(lp.verdict(black_box(&problem), black_box(&load)));
                            }
                        });
                        (if fast { "edge-simplex" } else { "clarabel" }, t, build_us)
                    }
                    Mode::Repeated => {
                        let setup = median_us(5, 0.0, || {
                            black_box(RepeatedChecker::new(&problem));
                        });
                        let mut rc = RepeatedChecker::new(&problem);
                        let t = median_us(opts.samples, opts.sample_us, || {
                            black_box(rc.query(black_box(&load)));
                        });
                        (rc.path().label(), t, setup)
                    }
                    Mode::General => {
                        let t = median_us(opts.samples.min(11), opts.sample_us, || {
                            black_box(potential_stability(&problem, &load));
                        });
                        ("clarabel", t, build_us)
                    }
                };
                rows.push(BenchRow {
                    contacts: n,
                    friction: model.to_string(),
                    mode: mode.name().to_string(),
                    path: path.to_string(),
                    median_us: median,
                    setup_us: setup,
                });
            }
        }
    }
    rows
}

/// A duration given in µs, for people: 4 significant digits in µs, ms or
/// s (JSON keeps the raw µs).
pub fn duration(us: f64) -> String {
    let (v, unit) = if us < 1e3 {
        (us, "µs")
    } else if us < 1e6 {
        (us / 1e3, "ms")
    } else {
        (us / 1e6, "s")
    };
    let decimals = match v {
        v if v < 10.0 => 3,
        v if v < 100.0 => 2,
        v if v < 1000.0 => 1,
        _ => 0,
    };
    format!("{v:.decimals$} {unit}")
}

/// The rows as an aligned text table.
pub fn table(rows: &[BenchRow]) -> String {
    let mut s = format!(
        "{:>8}  {:<10}  {:<9}  {:<13}  {:>10}  {:>10}\n",
        "contacts", "friction", "mode", "path", "median", "setup"
    );
    for r in rows {
        s.push_str(&format!(
            "{:>8}  {:<10}  {:<9}  {:<13}  {:>10}  {:>10}\n",
            r.contacts,
            r.friction,
            r.mode,
            r.path,
            duration(r.median_us),
            duration(r.setup_us)
        ));
    }
    s
}

/// The other benchmarks: percentage, guaranteed and motion analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Suite {
    /// The potential check on the standard instance (the default).
    Potential,
    /// Exact PS of thesis Case 1, guaranteed stability at n_c = 64, Monte
    /// Carlo with 10⁶ samples at n_c = 8.
    Percentage,
    /// Thesis Case 3 at h = 1 ms (10 001 instants): potential, percentage
    /// and guaranteed stability at each, boundaries refined.
    Motion,
    /// The full static analysis (potential, margin, μ_min, PS, guaranteed)
    /// and each component at n_c = 4, 5 and 8.
    Static,
    /// Batch throughput on every core: `check_many` (re-checked verdicts),
    /// `query_many` (face-matrix answers), `BatchQuery::stable_into` and
    /// `stable_many` (plain wrenches, f32 screen) and, at n_c = 4, the bare
    /// f64 mat-vec loop that bounds `query_many`.
    Batch,
    /// steadfast's side of the native hpp-centroidal-dynamics comparison
    /// (`bench/peers/hpp-cd/run.sh`): one-shot from raw arrays and
    /// repeated queries under a gravity load, over `--contacts`.
    Peers,
    /// The 1024- and 10 000-contact grids of `scenarios/large/`: each item
    /// of `check` timed, with its peak resident memory, in its own process.
    Large,
}

/// One timed task of the percentage, motion and batch suites.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TaskRow {
    /// `percentage`, `motion`, `static` or `batch`.
    pub suite: &'static str,
    /// What was timed.
    pub task: String,
    /// Median wall time of one run, µs.
    pub median_us: f64,
    /// For `batch`: checks per second.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub per_second: Option<f64>,
}

const CASE1: &str = include_str!("../../../scenarios/thesis/case1-torque.toml");
const CASE3: &str = include_str!("../../../scenarios/thesis/case3-2c1l.toml");

/// Runs a suite other than [`Suite::Potential`].
pub fn run_suite(suite: Suite, samples: usize) -> Result<Vec<TaskRow>, String> {
    use steadfast::motion::{AnalysisOptions, Complete, MotionScenario};
    use steadfast::stability::{
        guaranteed_stability, percentage_stability, Method, PercentageOptions,
    };
    use steadfast::GroundReaction;
    let mut rows = Vec::new();
    let mut push = |suite, task: &str, median_us, per_second| {
        rows.push(TaskRow {
            suite,
            task: task.to_string(),
            median_us,
            per_second,
        })
    };
    let err = |e: steadfast::Error| e.to_string();
    match suite {
        Suite::Potential | Suite::Peers | Suite::Large => {}
        Suite::Percentage => {
            let sc: steadfast::scenario::Scenario =
                toml::from_str(CASE1).map_err(|e| e.to_string())?;
            let p = sc.problem().map_err(err)?;
            let r = sc.reaction(&p).map_err(err)?;
            let exact = PercentageOptions::with_method(Method::Exact);
            let t = median_us(samples, 2000.0, || {
                black_box(percentage_stability(&p, &r, &exact).ok());
            });
            push("percentage", "exact PS, thesis Case 1, pyramid:4", t, None);
            // A light twist: guaranteed, so every vertex of V_N is examined.
            let p64 = standard(64, FrictionModel::Pyramid { faces: 4 }).map_err(err)?;
            let light = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 1e-6]).map_err(err)?;
            let t = median_us(samples, 2000.0, || {
                black_box(guaranteed_stability(&p64, &light).ok());
            });
            push(
                "percentage",
                "guaranteed stability, standard instance n_c = 64, pyramid:4 (all vertices)",
                t,
                None,
            );
            let p8 = standard(8, FrictionModel::Pyramid { faces: 4 }).map_err(err)?;
            let twist = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 0.05]).map_err(err)?;
            let t = median_us(samples, 2000.0, || {
                black_box(percentage_stability(&p8, &twist, &exact).ok());
            });
            push(
                "percentage",
                "exact PS (vertex enumeration, n_z = 5), standard instance n_c = 8, pyramid:4",
                t,
                None,
            );
            let mc = PercentageOptions::with_method(Method::MonteCarlo {
                samples: 1_000_000,
                seed: 1,
            });
            let t = median_us(samples.min(5), 0.0, || {
                black_box(percentage_stability(&p8, &twist, &mc).ok());
            });
            push(
                "percentage",
                "Monte Carlo, 10^6 samples, standard instance n_c = 8, pyramid:4",
                t,
                None,
            );
        }
        Suite::Motion => {
            let sc: MotionScenario = toml::from_str(CASE3).map_err(|e| e.to_string())?;
            let mut sc = sc;
            sc.discretisation.h = Some(0.001);
            sc.discretisation.n_d = None;
            let model = sc.build().map_err(err)?;
            let complete = Complete::default();
            let options = AnalysisOptions::default();
            let t = median_us(samples.min(11), 0.0, || {
                black_box(model.analyze(&complete, &options).ok());
            });
            push(
                "motion",
                "thesis Case 3, h = 1 ms (10 001 instants), potential + exact PS + guaranteed",
                t,
                None,
            );
        }
        Suite::Static => {
            for (task, t) in static_suite::run(samples)? {
                push("static", &task, t, None);
            }
        }
        Suite::Batch => {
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
                    "batch",
                    &format!(
                        "stable_many (BatchQuery set-up included), 10^5 loads, standard instance n_c = {n}, {threads} threads"
                    ),
                    t,
                    per_second(t),
                );
                if n == 4 {
                    let (t, rows) = matvec_limit_f32(&p, &wrenches, threads, samples);
                    push(
                        "batch",
                        &format!(
                            "f32 mat-vec limit of stable_into: max_f q_f·w > 0 over the same {rows} faces in f32, loads about O given in f32 by component, AVX2+FMA, 10^5 loads, n_c = {n}, {threads} threads"
                        ),
                        t,
                        per_second(t),
                    );
                    let (t, rows) = matvec_limit(&p, &loads, threads, samples);
                    push(
                        "batch",
                        &format!(
                            "mat-vec limit: q_f·w > 0 for some f, same face matrix ({rows} faces), loads about C given, 10^5 loads, n_c = {n}, {threads} threads"
                        ),
                        t,
                        per_second(t),
                    );
                }
            }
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

/// Task rows as an aligned text table.
pub fn task_table(rows: &[TaskRow]) -> String {
    let mut s = format!(
        "{:<11}  {:>10}  {:>14}  task\n",
        "suite", "median", "per_second"
    );
    for r in rows {
        s.push_str(&format!(
            "{:<11}  {:>10}  {:>14}  {}\n",
            r.suite,
            duration(r.median_us),
            r.per_second.map_or(String::new(), |x| format!("{x:.0}")),
            r.task
        ));
    }
    s
}

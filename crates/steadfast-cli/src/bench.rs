//! `steadfast bench`: in-process timings of the potential-stability check on
//! the standard instance (`steadfast::bench_instance`).

use std::hint::black_box;
use std::time::Instant;

use serde::Serialize;
use steadfast::bench_instance::{standard, standard_load};
use steadfast::contact::FrictionModel;
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::potential_stability;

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

/// Median time per call of `f`, µs, over `samples` samples.
fn median_us(samples: usize, sample_us: f64, mut f: impl FnMut()) -> f64 {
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
                        (rc.path(), t, setup)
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

/// The rows as an aligned text table.
pub fn table(rows: &[BenchRow]) -> String {
    let mut s = format!(
        "{:>8}  {:<10}  {:<9}  {:<13}  {:>12}  {:>12}\n",
        "contacts", "friction", "mode", "path", "median_us", "setup_us"
    );
    for r in rows {
        s.push_str(&format!(
            "{:>8}  {:<10}  {:<9}  {:<13}  {:>12.3}  {:>12.3}\n",
            r.contacts, r.friction, r.mode, r.path, r.median_us, r.setup_us
        ));
    }
    s
}

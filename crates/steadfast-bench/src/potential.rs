//! The potential suite: the potential-stability check on the standard
//! instance (`steadfast::bench_instance`), one-shot, repeated or by the
//! general solver.

use std::hint::black_box;

use serde::Serialize;
use steadfast::bench_instance::{standard, standard_load};
use steadfast::fast::{EdgeSimplex, FastAnswer, RepeatedChecker};
use steadfast::potential_stability;

use crate::options::{BenchOptions, Mode};
use crate::timing::{duration, median_us};

/// One timed configuration.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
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

//! The percentage and motion suites (and the dispatch to the batch
//! suite): fixed tasks timed, one row each.

use std::hint::black_box;

use steadfast::bench_instance::standard;
use steadfast::contact::FrictionModel;
use steadfast::motion::{AnalysisOptions, Complete};
use steadfast::stability::{guaranteed_stability, percentage_stability, Method, PercentageOptions};
use steadfast::text::{parse, Format};
use steadfast::GroundReaction;

use crate::options::Suite;
use crate::row::{err, push, TaskRow};
use crate::timing::{duration, median_us};

const CASE1: &str = include_str!("../../../scenarios/thesis/case1-torque.toml");
const CASE3: &str = include_str!("../../../scenarios/thesis/case3-2c1l.toml");

/// Runs a suite other than [`Suite::Potential`] (no rows for the suites
/// with rows of their own, [`Suite::Peers`] and [`Suite::Large`]).
pub fn run_suite(suite: Suite, samples: usize) -> Result<Vec<TaskRow>, String> {
    match suite {
        Suite::Potential | Suite::Peers | Suite::Large => Ok(Vec::new()),
        Suite::Percentage => percentage(samples),
        Suite::Motion => motion(samples),
        Suite::Static => Ok(crate::static_suite::run(samples)?
            .into_iter()
            .map(|(task, median_us)| TaskRow {
                suite: "static",
                task,
                median_us,
                per_second: None,
            })
            .collect()),
        Suite::Batch => crate::batch::run(samples),
    }
}

/// Exact PS of thesis Case 1, guaranteed stability at n_c = 64, exact PS
/// and Monte Carlo at n_c = 8.
fn percentage(samples: usize) -> Result<Vec<TaskRow>, String> {
    let mut rows = Vec::new();
    let sc =
        parse::<steadfast::scenario::Scenario>(CASE1, Format::Toml).map_err(|e| e.to_string())?;
    let p = sc.problem().map_err(err)?;
    let r = sc.reaction(&p).map_err(err)?;
    let exact = PercentageOptions::with_method(Method::Exact);
    let t = median_us(samples, 2000.0, || {
        black_box(percentage_stability(&p, &r, &exact).ok());
    });
    push(
        &mut rows,
        "percentage",
        "exact PS, thesis Case 1, pyramid:4",
        t,
        None,
    );
    // A light twist: guaranteed, so every vertex of V_N is examined.
    let p64 = standard(64, FrictionModel::Pyramid { faces: 4 }).map_err(err)?;
    let light = GroundReaction::new([0.0, 0.0, 5.0], [0.0, 0.0, 1e-6]).map_err(err)?;
    let t = median_us(samples, 2000.0, || {
        black_box(guaranteed_stability(&p64, &light).ok());
    });
    push(
        &mut rows,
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
        &mut rows,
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
        &mut rows,
        "percentage",
        "Monte Carlo, 10^6 samples, standard instance n_c = 8, pyramid:4",
        t,
        None,
    );
    Ok(rows)
}

/// Thesis Case 3 at h = 1 ms, every analysis at every instant.
fn motion(samples: usize) -> Result<Vec<TaskRow>, String> {
    let mut rows = Vec::new();
    let mut sc = parse::<steadfast::motion::MotionScenario>(CASE3, Format::Toml)
        .map_err(|e| e.to_string())?;
    sc.discretisation.h = Some(0.001);
    sc.discretisation.n_d = None;
    let model = sc.build().map_err(err)?;
    let complete = Complete::default();
    let options = AnalysisOptions::default();
    let t = median_us(samples.min(11), 0.0, || {
        black_box(model.analyze(&complete, &options).ok());
    });
    push(
        &mut rows,
        "motion",
        "thesis Case 3, h = 1 ms (10 001 instants), potential + exact PS + guaranteed",
        t,
        None,
    );
    Ok(rows)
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

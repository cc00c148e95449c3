//! `steadfast plot …`: gathers the numbers from the library and hands them,
//! as plain data, to the pure SVG functions in [`svg`].

pub mod svg;

use std::time::Instant;

use steadfast::contact::ContactProblem;
use steadfast::scenario::Scenario;
use steadfast::stability::{mu_min as compute_mu_min, potential_stability, MuMin};
use steadfast::{ContactSet, FrictionModel, GroundReaction};

use crate::input::read;
use crate::Failure;

use self::svg::{EfficiencyRow, MuMinPlot, PlotError, TimingPlot, TimingSeries};

impl From<PlotError> for Failure {
    // The data come from the engines, not from the user.
    fn from(e: PlotError) -> Self {
        Failure::Internal(e.to_string())
    }
}

/// The faces of Figs. 4.6 and 4.11: N = 4, 6, …, 20.
pub const DEFAULT_FACES: &str = "4,6,8,10,12,14,16,18,20";

/// The SVG on standard output, or written to `out` with a one-line note.
fn emit(svg: String, out: Option<&str>) -> Result<String, Failure> {
    match out {
        None => Ok(svg),
        Some(path) => {
            std::fs::write(path, svg)
                .map_err(|e| Failure::Input(format!("{path}: cannot write: {e}")))?;
            Ok(format!("wrote {path}\n"))
        }
    }
}

/// `steadfast plot efficiency`.
pub fn efficiency(faces: &[usize], out: Option<&str>) -> Result<String, Failure> {
    let mut rows = Vec::new();
    for &n in faces {
        rows.push(EfficiencyRow {
            faces: n,
            inscribed: FrictionModel::pyramid(n)
                .map_err(|e| Failure::Input(format!("--faces: {e}")))?
                .efficiency(),
            outer: FrictionModel::outer(n)
                .map_err(|e| Failure::Input(format!("--faces: {e}")))?
                .efficiency(),
        });
    }
    emit(svg::efficiency_svg(&rows)?, out)
}

/// μ_min of `problem`'s contacts under each inscribed and outer pyramid of
/// `faces` and under the cone (last).
pub fn mu_min_rows(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    faces: &[usize],
) -> Result<Vec<(FrictionModel, MuMin)>, Failure> {
    let mut models = Vec::new();
    for &n in faces {
        let bad = |e: steadfast::Error| Failure::Input(format!("--faces: {e}"));
        models.push(FrictionModel::pyramid(n).map_err(bad)?);
        models.push(FrictionModel::outer(n).map_err(bad)?);
    }
    models.push(FrictionModel::Cone);
    Ok(models
        .into_iter()
        .map(|m| (m, compute_mu_min(&problem.with_model(m), reaction)))
        .collect())
}

/// The plot data of [`mu_min_rows`].
pub fn mu_min_plot(rows: &[(FrictionModel, MuMin)], subtitle: String) -> MuMinPlot {
    let mut p = MuMinPlot {
        subtitle,
        inscribed: Vec::new(),
        outer: Vec::new(),
        cone: None,
        notes: Vec::new(),
    };
    for (m, mu) in rows {
        match (m, mu) {
            (FrictionModel::Pyramid { faces }, MuMin::Value(v)) => p.inscribed.push((*faces, *v)),
            (FrictionModel::Outer { faces }, MuMin::Value(v)) => p.outer.push((*faces, *v)),
            (FrictionModel::Cone, MuMin::Value(v)) => p.cone = Some(*v),
            (m, MuMin::Never) => p.notes.push(format!("{m}: no μ suffices")),
            (m, MuMin::Unknown(_)) => p.notes.push(format!("{m}: unknown")),
        }
    }
    p
}

/// A scenario's name for a subtitle, else its file name.
pub fn scenario_title(sc: &Scenario, file: &str) -> String {
    sc.name.clone().unwrap_or_else(|| file.to_string())
}

/// `steadfast plot mu-min FILE`.
pub fn mu_min(file: &str, faces: &[usize], out: Option<&str>) -> Result<String, Failure> {
    let sc: Scenario = read(file)?;
    let problem = sc.problem()?;
    let reaction = sc.reaction(&problem)?;
    let rows = mu_min_rows(&problem, &reaction, faces)?;
    let plot = mu_min_plot(&rows, scenario_title(&sc, file));
    emit(svg::mu_min_svg(&plot)?, out)
}

/// Side of the standard timing instance's square, m.
const TIMING_SIDE: f64 = 0.06;

/// The standard instance with `n` ≥ 4 contacts: the corners of the centred
/// d-square, then the centres of the cells of the smallest k×k grid with
/// k² ≥ n − 4, row by row, so that every requested n_c is met exactly.
pub fn timing_instance(n: usize, model: FrictionModel) -> Result<ContactProblem, Failure> {
    let h = TIMING_SIDE / 2.0;
    let mut pts = vec![[-h, -h, 0.0], [-h, h, 0.0], [h, h, 0.0], [h, -h, 0.0]];
    let m = n - 4;
    let k = (1..).find(|k| k * k >= m).unwrap_or(0);
    for c in 0..m {
        let (i, j) = (c / k, c % k);
        let at = |i: usize| -h + (i as f64 + 0.5) * TIMING_SIDE / k as f64;
        pts.push([at(j), at(i), 0.0]);
    }
    Ok(ContactProblem::new(ContactSet::on_ground(&pts, 0.3)?, model).with_origin([0.0; 3])?)
}

/// Median wall time of `potential_stability`, repeated until about `budget`
/// seconds are spent (at least 3, at most 25 runs, after one warm-up).
fn median_time(problem: &ContactProblem, load: &GroundReaction, budget: f64) -> f64 {
    let _ = potential_stability(problem, load);
    let start = Instant::now();
    let mut times = Vec::new();
    while times.len() < 3 || (times.len() < 25 && start.elapsed().as_secs_f64() < budget) {
        let t = Instant::now();
        std::hint::black_box(potential_stability(problem, load));
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// `steadfast plot timing`: a fresh measurement, a few seconds at most.
pub fn timing(
    contacts: &[usize],
    models: &[FrictionModel],
    out: Option<&str>,
) -> Result<String, Failure> {
    if let Some(&n) = contacts.iter().find(|&&n| !(4..=1024).contains(&n)) {
        return Err(Failure::Input(format!(
            "--contacts: {n} is outside 4..=1024 (the instance has 4 corners)"
        )));
    }
    if contacts.is_empty() || models.is_empty() {
        return Err(Failure::Input(
            "--contacts and --friction need at least one value each".into(),
        ));
    }
    let load = GroundReaction::new([0.2, 0.1, 5.0], [0.01, 0.01, 0.05])?;
    // Share about three seconds among the measurements.
    let budget = 3.0 / (contacts.len() * models.len()) as f64;
    let mut series = Vec::new();
    for &m in models {
        let mut points = Vec::new();
        for &n in contacts {
            let problem = timing_instance(n, m)?;
            points.push((n, median_time(&problem, &load, budget)));
        }
        series.push(TimingSeries {
            label: m.to_string(),
            points,
        });
    }
    let build = if cfg!(debug_assertions) {
        "build with debug assertions"
    } else {
        "release build"
    };
    let plot = TimingPlot {
        subtitle: format!(
            "d = 0.06 m square + grid cells, F_R = (0.2, 0.1, 5) N, M_O = (0.01, 0.01, 0.05) N·m, μ = 0.3; {build}"
        ),
        series,
    };
    emit(svg::timing_svg(&plot)?, out)
}

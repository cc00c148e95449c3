//! `steadfast plot …`: gathers the numbers from the library and hands them,
//! as plain data, to the pure SVG functions in [`svg`].

pub mod svg;

use steadfast::analysis::percentage_applies;
use steadfast::contact::ContactProblem;
use steadfast::motion::{AssessorKind, InstantClass};
use steadfast::scenario::Scenario;
use steadfast::stability::{
    mu_min as compute_mu_min, percentage_segment, percentage_stability, potential_stability,
    Method, MuMin, PercentageOptions,
};
use steadfast::{FrictionModel, GroundReaction};

use crate::analyze::{self, Motion, MotionRequest};
use crate::check::mu_min_text;
use crate::input::Input;
use crate::percentage::{MethodArg, PercentageArgs};
use crate::Failure;

use self::svg::{
    EfficiencyRow, Interval, MotionPlot, MuMinPlot, PlotError, RegionPlot, RegionPoint,
    SegmentPlot, SegmentPoint, StabilityClass, TimingPlot, TimingSeries,
};

impl From<PlotError> for Failure {
    // The data come from the engines, not from the user.
    fn from(e: PlotError) -> Self {
        Failure::Internal(e.to_string())
    }
}

/// The faces of Figs. 4.6 and 4.11: N = 4, 6, …, 20.
pub const DEFAULT_FACES: &str = "4,6,8,10,12,14,16,18,20";

/// The SVG on standard output, or written to `out` with a one-line note on
/// standard error (standard output stays the result: here, nothing).
fn emit(svg: String, out: Option<&str>) -> Result<String, Failure> {
    match out {
        None => Ok(svg),
        Some(path) => {
            crate::output::write_atomic(std::path::Path::new(path), svg.as_bytes())?;
            eprintln!("wrote {path}");
            Ok(String::new())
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
            (m, other) => p.notes.push(format!("{m}: {}", mu_min_text(other))),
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
    let input = Input::read(file)?;
    let file = input.name.as_str();
    let (sc, problem, reaction) = crate::check::load(&input, None, "plot mu-min")?;
    let rows = mu_min_rows(&problem, &reaction, faces)?;
    let plot = mu_min_plot(&rows, scenario_title(&sc, file));
    emit(svg::mu_min_svg(&plot)?, out)
}

/// Median wall time of `potential_stability`, repeated until about `budget`
/// seconds are spent (at least 3, at most 25 runs, after one warm-up).
/// Median seconds per general potential check, by `bench`'s harness.
fn median_time(problem: &ContactProblem, load: &GroundReaction) -> f64 {
    1e-6 * steadfast_bench::median_us(5, 0.0, || {
        std::hint::black_box(potential_stability(problem, load));
    })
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
    let load = steadfast::bench_instance::standard_load();
    let mut series = Vec::new();
    for &m in models {
        let mut points = Vec::new();
        for &n in contacts {
            let problem = steadfast::bench_instance::standard(n, m)?;
            points.push((n, median_time(&problem, &load)));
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

/// Fig. 6.3 of a static scenario, as data: the polygons (n_z = 2) or the
/// segment (n_z = 1).
pub enum Region {
    /// n_z = 2.
    Polygon(RegionPlot),
    /// n_z = 1.
    Segment(SegmentPlot),
}

impl Region {
    /// The SVG.
    pub fn svg(&self) -> Result<String, PlotError> {
        match self {
            Region::Polygon(p) => svg::region_svg(p),
            Region::Segment(p) => svg::segment_svg(p),
        }
    }
}

/// The axis label of the independent contact `i` (0-based).
fn axis(i: usize) -> String {
    format!("F_z{} (N)", i + 1)
}

/// The grid of the thesis with spacing `hs` in the chart of `independent`.
fn grid_nodes(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
    hs: f64,
    independent: &[usize],
) -> Result<Vec<(Vec<f64>, bool)>, Failure> {
    let grid = percentage_stability(
        problem,
        reaction,
        &PercentageOptions {
            method: Method::Grid { hs },
            // Chart indices (0-based, as in `Plot`) to contact numbers.
            independent: Some(independent.iter().map(|i| i + 1).collect()),
            ..options.clone()
        },
    )
    .map_err(|e| Failure::Input(format!("--hs: {e}")))?;
    Ok(grid
        .grid()
        .map(|g| {
            g.nodes
                .iter()
                .map(|n| (n.coordinates.clone(), n.stable))
                .collect()
        })
        .unwrap_or_default())
}

/// Fig. 6.3 of `problem` under `reaction`, or `Ok(None)` when percentage
/// stability has no picture (contacts not on one plane, n_z ∉ {1, 2}). The
/// polygons come from the exact method; PS in the legend from `args`'
/// method; the grid markers, when `--hs` or the scenario's `h_s` gives a
/// spacing, from the thesis' grid.
pub fn region(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    args: &PercentageArgs,
    scenario_hs: Option<f64>,
    subtitle: &str,
) -> Result<Option<Region>, Failure> {
    // Fig. 6.3 draws n_z = n_c − 3 ∈ {1, 2}, where PS applies at all.
    let nc = problem.contacts().len();
    if percentage_applies(problem.contacts()).is_err() || nc > 5 {
        return Ok(None);
    }
    let options = args.options(scenario_hs)?;
    args.check_independent(nc)?;
    let exact = PercentageOptions {
        method: Method::Exact,
        ..options.clone()
    };
    let shown = percentage_stability(problem, reaction, &options)?;
    let hs = args.hs.or(scenario_hs);
    let mut subtitle = format!("{subtitle}; {}", problem.model());
    if let Some(hs) = hs {
        subtitle.push_str(&format!("; grid h_s = {hs} N"));
    }
    if args.method != MethodArg::Auto {
        subtitle.push_str(&format!("; PS by {}", shown.method()));
    }
    if nc == 5 {
        let p = percentage_stability(problem, reaction, &exact)?;
        let Some(plot) = p.plot().cloned() else {
            // V_N empty or degenerate: nothing to draw as a polygon.
            return Ok(None);
        };
        if plot.valid_normal_forces.len() < 3 {
            return Ok(None);
        }
        let ind = plot.independent.clone();
        let points = match hs {
            Some(hs) => grid_nodes(problem, reaction, &options, hs, &ind)?
                .into_iter()
                .map(|(c, stable)| RegionPoint {
                    at: [c[0], c[1]],
                    stable,
                })
                .collect(),
            None => Vec::new(),
        };
        return Ok(Some(Region::Polygon(RegionPlot {
            subtitle,
            axes: [axis(ind[0]), axis(ind[1])],
            valid: plot.valid_normal_forces,
            stable: plot.stable_set,
            points,
            percentage: shown.value,
        })));
    }
    let Some(seg) = percentage_segment(problem, reaction, &exact)? else {
        return Ok(None);
    };
    let points = match hs {
        Some(hs) => grid_nodes(problem, reaction, &options, hs, &[seg.independent])?
            .into_iter()
            .map(|(c, stable)| SegmentPoint { at: c[0], stable })
            .collect(),
        None => Vec::new(),
    };
    Ok(Some(Region::Segment(SegmentPlot {
        subtitle,
        axis: axis(seg.independent),
        valid: seg.valid_normal_forces,
        stable: seg.stable_set,
        points,
        percentage: shown.value,
    })))
}

/// `steadfast plot region FILE`.
pub fn region_command(
    file: &str,
    friction: Option<FrictionModel>,
    args: &PercentageArgs,
    out: Option<&str>,
) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let file = input.name.as_str();
    let (sc, problem, reaction) = crate::check::load(&input, friction, "plot region")?;
    let nc = problem.contacts().len();
    match region(&problem, &reaction, args, sc.h_s, &scenario_title(&sc, file))? {
        Some(r) => emit(r.svg()?, out),
        None if !problem.contacts().is_planar_ground() => Err(Failure::Input(format!(
            "{file}: contacts: plot region needs every contact on one plane (thesis §4.3)"
        ))),
        None if !(4..=5).contains(&nc) => Err(Failure::Input(format!(
            "{file}: contacts: plot region needs n_z = n_c − 3 ∈ {{1, 2}}, got n_c = {nc}"
        ))),
        None => Err(Failure::Input(format!(
            "{file}: reaction: V_N has no area (the body tips or the distribution is unique): nothing to plot"
        ))),
    }
}

/// The plot data of an analyzed motion.
pub fn motion_plot(m: &Motion, subtitle: String) -> MotionPlot {
    let steps = m.analysis.steps();
    let intervals = m
        .analysis
        .intervals()
        .iter()
        .filter_map(|i| {
            let class = match i.class {
                InstantClass::Unstable => StabilityClass::Unstable,
                InstantClass::Partial => StabilityClass::Partial,
                InstantClass::Guaranteed => StabilityClass::Guaranteed,
                // Unknown instants stay unshaded.
                InstantClass::Unknown => return None,
            };
            Some(Interval {
                start: i.from,
                end: i.to,
                class,
            })
        })
        .collect();
    MotionPlot {
        subtitle,
        t: steps.iter().map(|s| s.t).collect(),
        percentage: steps.iter().map(|s| s.assessment.percentage).collect(),
        force: steps.iter().map(|s| s.reaction.force).collect(),
        moment: steps.iter().map(|s| s.reaction.moment).collect(),
        intervals,
    }
}

/// The subtitle of a motion's figure.
pub fn motion_subtitle(m: &Motion, file: &str) -> String {
    format!(
        "{}; {}, μ = {}, h = {} s{}",
        m.scenario.name.clone().unwrap_or_else(|| file.to_string()),
        m.model.problem().model(),
        m.scenario.mu,
        m.model.grid().step(),
        if m.assessor == AssessorKind::Potential {
            "; potential stability only (PS not computed)"
        } else {
            ""
        }
    )
}

/// `steadfast plot motion FILE`.
pub fn motion(file: &str, req: &MotionRequest, out: Option<&str>) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let m = analyze::analyze(&input, req, "plot motion")?;
    emit(
        svg::motion_svg(&motion_plot(&m, motion_subtitle(&m, &input.name)))?,
        out,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root(file: &str) -> String {
        format!("{}/../../{file}", env!("CARGO_MANIFEST_DIR"))
    }

    #[test]
    fn case3_motion_plot_shades_unstable_until_5_90784_s() {
        let args = PercentageArgs::default();
        let Ok(input) = Input::read(&root("scenarios/thesis/case3-2c1l.toml")) else {
            panic!("Case 3 cannot be read");
        };
        let Ok(m) = analyze::analyze(&input, &MotionRequest::defaults(&args), "plot motion") else {
            panic!("Case 3 does not analyze");
        };
        let p = motion_plot(&m, String::new());
        let unstable: Vec<_> = p
            .intervals
            .iter()
            .filter(|i| i.class == StabilityClass::Unstable)
            .collect();
        assert_eq!(unstable.len(), 1, "{:?}", p.intervals);
        assert!(unstable[0].start <= p.t[0] + 1e-12);
        assert!(
            (unstable[0].end - 5.90784).abs() < 1e-5,
            "{:?}",
            unstable[0]
        );
        assert_eq!(p.t.len(), m.analysis.steps().len());
        // The intervals tile the motion.
        for w in p.intervals.windows(2) {
            assert!((w[0].end - w[1].start).abs() < 1e-9, "{w:?}");
        }
    }
}

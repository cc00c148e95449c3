//! `analyze`: stability of a motion (thesis Fig. 6.1), instant by instant,
//! and the intervals of each class with refined boundaries.

use std::collections::BTreeSet;
use std::io::IsTerminal;

use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget};
use steadfast::motion::{
    AnalysisOptions, AssessorKind, Complete, InstantAssessor, MotionAnalysis, MotionModel,
    MotionReport, MotionScenario, PotentialOnly, RobotDynamics, DEFAULT_TOLERANCE,
};
use steadfast::scenario::Document;
use steadfast::urdf::UrdfMotionScenario;
use steadfast::FrictionModel;

use crate::input::Input;
use crate::output::{csv_field, num, printable, vec, write_table};
use crate::percentage::PercentageArgs;
use crate::Failure;

/// Instants above which a progress bar is worth drawing.
const PROGRESS_FROM: usize = 2000;
/// About how many evenly spaced instants the table shows.
const TABLE_ROWS: usize = 25;

/// How `analyze` prints its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AnalyzeFormat {
    /// A readable subset of the instants and the interval summary.
    Table,
    /// Every instant, the intervals and the verdict, as one JSON document.
    Json,
    /// Every instant, one CSV row each (the intervals are in table and JSON).
    Csv,
}

/// Arguments of `steadfast analyze`.
#[derive(Args)]
pub struct AnalyzeArgs {
    /// Motion scenario file (.toml, or .json; - reads standard input).
    file: String,
    /// Step size h, s, overriding the scenario's discretisation.
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
    #[arg(long, value_parser = crate::parse_model)]
    friction: Option<FrictionModel>,
    /// Bisection tolerance on each class boundary, s.
    #[arg(long, allow_negative_numbers = true, default_value_t = DEFAULT_TOLERANCE)]
    tolerance: f64,
    /// Potential stability only (skip percentage and guaranteed stability).
    #[arg(long)]
    potential_only: bool,
    #[command(flatten)]
    percentage: PercentageArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = AnalyzeFormat::Table)]
    format: AnalyzeFormat,
}

/// What the pages show of a scenario, I-Cubes or URDF.
pub struct ScenarioInfo {
    pub name: Option<String>,
    pub description: Option<String>,
    pub mu: f64,
}

/// A motion analyzed: what `analyze`, `plot motion` and `report` show.
pub struct Motion {
    pub scenario: ScenarioInfo,
    pub model: MotionModel,
    pub analysis: MotionAnalysis,
    pub options: AnalysisOptions,
    /// Which assessor classed the instants.
    pub assessor: AssessorKind,
}

impl Motion {
    /// The library's report of the analysis: what every output shows.
    pub fn report(&self) -> MotionReport<'_> {
        MotionReport::new(
            self.scenario.name.as_deref(),
            self.scenario.mu,
            &self.model,
            &self.analysis,
            &self.options,
            self.assessor,
        )
    }
}

/// How a motion is analyzed (the options `analyze` shares with `plot
/// motion` and `report`).
pub struct MotionRequest<'a> {
    pub step: Option<f64>,
    pub friction: Option<FrictionModel>,
    pub tolerance: f64,
    pub potential_only: bool,
    pub percentage: &'a PercentageArgs,
}

impl MotionRequest<'_> {
    /// The defaults of `analyze`.
    pub fn defaults(percentage: &PercentageArgs) -> MotionRequest<'_> {
        MotionRequest {
            step: None,
            friction: None,
            tolerance: DEFAULT_TOLERANCE,
            potential_only: false,
            percentage,
        }
    }
}

/// Analyses the motion of `input`, an I-Cubes or a URDF robot (whose URDF
/// file is read here); another kind is refused, naming `command` and the
/// one that reads it.
pub fn analyze(input: &Input, req: &MotionRequest, command: &str) -> Result<Motion, Failure> {
    match &input.doc {
        Document::Motion(sc) => analyze_scenario((**sc).clone(), req),
        Document::UrdfMotion(sc) => analyze_urdf_scenario((**sc).clone(), &input.urdf()?, req),
        _ => Err(input.refuse(command)),
    }
}

/// The column head of moving joint `k`: θ_(k+1) (rad) for the I-Cubes,
/// the joint's name for a URDF robot.
pub fn joint_header(model: &MotionModel, k: usize) -> String {
    match model.robot() {
        RobotDynamics::BodySystems(_) => format!("θ_{} (rad)", k + 2),
        _ => model.joint_names()[k].clone(),
    }
}

/// Analyses a motion scenario already read.
pub fn analyze_scenario(mut sc: MotionScenario, req: &MotionRequest) -> Result<Motion, Failure> {
    if let Some(h) = req.step {
        sc.discretisation.h = Some(h);
        sc.discretisation.n_d = None;
    }
    if let Some(f) = req.friction {
        sc.friction = f;
    }
    let model = sc.build()?;
    let info = ScenarioInfo {
        name: sc.name,
        description: sc.description,
        mu: sc.mu,
    };
    analyze_model(info, model, sc.h_s, req)
}

/// Analyses a URDF motion scenario already read, with the text of its URDF
/// file.
pub fn analyze_urdf_scenario(
    mut sc: UrdfMotionScenario,
    urdf: &str,
    req: &MotionRequest,
) -> Result<Motion, Failure> {
    if let Some(h) = req.step {
        sc.discretisation.h = Some(h);
        sc.discretisation.n_d = None;
    }
    if let Some(f) = req.friction {
        sc.friction = f;
    }
    let model = sc.build(urdf)?;
    let info = ScenarioInfo {
        name: sc.name,
        description: sc.description,
        mu: sc.mu,
    };
    analyze_model(info, model, sc.h_s, req)
}

/// Analyses a built motion model.
fn analyze_model(
    info: ScenarioInfo,
    model: MotionModel,
    h_s: Option<f64>,
    req: &MotionRequest,
) -> Result<Motion, Failure> {
    req.percentage
        .check_independent(model.problem().contacts().len())?;
    let options = AnalysisOptions {
        tolerance: req.tolerance,
    };
    let complete = Complete {
        options: req.percentage.options(h_s)?,
    };
    let (assessor, assessor_name): (&dyn InstantAssessor, AssessorKind) = if req.potential_only {
        (&PotentialOnly, AssessorKind::Potential)
    } else {
        (&complete, AssessorKind::Complete)
    };
    let analysis = analyze_with_bar(&model, assessor, &options)?;
    Ok(Motion {
        scenario: info,
        model,
        analysis,
        options,
        assessor: assessor_name,
    })
}

/// `analyze --format json`: every instant, the intervals and the verdict.
pub fn json_text(m: &Motion) -> Result<String, Failure> {
    let mut out = Vec::new();
    write_json(m, &mut out).map_err(|e| Failure::Internal(format!("cannot write JSON: {e}")))?;
    String::from_utf8(out).map_err(|e| Failure::Internal(format!("cannot write JSON: {e}")))
}

/// [`json_text`] written to `w` as it is serialised (pretty, with a
/// trailing newline): the document is never whole in memory.
pub fn write_json(m: &Motion, w: &mut dyn std::io::Write) -> std::io::Result<()> {
    serde_json::to_writer_pretty(&mut *w, &m.report())?;
    w.write_all(b"\n")
}

/// `steadfast analyze FILE`: the analysis (bad input fails here, before
/// anything is written); [`write()`] then renders it.
pub fn run(args: &AnalyzeArgs) -> Result<Motion, Failure> {
    analyze(
        &Input::read(&args.file)?,
        &MotionRequest {
            step: args.step,
            friction: args.friction,
            tolerance: args.tolerance,
            potential_only: args.potential_only,
            percentage: &args.percentage,
        },
        "analyze",
    )
}

/// Writes `m` to `w` in the format of `args`, instant by instant (table,
/// JSON or CSV): the output is never built whole in memory.
pub fn write(m: &Motion, args: &AnalyzeArgs, w: &mut dyn std::io::Write) -> std::io::Result<()> {
    match args.format {
        AnalyzeFormat::Json => write_json(m, w),
        AnalyzeFormat::Csv => write_csv(m, w),
        AnalyzeFormat::Table => write_text(m, w),
    }
}

/// Runs the analysis, with a progress bar on stderr for long runs when
/// stderr is a terminal.
fn analyze_with_bar(
    model: &MotionModel,
    assessor: &dyn InstantAssessor,
    options: &AnalysisOptions,
) -> Result<MotionAnalysis, Failure> {
    let n = model.grid().len();
    let bar = (n >= PROGRESS_FROM && std::io::stderr().is_terminal())
        .then(|| ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr()));
    let mut progress = |done: usize, _total: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let result = model.analyze_with_progress(assessor, options, &mut progress);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    Ok(result?)
}

fn opt<T: ToString>(x: Option<T>) -> String {
    x.map_or_else(String::new, |v| v.to_string())
}

fn write_csv(m: &Motion, out: &mut dyn std::io::Write) -> std::io::Result<()> {
    let model = &m.model;
    out.write_all(b"t")?;
    // I-Cubes: joint k + 1 is the k-th moving joint, θ_2 … as in the table
    // (θ_1 is the passive body system's fixed angle, thesis Fig. 6.1, input
    // I-1); a URDF robot's columns are its joint names.
    for (k, name) in model.joint_names().iter().enumerate() {
        match model.robot() {
            RobotDynamics::BodySystems(_) => write!(out, ",theta_{}", k + 2)?,
            #[allow(unreachable_patterns)]
            _ => write!(out, ",{}", csv_field(name))?,
        }
    }
    out.write_all(b",F_Rx,F_Ry,F_Rz,M_Ox,M_Oy,M_Oz,potential,percentage,guaranteed,class\n")?;
    for s in m.report().instant_reports() {
        write!(out, "{}", s.t)?;
        for q in s.theta {
            write!(out, ",{q}")?;
        }
        for x in s.F_R.iter().chain(&s.M_O) {
            write!(out, ",{x}")?;
        }
        writeln!(
            out,
            ",{},{},{},{}",
            s.potential,
            opt(s.percentage),
            opt(s.guaranteed),
            s.class
        )?;
    }
    Ok(())
}

/// The rows the table shows: about `TABLE_ROWS` (25) evenly spaced instants
/// plus the instants on either side of every interval boundary.
pub fn table_rows(a: &MotionAnalysis) -> BTreeSet<usize> {
    let n = a.steps().len();
    let mut rows: BTreeSet<usize> = if n <= TABLE_ROWS {
        (0..n).collect()
    } else {
        (0..TABLE_ROWS)
            .map(|j| j * (n - 1) / (TABLE_ROWS - 1))
            .collect()
    };
    for i in a.intervals() {
        rows.insert(i.first_step);
        rows.insert(i.last_step);
    }
    rows
}

fn write_text(m: &Motion, out: &mut dyn std::io::Write) -> std::io::Result<()> {
    let (sc, model, a, options, assessor) =
        (&m.scenario, &m.model, &m.analysis, &m.options, m.assessor);
    let report = m.report();
    if let Some(name) = &sc.name {
        writeln!(out, "{}", printable(name))?;
    }
    let grid = model.grid();
    writeln!(
        out,
        "friction {}, μ = {}, {} contacts, h = {} s ({} instants), boundaries refined to {} s",
        model.problem().model(),
        num(sc.mu),
        model.problem().contacts().len(),
        num(grid.step()),
        grid.len(),
        num(options.tolerance)
    )?;
    let rows: Vec<usize> = table_rows(a).into_iter().collect();
    let n = a.steps().len();
    if rows.len() < n {
        writeln!(
            out,
            "showing {} of {n} instants (every instant: --format csv or json)",
            rows.len(),
        )?;
    }
    out.write_all(b"\n")?;
    let head = || {
        let mut h = vec!["t (s)".to_string()];
        h.extend((0..model.joint_count()).map(|k| joint_header(model, k)));
        h.extend(
            ["F_R (N)", "M_O (N·m)", "potential", "PS (%)", "guaranteed"]
                .iter()
                .map(|s| s.to_string()),
        );
        h
    };
    let row = |k: usize| {
        let Some(s) = report.instant(k) else {
            return Vec::new();
        };
        let mut r = vec![num(s.t)];
        r.extend(s.theta.iter().map(|&q| num(q)));
        r.push(vec(&s.F_R));
        r.push(vec(&s.M_O));
        r.push(s.potential.to_string());
        r.push(s.percentage.map_or_else(|| "-".into(), num));
        r.push(s.guaranteed.map_or_else(|| "-".into(), |g| g.to_string()));
        r
    };
    write_table(out, || {
        std::iter::once(head()).chain(rows.iter().map(|&k| row(k)))
    })?;
    out.write_all(if assessor == AssessorKind::Potential {
        "\nintervals (potential stability only: PS and guaranteed not computed)\n".as_bytes()
    } else {
        "\nintervals (unstable: PS = 0; partial: 0 < PS < 100 %; guaranteed: PS = 100 %)\n"
            .as_bytes()
    })?;
    write_table(out, || {
        std::iter::once(vec!["from (s)".into(), "to (s)".into(), "class".into()]).chain(
            a.intervals()
                .iter()
                .map(|i| vec![num(i.from), num(i.to), i.class.label_under(assessor).into()]),
        )
    })?;
    if let Some(st) = report.stance() {
        writeln!(
            out,
            "\nstance: {} contacts on {}; each may move {} m",
            st.links.len(),
            steadfast::motion::stance::distinct(st.links.iter().copied()).join(", "),
            num(st.tolerance)
        )?;
        match (st.slips.first(), st.slips.last()) {
            (Some(f), Some(l)) => writeln!(
                out,
                "a stance contact moved at {} instants, {} s to {} s (first: {} by {} m, at height {} m)",
                st.slips.len(),
                num(f.t),
                num(l.t),
                f.link,
                num(f.displacement),
                num(f.height)
            )?,
            _ => writeln!(
                out,
                "every stance contact stayed put (the largest move: {} m)",
                st.largest.map_or_else(|| "-".into(), |l| num(l.displacement))
            )?,
        }
        if let Some(p) = st.penetrations.first() {
            writeln!(
                out,
                "a link went into the ground at {} instants (first: {} at {} s, z = {} m)",
                st.penetrations.len(),
                p.link,
                num(p.t),
                num(p.height)
            )?;
        } else if !st.clearance_links.is_empty() {
            writeln!(
                out,
                "the other links stayed above the ground: {}",
                st.clearance_links.join(", ")
            )?;
        }
    }
    writeln!(
        out,
        "\nexecutable: {}",
        if a.executable() {
            if report.stance().is_some() {
                "yes (never unstable or unknown, the stance kept)"
            } else {
                "yes (never unstable or unknown)"
            }
        } else {
            "no"
        }
    )
}

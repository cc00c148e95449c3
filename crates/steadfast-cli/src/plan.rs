//! `plan`: a reconfiguration plan for an I-Cubes group whose every move is
//! a motion certified executable (the `steadfast-plan` crate).

use std::fmt::Write;
use std::path::Path;

use clap::Args;
use steadfast_plan::lattice::UP;
use steadfast_plan::pose_moves::PoseMove;
use steadfast_plan::simultaneous::StepKind;
use steadfast_plan::{plan, Move, PlanMotion, PlanProblem, PlanResult};

use crate::input::Input;
use crate::output::{json, num, table, Format};
use crate::Failure;
use steadfast::scenario::Document;

/// Arguments of `steadfast plan`.
#[derive(Args)]
pub struct PlanArgs {
    /// Planning problem file (.toml, or .json).
    file: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write each rotation as a motion scenario PLAN-move-NN.toml in DIR
    /// (PLAN: the plan file's name, NN: the move's number). DIR must be new
    /// or empty, or hold only a previous export (listed in its
    /// .steadfast-export file), which is then replaced whole; any other
    /// content is refused (exit 2).
    #[arg(long, value_name = "DIR")]
    export: Option<String>,
    /// Write the 3-D viewer page animating the whole plan to OUT.html.
    #[arg(long, value_name = "OUT.html")]
    view: Option<String>,
}

/// Runs `steadfast plan`.
pub fn run(args: &PlanArgs) -> Result<String, Failure> {
    let input = Input::read(&args.file)?;
    let Document::Plan(doc) = &input.doc else {
        return Err(input.refuse("plan"));
    };
    let problem: PlanProblem = doc
        .parse()
        .map_err(|e| Failure::Input(e.in_file(&input.name)))?;
    let result = plan(&problem).map_err(|e| Failure::Input(format!("{}: {e}", args.file)))?;
    if let Some(dir) = &args.export {
        export(&problem, &result, &args.file, dir)?;
    }
    if let Some(out) = &args.view {
        view(&problem, &result, out)?;
    }
    match args.format {
        Format::Json => json(&result),
        Format::Table => Ok(render(&problem, &result)),
    }
}

/// The file in an export folder that lists the files of the export, one
/// name a line: what lets the next export recognise and replace them.
pub const EXPORT_LIST: &str = ".steadfast-export";

/// The name part of an exported move: the plan file's stem, with anything
/// but letters, digits, `-`, `_` and `.` replaced by `_`.
fn plan_stem(file: &str) -> String {
    let stem = Path::new(file)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if stem.is_empty() || stem == "-" {
        "plan".into()
    } else {
        stem
    }
}

/// The files of the previous export in `dir` (none when `dir` is missing
/// or empty). A folder with anything else is refused: a second export
/// must not leave the first one's moves beside its own, nor delete files
/// steadfast did not write.
fn previous_export(dir: &Path) -> Result<Vec<String>, Failure> {
    let shown = dir.display();
    let refuse = |why: String| Failure::Input(format!("--export {shown}: {why}"));
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Failure::Io(format!("--export {shown}: cannot read: {e}"))),
        Ok(m) if !m.is_dir() => return Err(refuse("exists and is not a folder".into())),
        Ok(_) => {}
    }
    let io = |e: std::io::Error| Failure::Io(format!("--export {shown}: cannot read: {e}"));
    let mut entries = Vec::new();
    for e in std::fs::read_dir(dir).map_err(io)? {
        let e = e.map_err(io)?;
        let is_file = e.file_type().map_err(io)?.is_file();
        entries.push((e.file_name().to_string_lossy().into_owned(), is_file));
    }
    if entries.is_empty() {
        return Ok(Vec::new());
    }
    let list_path = dir.join(EXPORT_LIST);
    if !entries.iter().any(|(n, f)| n == EXPORT_LIST && *f) {
        return Err(refuse(format!(
            "the folder is not empty and holds no previous export of steadfast \
             (no {EXPORT_LIST} list): choose a new or empty folder"
        )));
    }
    // A list of a few hundred names: anything larger did not come from us.
    let list = std::fs::metadata(&list_path).map_err(io).and_then(|m| {
        if m.len() > 1 << 20 {
            Err(refuse(format!("{EXPORT_LIST} is larger than 1 MiB")))
        } else {
            std::fs::read_to_string(&list_path).map_err(io)
        }
    })?;
    let listed: Vec<String> = list
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(String::from)
        .collect();
    for (name, is_file) in &entries {
        if name != EXPORT_LIST && !(*is_file && listed.contains(name)) {
            return Err(refuse(format!(
                "the folder holds {name}, which is not part of the previous export \
                 (listed in {EXPORT_LIST}): refusing to replace the folder; \
                 choose a new or empty folder"
            )));
        }
    }
    // Only the listed files that exist, and only plain names: the list
    // never reaches outside the folder.
    Ok(listed
        .into_iter()
        .filter(|n| entries.iter().any(|(e, _)| e == n))
        .collect())
}

fn write_list(dir: &Path, names: &[&str]) -> Result<(), Failure> {
    let mut text = String::from(
        "# steadfast plan --export: the files of this export, replaced whole by the next\n",
    );
    for n in names {
        text.push_str(n);
        text.push('\n');
    }
    crate::output::write_atomic(&dir.join(EXPORT_LIST), text.as_bytes())
}

/// A tree move (simultaneous, or the final tilt) as files `NAME.toml`,
/// the URDF motion scenario naming its URDF file, and `NAME.urdf`.
fn tree_files(
    name: &str,
    sc: &steadfast::urdf::UrdfMotionScenario,
    urdf: &str,
) -> Result<[(String, String); 2], toml::ser::Error> {
    let mut sc = sc.clone();
    sc.robot.urdf = format!("{name}.urdf");
    Ok([
        (format!("{name}.toml"), toml::to_string(&sc)?),
        (format!("{name}.urdf"), urdf.to_string()),
    ])
}

/// Writes each motion of `result` ([`steadfast_plan::motions()`]: its
/// schedule's when it has one, then the tilt that ends it) as
/// `PLAN-move-NN.toml` in `dir`, NN its move's number, a simultaneous move
/// or the tilt with its `PLAN-move-NN.urdf`, replacing a previous export
/// there whole.
fn export(
    problem: &PlanProblem,
    result: &PlanResult,
    plan_file: &str,
    dir: &str,
) -> Result<(), Failure> {
    let path = Path::new(dir);
    let old = previous_export(path)?;
    let stem = plan_stem(plan_file);
    let mut files = Vec::new();
    let cannot = |i: usize, e: toml::ser::Error| {
        Failure::Internal(format!("cannot write move {}: {e}", i + 1))
    };
    for step in steadfast_plan::motions(&problem.start, result) {
        let (i, name) = (step.index, format!("{stem}-move-{:02}", step.index + 1));
        match step.motion {
            PlanMotion::Chain { scenario, .. } => {
                let text = toml::to_string(scenario).map_err(|e| cannot(i, e))?;
                files.push((format!("{name}.toml"), text));
            }
            PlanMotion::Tree { scenario, urdf } => {
                files.extend(tree_files(&name, scenario, urdf).map_err(|e| cannot(i, e))?);
            }
        }
    }
    std::fs::create_dir_all(path)
        .map_err(|e| Failure::Io(format!("--export {dir}: cannot create: {e}")))?;
    let new: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    // The list names old and new files while both may be there, so an
    // interrupted export is still recognised (and replaced) by the next.
    let both: Vec<&str> = old
        .iter()
        .map(String::as_str)
        .chain(new.iter().copied().filter(|n| !old.iter().any(|o| o == n)))
        .collect();
    write_list(path, &both)?;
    let paths: Vec<_> = files.iter().map(|(n, _)| path.join(n)).collect();
    let contents: Vec<(&Path, &[u8])> = paths
        .iter()
        .zip(&files)
        .map(|(p, (_, t))| (p.as_path(), t.as_bytes()))
        .collect();
    crate::output::write_all_atomic(&contents)?;
    for o in old.iter().filter(|o| !new.contains(&o.as_str())) {
        std::fs::remove_file(path.join(o))
            .map_err(|e| Failure::Io(format!("--export {dir}: cannot remove {o}: {e}")))?;
    }
    write_list(path, &new)
}

/// The page of the plan: its motions in the order they run (a
/// simultaneous move or the tilt drawn from its tree).
fn view(problem: &PlanProblem, result: &PlanResult, out: &str) -> Result<(), Failure> {
    let steps = steadfast_plan::motions(&problem.start, result);
    let n = problem.start.cubes.len() + 2 * problem.start.links.len();
    let title = problem.name.clone().unwrap_or_else(|| "plan".into());
    let page = crate::plan_view::plan_page(&title, &steps, n, &problem.terrain)?;
    crate::output::write_atomic(std::path::Path::new(out), page.as_bytes())
}

/// A move's analysis in a table cell.
fn stability_cell(s: Option<&steadfast_plan::StabilitySummary>) -> String {
    s.map_or("-".to_string(), |s| {
        format!(
            "{} ({} instants, {} unstable, {} unknown)",
            if s.executable {
                "executable"
            } else {
                "NOT executable"
            },
            s.instants,
            s.unstable_instants,
            s.unknown_instants
        )
    })
}

/// The table of a plan off the lattice: every move with the joints it
/// turns and its analysis, then the totals and the search figures.
fn render_off_lattice(out: &mut String, p: &steadfast_plan::pose_search::PosePlan) {
    let mut rows = vec![vec![
        "#".to_string(),
        "move".into(),
        "joints".into(),
        "duration (s)".into(),
        "stability".into(),
    ]];
    for (i, m) in p.moves.iter().enumerate() {
        let (kind, what) = match m.step {
            PoseMove::Turn { link, .. } => ("turn", format!("link {}", link + 1)),
            PoseMove::Tilt { link, .. } => ("tilt", format!("link {}", link + 1)),
            PoseMove::Swing { link, .. } => ("swing + attach", format!("link {}", link + 1)),
            PoseMove::Attach { link, end } => (
                "attach",
                format!("link {} end {}", link + 1, ["a", "b"][end.min(1)]),
            ),
            PoseMove::Detach { link, end } => (
                "detach",
                format!("link {} end {}", link + 1, ["a", "b"][end.min(1)]),
            ),
        };
        let joints = if m.joints.is_empty() {
            what
        } else {
            m.joints
                .iter()
                .map(|j| format!("{} {}°", j.name, num(j.to)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let stab = stability_cell(m.stability.as_ref());
        rows.push(vec![
            (i + 1).to_string(),
            kind.into(),
            joints,
            num(m.duration),
            stab,
        ]);
    }
    out.push_str(&table(&rows));
    let s = &p.search;
    let _ = writeln!(out, "outcome: {}", p.outcome.label());
    let _ = writeln!(
        out,
        "off the lattice: {} motions, total duration: {} s, executable: {} (a certified plan, not proved shortest)",
        p.motions,
        num(p.total_duration),
        p.executable
    );
    let _ = writeln!(
        out,
        "search: {} expanded, {} generated, {} motion analyses ({} not executable), {} s",
        s.nodes_expanded,
        s.nodes_generated,
        s.stability_checks,
        s.rejected_unstable,
        num(s.total_seconds)
    );
}

fn render(problem: &PlanProblem, r: &PlanResult) -> String {
    let mut out = String::new();
    if let Some(name) = &problem.name {
        let _ = writeln!(out, "{name}");
    }
    if let Some(p) = &r.off_lattice {
        render_off_lattice(&mut out, p);
        return out;
    }
    let mut rows = vec![vec![
        "#".to_string(),
        "move".into(),
        "module".into(),
        "joint".into(),
        "angle".into(),
        "duration (s)".into(),
        "stability".into(),
    ]];
    for (i, m) in r.moves.iter().enumerate() {
        let joint = match m.step {
            Move::Rotate { joint, side, .. } => format!("{} (side {side})", joint.label()),
            Move::Attach { end, .. } | Move::Detach { end, .. } => {
                format!("end {}", if end == 0 { "a" } else { "b" })
            }
        };
        let stab = stability_cell(m.stability.as_ref());
        rows.push(vec![
            (i + 1).to_string(),
            m.step.label().into(),
            m.module.clone(),
            joint,
            format!("{}°", num(m.angle)),
            num(m.duration),
            stab,
        ]);
    }
    out.push_str(&table(&rows));
    let s = &r.search;
    if let Some(why) = &r.certificate {
        let _ = writeln!(out, "no plan exists: {why}");
    }
    match r.stopped_by {
        Some(limit) => {
            let _ = writeln!(
                out,
                "outcome: {} (optimality proof stopped by {})",
                r.outcome.label(),
                limit.label()
            );
        }
        None => {
            let _ = writeln!(out, "outcome: {}", r.outcome.label());
        }
    }
    let _ = writeln!(
        out,
        "total rotations: {}, total duration: {} s, executable: {}, optimal: {}, lower bound: {}",
        r.total_rotations,
        num(r.total_duration),
        r.executable,
        r.optimal,
        r.lower_bound.map_or("none (no plan exists)".into(), num)
    );
    if let Some(f) = &r.tilt {
        let _ = match &f.chosen {
            Some(m) => {
                let st = &m.stability;
                let t = m.translation;
                writeln!(
                    out,
                    "tilt: {} by {}° with {} by {}° (compensated, off the lattice): the far side moves by ({}, {}, {}) m in {} s, executable: {} ({} instants, {} unstable, {} unknown); the nearest of {} landing tilts tried",
                    m.joints[0],
                    num(m.tilt.angle.to_degrees()),
                    m.joints[1],
                    num(-m.tilt.angle.to_degrees()),
                    num(t[0]),
                    num(t[1]),
                    num(t[2]),
                    num(m.duration),
                    st.executable,
                    st.instants,
                    st.unstable_instants,
                    st.unknown_instants,
                    f.tried
                )
            }
            None => writeln!(
                out,
                "tilt: none of the {} landing tilts of the last configuration is collision-free and executable",
                f.tried
            ),
        };
    }
    if let Some(end) = r
        .moves
        .last()
        .map(|m| &m.after)
        .filter(|c| !c.tops.is_empty())
    {
        let up = end.tops.iter().filter(|&&t| t == UP).count();
        let _ = writeln!(
            out,
            "faces up: {up} of {} cubes end with their start top face up (same_faces_up)",
            end.tops.len()
        );
    }
    let _ = writeln!(
        out,
        "search: {} expanded, {} generated, {} stability checks ({} cached, {} rejected), {} s in checks of {} s ({}%)",
        s.nodes_expanded,
        s.nodes_generated,
        s.stability_checks,
        s.cache_hits,
        s.rejected_unstable,
        num(s.check_seconds),
        num(s.total_seconds),
        num(100.0 * s.check_share)
    );
    if let Some(t) = s.first_plan_seconds {
        let _ = writeln!(
            out,
            "guided pass: plan held after {} s ({} expanded); the rest of the time went to the A* bound",
            num(t),
            s.guided_nodes
        );
    }
    // The shallowest state between moves: the plan's margin in metres.
    let shallowest = r
        .moves
        .iter()
        .enumerate()
        .filter_map(|(k, m)| Some((k, m.com_depth?)))
        .flat_map(|(k, d)| [(k, "before", d.before), (k, "after", d.after)])
        .filter_map(|(k, when, d)| Some((k, when, d?)))
        .min_by(|a, b| a.2.total_cmp(&b.2));
    if let Some((k, when, d)) = shallowest {
        let _ = writeln!(
            out,
            "CoM depth: at every state the CoM lies at least {} m inside its equilibrium region (least {} move {})",
            num(d),
            when,
            k + 1
        );
    }
    // And in the guaranteed region (PS = 100 %), where it is measured.
    let shallowest = r
        .moves
        .iter()
        .enumerate()
        .filter_map(|(k, m)| Some((k, m.com_depth?)))
        .flat_map(|(k, d)| {
            [
                (k, "before", d.guaranteed_before),
                (k, "after", d.guaranteed_after),
            ]
        })
        .filter_map(|(k, when, d)| Some((k, when, d?)))
        .min_by(|a, b| a.2.total_cmp(&b.2));
    if let Some((k, when, d)) = shallowest {
        let _ = writeln!(
            out,
            "CoM depth in the guaranteed region (PS = 100 %): {} m at the shallowest state measured ({} move {}; negative: outside it)",
            num(d),
            when,
            k + 1
        );
    }
    if let Some(sch) = &r.schedule {
        if problem.simultaneous && problem.objective == steadfast_plan::Objective::Time {
            out.push_str(
                "the search expanded simultaneous moves: the rows above list their joints one \
                 at a time (each with its move's analysis); the schedule below is the plan\n",
            );
        }
        out.push_str(&schedule_table(sch));
    }
    if let Some(g) = &r.margins {
        let _ = writeln!(
            out,
            "margins: smallest μ at which every move stays executable {} (bracket {}), \
             shortest T per 90° {} s (bracket {} s); {} analyses",
            num(g.mu_min),
            num(g.mu_tolerance),
            num(g.duration_min),
            num(g.duration_tolerance),
            g.checks
        );
    }
    out
}

/// The schedule: each step with every joint it turns, and the times.
fn schedule_table(sch: &steadfast_plan::Schedule) -> String {
    let mut rows = vec![vec![
        "#".to_string(),
        "step".into(),
        "joints (from → to)".into(),
        "duration (s)".into(),
        "stability".into(),
    ]];
    for (i, m) in sch.moves.iter().enumerate() {
        let joints = match m.kind {
            StepKind::Attach | StepKind::Detach => format!(
                "link {} end {}",
                m.link.map_or(0, |l| l + 1),
                if m.end == Some(0) { "a" } else { "b" }
            ),
            _ => m
                .joints
                .iter()
                .map(|j| {
                    format!(
                        "{} {} (side {}) {}° → {}°",
                        j.module,
                        j.joint.label(),
                        j.side,
                        num(j.from),
                        num(j.to)
                    )
                })
                .collect::<Vec<_>>()
                .join(", "),
        };
        let stab = m.stability.as_ref().map_or("-".to_string(), |s| {
            let verdict = if s.executable {
                "executable"
            } else {
                "NOT executable"
            };
            format!("{verdict} ({} instants)", s.instants)
        });
        let kind = match m.kind {
            StepKind::Rotate => "rotate",
            StepKind::Simultaneous => "simultaneous",
            StepKind::Attach => "attach",
            StepKind::Detach => "detach",
        };
        rows.push(vec![
            (i + 1).to_string(),
            kind.into(),
            joints,
            num(m.duration),
            stab,
        ]);
    }
    let mut out = String::from("schedule with simultaneous moves:\n");
    out.push_str(&table(&rows));
    let _ = writeln!(
        out,
        "total time: {} s against {} s sequential ({}% less), {} simultaneous moves ({} merges analysed), executable: {}",
        num(sch.total_time),
        num(sch.sequential_time),
        num(100.0 * sch.saving),
        sch.simultaneous_moves,
        sch.merges_tried,
        sch.executable
    );
    out
}

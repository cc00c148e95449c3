//! `plan`: a reconfiguration plan for an I-Cubes group whose every move is
//! a motion certified executable (issue 16; library `steadfast::plan`).

use std::fmt::Write;

use clap::Args;
use steadfast::plan::{plan, Move, PlanProblem, PlanResult};

use crate::input::read;
use crate::output::{json, num, table, Format};
use crate::Failure;

/// Arguments of `steadfast plan`.
#[derive(Args)]
pub struct PlanArgs {
    /// Planning problem file (.toml, or .json).
    file: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write each rotation as a motion scenario `move-NN.toml` in DIR.
    #[arg(long, value_name = "DIR")]
    export: Option<String>,
    /// Write the 3-D viewer page animating the whole plan to OUT.html.
    #[arg(long, value_name = "OUT.html")]
    view: Option<String>,
}

/// Runs `steadfast plan`.
pub fn run(args: &PlanArgs) -> Result<String, Failure> {
    let problem: PlanProblem = read(&args.file)?;
    let result = plan(&problem).map_err(|e| Failure::Input(format!("{}: {e}", args.file)))?;
    if let Some(dir) = &args.export {
        export(&result, dir)?;
    }
    if let Some(out) = &args.view {
        view(&problem, &result, out)?;
    }
    match args.format {
        Format::Json => json(&result),
        Format::Table => Ok(render(&problem, &result)),
    }
}

fn export(result: &PlanResult, dir: &str) -> Result<(), Failure> {
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::Io(format!("--export {dir}: cannot create: {e}")))?;
    for (i, m) in result.moves.iter().enumerate() {
        let Some(sc) = &m.scenario else { continue };
        let text = toml::to_string(sc)
            .map_err(|e| Failure::Internal(format!("cannot write move {}: {e}", i + 1)))?;
        let path = std::path::Path::new(dir).join(format!("move-{:02}.toml", i + 1));
        crate::output::write_atomic(&path, text.as_bytes())?;
    }
    Ok(())
}

fn view(problem: &PlanProblem, result: &PlanResult, out: &str) -> Result<(), Failure> {
    let mut from = problem.start.clone();
    let mut moves = Vec::new();
    for m in &result.moves {
        if let (Some(sc), Some(r)) = (
            &m.scenario,
            steadfast::plan::moves::rotation(&from, &m.step),
        ) {
            moves.push(crate::plan_view::PlanMotion {
                scenario: sc.clone(),
                parts: steadfast::plan::scenario_parts(&from, &r),
            });
        }
        from = m.after.clone();
    }
    let n = problem.start.cubes.len() + 2 * problem.start.links.len();
    let title = problem.name.clone().unwrap_or_else(|| "plan".into());
    let page = crate::plan_view::plan_page(&title, &moves, n)?;
    crate::output::write_atomic(std::path::Path::new(out), page.as_bytes())
}

fn render(problem: &PlanProblem, r: &PlanResult) -> String {
    let mut out = String::new();
    if let Some(name) = &problem.name {
        let _ = writeln!(out, "{name}");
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
        let stab = m.stability.as_ref().map_or("-".to_string(), |s| {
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
        });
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
                "outcome: {:?} (optimality proof stopped by {limit:?})",
                r.outcome
            );
        }
        None => {
            let _ = writeln!(out, "outcome: {:?}", r.outcome);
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

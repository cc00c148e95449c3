//! `check`, `mu-min` and `efficiency`: static contact stability.

use std::fmt::Write;

use serde::Serialize;
use steadfast::analysis::{
    analyze_static_with_progress, PotentialReport, StaticOptions, StaticReport,
};
use steadfast::contact::ContactProblem;
use steadfast::scenario::{Document, Scenario};
use steadfast::stability::{
    mu_min as compute_mu_min, Guaranteed, GuaranteedMethod, MuMin, MuMinStatus, Percentage, Verdict,
};
use steadfast::{FrictionModel, GroundReaction};

use crate::input::Input;
use crate::output::{json, num, printable, table, vec, Format};
use crate::percentage::PercentageArgs;
use crate::Failure;

/// The static scenario of `input`, its contact problem and its load;
/// another kind is refused, naming `command` and the one that reads it.
pub fn load(
    input: &Input,
    friction: Option<FrictionModel>,
    command: &str,
) -> Result<(Scenario, ContactProblem, GroundReaction), Failure> {
    let Document::Static(sc) = &input.doc else {
        return Err(input.refuse(command));
    };
    let sc = (**sc).clone();
    let problem = sc.problem_with(friction.unwrap_or(sc.friction))?;
    let reaction = sc.reaction(&problem)?;
    Ok((sc, problem, reaction))
}

/// `steadfast check FILE`.
pub fn check(
    file: &str,
    friction: Option<FrictionModel>,
    bounds: bool,
    percentage: &PercentageArgs,
    format: Format,
) -> Result<String, Failure> {
    let input = Input::read(file)?;
    let (_, problem, _, out) = check_out(&input, friction, bounds, percentage, "check")?;
    match format {
        Format::Json => json(&out),
        Format::Table => Ok(check_table(&out, &problem)),
    }
}

/// The library's static analysis of a scenario file: what `check` prints
/// and `report` renders.
pub fn check_out(
    input: &Input,
    friction: Option<FrictionModel>,
    bounds: bool,
    percentage: &PercentageArgs,
    command: &str,
) -> Result<(Scenario, ContactProblem, GroundReaction, StaticReport), Failure> {
    let (sc, problem, reaction) = load(input, friction, command)?;
    percentage.check_independent(problem.contacts().len())?;
    let options = StaticOptions {
        percentage: percentage.options(sc.h_s)?,
        bounds,
    };
    // A choice of independent contacts where PS does not apply is input.
    if let (Err(why), Some(_)) = (
        steadfast::analysis::percentage_applies(problem.contacts()),
        &options.percentage.independent,
    ) {
        return Err(Failure::Input(format!("--independent: {why}")));
    }
    let mut bar = crate::percentage::SampleBar::new();
    let mut out =
        analyze_static_with_progress(&problem, &reaction, &options, &mut |p| bar.update(p))?;
    drop(bar);
    out.scenario = sc.name.clone();
    Ok((sc, problem, reaction, out))
}

/// μ_min for people, the one way every command prints it: 9 decimals (it is
/// found to about 1e-9), or why there is none.
pub fn mu_min_text(m: &MuMin) -> String {
    match m {
        MuMin::Value(v) => format!("{v:.9}"),
        MuMin::Never => {
            "none: no friction coefficient suffices (the normal forces cannot balance the load)"
                .into()
        }
        MuMin::Unknown { reason } => format!("unknown: {reason}"),
    }
}

/// The witness table rows (contact, position, F_x, F_y, F_z), one per
/// contact, shared by `check` and `report`; `scale` as in [`force_cell`].
pub fn witness_rows(forces: &[[f64; 3]], problem: &ContactProblem, scale: f64) -> Vec<Vec<String>> {
    forces
        .iter()
        .zip(problem.contacts().frames())
        .enumerate()
        .map(|(i, (f, c))| {
            vec![
                format!("P{}", i + 1),
                vec(&c.position),
                force_cell(f[0], scale),
                force_cell(f[1], scale),
                force_cell(f[2], scale),
            ]
        })
        .collect()
}

/// A witness force component for people: below 10⁻¹² of the load `scale`
/// (N) it is the solver's rounding, printed 0; the JSON keeps every digit.
pub fn force_cell(x: f64, scale: f64) -> String {
    if x.abs() <= 1e-12 * scale {
        "0".into()
    } else {
        num(x)
    }
}

/// The load scale of a report: the largest component of F_R (1 N if zero).
pub fn load_scale(out: &StaticReport) -> f64 {
    match out
        .reaction
        .force
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
    {
        x if x > 0.0 => x,
        _ => 1.0,
    }
}

fn verdict_line(p: &PotentialReport) -> String {
    match &p.verdict {
        Verdict::Stable { .. } => format!(
            "potentially stable under {} (witness forces re-checked, tolerance {:e})",
            p.friction, p.tolerance
        ),
        Verdict::Unstable { certificate } => format!(
            "NOT potentially stable under {} (certificate re-checked: c·w = {} N < 0)",
            p.friction,
            num(certificate.load_value)
        ),
        Verdict::Unknown { reason } => format!("unknown under {}: {reason}", p.friction),
    }
}

fn check_table(out: &StaticReport, problem: &ContactProblem) -> String {
    let mut s = String::new();
    if let Some(name) = &out.scenario {
        let _ = writeln!(s, "scenario   {}", printable(name));
    }
    let _ = writeln!(
        s,
        "loads      F_R = {} N   M_O = {} N·m about O = {}",
        vec(&out.reaction.force),
        vec(&out.reaction.moment),
        vec(&out.reference_point)
    );
    if out.on_boundary() {
        let _ = writeln!(
            s,
            "potential  ON THE BOUNDARY: the load lies within the tolerance band of the stability boundary; {}",
            verdict_line(&out.potential)
        );
    } else {
        let _ = writeln!(s, "potential  {}", verdict_line(&out.potential));
    }
    match &out.potential.verdict {
        Verdict::Stable { forces } => {
            let mut rows = vec![vec![
                "  contact".into(),
                "position (m)".into(),
                "Fx (N)".into(),
                "Fy (N)".into(),
                "Fz (N)".into(),
            ]];
            for mut r in witness_rows(forces, problem, load_scale(out)) {
                r[0] = format!("  {}", r[0]);
                rows.push(r);
            }
            s.push_str(&table(&rows));
        }
        Verdict::Unstable { certificate } => {
            let _ = writeln!(
                s,
                "  certificate c = {} (c·W >= 0 for every admissible contact wrench W about the contacts' centroid C)",
                vec(&certificate.direction)
            );
        }
        Verdict::Unknown { .. } => {}
    }
    let _ = writeln!(
        s,
        "margin     {}   ({})",
        out.margin.value().map_or("unknown".into(), num),
        out.margin_norm()
    );
    if let Some(b) = &out.boundary {
        let _ = writeln!(
            s,
            "boundary   measured margin {} ({} the band |margin| <= {:e}{})",
            num(b.margin),
            if b.within_band { "within" } else { "outside" },
            b.band,
            if b.within_band {
                ": on the boundary, to the re-check's tolerance"
            } else {
                ": the verdict is unknown for another reason"
            }
        );
    }
    let _ = writeln!(s, "mu_min     {}", mu_min_text(&out.mu_min));
    match (out.percentage.percentage(), out.percentage.guaranteed()) {
        (Some(p), Some(g)) => {
            let _ = writeln!(s, "percentage {}", percentage_line(p));
            let _ = writeln!(s, "guaranteed {}", guaranteed_line(g));
        }
        _ => {
            let why = out
                .percentage
                .not_applicable()
                .map(|n| n.label())
                .unwrap_or_default();
            let _ = writeln!(s, "percentage {why}");
        }
    }
    if let Some(b) = &out.bounds {
        for p in b {
            let _ = writeln!(s, "bound      {}", verdict_line(p));
        }
    }
    s
}

/// μ_min of a scenario under its friction model.
#[derive(Serialize, schemars::JsonSchema)]
pub struct MuMinOut {
    /// The friction model, as written in a scenario (`pyramid:4`, `cone`, …).
    friction: String,
    /// μ_min, the smallest friction coefficient that keeps the body still;
    /// null when there is none (`never`) or it is unknown.
    mu_min: Option<f64>,
    /// Whether μ_min is a value, does not exist, or is unknown.
    mu_min_status: MuMinStatus,
}

/// `steadfast mu-min FILE`.
pub fn mu_min(
    file: &str,
    friction: Option<FrictionModel>,
    format: Format,
) -> Result<String, Failure> {
    let (_, problem, reaction) = load(&Input::read(file)?, friction, "mu-min")?;
    let m = compute_mu_min(&problem, &reaction);
    let (mu_min, mu_min_status) = (m.value(), m.status());
    let out = MuMinOut {
        friction: problem.model().to_string(),
        mu_min,
        mu_min_status,
    };
    match format {
        Format::Json => json(&out),
        Format::Table => Ok(format!(
            "mu_min under {}: {}\n",
            out.friction,
            mu_min_text(&m)
        )),
    }
}

/// The linearisation efficiency η(N) of the pyramids with N faces (thesis
/// Fig. 4.6).
#[derive(Serialize, schemars::JsonSchema)]
pub struct EfficiencyRow {
    /// N, the number of faces.
    faces: usize,
    /// η of the inscribed pyramid (`pyramid:N`).
    inscribed: f64,
    /// η of the outer, circumscribed pyramid (`outer:N`).
    outer: f64,
}

/// `steadfast efficiency`.
pub fn efficiency(faces: &[usize], format: Format) -> Result<String, Failure> {
    let mut rows = Vec::new();
    for &n in faces {
        rows.push(EfficiencyRow {
            faces: n,
            inscribed: FrictionModel::pyramid(n)?.efficiency(),
            outer: FrictionModel::outer(n)?.efficiency(),
        });
    }
    match format {
        Format::Json => json(&rows),
        Format::Table => {
            let mut t = vec![vec![
                "faces".to_string(),
                "eta inscribed".to_string(),
                "eta outer".to_string(),
            ]];
            for r in &rows {
                t.push(vec![
                    r.faces.to_string(),
                    format!("{:.6}", r.inscribed),
                    format!("{:.6}", r.outer),
                ]);
            }
            Ok(table(&t))
        }
    }
}

fn percentage_line(p: &Percentage) -> String {
    // An unconverged bracket is shown as the interval it is: its midpoint
    // says nothing more than its ends.
    let unconverged = p.cone().is_some_and(|c| !c.converged);
    let value = match (p.interval, unconverged) {
        _ if p.unknown.is_some() => format!("unknown: {}", p.unknown.as_ref().expect("checked")),
        (Some([lo, hi]), true) => format!(
            "between {} % and {} % (the cone's bracket did not converge)",
            num(lo),
            num(hi)
        ),
        _ => p
            .value
            .map_or("undefined".into(), |v| format!("{} %", num(v))),
    };
    let mut line = format!("{value} ({}", p.method());
    if let Some(g) = p.grid() {
        line += &format!(
            ", h_s = {} N: {} of {} grid points stable",
            num(g.hs),
            g.stable,
            g.points
        );
    }
    if let Some(s) = p.samples() {
        line += &format!(", {} samples, seed {}", s.samples, s.seed);
    }
    if let Some([lo, hi]) = p.interval {
        line += &format!(", interval [{}, {}] %", num(lo), num(hi));
    }
    line += &format!("; n_z = {}, V_N {})", p.dimension, p.measure.label());
    if p.zero_volume_stable_set {
        line += " — potentially stable on a set of zero volume";
    } else if p.potentially_stable && p.value == Some(0.0) {
        line += " — no sample fell in S, which is small but not empty (potentially stable)";
    }
    line.replace("Empty", "empty")
        .replace("Point", "a point")
        .replace("Degenerate", "degenerate")
}

fn guaranteed_line(g: &Guaranteed) -> String {
    match g {
        Guaranteed::Yes {
            method: GuaranteedMethod::Vertices,
            vertices_checked,
        } => format!(
            "yes: every one of the {vertices_checked} vertices of V_N is stable (PS = 100 %)"
        ),
        Guaranteed::Yes {
            method: GuaranteedMethod::FacetLps,
            vertices_checked,
        } => format!(
            "yes: every facet inequality of S holds on all of V_N ({vertices_checked} minimised by LP, the rest bounded at the centre of pressure; PS = 100 %)"
        ),
        Guaranteed::Unknown { reason, .. } => format!("unknown: {reason}"),
        Guaranteed::Tips { .. } => "no: V_N is empty, the body tips".into(),
        Guaranteed::No { counterexample: c, .. } => {
            let loaded: Vec<String> = c
                .normal_forces
                .iter()
                .enumerate()
                .filter(|(_, &f)| f != 0.0)
                .map(|(i, &f)| format!("P{}: {} N", i + 1, num(f)))
                .collect();
            // With no normal load at all V_N is the single point F_z = 0.
            let vertex = if loaded.is_empty() {
                "F_z = 0 at every contact".to_string()
            } else {
                format!("F_z = {} (all others 0)", loaded.join(", "))
            };
            format!(
                "no: the vertex of V_N with {vertex} is not stable{}",
                c.shortfall.map_or(String::new(), |s| format!(
                    " (friction falls short by {} N)",
                    num(s)
                ))
            )
        }
    }
}

//! The rapier run behind `steadfast simulate` (the `simulate` feature): the
//! only part of the CLI that needs steadfast-sim, so a build without the
//! feature does not compile rapier.

use std::fmt::Write;

use serde::Serialize;
use steadfast::motion::{AnalysisOptions, Complete, InstantClass};
use steadfast::scenario::{Document, Scenario};
use steadfast::stability::{guaranteed_stability, potential_stability, Verdict};
use steadfast::FrictionModel;
use steadfast_sim::{agreement, Agreement, SimSettings, Simulation};

use super::args::SimulateArgs;
use crate::input::Input;
use crate::output::{json, num, Format};
use crate::Failure;

/// A run in the rapier physics engine, and with `--agree` the analysis
/// against it.
#[derive(Serialize, schemars::JsonSchema)]
pub struct Out<'a> {
    /// The scenario's kind: a static scenario (one load over the run) or a
    /// motion.
    #[schemars(extend("enum" = ["static", "motion"]))]
    kind: &'static str,
    #[serde(flatten)]
    simulation: &'a Simulation,
    /// With `--agree`: the analysis, instant by instant, against the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    agreement: Option<&'a Agreement>,
}

/// The class of the static scenario's one load, as the motion analysis
/// would class it, under the cone (rapier's model: one cone per point).
fn static_class(s: &Scenario) -> Result<InstantClass, Failure> {
    let problem = s.problem_with(FrictionModel::Cone)?;
    let reaction = s.reaction(&problem)?;
    Ok(match potential_stability(&problem, &reaction) {
        Verdict::Unknown { .. } => InstantClass::Unknown,
        Verdict::Unstable { .. } => InstantClass::Unstable,
        Verdict::Stable { .. } => match guaranteed_stability(&problem, &reaction) {
            Ok(g) if g.is_guaranteed() => InstantClass::Guaranteed,
            _ => InstantClass::Partial,
        },
    })
}

/// How long a run goes before it shows a progress bar: a step's cost
/// grows with the scene (docs/simulate.md), so the bar waits on time.
const BAR_AFTER: std::time::Duration = std::time::Duration::from_secs(1);

pub(super) fn run(a: &SimulateArgs) -> Result<(String, bool), Failure> {
    if !(a.grace.is_finite() && a.grace >= 0.0) {
        return Err(Failure::Input(format!(
            "--grace: must be finite and ≥ 0, got {}",
            a.grace
        )));
    }
    let settings = SimSettings {
        duration: a.duration,
        dt: a.dt,
        ..SimSettings::default()
    };
    let flag = |e: steadfast::Error| {
        let m = e.to_string();
        Failure::Input(
            m.replace("duration:", "--duration:")
                .replace("dt:", "--dt:"),
        )
    };
    let input = Input::read(&a.file)?;
    let (statics, motion) = match &input.doc {
        Document::Static(s) => (Some(&**s), None),
        Document::Motion(m) => (None, Some(&**m)),
        Document::UrdfMotion(_) => {
            return Err(Failure::Input(format!(
                "{}: a motion scenario of a URDF robot: `simulate` does not read it (the \
                 rapier cross-check builds I-Cubes body systems only); `analyze`, `report` \
                 and `view` take it",
                input.name
            )))
        }
        Document::Plan(_) => return Err(input.refuse("simulate")),
    };
    // Long runs show a bar (stderr, terminals only), as check's Monte Carlo.
    let mut bar = crate::percentage::SampleBar::after(BAR_AFTER);
    let mut progress = |done: usize, total: usize| {
        bar.update(steadfast::stability::Progress {
            done: done as u64,
            total: total as u64,
        })
    };
    let (sim, classes) = if let Some(s) = motion {
        let sim = steadfast_sim::simulate_motion_with_progress(s, &settings, &mut progress)
            .map_err(flag)?;
        let classes = if a.agree {
            let model = s.build()?.with_friction(FrictionModel::Cone);
            let an = model.analyze(&Complete::default(), &AnalysisOptions::default())?;
            an.steps().iter().map(|r| (r.t, r.class())).collect()
        } else {
            Vec::new()
        };
        (sim, classes)
    } else if let Some(s) = statics {
        let sim = steadfast_sim::simulate_static_with_progress(s, &settings, &mut progress)
            .map_err(flag)?;
        // One load over the whole run: judged at its end.
        let classes = if a.agree {
            vec![(settings.duration, static_class(s)?)]
        } else {
            Vec::new()
        };
        (sim, classes)
    } else {
        return Err(input.refuse("simulate"));
    };
    let motion = motion.is_some();
    let grace = if motion { a.grace } else { 0.0 };
    let agree = a.agree.then(|| agreement(&classes, &sim, grace));
    let ok = agree.as_ref().is_none_or(|g| g.agree);
    let kind = if motion { "motion" } else { "static" };
    let text = match a.format {
        Format::Json => json(&Out {
            kind,
            simulation: &sim,
            agreement: agree.as_ref(),
        })?,
        Format::Table => table(&sim, agree.as_ref()),
    };
    Ok((text, ok))
}

fn table(sim: &Simulation, agree: Option<&Agreement>) -> String {
    let mut s = String::new();
    let th = sim.settings.thresholds;
    let _ = writeln!(
        s,
        "{:>8}  {:>12}  {:>12}  {:>12}  {:>9}  {:>12}",
        "t [s]", "disp [m]", "vert [m]", "rot [deg]", "tilt [deg]", "track [deg]"
    );
    for x in &sim.samples {
        let _ = writeln!(
            s,
            "{:>8}  {:>12}  {:>12}  {:>12}  {:>9}  {:>12}",
            num(x.t),
            num(x.displacement_m),
            num(x.vertical_m),
            num(x.rotation_deg),
            num(x.tilt_deg),
            num(x.tracking_error_deg)
        );
    }
    let _ = writeln!(
        s,
        "outcome: {} (max displacement {} m, rotation {}°, tilt {}°; thresholds {} m, {}°, {}°){}",
        sim.outcome.label(),
        num(sim.max_displacement_m),
        num(sim.max_rotation_deg),
        num(sim.max_tilt_deg),
        num(th.displacement_m),
        num(th.rotation_deg),
        num(th.tilt_deg),
        sim.moved_at
            .map(|t| format!(", moved at t = {} s", num(t)))
            .unwrap_or_default()
    );
    if let Some(g) = agree {
        let _ = writeln!(
            s,
            "\n{:>8}  {:>10}  {:>7}  judgement",
            "t [s]", "analysis", "moved"
        );
        for i in &g.instants {
            let j = match i.judgement {
                steadfast_sim::Judgement::Agree => "agree",
                steadfast_sim::Judgement::Disagree => "DISAGREE",
                steadfast_sim::Judgement::NotJudged => "not judged",
            };
            let _ = writeln!(
                s,
                "{:>8}  {:>10}  {:>7}  {j}",
                num(i.t),
                i.class.label(),
                if i.moved { "yes" } else { "no" }
            );
        }
        let _ = writeln!(s, "agreement: {}", if g.agree { "yes" } else { "NO" });
    }
    s
}

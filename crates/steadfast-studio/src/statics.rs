//! The static mode's answer: what `steadfast check --format json` prints
//! for the page's state, with the support polygon, the centre of pressure
//! and the equilibrium region the page draws.

use serde::Serialize;
use serde_json::{json, Value};
use steadfast::analysis::{analyze_static, StaticReport};
use steadfast::icubes::{ground_plane, support_polygon};
use steadfast::scenario::Scenario;
use steadfast::stability::equilibrium_region;

use crate::boundary::{check_options, engine_error, error, scenario_of};

/// The page's answer for one scenario: what `check --format json` prints,
/// plus what the page draws.
#[derive(Serialize)]
struct Answer {
    ok: bool,
    /// The static report, serialised exactly as `check --format json`.
    report: StaticReport,
    /// The contacts' convex hull (x, y) when they lie on one ground plane.
    support_polygon: Vec<[f64; 2]>,
    /// z of that ground plane.
    ground_z: Option<f64>,
    /// Where F_R acts on the ground plane (with a free moment about z).
    centre_of_pressure: Option<[f64; 3]>,
    /// The equilibrium region of the CoM (`steadfast region`), or why there
    /// is none (`{"kind": "unavailable", "field", "reason"}`).
    region: Value,
}

/// The full answer for the page's state (the `Answer` fields).
pub fn analyze(state: &str) -> String {
    let sc = match scenario_of(state) {
        Ok(sc) => sc,
        Err(e) => return e,
    };
    match answer(&sc) {
        Ok(a) => serde_json::to_string(&a).unwrap_or_else(|e| error("", &e.to_string())),
        Err(e) => engine_error(&e),
    }
}

fn answer(sc: &Scenario) -> Result<Answer, steadfast::Error> {
    let problem = sc.problem()?;
    let reaction = sc.reaction(&problem)?;
    let mut report = analyze_static(&problem, &reaction, &check_options()?)?;
    report.scenario = sc.name.clone();
    let frames = problem.contacts().frames();
    let ground_z = ground_plane(frames);
    let region = match sc
        .movable_loads()
        .and_then(|loads| equilibrium_region(&problem, &loads))
    {
        Ok(r) => json!(r),
        Err(steadfast::Error::Invalid { field, reason }) => {
            json!({"kind": "unavailable", "field": field, "reason": reason})
        }
    };
    Ok(Answer {
        ok: true,
        support_polygon: support_polygon(frames)?,
        ground_z,
        centre_of_pressure: ground_z.and_then(|z| reaction.centre_of_pressure(problem.origin(), z)),
        report,
        region,
    })
}

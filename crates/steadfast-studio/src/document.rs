//! Scenario files in and out: a file's text as the page's state (its kind
//! choosing the mode), and the state written back as a file the CLI reads.

use serde::Serialize;
use serde_json::json;
use steadfast::scenario::Document;
use steadfast::text::Format;

use crate::boundary::{engine_error, error, scenario_of, text_error};
use crate::lattice::{is_lattice, problem_of};
use crate::motion::{is_motion, is_urdf, motion_of};

/// A scenario file's text (TOML, or JSON when `name` ends in `.json` or
/// the text starts with `{`) as the page's state: `{"ok": true, "kind":
/// "static" | "motion", "scenario": …}`. Static scenarios open in the
/// static mode, I-Cubes motions in the motion mode; other kinds are refused
/// in words.
pub fn parse(text: &str, name: &str) -> String {
    let doc = match Document::parse(text, Format::of(name, text)) {
        Ok(d) => d,
        Err(e) => return text_error(&e),
    };
    match doc {
        Document::Static(sc) => json!({"ok": true, "kind": "static", "scenario": sc}).to_string(),
        Document::Motion(sc) => json!({"ok": true, "kind": "motion", "scenario": sc}).to_string(),
        Document::UrdfMotion(sc) => json!({
            "ok": true, "kind": "urdf", "urdf": sc.robot.urdf, "scenario": sc
        })
        .to_string(),
        Document::Plan(doc) => match doc.parse::<steadfast_plan::PlanProblem>() {
            Ok(p) => json!({"ok": true, "kind": "lattice", "scenario": p}).to_string(),
            Err(e) => text_error(&e),
        },
    }
}

/// The page's state as a scenario file, `format` `toml` or `json`:
/// `{"ok": true, "text": …}`. The state (static, or a motion when it has a
/// `robot` table) is read and validated as `check` or `analyze` validates
/// it first, so an export always reads back.
pub fn export(state: &str, format: &str) -> String {
    if is_lattice(state) {
        return match problem_of(state) {
            Ok(p) => written(&p, format),
            Err(e) => e,
        };
    }
    if is_urdf(state) {
        // The URDF file is the user's, beside the scenario: not checked here.
        return match steadfast::text::parse::<steadfast::urdf::UrdfMotionScenario>(
            state,
            Format::Json,
        ) {
            Ok(sc) => written(&sc, format),
            Err(e) => text_error(&e),
        };
    }
    if is_motion(state) {
        let sc = match motion_of(state) {
            Ok(sc) => sc,
            Err(e) => return e,
        };
        if let Err(e) = sc.build() {
            return engine_error(&e);
        }
        return written(&sc, format);
    }
    let sc = match scenario_of(state) {
        Ok(sc) => sc,
        Err(e) => return e,
    };
    // What the engine would refuse (μ < 0, a bad friction model) is refused
    // here too, so that an export is a file `check` reads.
    if let Err(e) = sc.problem().and_then(|p| sc.reaction(&p)) {
        return engine_error(&e);
    }
    written(&sc, format)
}

fn written<T: Serialize>(sc: &T, format: &str) -> String {
    let text = match format {
        "toml" => toml::to_string(sc).map_err(|e| e.to_string()),
        "json" => serde_json::to_string_pretty(sc).map_err(|e| e.to_string()),
        _ => return error("format", "must be `toml` or `json`"),
    };
    match text {
        Ok(text) => json!({"ok": true, "text": text}).to_string(),
        Err(e) => error("", &e),
    }
}

//! The engine of `steadfast studio` (docs/studio.md): JSON in, JSON out,
//! compiled to WebAssembly and inlined in the page. Every answer comes from
//! the same library calls as the CLI's `check` (and `region` for the
//! equilibrium region), with the CLI's default options, so the page and
//! `steadfast check --format json` on its export agree.
//!
//! Each function takes and returns text and never fails across the
//! boundary: bad input comes back as `{"ok": false, "error": {"field",
//! "reason", "message"}}` naming the field, a result as `{"ok": true, …}`.
//! Ordinary Rust functions on the host (their tests, clippy); the
//! `#[wasm_bindgen]` exports exist only in the wasm32 build.

use serde::Serialize;
use serde_json::{json, Value};
use steadfast::analysis::{analyze_static, StaticOptions, StaticReport};
use steadfast::icubes::{ground_plane, support_polygon};
use steadfast::motion::{
    AnalysisOptions, AssessorKind, Complete, MotionReport, MotionScenario, DEFAULT_TOLERANCE,
};
use steadfast::scenario::{Document, Scenario};
use steadfast::stability::equilibrium_region;
use steadfast::stability::{MethodName, PercentageOptions, Sampling};
use steadfast::text::{Format, TextError};

mod lattice;
mod layers;
mod motion;
pub use lattice::{analyze_lattice, lattice_move, plan_lattice};
use lattice::{is_lattice, problem_of};
pub use layers::{layers, MAX_LAYER_GRID};
pub use motion::{analyze_motion, analyze_urdf, MAX_FRAMES, MAX_INSTANTS};
use motion::{is_motion, is_urdf, motion_of};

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

/// An error naming the field, as the page shows it.
fn error(field: &str, reason: &str) -> String {
    let message = if field.is_empty() {
        reason.to_string()
    } else {
        format!("{field}: {reason}")
    };
    json!({"ok": false, "error": {"field": field, "reason": reason, "message": message}})
        .to_string()
}

fn text_error(e: &TextError) -> String {
    let reason = match e.location {
        Some((l, c)) => format!("{} (line {l}, column {c})", e.reason),
        None => e.reason.clone(),
    };
    error(&e.field, &reason)
}

fn engine_error(e: &steadfast::Error) -> String {
    match e {
        steadfast::Error::Invalid { field, reason } => error(field, reason),
    }
}

/// The scenario of the page's state (a static scenario as JSON, the schema
/// of scenario files), read by the library's own reader.
fn scenario_of(state: &str) -> Result<Scenario, String> {
    steadfast::text::parse::<Scenario>(state, Format::Json).map_err(|e| text_error(&e))
}

/// The options of `steadfast check` with no flags (percentage::PercentageArgs's
/// defaults in the CLI): automatic method, 100 000 Monte Carlo samples,
/// seed 0, cone width 1e-6, no bounds.
fn check_options() -> Result<StaticOptions, steadfast::Error> {
    Ok(StaticOptions {
        percentage: PercentageOptions::builder()
            .method(MethodName::Auto)
            .hs(None)
            .samples(100_000)
            .seed(0)
            .sampler(Sampling::Auto)
            .cone_width(1e-6)
            .independent(None)
            .build()?,
        bounds: false,
    })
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

/// The exports of the WebAssembly module (wasm-bindgen's glue calls them).
#[cfg(target_arch = "wasm32")]
mod bindings {
    use wasm_bindgen::prelude::wasm_bindgen;

    /// [`super::analyze`].
    #[wasm_bindgen]
    pub fn analyze(state: &str) -> String {
        super::analyze(state)
    }

    /// [`super::parse`].
    #[wasm_bindgen]
    pub fn parse_scenario(text: &str, name: &str) -> String {
        super::parse(text, name)
    }

    /// [`super::analyze_urdf`].
    #[wasm_bindgen]
    pub fn analyze_urdf(state: &str, urdf: &str) -> String {
        super::analyze_urdf(state, urdf)
    }

    /// [`super::analyze_motion`].
    #[wasm_bindgen]
    pub fn analyze_motion(state: &str) -> String {
        super::analyze_motion(state)
    }

    /// [`super::layers`].
    #[wasm_bindgen]
    pub fn layers(state: &str, grid: usize) -> String {
        super::layers(state, grid)
    }

    /// [`super::analyze_lattice`].
    #[wasm_bindgen]
    pub fn analyze_lattice(state: &str) -> String {
        super::analyze_lattice(state)
    }

    /// [`super::lattice_move`].
    #[wasm_bindgen]
    pub fn lattice_move(state: &str, index: usize) -> String {
        super::lattice_move(state, index)
    }

    /// [`super::plan_lattice`].
    #[wasm_bindgen]
    pub fn plan_lattice(state: &str) -> String {
        super::plan_lattice(state)
    }

    /// [`super::export`] (`export` is a JavaScript keyword).
    #[wasm_bindgen]
    pub fn export_scenario(state: &str, format: &str) -> String {
        super::export(state, format)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASE1: &str = include_str!("../../../scenarios/thesis/case1-torque.toml");

    fn state_of(text: &str, name: &str) -> String {
        let v: Value = serde_json::from_str(&parse(text, name)).unwrap();
        assert_eq!(v["ok"], true, "{v}");
        v["scenario"].to_string()
    }

    #[test]
    fn case1_answer_is_the_thesis_figures_with_the_region_and_the_centre_of_pressure() {
        let a: Value = serde_json::from_str(&analyze(&state_of(CASE1, "case1.toml"))).unwrap();
        assert_eq!(a["ok"], true, "{a}");
        let r = &a["report"];
        assert_eq!(r["potential"]["verdict"], "stable");
        assert!((r["percentage"]["value"].as_f64().unwrap() - 38.2716049382716).abs() < 1e-9);
        assert!((r["mu_min"].as_f64().unwrap() - 0.2357022606312182).abs() < 1e-9);
        let cop = a["centre_of_pressure"].as_array().unwrap();
        assert!((cop[0].as_f64().unwrap() - 0.03).abs() < 1e-12);
        assert_eq!(a["support_polygon"].as_array().unwrap().len(), 4);
        assert_eq!(a["region"]["kind"], "polygon");
    }

    #[test]
    fn a_bad_field_comes_back_as_an_error_naming_it() {
        let mut s: Value = serde_json::from_str(&state_of(CASE1, "case1.toml")).unwrap();
        s["contacts"][2]["mu"] = json!(-1.0);
        let a: Value = serde_json::from_str(&analyze(&s.to_string())).unwrap();
        assert_eq!(a["ok"], false);
        assert_eq!(a["error"]["field"], "contacts[2].mu", "{a}");
        s["contacts"][2]["mu"] = Value::Null;
        s["contacts"][2]["position"][0] = json!("x");
        let a: Value = serde_json::from_str(&analyze(&s.to_string())).unwrap();
        assert_eq!(a["ok"], false);
        assert!(
            a["error"]["field"]
                .as_str()
                .unwrap()
                .starts_with("contacts[2].position"),
            "{a}"
        );
        let e: Value = serde_json::from_str(&export(&s.to_string(), "toml")).unwrap();
        assert!(
            e["error"]["field"]
                .as_str()
                .unwrap()
                .starts_with("contacts[2].position"),
            "{e}"
        );
        s["contacts"][2]["position"][0] = json!(0.06);
        s["mu"] = json!(-0.1);
        let e: Value = serde_json::from_str(&export(&s.to_string(), "toml")).unwrap();
        assert_eq!(e["error"]["field"], "mu", "{e}");
        s["mu"] = json!(0.3);
        let e: Value = serde_json::from_str(&export(&s.to_string(), "yaml")).unwrap();
        assert_eq!(e["error"]["field"], "format");
    }

    #[test]
    fn an_export_reads_back_as_the_same_scenario_in_both_formats() {
        let state = state_of(CASE1, "case1.toml");
        for (format, name) in [("toml", "x.toml"), ("json", "x.json")] {
            let e: Value = serde_json::from_str(&export(&state, format)).unwrap();
            let text = e["text"].as_str().unwrap();
            assert_eq!(state_of(text, name), state, "{format}: {text}");
        }
    }
}

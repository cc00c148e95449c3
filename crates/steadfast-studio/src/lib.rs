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

mod boundary;
mod document;
mod lattice;
mod layers;
mod motion;
mod statics;

pub use document::{export, parse};
pub use lattice::{analyze_lattice, lattice_move, plan_lattice};
pub use layers::{layers, MAX_LAYER_GRID};
pub use motion::{analyze_motion, analyze_urdf, MAX_FRAMES, MAX_INSTANTS};
pub use statics::analyze;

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
    use serde_json::{json, Value};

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

//! `check --format json` is the library's [`StaticReport`] serialised: the
//! CLI adds nothing and drops nothing.

use std::path::PathBuf;

use assert_cmd::Command;
use steadfast::analysis::StaticOptions;
use steadfast::scenario::Scenario;
use steadfast::stability::{Method, PercentageOptions};
use steadfast::FrictionModel;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn cli_json(args: &[&str]) -> serde_json::Value {
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .current_dir(root())
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn library_json(
    file: &str,
    friction: Option<FrictionModel>,
    options: &StaticOptions,
) -> serde_json::Value {
    let text = std::fs::read_to_string(root().join(file)).unwrap();
    let sc: Scenario = toml::from_str(&text).unwrap();
    let report = sc.analyze_static(friction, options).unwrap();
    serde_json::to_value(&report).unwrap()
}

#[test]
fn check_json_is_the_serialised_library_report_for_every_static_thesis_scenario() {
    for file in [
        "scenarios/thesis/case1-torque.toml",
        "scenarios/thesis/case6-two-face.toml",
        "scenarios/thesis/fig4-7.toml",
    ] {
        for bounds in [false, true] {
            let mut args = vec!["check", file];
            if bounds {
                args.push("--bounds");
            }
            let options = StaticOptions {
                bounds,
                ..StaticOptions::default()
            };
            assert_eq!(
                cli_json(&args),
                library_json(file, None, &options),
                "{file} bounds={bounds}"
            );
        }
    }
}

#[test]
fn check_json_is_the_library_report_under_other_models_and_methods() {
    let file = "scenarios/thesis/case1-torque.toml";
    let cone = StaticOptions::default();
    assert_eq!(
        cli_json(&["check", file, "--friction", "cone"]),
        library_json(file, Some(FrictionModel::Cone), &cone)
    );
    let mc = StaticOptions {
        percentage: PercentageOptions::with_method(Method::MonteCarlo {
            samples: 2000,
            seed: 7,
        }),
        bounds: false,
    };
    assert_eq!(
        cli_json(&[
            "check",
            file,
            "--method",
            "monte-carlo",
            "--samples",
            "2000",
            "--seed",
            "7"
        ]),
        library_json(file, None, &mc)
    );
}

#[test]
fn the_documented_check_fields_are_present() {
    let v = cli_json(&["check", "scenarios/thesis/case1-torque.toml", "--bounds"]);
    for key in [
        "scenario",
        "contacts",
        "loads",
        "potential",
        "margin",
        "margin_norm",
        "mu_min",
        "mu_min_status",
        "percentage",
        "guaranteed",
        "bounds",
    ] {
        assert!(v.get(key).is_some(), "{key} missing");
    }
    for key in ["F_R", "M_O", "reference_point"] {
        assert!(v["loads"].get(key).is_some(), "loads.{key} missing");
    }
    for key in ["friction", "verdict", "forces", "solver", "tolerance"] {
        assert!(v["potential"].get(key).is_some(), "potential.{key} missing");
    }
    // The fast path decides Case 1 (the general solver is its fallback).
    assert_eq!(v["potential"]["solver"], "edge_simplex");
    assert_eq!(v["mu_min_status"], "value");
}

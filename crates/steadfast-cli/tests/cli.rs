//! The `steadfast` binary: thesis scenarios, JSON fields, exit codes and bad
//! input (each error names its field; exit code 2; never a panic).

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn steadfast() -> Command {
    let mut c = Command::cargo_bin("steadfast").unwrap();
    c.current_dir(root());
    c
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = steadfast()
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

#[test]
fn case1_check_reports_the_documented_json_fields() {
    let v = json(&["check", "scenarios/thesis/case1-torque.toml"]);
    assert_eq!(v["potential"]["verdict"], "stable");
    let want = [0.0, 0.0, 1.0];
    for (k, w) in want.iter().enumerate() {
        assert!((v["loads"]["F_R"][k].as_f64().unwrap() - w).abs() < 1e-12);
    }
    assert!((v["loads"]["M_O"][2].as_f64().unwrap() + 0.01).abs() < 1e-12);
    assert_eq!(v["potential"]["forces"].as_array().unwrap().len(), 5);
    assert!(v["margin"].as_f64().unwrap() > 0.0);
    assert!(v["mu_min"].as_f64().unwrap() < 0.3);
}

#[test]
fn case6_is_stable_under_every_model_from_the_cli() {
    for m in ["pyramid:4", "pyramid:12", "outer:8", "cone"] {
        let v = json(&[
            "check",
            "scenarios/thesis/case6-two-face.toml",
            "--friction",
            m,
        ]);
        assert_eq!(v["potential"]["verdict"], "stable", "{m}");
        let mo = [0.48, -0.1806, -0.1497];
        for (k, w) in mo.iter().enumerate() {
            assert!((v["loads"]["M_O"][k].as_f64().unwrap() - w).abs() < 5e-5);
        }
    }
}

#[test]
fn bounds_report_inner_cone_and_outer() {
    let v = json(&[
        "check",
        "scenarios/thesis/fig4-7.toml",
        "--bounds",
        "--friction",
        "pyramid:4",
    ]);
    let b = v["bounds"].as_array().unwrap();
    let names: Vec<_> = b.iter().map(|x| x["friction"].as_str().unwrap()).collect();
    assert_eq!(names, ["pyramid:4", "cone", "outer:4"]);
}

#[test]
fn an_unstable_load_carries_a_certificate_and_exits_zero() {
    let dir = tempdir();
    let f = dir.join("corner.toml");
    std::fs::write(
        &f,
        "mu = 0.3\n[[contacts]]\nposition = [0,0,0]\n[[contacts]]\nposition = [0,0.06,0]\n\
         [[contacts]]\nposition = [0.06,0.06,0]\n[[contacts]]\nposition = [0.06,0,0]\n\
         [reaction]\nF_R = [0.2, 0.1, 5]\nM_O = [0.01, 0.01, 0.05]\n",
    )
    .unwrap();
    let v = json(&["check", f.to_str().unwrap()]);
    assert_eq!(v["potential"]["verdict"], "unstable");
    assert_eq!(
        v["potential"]["certificate"]["direction"]
            .as_array()
            .unwrap()
            .len(),
        6
    );
    assert!(
        v["potential"]["certificate"]["load_value"]
            .as_f64()
            .unwrap()
            < 0.0
    );
    assert!(v["margin"].as_f64().unwrap() < 0.0);
    assert_eq!(v["mu_min_status"], "never");
}

#[test]
fn efficiency_and_mu_min_commands() {
    let v = json(&["efficiency", "--faces", "4,12"]);
    assert!((v[0]["inscribed"].as_f64().unwrap() - 2.0 / std::f64::consts::PI).abs() < 1e-12);
    let v = json(&[
        "mu-min",
        "scenarios/thesis/fig4-7.toml",
        "--friction",
        "cone",
    ]);
    assert!(v["mu_min"].as_f64().unwrap() > 0.2);
}

#[test]
fn json_scenarios_use_the_same_schema() {
    let dir = tempdir();
    let f = dir.join("case1.json");
    std::fs::write(
        &f,
        r#"{"mu": 0.3, "contacts": [{"position": [0,0,0]}, {"position": [0,0.06,0]},
           {"position": [0.06,0.06,0]}, {"position": [0.06,0,0]}, {"position": [0.03,0.03,0]}],
           "loads": {"weight": 1.0, "center_of_mass": [0.03,0.03,0.03], "moments": [[0,0,0.01]]}}"#,
    )
    .unwrap();
    let v = json(&["check", f.to_str().unwrap()]);
    assert_eq!(v["potential"]["verdict"], "stable");
}

fn tempdir() -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "steadfast-cli-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const GOOD_CONTACTS: &str =
    "[[contacts]]\nposition = [0,0,0]\n[[contacts]]\nposition = [0,0.06,0]\n\
                             [[contacts]]\nposition = [0.06,0.06,0]\n";
const GOOD_LOADS: &str = "[loads]\nweight = 1.0\ncenter_of_mass = [0.02,0.02,0.03]\n";

/// Runs `check` on `text`; asserts exit code 2 and that stderr contains
/// every one of `needles`.
fn rejects(name: &str, text: &str, extra: &[&str], needles: &[&str]) {
    let dir = tempdir();
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    let out = steadfast()
        .arg("check")
        .arg(&f)
        .args(extra)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    for n in needles {
        assert!(err.contains(n), "{name}: `{n}` not in: {err}");
    }
}

#[test]
fn unknown_keys_are_rejected_with_line_and_column() {
    rejects(
        "unknown.toml",
        &format!("mu = 0.3\nfrction = \"cone\"\n{GOOD_CONTACTS}{GOOD_LOADS}"),
        &[],
        &["2:1", "frction"],
    );
    rejects(
        "unknown-contact.toml",
        &format!("mu = 0.3\n[[contacts]]\nposition = [0,0,0]\nnormals = [0,0,1]\n{GOOD_LOADS}"),
        &[],
        &["normals"],
    );
}

#[test]
fn wrong_types_are_rejected_with_line_and_column() {
    rejects(
        "type.toml",
        &format!("mu = \"high\"\n{GOOD_CONTACTS}{GOOD_LOADS}"),
        &[],
        &["1:", "mu"],
    );
    rejects(
        "short.toml",
        &format!("mu = 0.3\n[[contacts]]\nposition = [0,0]\n{GOOD_LOADS}"),
        &[],
        &["3:"],
    );
    rejects("bad.json", "{\"mu\": 0.3,\n \"contacts\": 5}", &[], &["2:"]);
}

#[test]
fn nan_and_infinity_are_rejected_naming_the_field() {
    rejects(
        "nan.toml",
        &format!("mu = nan\n{GOOD_CONTACTS}{GOOD_LOADS}"),
        &[],
        &["mu", "finite"],
    );
    rejects(
        "inf.toml",
        &format!(
            "mu = 0.3\n{GOOD_CONTACTS}[loads]\nweight = 1.0\ncenter_of_mass = [0.02,inf,0.03]\n"
        ),
        &[],
        &["loads.center_of_mass[1]", "finite"],
    );
    rejects(
        "nan-reaction.toml",
        &format!("mu = 0.3\n{GOOD_CONTACTS}[reaction]\nF_R = [0,0,nan]\nM_O = [0,0,0]\n"),
        &[],
        &["reaction.F_R[2]"],
    );
}

#[test]
fn negative_mu_is_rejected() {
    rejects(
        "mu.toml",
        &format!("mu = -0.1\n{GOOD_CONTACTS}{GOOD_LOADS}"),
        &[],
        &["mu", "non-negative"],
    );
    rejects(
        "mu-contact.toml",
        &format!(
            "mu = 0.3\n{GOOD_CONTACTS}[[contacts]]\nposition = [0.06,0,0]\nmu = -1\n{GOOD_LOADS}"
        ),
        &[],
        &["contacts[3].mu"],
    );
}

#[test]
fn bad_pyramids_are_rejected() {
    for n in ["pyramid:5", "pyramid:2", "outer:7"] {
        rejects(
            "model.toml",
            &format!("mu = 0.3\nfriction = \"{n}\"\n{GOOD_CONTACTS}{GOOD_LOADS}"),
            &[],
            &["even"],
        );
        rejects(
            "model-flag.toml",
            &format!("mu = 0.3\n{GOOD_CONTACTS}{GOOD_LOADS}"),
            &["--friction", n],
            &["even"],
        );
    }
}

#[test]
fn two_or_collinear_contacts_get_a_verdict_and_no_contact_is_rejected() {
    // A load off the line of contacts tips about it: unstable, certified;
    // PS and guaranteed stability say in words why they do not apply.
    for (name, contacts) in [
        (
            "two.toml",
            "[[contacts]]\nposition = [0,0,0]\n[[contacts]]\nposition = [0,1,0]\n",
        ),
        (
            "line.toml",
            "[[contacts]]\nposition = [0,0,0]\n[[contacts]]\nposition = [0,1,0]\n\
             [[contacts]]\nposition = [0,2,0]\n[[contacts]]\nposition = [0,2,0]\n",
        ),
    ] {
        let dir = tempdir();
        let f = dir.join(name);
        std::fs::write(&f, format!("mu = 0.3\n{contacts}{GOOD_LOADS}")).unwrap();
        let out = steadfast().arg("check").arg(&f).output().unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            stdout.contains("NOT potentially stable"),
            "{name}: {stdout}"
        );
        assert!(stdout.contains("span a plane"), "{name}: {stdout}");
    }
    rejects(
        "none.toml",
        &format!("mu = 0.3\ncontacts = []\n{GOOD_LOADS}"),
        &[],
        &["contacts", "at least one"],
    );
}

#[test]
fn zero_normals_and_bad_loads_are_rejected() {
    rejects(
        "normal.toml",
        &format!("mu = 0.3\n{GOOD_CONTACTS}[[contacts]]\nposition = [0.06,0,0]\nnormal = [0,0,0]\n{GOOD_LOADS}"),
        &[],
        &["contacts[3].normal", "non-zero"],
    );
    rejects(
        "mass.toml",
        &format!("mu = 0.3\n{GOOD_CONTACTS}[loads]\nmass = -1\ncenter_of_mass = [0,0,0]\n"),
        &[],
        &["loads.mass"],
    );
    rejects(
        "both.toml",
        &format!("mu = 0.3\n{GOOD_CONTACTS}{GOOD_LOADS}[reaction]\nF_R = [0,0,1]\nM_O = [0,0,0]\n"),
        &[],
        &["either"],
    );
    rejects(
        "none.toml",
        &format!("mu = 0.3\n{GOOD_CONTACTS}"),
        &[],
        &["loads", "missing"],
    );
    rejects("missing.toml", "", &[], &["mu"]);
}

#[test]
fn a_missing_file_is_bad_input() {
    let out = steadfast()
        .args(["check", "no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn zero_mass_is_a_valid_and_trivially_stable_load() {
    let dir = tempdir();
    let f = dir.join("zero.toml");
    std::fs::write(
        &f,
        format!("mu = 0.0\n{GOOD_CONTACTS}[loads]\nmass = 0\ncenter_of_mass = [0,0,0]\n"),
    )
    .unwrap();
    let v = json(&["check", f.to_str().unwrap()]);
    assert_eq!(v["potential"]["verdict"], "stable");
}

#[test]
fn case1_percentage_grid_reproduces_the_thesis_36_points_16_stable() {
    let v = json(&[
        "check",
        "scenarios/thesis/case1-torque.toml",
        "--method",
        "grid",
    ]);
    let p = &v["percentage"];
    assert_eq!(p["method"], "grid");
    assert_eq!(p["grid"]["points"], 36);
    assert_eq!(p["grid"]["stable"], 16);
    assert!((p["value"].as_f64().unwrap() - 1600.0 / 36.0).abs() < 1e-9);
    assert_eq!(v["guaranteed"]["verdict"], false);
    assert!(v["guaranteed"]["counterexample"]["normal_forces"].is_array());
}

#[test]
fn case1_exact_percentage_is_31_over_81() {
    let v = json(&["check", "scenarios/thesis/case1-torque.toml"]);
    assert_eq!(v["percentage"]["method"], "exact");
    assert!((v["percentage"]["value"].as_f64().unwrap() - 3100.0 / 81.0).abs() < 1e-9);
    let v = json(&[
        "check",
        "scenarios/thesis/case1-torque.toml",
        "--friction",
        "cone",
    ]);
    let [lo, hi] = [0, 1].map(|k| v["percentage"]["interval"][k].as_f64().unwrap());
    assert!(lo <= hi && hi <= 3100.0 / 81.0 + 1e-9);
}

#[test]
fn monte_carlo_is_reproducible_with_a_seed() {
    let args = [
        "check",
        "scenarios/thesis/case1-torque.toml",
        "--method",
        "monte-carlo",
        "--samples",
        "20000",
        "--seed",
        "7",
    ];
    let (a, b) = (json(&args), json(&args));
    assert_eq!(a["percentage"], b["percentage"]);
    let [lo, hi] = [0, 1].map(|k| a["percentage"]["interval"][k].as_f64().unwrap());
    assert!(lo < 3100.0 / 81.0 && 3100.0 / 81.0 < hi);
}

#[test]
fn percentage_is_unavailable_with_general_normals() {
    let v = json(&["check", "scenarios/thesis/case6-two-face.toml"]);
    assert!(v["percentage"].is_null() && v["guaranteed"].is_null());
    assert!(v["percentage_unavailable"]
        .as_str()
        .unwrap()
        .contains("one plane"));
}

#[test]
fn grid_without_a_spacing_is_bad_input() {
    let out = steadfast()
        .args(["check", "scenarios/thesis/fig4-7.toml", "--method", "grid"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--hs"));
}

#[test]
fn bench_json_rows_have_the_documented_fields() {
    let out = steadfast()
        .args([
            "bench",
            "--contacts",
            "4,8",
            "--friction",
            "pyramid:4,cone",
            "--samples",
            "1",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2 * 2 * 2);
    for r in rows {
        for k in [
            "contacts",
            "friction",
            "mode",
            "path",
            "median_us",
            "setup_us",
        ] {
            assert!(!r[k].is_null(), "{k} missing in {r}");
        }
    }
    let out = steadfast()
        .args(["bench", "--contacts", "3"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

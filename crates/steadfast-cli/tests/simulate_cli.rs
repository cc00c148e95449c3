//! `steadfast simulate`: outcomes, the `--agree` table and its exit codes
//! (0 agree, 3 disagree, 2 bad input).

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

/// Case 1 on its four corners under a torque τ about z, as a file.
fn case1_corners(tau: f64) -> String {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("case1-corners-{tau}.toml"));
    let text = format!(
        "mu = 0.3\nfriction = \"cone\"\n\
         contacts = [{{ position = [0.0, 0.0, 0.0] }}, {{ position = [0.0, 0.06, 0.0] }},\n\
         {{ position = [0.06, 0.06, 0.0] }}, {{ position = [0.06, 0.0, 0.0] }}]\n\
         [loads]\nweight = 1.0\ncenter_of_mass = [0.03, 0.03, 0.03]\nmoments = [[0.0, 0.0, {tau}]]\n"
    );
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

fn run_json(args: &[&str]) -> (i32, serde_json::Value) {
    let out = steadfast()
        .arg("simulate")
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    let v = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!("{e}: {}", String::from_utf8_lossy(&out.stderr));
    });
    (out.status.code().unwrap(), v)
}

#[test]
fn case2_motion_stays_and_agrees() {
    let (code, v) = run_json(&["scenarios/thesis/case2-1c1l.toml", "--agree"]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["kind"], "motion");
    assert_eq!(v["outcome"], "stayed");
    assert!(v["max_tilt_deg"].as_f64().unwrap() < 0.5);
    assert!(v["max_displacement_m"].as_f64().unwrap() < 1e-3);
    assert!(v["max_rotation_deg"].as_f64().unwrap() < 0.5);
    assert_eq!(v["agreement"]["agree"], true);
    let judged = v["agreement"]["instants"].as_array().unwrap();
    assert_eq!(judged.len(), 6);
    assert!(judged.iter().all(|i| i["judgement"] == "agree"));
}

#[test]
fn case3_motion_moves_and_agrees() {
    let (code, v) = run_json(&["scenarios/thesis/case3-2c1l.toml", "--agree"]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["outcome"], "moved");
    assert!(v["moved_at"].as_f64().unwrap() < 0.5);
    assert_eq!(v["agreement"]["instants"][0]["class"], "unstable");
    assert_eq!(v["agreement"]["instants"][0]["judgement"], "agree");
}

#[test]
fn case1_on_four_corners_holds_then_turns() {
    let (code, v) = run_json(&[&case1_corners(0.01), "--agree"]);
    assert_eq!((code, &v["outcome"]), (0, &"stayed".into()), "{v}");
    let (code, v) = run_json(&[&case1_corners(0.02), "--agree"]);
    assert_eq!((code, &v["outcome"]), (0, &"moved".into()), "{v}");
}

/// Too short a run to see an unstable body move is a disagreement: exit 3.
#[test]
fn unstable_body_not_yet_moved_exits_3() {
    let (code, v) = run_json(&[&case1_corners(0.02), "--agree", "--duration", "0.004"]);
    assert_eq!(code, 3, "{v}");
    assert_eq!(v["outcome"], "stayed");
    assert_eq!(v["agreement"]["instants"][0]["judgement"], "disagree");
    let out = steadfast()
        .args([
            "simulate",
            &case1_corners(0.02),
            "--agree",
            "--duration",
            "0.004",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stdout).contains("DISAGREE"));
}

#[test]
fn bad_simulate_input_names_the_flag_and_exits_2() {
    for (args, needle) in [
        (vec!["--dt", "0"], "--dt"),
        (vec!["--duration", "-1"], "--duration"),
        (vec!["--duration", "1e12"], "--duration"),
        (vec!["--grace", "nan"], "--grace"),
    ] {
        let out = steadfast()
            .args(["simulate", "scenarios/thesis/case1-torque.toml"])
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    let out = steadfast()
        .args(["simulate", "scenarios/thesis/case6-two-face.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("contacts["));
}

#[test]
fn a_time_step_not_below_the_simulated_time_or_outside_its_range_is_refused_naming_dt() {
    // It used to report "moved at t = 1e9 s" of a 1 s run.
    let short_case2 = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("case2-short.toml");
    let text = std::fs::read_to_string(root().join("scenarios/thesis/case2-1c1l.toml")).unwrap();
    assert!(text.contains("t_f = 10.0") && text.contains("h = 2.0"));
    std::fs::write(
        &short_case2,
        text.replace("t_f = 10.0", "t_f = 0.05")
            .replace("h = 2.0", "h = 0.01"),
    )
    .unwrap();
    let short_case2 = short_case2.to_string_lossy().into_owned();
    for (file, args, needle) in [
        (
            "scenarios/thesis/case1-torque.toml",
            vec!["--dt", "1e9", "--duration", "1"],
            "1e-6 … 0.1 s",
        ),
        (
            "scenarios/thesis/case1-torque.toml",
            vec!["--dt", "0.05", "--duration", "0.05"],
            "below the duration (0.05 s)",
        ),
        (
            "scenarios/thesis/case1-torque.toml",
            vec!["--dt", "1e-7", "--duration", "0.01"],
            "1e-6 … 0.1 s",
        ),
        // A motion runs over its t_f (0.05 s here): dt must be below it.
        (
            short_case2.as_str(),
            vec!["--dt", "0.08"],
            "below the motion's t_f (0.05 s)",
        ),
    ] {
        let out = steadfast()
            .args(["simulate", file])
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--dt:"), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

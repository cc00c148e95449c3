//! `steadfast analyze` on URDF robots: output of the I-Cubes shape with
//! joint names, joint motions from a CSV file, the I-Cubes catalogue as URDF
//! against the built-in model, and bad input (exit 2 naming the joint).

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

fn run(args: &[&str]) -> (i32, String, String) {
    let out = steadfast().args(args).output().unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(file: &str) -> serde_json::Value {
    let (code, out, err) = run(&["analyze", file, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

fn tmp(name: &str, text: &str) -> String {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn arm_urdf() -> String {
    root()
        .join("scenarios/urdf/arm/box-arm.urdf")
        .canonicalize()
        .unwrap()
        .display()
        .to_string()
}

#[test]
fn snake_json_has_the_analyze_shape_with_joint_names() {
    let v = json("scenarios/urdf/snake/lift-head.toml");
    assert_eq!(
        v["joints"],
        serde_json::json!(["j1_pitch", "j2_yaw", "j3_pitch", "j4_yaw"])
    );
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 101);
    for s in steps {
        assert_eq!(s["theta"].as_array().unwrap().len(), 4);
        for key in [
            "t",
            "F_R",
            "M_O",
            "potential",
            "percentage",
            "guaranteed",
            "class",
        ] {
            assert!(s.get(key).is_some(), "{key}");
        }
    }
    // At rest the ground carries the weight, 5 × 0.2 kg × 9.81.
    assert!((steps[0]["F_R"][2].as_f64().unwrap() - 9.81).abs() < 1e-9);
    assert_eq!(v["contacts"].as_array().unwrap().len(), 4);
    assert!(!v["intervals"].as_array().unwrap().is_empty());
    assert_eq!(v["executable"], true);
}

#[test]
fn csv_output_has_one_column_per_joint_name() {
    let (code, out, err) = run(&[
        "analyze",
        "scenarios/urdf/arm/reach-and-lift.toml",
        "--format",
        "csv",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        out.lines().next().unwrap(),
        "t,lift,shoulder_yaw,shoulder_pitch,elbow,F_Rx,F_Ry,F_Rz,M_Ox,M_Oy,M_Oz,potential,percentage,guaranteed,class"
    );
    let (code, out, _) = run(&["analyze", "scenarios/urdf/arm/reach-and-lift.toml"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("shoulder_pitch") && out.contains("executable: yes"),
        "{out}"
    );
}

#[test]
fn a_faster_arm_move_is_not_executable() {
    let text = std::fs::read_to_string(root().join("scenarios/urdf/arm/reach-and-lift.toml"))
        .unwrap()
        .replace("t_f = 2.0", "t_f = 1.0")
        .replace("box-arm.urdf", &arm_urdf());
    let v = json(&tmp("arm-fast.toml", &text));
    assert_eq!(v["executable"], false);
    assert!(v["intervals"]
        .as_array()
        .unwrap()
        .iter()
        .any(|i| i["class"] == "unstable"));
}

#[test]
fn joint_motions_can_come_from_a_csv_file() {
    let csv = "# t, then one column per joint\nt,lift,shoulder_yaw,shoulder_pitch,elbow\n0,0,0,1.1,1.2\n1,0.05,0.2,0.5,0.6\n2,0.12,0.5,-0.2,0.1\n";
    let csv_path = tmp("arm-q.csv", csv);
    let sc = format!(
        "mu = 0.4\ncontacts = \"geometry\"\n[robot]\nurdf = {:?}\n[discretisation]\nh = 0.5\n[motion]\ncsv = {:?}\ninterpolation = \"linear\"\n",
        arm_urdf(),
        csv_path
    );
    let v = json(&tmp("arm-csv.toml", &sc));
    let steps = v["steps"].as_array().unwrap();
    // t_f from the last sample; the samples are met at their instants.
    assert_eq!(steps.len(), 5);
    assert_eq!(steps[2]["t"], 1.0);
    assert_eq!(steps[2]["theta"], serde_json::json!([0.05, 0.2, 0.5, 0.6]));
    // A column that is not a joint, a short row.
    let bad = tmp("arm-q-bad.csv", &csv.replace("elbow", "wrist"));
    let (code, _, err) = run(&[
        "analyze",
        &tmp("arm-csv-bad.toml", &sc.replace(&csv_path, &bad)),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("motion.wrist: is not a joint"), "{err}");
    let short = tmp(
        "arm-q-short.csv",
        &csv.replace("1,0.05,0.2,0.5,0.6", "1,0.05,0.2"),
    );
    let (code, _, err) = run(&[
        "analyze",
        &tmp("arm-csv-short.toml", &sc.replace(&csv_path, &short)),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("arm-q-short.csv:4:1: expected 5 numbers"),
        "{err}"
    );
}

#[test]
fn bad_urdf_input_exits_2_naming_the_joint() {
    let text =
        std::fs::read_to_string(root().join("scenarios/urdf/arm/reach-and-lift.toml")).unwrap();
    let urdf = std::fs::read_to_string(arm_urdf()).unwrap();
    let floating = tmp(
        "arm-floating.urdf",
        &urdf.replace(
            r#"name="elbow" type="revolute""#,
            r#"name="elbow" type="floating""#,
        ),
    );
    let (code, _, err) = run(&[
        "analyze",
        &tmp(
            "arm-floating.toml",
            &text.replace("box-arm.urdf", &floating),
        ),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("robot.urdf: joint \"elbow\" (line 59)")
            && err.contains("`floating` is not supported"),
        "{err}"
    );
    let missing = text
        .replace("[motion.elbow]", "[motion.elbow_typo]")
        .replace("box-arm.urdf", &arm_urdf());
    let (code, _, err) = run(&["analyze", &tmp("arm-missing.toml", &missing)]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("motion.elbow_typo: is not a joint"), "{err}");
    let (code, _, err) = run(&[
        "analyze",
        &tmp(
            "arm-nofile.toml",
            &text.replace("box-arm.urdf", "nowhere.urdf"),
        ),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("robot.urdf:") && err.contains("cannot read"),
        "{err}"
    );
}

#[test]
fn icubes_case3_as_urdf_analyses_like_the_thesis_file() {
    let a = json("scenarios/thesis/case3-2c1l.toml");
    let b = json("scenarios/urdf/icubes/case3.toml");
    let (sa, sb) = (
        a["steps"].as_array().unwrap(),
        b["steps"].as_array().unwrap(),
    );
    assert_eq!(sa.len(), sb.len());
    for (x, y) in sa.iter().zip(sb) {
        for key in ["F_R", "M_O"] {
            for k in 0..3 {
                let (p, q) = (x[key][k].as_f64().unwrap(), y[key][k].as_f64().unwrap());
                assert!((p - q).abs() < 1e-9, "{key}: {p} vs {q}");
            }
        }
        assert_eq!(x["class"], y["class"]);
    }
    assert_eq!(
        a["intervals"].as_array().unwrap().len(),
        b["intervals"].as_array().unwrap().len()
    );
    assert_eq!(a["executable"], b["executable"]);
}

#[test]
fn report_pages_a_urdf_motion() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("urdf-report");
    let (code, _, err) = run(&[
        "report",
        "scenarios/urdf/snake/lift-head.toml",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(
        page.contains("j3_pitch"),
        "joint names head the instants table"
    );
}

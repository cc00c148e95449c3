//! `steadfast region`: on every shipped static scenario, on a motion at an
//! instant (`--at T`: thesis Case 3 at several instants, where the CoM
//! inside the region must be exactly `analyze`'s potential verdict), and
//! the errors that name `--at`.

use assert_cmd::Command;
use serde_json::Value;

use crate::support::{root, shipped};

fn steadfast(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("steadfast")
        .unwrap()
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = steadfast(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn refused(args: &[&str]) -> String {
    let out = steadfast(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// The signed distance (m, positive inside) of the point `p` (3-D) from the
/// boundary of the region's polygon, along its axes; `None` unless the
/// region is a polygon of at least three vertices.
fn depth_inside(region: &Value, p: [f64; 3]) -> Option<f64> {
    let axes = region["axes"].as_array()?;
    let proj = |c: [f64; 3]| {
        let a = |k: usize| (0..3).map(|i| f(&axes[k][i]) * c[i]).sum::<f64>();
        [a(0), a(1)]
    };
    let vs: Vec<[f64; 2]> = region["vertices"]
        .as_array()?
        .iter()
        .map(|v| proj([0, 1, 2].map(|i| f(&v["com"][i]))))
        .collect();
    if vs.len() < 3 {
        return None;
    }
    let q = proj(p);
    let mut depth = f64::INFINITY;
    for k in 0..vs.len() {
        let (a, b) = (vs[k], vs[(k + 1) % vs.len()]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len = ex.hypot(ey);
        // Counter-clockwise: inside is to the left of each edge.
        depth = depth.min((ex * (q[1] - a[1]) - ey * (q[0] - a[0])) / len);
    }
    Some(depth)
}

#[test]
fn region_runs_on_every_shipped_static_scenario_with_loads() {
    let mut ran = 0;
    for p in shipped() {
        let text = std::fs::read_to_string(&p).unwrap();
        let s = p.to_string_lossy().into_owned();
        if text.contains("[robot") || s.contains("/planning/") || s.contains("/urdf/") {
            continue;
        }
        if text.contains("[reaction]") {
            assert!(refused(&["region", &s]).contains("not `reaction`"), "{s}");
            continue;
        }
        let out = json(&["region", &s, "--format", "json"]);
        assert!(out.get("at").is_none(), "{s}");
        let kind = out["equilibrium"]["kind"].as_str().unwrap();
        assert!(
            ["polygon", "empty", "unbounded"].contains(&kind),
            "{s}: {kind}"
        );
        ran += 1;
    }
    assert!(ran >= 3, "{ran}");
}

#[test]
fn case3_at_each_instant_has_its_com_inside_the_region_exactly_when_analyze_finds_it_stable() {
    let file = "scenarios/thesis/case3-2c1l.toml";
    // The instants of `analyze --step 0.5` (0, 0.5, …, 10 s).
    let analysis = json(&[
        "analyze",
        file,
        "--potential-only",
        "--step",
        "0.5",
        "--format",
        "json",
    ]);
    let instants = analysis["steps"].as_array().unwrap();
    assert_eq!(instants.len(), 21);
    let mut inside = 0;
    for inst in instants.iter().step_by(3) {
        let t = f(&inst["t"]);
        let stable = inst["potential"].as_str() == Some("stable");
        let out = json(&["region", file, "--at", &t.to_string(), "--format", "json"]);
        assert_eq!(f(&out["at"]["t"]), t);
        let loads = &out["at"]["loads"];
        // The motion's load at T: the robot's whole mass (2 cubes, 1 link).
        assert!((f(&loads["mass"]) - 0.605).abs() < 1e-12, "{loads}");
        let com = [0, 1, 2].map(|i| f(&loads["center_of_mass"][i]));
        let region = &out["equilibrium"];
        assert_eq!(region["kind"], "polygon", "t = {t}");
        let depth = depth_inside(region, com).unwrap();
        // Away from the boundary (t ≈ 5.908 s) the two must agree.
        assert!(depth.abs() > 1e-4, "t = {t}: depth {depth}");
        assert_eq!(depth > 0.0, stable, "t = {t}: depth {depth} m");
        inside += usize::from(stable);
        // Every vertex's forces hold the load there: they sum to the weight
        // and the inertial force (F_R of eq. 4.1).
        let fz_need =
            -(f(&loads["forces"][0]["force"][2]) + f(&loads["mass"]) * f(&loads["gravity"][2]));
        for v in region["vertices"].as_array().unwrap() {
            let fz: f64 = v["forces"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| f(&c[2]))
                .sum();
            assert!(
                (fz - fz_need).abs() < 1e-9 * fz_need,
                "t = {t}: {fz} vs {fz_need}"
            );
        }
    }
    // Case 3 is unstable before 5.9 s and stable after (thesis §6.5).
    assert!(inside >= 2 && inside <= 5, "{inside}");
}

#[test]
fn a_urdf_motion_at_an_instant_has_a_region() {
    let out = json(&[
        "region",
        "scenarios/urdf/icubes/case3.toml",
        "--at",
        "7.5",
        "--format",
        "json",
    ]);
    assert_eq!(out["equilibrium"]["kind"], "polygon");
    let com = [0, 1, 2].map(|i| f(&out["at"]["loads"]["center_of_mass"][i]));
    assert!(depth_inside(&out["equilibrium"], com).unwrap() > 0.0);
}

#[test]
fn at_is_named_when_the_file_is_static_the_motion_has_no_instant_or_t_is_outside_it() {
    let e = refused(&["region", "scenarios/thesis/case1-torque.toml", "--at", "1"]);
    assert!(e.starts_with("error: --at:") && e.contains("static"), "{e}");
    let e = refused(&["region", "scenarios/thesis/case3-2c1l.toml"]);
    assert!(e.starts_with("error: --at:") && e.contains("motion"), "{e}");
    for t in ["-0.5", "10.001", "NaN"] {
        let e = refused(&["region", "scenarios/thesis/case3-2c1l.toml", "--at", t]);
        assert!(
            e.starts_with("error: --at:") && e.contains("[0, 10] s"),
            "{t}: {e}"
        );
    }
}

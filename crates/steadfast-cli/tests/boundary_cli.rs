//! `check` on a load on the boundary of potential stability: within the
//! tolerance band of the boundary the answer is an explicit boundary or
//! unknown with the measured margin. Case 1 at its μ_min = √2/6
//! under pyramid:4 says so in the table and carries the signed margin and
//! the band in the JSON; at μ = 0.3 neither appears.

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Case 1 (`scenarios/thesis/case1-torque.toml`) with its μ replaced.
fn case1_with_mu(mu: f64, tag: &str) -> PathBuf {
    let text = std::fs::read_to_string(root().join("scenarios/thesis/case1-torque.toml")).unwrap();
    let text = text.replace("mu = 0.3\n", &format!("mu = {mu:?}\n"));
    assert!(text.contains(&format!("mu = {mu:?}")));
    let dir = std::env::temp_dir().join(format!("steadfast-boundary-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("case1.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn check(path: &PathBuf, json: bool) -> String {
    let mut cmd = Command::cargo_bin("steadfast").unwrap();
    cmd.arg("check")
        .arg(path)
        .args(["--method", "monte-carlo", "--samples", "500"]);
    if json {
        cmd.args(["--format", "json"]);
    }
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn check_reports_case1_at_its_mu_min_on_the_boundary_with_the_measured_margin() {
    let path = case1_with_mu(2f64.sqrt() / 6.0, "on");
    let table = check(&path, false);
    assert!(table.contains("potential  ON THE BOUNDARY"), "{table}");
    assert!(
        table.contains("boundary   measured margin") && table.contains("within the band"),
        "{table}"
    );
    let v: serde_json::Value = serde_json::from_str(&check(&path, true)).unwrap();
    let b = &v["boundary"];
    let (m, band) = (b["margin"].as_f64().unwrap(), b["band"].as_f64().unwrap());
    assert_eq!(b["within_band"], serde_json::Value::Bool(true), "{v}");
    assert!(m.abs() <= band && band <= 1e-6, "{b}");
    std::fs::remove_dir_all(path.parent().unwrap()).unwrap();
}

#[test]
fn check_has_no_boundary_entry_clear_of_the_boundary() {
    let path = case1_with_mu(0.3, "off");
    let table = check(&path, false);
    assert!(
        !table.contains("BOUNDARY") && !table.contains("boundary   "),
        "{table}"
    );
    let v: serde_json::Value = serde_json::from_str(&check(&path, true)).unwrap();
    assert!(v.get("boundary").is_none(), "{v}");
    std::fs::remove_dir_all(path.parent().unwrap()).unwrap();
}

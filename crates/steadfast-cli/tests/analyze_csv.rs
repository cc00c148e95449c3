//! `analyze` with a joint trajectory sampled in a CSV file.

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Case 3 with its quintic replaced by `csv = "theta.csv"`, in a fresh folder.
fn case3_with_csv(tag: &str, csv: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("steadfast-csv-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(root().join("scenarios/thesis/case3-2c1l.toml")).unwrap();
    let quintic = "[[motion]]\nkind = \"quintic\"\nq0 = 0.0\nqf = -1.5707963267948966\nt_f = 10.0";
    assert!(text.contains(quintic), "the Case 3 file changed");
    let text = text.replace(
        quintic,
        "[[motion]]\ncsv = \"theta.csv\"\ninterpolation = \"cubic\"",
    );
    std::fs::write(dir.join("case3.toml"), text).unwrap();
    std::fs::write(dir.join("theta.csv"), csv).unwrap();
    dir.join("case3.toml")
}

/// The thesis' quintic θ₂(t) (eq. 5.32) sampled every 0.1 s.
fn quintic_csv() -> String {
    let mut s = String::from("t,q\n# eq. (5.32), q0 = 0, qf = -pi/2, t_f = 10 s\n");
    for k in 0..=100 {
        let t = k as f64 * 0.1;
        let u = t / 10.0;
        let q =
            -std::f64::consts::FRAC_PI_2 * (10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5));
        s += &format!("{t},{q}\n");
    }
    s
}

#[test]
fn a_cubic_through_csv_samples_of_the_quintic_finds_the_same_boundary() {
    let f = case3_with_csv("ok", &quintic_csv());
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .args(["analyze", f.to_str().unwrap(), "--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let t = v["intervals"][0]["to"].as_f64().unwrap();
    assert_eq!(v["intervals"][0]["class"], "unstable");
    assert!((t - 5.90784).abs() < 1e-3, "{t}");
}

#[test]
fn a_bad_csv_row_names_the_file_and_line() {
    let f = case3_with_csv("bad", "t,q\n0,0\n1,oops\n");
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .args(["analyze", f.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("theta.csv:3"), "{err}");
}

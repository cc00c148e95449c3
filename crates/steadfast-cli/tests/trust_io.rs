//! Input and output: every input that scales work has a limit
//! checked before allocating, both scenario formats follow one set of rules,
//! and output files are replaced atomically, with I/O failures exiting 1.

use std::path::{Path, PathBuf};
use std::process::Output;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn thesis(name: &str) -> String {
    root()
        .join("scenarios/thesis")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

/// A fresh folder per test.
fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("steadfast-trust-io-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> Output {
    Command::cargo_bin("steadfast")
        .unwrap()
        .args(args)
        .output()
        .unwrap()
}

/// Asserts exit `code`, no panic, and every needle in stderr.
fn fails_with(out: &Output, code: i32, needles: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "`{n}` not in: {err}");
    }
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let f = dir.join(name);
    std::fs::write(&f, text).unwrap();
    f.to_string_lossy().into_owned()
}

fn case(name: &str) -> String {
    std::fs::read_to_string(thesis(name)).unwrap()
}

/// Case 3 (a motion) with its discretisation replaced by `disc`.
fn case3_with(dir: &Path, disc: &str) -> String {
    let text = case("case3-2c1l.toml");
    let old = "[discretisation]\nh = 2.0";
    assert!(text.contains(old), "the Case 3 file changed");
    let start = text.find(old).unwrap();
    let end = start + text[start..].find("\n\n").unwrap();
    let text = format!("{}[discretisation]\n{disc}{}", &text[..start], &text[end..]);
    write(dir, "case3.toml", &text)
}

// ---- bounded resources ----------------------------------------------------

#[test]
fn a_pyramid_with_thousands_of_faces_is_refused_before_allocating() {
    for model in [
        "pyramid:4000",
        "outer:1000000000",
        "pyramid:99999999999999999999999",
    ] {
        let out = run(&["check", &thesis("case1-torque.toml"), "--friction", model]);
        fails_with(&out, 2, &["friction", "at most 256 pyramid faces"]);
    }
    let d = dir("faces");
    let text = case("case1-torque.toml").replace("friction = \"pyramid:4\"", "");
    let f = write(
        &d,
        "f.toml",
        &format!("friction = \"pyramid:4000\"\n{text}"),
    );
    fails_with(&run(&["check", &f]), 2, &["friction", "at most 256"]);
}

#[test]
fn a_huge_n_d_is_refused_naming_the_field() {
    let d = dir("nd");
    let f = case3_with(&d, "n_d = 100000000000\nt_f = 10.0");
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["discretisation.n_d", "at most 1000000 intervals"],
    );
}

#[test]
fn a_tiny_step_is_refused_before_allocating() {
    let out = run(&["analyze", &thesis("case3-2c1l.toml"), "--step", "1e-7"]);
    fails_with(
        &out,
        2,
        &["discretisation.h", "more than 1000000 intervals"],
    );
}

#[test]
fn too_many_monte_carlo_samples_are_refused() {
    let out = run(&[
        "check",
        &thesis("case1-torque.toml"),
        "--method",
        "monte-carlo",
        "--samples",
        "10000000000",
    ]);
    fails_with(&out, 2, &["--samples", "at most 100000000"]);
}

#[test]
fn an_endless_input_file_is_read_only_up_to_the_limit() {
    fails_with(
        &run(&["check", "/dev/zero"]),
        2,
        &["/dev/zero", "16 MiB limit"],
    );
    fails_with(&run(&["analyze", "/dev/zero"]), 2, &["16 MiB limit"]);
}

#[test]
fn more_contacts_than_the_limit_are_refused_naming_the_field() {
    let d = dir("contacts");
    let mut text = String::from("mu = 0.5\n");
    for k in 0..100_001 {
        let (x, y) = ((k % 400) as f64 * 0.01, (k / 400) as f64 * 0.01);
        text += &format!("[[contacts]]\nposition = [{x}, {y}, 0.0]\n");
    }
    text += "[loads]\nweight = 1.0\ncenter_of_mass = [1.0, 1.0, 0.1]\n";
    let f = write(&d, "many.toml", &text);
    fails_with(
        &run(&["check", &f]),
        2,
        &["contacts", "at most 100000 contacts"],
    );
}

#[test]
fn the_contact_limit_leaves_room_for_ten_thousand_contacts() {
    const { assert!(steadfast::limits::MAX_CONTACTS >= 10_000) };
}

#[test]
fn a_motion_chain_longer_than_the_limit_is_refused() {
    let d = dir("chain");
    let mut text = case("case3-2c1l.toml");
    for _ in 0..1000 {
        text += "\n[[robot.active]]\njoint = { alpha = 0.0 }\n[[robot.active.bodies]]\n\
                 mass = 0.1\ncenter_of_mass = [0.03, 0.0, 0.03]\n\
                 inertia = { kind = \"box\", dims = [0.06, 0.06, 0.06] }\n";
    }
    let f = write(&d, "chain.toml", &text);
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["robot.active", "at most 1000 active body systems"],
    );
}

// ---- input holes ---------------------------------------------------------

#[test]
fn a_toml_array_longer_than_its_field_is_an_error() {
    let d = dir("long-toml");
    let text = case("case6-two-face.toml").replacen(
        "position = [0.0, 0.0, 0.0]",
        "position = [0.0, 0.0, 0.0, \"junk\", [1, 2]]",
        1,
    );
    let f = write(&d, "long.toml", &text);
    fails_with(
        &run(&["check", &f]),
        2,
        &["contacts[0].position", "too many elements (5)"],
    );
}

#[test]
fn json_and_toml_give_the_same_message_for_a_long_array() {
    let d = dir("long-json");
    let f = write(
        &d,
        "long.json",
        r#"{"mu": 0.3, "contacts": [{"position": [0, 0, 0, "junk", [1, 2]]},
            {"position": [0, 0.06, 0]}, {"position": [0.06, 0.06, 0]}],
            "loads": {"weight": 1.0, "center_of_mass": [0.02, 0.02, 0.03]}}"#,
    );
    let out = run(&["check", &f]);
    fails_with(
        &out,
        2,
        &[
            "long.json:",
            "contacts[0].position",
            "too many elements (5)",
        ],
    );
    assert!(!String::from_utf8_lossy(&out.stderr).contains("trailing characters"));
    let short = write(
        &d,
        "short.json",
        r#"{"mu": 0.3, "contacts": [{"position": [0, 0]}]}"#,
    );
    fails_with(
        &run(&["check", &short]),
        2,
        &["contacts[0].position", "expected an array of length 3"],
    );
}

#[test]
fn text_after_a_json_document_is_an_error_with_its_line() {
    let d = dir("trail");
    let json = r#"{"mu": 0.3, "contacts": [{"position": [0, 0, 0]},
        {"position": [0, 0.06, 0]}, {"position": [0.06, 0.06, 0]}],
        "loads": {"weight": 1.0, "center_of_mass": [0.02, 0.02, 0.03]}}"#;
    let f = write(&d, "ok.json", json);
    assert!(run(&["check", &f]).status.success());
    let f = write(&d, "trail.json", &format!("{json}\nxyz\n"));
    fails_with(
        &run(&["check", &f]),
        2,
        &["trail.json:4:", "unexpected text after the JSON document"],
    );
}

#[test]
fn a_negative_h_s_in_a_file_is_rejected_whatever_the_method() {
    let d = dir("hs-file");
    let text = case("case1-torque.toml");
    assert!(text.contains("\nh_s = 0.1 "), "the Case 1 file changed");
    let text = text.replacen("\nh_s = 0.1 ", "\nh_s = -0.5 ", 1);
    let f = write(&d, "neg.toml", &text);
    for method in ["auto", "exact", "grid", "monte-carlo"] {
        fails_with(
            &run(&["check", &f, "--method", method]),
            2,
            &["h_s", "must be a positive number"],
        );
    }
}

#[test]
fn a_negative_hs_flag_is_rejected_whatever_the_method() {
    for method in ["auto", "exact", "grid", "monte-carlo"] {
        let out = run(&[
            "check",
            &thesis("case1-torque.toml"),
            "--method",
            method,
            "--hs",
            "-0.01",
        ]);
        fails_with(&out, 2, &["--hs", "must be a positive number"]);
    }
}

#[test]
fn independent_errors_exit_2_under_every_method() {
    for method in ["auto", "exact", "grid", "monte-carlo"] {
        for (ind, needle) in [
            ("0", "numbered 1 … 5"),
            ("99", "numbered 1 … 5"),
            ("1", "n_c − 3 = 2"),
            ("1,99", "numbered 1 … 5"),
            ("1,1", "named twice"),
        ] {
            let out = run(&[
                "check",
                &thesis("case1-torque.toml"),
                "--method",
                method,
                "--hs",
                "0.01",
                "--independent",
                ind,
            ]);
            fails_with(&out, 2, &["--independent", needle]);
        }
        let out = run(&[
            "analyze",
            &thesis("case3-2c1l.toml"),
            "--method",
            method,
            "--hs",
            "0.05",
            "--independent",
            "99",
        ]);
        fails_with(&out, 2, &["--independent"]);
    }
    let ok = run(&[
        "check",
        &thesis("case1-torque.toml"),
        "--method",
        "monte-carlo",
        "--independent",
        "4,5",
    ]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
}

/// Case 3 with its quintic replaced by `csv = "theta.csv"`.
fn case3_with_csv(d: &Path, csv: &str) -> String {
    let text = case("case3-2c1l.toml");
    let quintic = "[[motion]]\nkind = \"quintic\"\nq0 = 0.0\nqf = -1.5707963267948966\nt_f = 10.0";
    assert!(text.contains(quintic), "the Case 3 file changed");
    let text = text.replace(
        quintic,
        "[[motion]]\ncsv = \"theta.csv\"\ninterpolation = \"linear\"",
    );
    write(d, "theta.csv", csv);
    write(d, "case3.toml", &text)
}

#[test]
fn csv_comment_lines_may_come_before_the_header_and_after_values() {
    let d = dir("csv-comments");
    let f = case3_with_csv(
        &d,
        "# theta_2 of Case 3\n\n# columns:\nt, q\n0, 0 # start\n5, -0.7\n# middle\n10, -1.5707963267948966\n",
    );
    let out = run(&["analyze", &f, "--potential-only"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn nan_or_non_increasing_csv_rows_name_the_file_and_line() {
    let d = dir("csv-bad");
    let f = case3_with_csv(&d, "t,q\n0,0\n1,NaN\n2,1\n");
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["theta.csv:3", "q must be a finite"],
    );
    let f = case3_with_csv(&d, "t,q\n0,0\nnan,0\n");
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["theta.csv:3", "t must be a finite"],
    );
    let f = case3_with_csv(&d, "t,q\n# c\n0,0\n2,0\n2,1\n");
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["theta.csv:5", "strictly increasing"],
    );
    // A line that is half numbers is not a header.
    let f = case3_with_csv(&d, "1,abc\n2,0\n3,0\n");
    fails_with(&run(&["analyze", &f]), 2, &["theta.csv:1"]);
}

#[test]
fn a_csv_trajectory_lifting_before_t_zero_is_not_called_executable() {
    let d = dir("csv-before-zero");
    // The whole lift happens at t < 0; cut at t = 0 it would look at rest.
    let f = case3_with_csv(&d, "t,q\n-10,0\n-5,-0.7\n-1,-1.5707963267948966\n");
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["theta.csv:2", "before t = 0", "shift the times"],
    );
    // The same samples inline, in JSON, meet the library's check.
    let text = case("case3-2c1l.toml");
    let quintic = "[[motion]]\nkind = \"quintic\"\nq0 = 0.0\nqf = -1.5707963267948966\nt_f = 10.0";
    let text = text.replace(
        quintic,
        "[[motion]]\nkind = \"samples\"\ninterpolation = \"linear\"\n\
         samples = [[-10, 0], [-5, -0.7], [-1, -1.5707963267948966]]",
    );
    let f = write(&d, "inline.toml", &text);
    fails_with(
        &run(&["analyze", &f]),
        2,
        &["motion[0].samples[0].t", "before t = 0"],
    );
}

// ---- output ----------------------------------------------------------------

#[test]
fn a_failing_stdout_exits_non_zero() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = std::process::Command::new(assert_cmd::cargo::cargo_bin("steadfast"))
        .args(["check", &thesis("case1-torque.toml")])
        .stdout(full)
        .output()
        .unwrap();
    fails_with(&out, 1, &["standard output", "No space left"]);
}

#[test]
fn an_unwritable_plot_path_exits_1_naming_the_path() {
    let d = dir("plot-path");
    write(&d, "a-file", "x");
    let target = d.join("a-file/fig.svg");
    let out = run(&["plot", "efficiency", "-o", target.to_str().unwrap()]);
    fails_with(&out, 1, &["a-file/fig.svg", "cannot write"]);
    let out = run(&["plot", "efficiency", "-o", "/dev/full"]);
    fails_with(&out, 1, &["/dev/full", "No space left"]);
}

#[test]
fn a_report_into_a_file_path_exits_1_naming_it() {
    let d = dir("report-path");
    let f = write(&d, "a-file", "x");
    let out = run(&["report", &thesis("case1-torque.toml"), "-o", &f]);
    fails_with(&out, 1, &["a-file", "cannot create"]);
}

/// Files in `d` whose names end in `.tmp`.
fn temps(d: &Path) -> Vec<String> {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect()
}

#[test]
fn an_existing_report_survives_a_full_disk_and_no_temp_file_is_left() {
    let d = dir("report-full");
    let out_dir = d.join("rep");
    let out = run(&[
        "report",
        &thesis("case1-torque.toml"),
        "-o",
        out_dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read(out_dir.join("report.html")).unwrap();
    let json = std::fs::read(out_dir.join("result.json")).unwrap();
    // A file size limit of 8 kB (SIGXFSZ ignored) fails writes as a full
    // disk does, part way through report.html.
    let script = format!(
        "trap '' XFSZ; ulimit -f 8; exec '{}' report '{}' -o '{}'",
        assert_cmd::cargo::cargo_bin("steadfast").display(),
        thesis("case6-two-face.toml"),
        out_dir.display()
    );
    let out = std::process::Command::new("bash")
        .args(["-c", &script])
        .output()
        .unwrap();
    fails_with(&out, 1, &["report.html", "cannot write"]);
    assert_eq!(std::fs::read(out_dir.join("report.html")).unwrap(), html);
    assert_eq!(std::fs::read(out_dir.join("result.json")).unwrap(), json);
    assert!(temps(&out_dir).is_empty(), "{:?}", temps(&out_dir));
}

#[test]
fn a_plot_replaces_an_existing_file_only_when_complete() {
    let d = dir("plot-full");
    let svg = d.join("fig.svg");
    std::fs::write(&svg, "old").unwrap();
    let script = format!(
        "trap '' XFSZ; ulimit -f 4; exec '{}' plot efficiency -o '{}'",
        assert_cmd::cargo::cargo_bin("steadfast").display(),
        svg.display()
    );
    let out = std::process::Command::new("bash")
        .args(["-c", &script])
        .output()
        .unwrap();
    fails_with(&out, 1, &["fig.svg", "cannot write"]);
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), "old");
    assert!(temps(&d).is_empty(), "{:?}", temps(&d));
    let out = run(&["plot", "efficiency", "-o", svg.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

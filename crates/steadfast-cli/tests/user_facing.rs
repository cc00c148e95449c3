//! What a user sees: contact numbers, flag names in messages, column names,
//! printed numbers, which command reads which scenario, labels, where notes
//! go, refused flags, legends and help texts.

use std::path::{Path, PathBuf};

use crate::support::steadfast as run;

fn stdout(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout(args)).unwrap()
}

/// Standard error of a run that must fail as bad input (exit code 2).
fn refused(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

const CASE1: &str = "scenarios/thesis/case1-torque.toml";
const CASE3: &str = "scenarios/thesis/case3-2c1l.toml";

#[test]
fn json_numbers_contacts_from_1_like_the_flags_and_tables() {
    let v = json(&["check", CASE1, "--format", "json"]);
    // The thesis' independent forces of Case 1 are F_z4 and F_z5.
    assert_eq!(
        v["percentage"]["plot"]["independent"],
        serde_json::json!([4, 5])
    );
    let v = json(&[
        "check",
        CASE1,
        "--method",
        "monte-carlo",
        "--samples",
        "500",
        "--format",
        "json",
    ]);
    assert_eq!(
        v["percentage"]["samples"]["independent"],
        serde_json::json!([4, 5])
    );
    let v = json(&["check", CASE1, "--independent", "1,2", "--format", "json"]);
    assert_eq!(
        v["percentage"]["plot"]["independent"],
        serde_json::json!([1, 2])
    );
}

#[test]
fn a_bad_independent_contact_is_named_by_its_1_based_number() {
    let err = refused(&["check", CASE1, "--independent", "2,9"]);
    assert!(err.contains("contact 9 is out of range"), "{err}");
    assert!(err.contains("numbered 1 … 5"), "{err}");
}

/// A static scenario with `n` contacts on a circle, under its weight.
fn ring(n: usize) -> PathBuf {
    let mut s =
        String::from("mu = 0.5\n[loads]\nweight = 1.0\ncenter_of_mass = [0.0, 0.0, 0.05]\n");
    for k in 0..n {
        let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
        s += &format!(
            "[[contacts]]\nposition = [{}, {}, 0.0]\n",
            0.05 * a.cos(),
            0.05 * a.sin()
        );
    }
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("ring{n}.toml"));
    std::fs::write(&path, s).unwrap();
    path
}

#[test]
fn the_exact_method_beyond_its_reach_suggests_the_monte_carlo_flag_as_spelt() {
    // Exact volumes reach n_z = 7 (n_c = 10); 11 contacts are beyond.
    let file = ring(11);
    let err = refused(&["check", file.to_str().unwrap(), "--method", "exact"]);
    assert!(err.contains("`monte-carlo`"), "{err}");
    assert!(!err.contains("monte_carlo"), "{err}");
}

#[test]
fn csv_names_the_joint_angles_as_the_table_does() {
    let csv = stdout(&["analyze", CASE3, "--format", "csv"]);
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t,theta_2,F_Rx"), "{header}");
    let table = stdout(&["analyze", CASE3]);
    assert!(table.contains("θ_2 (rad)"), "{table}");
}

#[test]
fn rounding_noise_is_not_printed_as_a_number() {
    // Case 1's F_R = (0, 0, 1) N came out as (−0, −0, 1).
    let text = stdout(&["check", CASE1, "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for k in 0..3 {
        let x = v["loads"]["F_R"][k].as_f64().unwrap();
        assert!(x == 0.0 || x == 1.0);
        assert!(x.is_sign_positive(), "F_R[{k}] = {x}");
    }
    // The witness table of Case 1 printed P5's friction as ±1e-17 N.
    let table = stdout(&["check", CASE1]);
    let p5 = table
        .lines()
        .find(|l| l.trim_start().starts_with("P5"))
        .unwrap();
    assert!(!p5.contains("e-1"), "{p5}");
    // Case 3 is a planar motion: F_Ry ≡ 0, printed as 0, not ±1.97e-19.
    let csv = stdout(&["analyze", CASE3, "--format", "csv"]);
    for line in csv.lines().skip(1) {
        let f_ry = line.split(',').nth(3).unwrap();
        assert_eq!(f_ry, "0", "{line}");
    }
    // No "-0" tick on the motion plot.
    let svg = stdout(&["plot", "motion", CASE3]);
    let texts: Vec<&str> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| t.split('>').nth(1))
        .map(|t| t.split('<').next().unwrap().trim())
        .collect();
    assert!(
        !texts.iter().any(|t| *t == "-0" || *t == "-0.0"),
        "{texts:?}"
    );
}

#[test]
fn durations_are_printed_in_a_fitting_unit() {
    use steadfast_bench::duration;
    assert_eq!(duration(814_094.216), "814.1 ms");
    assert_eq!(duration(12.3456), "12.35 µs");
    assert_eq!(duration(2_500_000.0), "2.500 s");
    assert_eq!(duration(0.5), "0.500 µs");
}

#[test]
fn each_command_names_the_other_for_the_other_kind_of_scenario() {
    let err = refused(&["analyze", CASE1]);
    assert!(err.contains("a static scenario"), "{err}");
    assert!(err.contains("use `steadfast check`"), "{err}");
    assert!(!err.contains("unknown field"), "{err}");
    for cmd in [vec!["check", CASE3], vec!["plot", "region", CASE3]] {
        let err = refused(&cmd);
        assert!(err.contains("a motion scenario"), "{err}");
        assert!(err.contains("use `steadfast analyze`"), "{err}");
    }
}

#[test]
fn potential_only_calls_a_potentially_stable_interval_stable_not_partial() {
    let v = json(&["analyze", CASE3, "--potential-only", "--format", "json"]);
    let classes: Vec<&str> = v["intervals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["class"].as_str().unwrap())
        .collect();
    assert_eq!(classes, ["unstable", "stable"]);
    assert_eq!(v["assessor"], "potential");
    let table = stdout(&["analyze", CASE3, "--potential-only"]);
    assert!(!table.contains("partial"), "{table}");
    // With percentage stability, partial keeps its meaning.
    let v = json(&["analyze", CASE3, "--format", "json"]);
    assert_eq!(v["assessor"], "complete");
}

#[test]
fn hit_and_run_reports_exactly_the_samples_asked_for() {
    let v = json(&[
        "check",
        CASE1,
        "--method",
        "monte-carlo",
        "--sampler",
        "hit-and-run",
        "--samples",
        "1000",
        "--format",
        "json",
    ]);
    assert_eq!(v["percentage"]["samples"]["samples"], 1000);
    assert_eq!(v["percentage"]["samples"]["sampler"], "hit-and-run");
}

#[test]
fn notes_about_written_files_go_to_stderr() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-case1");
    let out = run(&["report", CASE1, "-o", dir.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("wrote "));
    assert!(dir.join("report.html").exists());
}

#[test]
fn bench_refuses_flags_its_suite_does_not_use() {
    for flag in [
        ["--contacts", "4"],
        ["--friction", "cone"],
        ["--mode", "general"],
    ] {
        let err = refused(&["bench", "--suite", "motion", flag[0], flag[1]]);
        assert!(err.contains(flag[0]), "{err}");
        assert!(err.contains("--suite potential only"), "{err}");
    }
    // The peers suite takes contacts, not friction models or modes.
    for flag in [["--friction", "cone"], ["--mode", "general"]] {
        let err = refused(&["bench", "--suite", "peers", flag[0], flag[1]]);
        assert!(
            err.contains(flag[0]) && err.contains("--suite potential only"),
            "{err}"
        );
    }
    let err = refused(&["bench", "--suite", "large", "--samples", "3"]);
    assert!(
        err.contains("--samples") && err.contains("--suite large"),
        "{err}"
    );
}

#[test]
fn bench_samples_out_of_range_are_refused_naming_the_range() {
    // 10¹² used to abort on an 8 TB allocation.
    for n in ["0", "1000000000000", "10001"] {
        let err = refused(&["bench", "--samples", n]);
        assert!(err.contains("--samples: must be 1 … 10000"), "{n}: {err}");
        assert!(err.contains(n), "{n}: {err}");
    }
    let err = refused(&[
        "bench",
        "--suite",
        "percentage",
        "--samples",
        "1000000000000",
    ]);
    assert!(err.contains("--samples: must be 1 … 10000"), "{err}");
}

#[test]
fn bench_contacts_out_of_range_are_refused_before_any_row() {
    // 10⁹ took 6.3 GB before the contact limit; 100 001 printed an empty
    // table and exited 0.
    for n in ["3", "100001", "1000000000"] {
        for suite in ["potential", "peers"] {
            let out = run(&["bench", "--suite", suite, "--contacts", n, "--samples", "1"]);
            assert_eq!(out.status.code(), Some(2), "{suite} {n}");
            assert!(out.stdout.is_empty(), "{suite} {n}");
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(
                err.contains("--contacts") && err.contains("4 … 100000"),
                "{err}"
            );
            assert!(err.contains(n), "{err}");
        }
    }
    // The one bad value among good ones is found before any is timed.
    let out = run(&["bench", "--contacts", "4,100001", "--samples", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

#[test]
fn bench_lists_longer_than_their_limit_are_refused() {
    let many = vec!["4"; 65].join(",");
    let err = refused(&["bench", "--contacts", &many]);
    assert!(err.contains("--contacts: takes 1 … 64"), "{err}");
    let many = vec!["pyramid:4"; 65].join(",");
    let err = refused(&["bench", "--friction", &many]);
    assert!(err.contains("--friction: takes 1 … 64"), "{err}");
    let many = vec!["general"; 65].join(",");
    let err = refused(&["bench", "--mode", &many]);
    assert!(err.contains("--mode: takes 1 … 64"), "{err}");
    // A friction model out of its own range is the parser's error (exit 2).
    let err = refused(&["bench", "--friction", "pyramid:1000"]);
    assert!(err.contains("--friction"), "{err}");
}

#[test]
fn the_region_legend_lists_grid_points_only_when_there_are_some() {
    // fig4-7.toml has no h_s: no grid points, so no grid legend.
    let svg = stdout(&["plot", "region", "scenarios/thesis/fig4-7.toml"]);
    assert!(!svg.contains("grid point"), "legend without points");
    let svg = stdout(&["plot", "region", CASE1, "--hs", "0.05"]);
    assert!(svg.contains("stable grid point"));
}

#[test]
fn efficiency_help_names_both_pyramids() {
    let help = stdout(&["efficiency", "--help"]);
    assert!(help.contains("inscribed"), "{help}");
    assert!(help.contains("outer"), "{help}");
}

#[test]
fn each_command_summary_names_what_it_computes() {
    // The one-line summaries of `steadfast --help` (and of `-h`): each
    // names every quantity its command's output carries.
    let top = stdout(&["--help"]);
    let summary = |cmd: &str| -> String {
        top.lines()
            .find(|l| l.trim_start().starts_with(&format!("{cmd} ")))
            .unwrap_or_else(|| panic!("{cmd}: {top}"))
            .to_string()
    };
    for (cmd, words) in [
        (
            "check",
            &[
                "loads",
                "potential stability",
                "evidence",
                "robustness margin",
                "μ_min",
                "percentage stability",
                "guaranteed stability",
            ][..],
        ),
        ("mu-min", &["μ_min", "never"][..]),
        (
            "analyze",
            &[
                "ground reaction",
                "potential",
                "percentage",
                "guaranteed",
                "intervals",
                "executable",
            ][..],
        ),
        (
            "plan",
            &["moves", "stability", "lower bound", "search", "no plan"][..],
        ),
        ("efficiency", &["inscribed", "outer"][..]),
    ] {
        let line = summary(cmd);
        for w in words {
            assert!(line.contains(w), "{cmd}: {w:?} missing from {line:?}");
        }
    }
    // The long help repeats the summary and says what each quantity is.
    let check = stdout(&["check", "--help"]);
    assert!(check.contains("eq. 4.23"), "{check}");
    assert!(check.contains("guaranteed stability"), "{check}");
}

#[test]
fn mu_min_is_printed_one_way_by_check_mu_min_and_report() {
    let check = stdout(&["check", CASE1]);
    let line = check.lines().find(|l| l.starts_with("mu_min")).unwrap();
    let value = line.split_whitespace().nth(1).unwrap().to_string();
    // μ_min is found to about 1e-9: Case 1's exact value is √2/6 (the
    // twist about P5 binds, docs/percentage.md).
    let exact = 2f64.sqrt() / 6.0;
    assert!(
        (value.parse::<f64>().unwrap() - exact).abs() < 1.5e-9,
        "{line}"
    );
    assert_eq!(value.len(), "0.235702260".len(), "{line}: 9 decimals");
    let mu = stdout(&["mu-min", CASE1]);
    assert!(mu.trim_end().ends_with(&value), "{mu}");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-mu");
    assert!(run(&["report", CASE1, "-o", dir.to_str().unwrap()])
        .status
        .success());
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains(&format!("<td>{value}</td>")));
}

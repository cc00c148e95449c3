//! The JSON documents of `check` and `analyze` on every shipped scenario,
//! byte for byte against the copies in `tests/golden/`. A change to the
//! output shows here as a diff; a deliberate one is re-blessed with
//! `STEADFAST_BLESS=1 cargo test -p steadfast-cli --test integration json_golden`
//! and explained in CHANGELOG.md.
//!
//! Left out: `scenarios/large/grid-10000.toml`, whose percentage stability
//! takes minutes in a test build (its verdicts are checked by
//! `large_contact_sets` and timed by `steadfast bench --suite large`), and
//! the planning scenarios, which are `plan`'s input (`plan_cli`).

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// (golden name, command line after `steadfast`).
const CASES: &[(&str, &[&str])] = &[
    (
        "check-case1-torque",
        &["check", "scenarios/thesis/case1-torque.toml"],
    ),
    (
        "check-case1-torque-bounds-cone",
        &[
            "check",
            "scenarios/thesis/case1-torque.toml",
            "--bounds",
            "--friction",
            "cone",
        ],
    ),
    (
        "check-case6-two-face",
        &["check", "scenarios/thesis/case6-two-face.toml"],
    ),
    ("check-fig4-7", &["check", "scenarios/thesis/fig4-7.toml"]),
    (
        "check-grid-1024",
        &["check", "scenarios/large/grid-1024.toml"],
    ),
    (
        "analyze-case2-1c1l",
        &["analyze", "scenarios/thesis/case2-1c1l.toml"],
    ),
    (
        "analyze-case3-2c1l",
        &["analyze", "scenarios/thesis/case3-2c1l.toml"],
    ),
    (
        "analyze-case4-3c2l",
        &["analyze", "scenarios/thesis/case4-3c2l.toml"],
    ),
    (
        "analyze-case5-4c4l",
        &["analyze", "scenarios/thesis/case5-4c4l.toml"],
    ),
    (
        "analyze-urdf-arm-reach-and-lift",
        &["analyze", "scenarios/urdf/arm/reach-and-lift.toml"],
    ),
    (
        "analyze-urdf-icubes-case2",
        &["analyze", "scenarios/urdf/icubes/case2.toml"],
    ),
    (
        "analyze-urdf-icubes-case3",
        &["analyze", "scenarios/urdf/icubes/case3.toml"],
    ),
    (
        "analyze-urdf-icubes-case4",
        &["analyze", "scenarios/urdf/icubes/case4.toml"],
    ),
    (
        "analyze-urdf-icubes-case5",
        &["analyze", "scenarios/urdf/icubes/case5.toml"],
    ),
    (
        "analyze-urdf-snake-lift-head",
        &["analyze", "scenarios/urdf/snake/lift-head.toml"],
    ),
];

fn json_of(args: &[&str]) -> String {
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .current_dir(root())
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "steadfast {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn check_and_analyze_print_the_golden_json_on_every_shipped_scenario() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    let bless = std::env::var_os("STEADFAST_BLESS").is_some();
    let mut changed = Vec::new();
    for (name, args) in CASES {
        let now = json_of(args);
        let path = dir.join(format!("{name}.json"));
        if bless {
            std::fs::write(&path, &now).unwrap();
            continue;
        }
        let before = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (bless with STEADFAST_BLESS=1)", path.display()));
        if before != now {
            let line = before
                .lines()
                .zip(now.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(before.lines().count().min(now.lines().count()));
            changed.push(format!(
                "{name}: first difference at line {}: golden {:?}, now {:?}",
                line + 1,
                before.lines().nth(line),
                now.lines().nth(line)
            ));
        }
    }
    assert!(changed.is_empty(), "JSON changed:\n{}", changed.join("\n"));
}

#[test]
fn every_shipped_scenario_but_the_listed_ones_has_a_golden_document() {
    let mut shipped = Vec::new();
    for dir in [
        "scenarios/thesis",
        "scenarios/large",
        "scenarios/urdf/arm",
        "scenarios/urdf/icubes",
        "scenarios/urdf/snake",
    ] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                shipped.push(format!(
                    "{dir}/{}",
                    p.file_name().unwrap().to_string_lossy()
                ));
            }
        }
    }
    let covered: Vec<&str> = CASES.iter().map(|(_, a)| a[1]).collect();
    let missing: Vec<&String> = shipped
        .iter()
        .filter(|s| !covered.contains(&s.as_str()) && !s.ends_with("grid-10000.toml"))
        .collect();
    assert!(
        missing.is_empty(),
        "scenarios without a golden document: {missing:?}"
    );
}

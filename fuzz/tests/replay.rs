//! Every fuzz target, built by the test command as its own replay runner
//! (src/replay.rs: no libFuzzer, no coverage instrumentation), runs every input of its seed
//! corpus (`fuzz/seeds/TARGET`: the thesis scenarios, the shipped URDF robots
//! and planning problems) and of its regression inputs
//! (`fuzz/regressions/TARGET`). A panic, an input over 1 s, over 1 GB
//! resident or a single allocation over 1 GiB (the targets' allocator
//! aborts) fails the test, as in a fuzzing run. Real fuzzing: `FUZZ_SECONDS=N scripts/fuzz.sh`
//! (docs/reliability.md, "Fuzzing").

use std::path::{Path, PathBuf};
use std::process::Command;

/// The targets and their runners, as cargo builds them for this test.
const TARGETS: [(&str, &str); 6] = [
    ("scenario", env!("CARGO_BIN_EXE_scenario")),
    ("check", env!("CARGO_BIN_EXE_check")),
    ("analyze", env!("CARGO_BIN_EXE_analyze")),
    ("trajectory_csv", env!("CARGO_BIN_EXE_trajectory_csv")),
    ("urdf", env!("CARGO_BIN_EXE_urdf")),
    ("plan", env!("CARGO_BIN_EXE_plan")),
];

fn fuzz_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .map(|e| e.expect("a readable corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

fn replay(target: &str) {
    let runner = TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .map(|(_, exe)| *exe)
        .expect("a target of TARGETS");
    let mut inputs = files_in(&fuzz_dir().join("seeds").join(target));
    assert!(
        !inputs.is_empty(),
        "{target}: fuzz/seeds/{target} holds no input"
    );
    inputs.extend(files_in(&fuzz_dir().join("regressions").join(target)));
    let out = Command::new(runner)
        .args(&inputs)
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .expect("the fuzz runner starts");
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{target} failed:\n{log}");
    let ran = log.lines().filter(|l| l.starts_with("Executed ")).count();
    assert_eq!(
        ran,
        inputs.len(),
        "{target} ran {ran} of {} inputs:\n{log}",
        inputs.len()
    );
}

#[test]
fn every_fuzz_target_has_a_replay() {
    let mut sources: Vec<String> = files_in(&fuzz_dir().join("fuzz_targets"))
        .iter()
        .filter_map(|p| Some(p.file_stem()?.to_str()?.to_owned()))
        .collect();
    sources.sort();
    let mut replayed: Vec<String> = TARGETS.iter().map(|(n, _)| n.to_string()).collect();
    replayed.sort();
    assert_eq!(sources, replayed);
}

#[test]
fn scenario_target_runs_its_seeds_and_regressions() {
    replay("scenario");
}

#[test]
fn check_target_runs_its_seeds_and_regressions() {
    replay("check");
}

#[test]
fn analyze_target_runs_its_seeds_and_regressions() {
    replay("analyze");
}

#[test]
fn trajectory_csv_target_runs_its_seeds_and_regressions() {
    replay("trajectory_csv");
}

#[test]
fn urdf_target_runs_its_seeds_and_regressions() {
    replay("urdf");
}

#[test]
fn plan_target_runs_its_seeds_and_regressions() {
    replay("plan");
}

//! A build without the `simulate` feature (the default: rapier is not
//! compiled) keeps `steadfast simulate` in its help and refuses to run it,
//! exit 2, naming the command that builds one with the engine.

use crate::support::steadfast;

const REBUILD: &str =
    "rebuild with `cargo install --locked --path crates/steadfast-cli --features simulate`";

#[test]
fn simulate_is_refused_with_the_rebuild_command_and_exit_2() {
    for args in [
        vec!["simulate", "scenarios/thesis/case1-torque.toml"],
        vec!["simulate", "scenarios/thesis/case3-2c1l.toml", "--agree"],
        vec!["simulate", "no-such-file.toml", "--format", "json"],
    ] {
        let out = steadfast(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(err.contains("this build has no simulate command"), "{err}");
        assert!(err.contains(REBUILD), "{err}");
    }
}

#[test]
fn help_lists_simulate_and_says_this_build_lacks_it() {
    let top = String::from_utf8(steadfast(&["--help"]).stdout).unwrap();
    let line = top
        .lines()
        .find(|l| l.trim_start().starts_with("simulate"))
        .unwrap_or_else(|| panic!("{top}"));
    assert!(line.contains("not in this build"), "{line}");
    let help = steadfast(&["simulate", "--help"]);
    assert!(help.status.success());
    let help = String::from_utf8(help.stdout).unwrap();
    assert!(help.contains(REBUILD), "{help}");
    // The flags stay documented: the same help as a build with the engine.
    for flag in ["--duration", "--dt", "--agree", "--grace", "--format"] {
        assert!(help.contains(flag), "{flag}: {help}");
    }
}

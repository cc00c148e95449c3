//! Every scenario-reading command on every shipped scenario: each either
//! succeeds or refuses with exit 2 and a message that names the kind and
//! the command that reads it. The table here is the documented one
//! (docs/scenarios.md, "Which command reads which file"); long runs are kept short
//! (`simulate --duration`, a coarse `--step`), and the 10 000-contact grid
//! (scenarios/large) takes only the commands that skip percentage stability.

use std::path::{Path, PathBuf};

use assert_cmd::Command;

use crate::support::{root, shipped};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Static,
    Motion,
    Urdf,
    Plan,
}

fn kind(p: &Path) -> Kind {
    let s = p.to_string_lossy();
    if s.contains("/planning/") {
        Kind::Plan
    } else if s.contains("/urdf/") {
        Kind::Urdf
    } else if std::fs::read_to_string(p).unwrap().contains("[robot") {
        Kind::Motion
    } else {
        Kind::Static
    }
}

/// The command (as `steadfast` arguments) and whether it reads the kind;
/// a refusal names this reader.
fn reader(k: Kind) -> &'static str {
    match k {
        Kind::Static => "use `steadfast check`",
        Kind::Motion | Kind::Urdf => "use `steadfast analyze`",
        Kind::Plan => "use `steadfast plan`",
    }
}

fn run(args: &[&str], dir: &Path) -> (i32, String) {
    let out = Command::cargo_bin("steadfast")
        .unwrap()
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A copy of planning problem `p` whose search stops after at most 2 s:
/// this test checks that `plan` reads every shipped problem, not how far
/// its search gets (plan_cli does), and 4l4c-step-2d.toml's own limit of
/// 60 s was most of the test's time.
fn with_short_search(p: &Path, tmp: &Path) -> PathBuf {
    let mut doc: toml::Table = std::fs::read_to_string(p).unwrap().parse().unwrap();
    if let Some(limits) = doc.get_mut("limits").and_then(|l| l.as_table_mut()) {
        if let Some(s) = limits.get("max_seconds") {
            let s = s.as_float().or(s.as_integer().map(|i| i as f64)).unwrap();
            limits.insert("max_seconds".into(), s.min(2.0).into());
        }
    }
    let out = tmp.join(format!(
        "short-{}",
        p.file_name().unwrap().to_str().unwrap()
    ));
    std::fs::write(&out, toml::to_string(&doc).unwrap()).unwrap();
    out
}

#[test]
fn each_command_reads_each_shipped_scenario_or_names_the_one_that_does() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR")).join("every-command");
    std::fs::create_dir_all(&tmp).unwrap();
    let files = shipped();
    assert!(files.len() >= 15, "{files:?}");
    let mut ran = 0;
    for f in &files {
        let k = kind(f);
        let file = f.to_str().unwrap();
        let large = file.contains("/large/");
        let stem = f.file_stem().unwrap().to_str().unwrap().to_string();
        let out = tmp.join(&stem);
        let out = out.to_str().unwrap();
        let html = format!("{out}.html");
        let plan_file = if k == Kind::Plan {
            with_short_search(f, &tmp).to_str().unwrap().to_string()
        } else {
            file.to_string()
        };
        // (arguments, accepted kinds)
        let mut commands: Vec<(Vec<&str>, &[Kind])> = vec![
            (vec!["mu-min", file], &[Kind::Static]),
            (vec!["region", file], &[Kind::Static]),
            (
                vec!["region", file, "--at", "1"],
                &[Kind::Motion, Kind::Urdf],
            ),
            (
                vec!["plot", "mu-min", file, "--faces", "4,8"],
                &[Kind::Static],
            ),
            (
                vec!["analyze", file, "--potential-only", "--step", "0.5"],
                &[Kind::Motion, Kind::Urdf],
            ),
            (
                vec!["plot", "motion", file, "--potential-only", "--step", "0.5"],
                &[Kind::Motion, Kind::Urdf],
            ),
            (
                vec!["view", file, "-o", &html, "--step", "0.5"],
                &[Kind::Motion, Kind::Urdf],
            ),
            (vec!["plan", &plan_file], &[Kind::Plan]),
        ];
        if !large {
            commands.push((vec!["check", file], &[Kind::Static]));
            commands.push((
                vec!["report", file, "-o", out],
                &[Kind::Static, Kind::Motion, Kind::Urdf],
            ));
            commands.push((vec!["view", file, "-o", &html], &[Kind::Static]));
            commands.push((
                vec!["simulate", file, "--duration", "0.05"],
                &[Kind::Static],
            ));
        }
        for (args, takes) in &commands {
            // A motion's rapier run lasts its whole t_f: simulate_cli covers it.
            if args[0] == "simulate" && k == Kind::Motion {
                continue;
            }
            let (code, err) = run(args, &root());
            ran += 1;
            // A build without the `simulate` feature refuses the command
            // whatever the file, naming the build that has it.
            if args[0] == "simulate" && !cfg!(feature = "simulate") {
                assert_eq!(code, 2, "{args:?}: {err}");
                assert!(err.contains("--features simulate"), "{args:?}: {err}");
                continue;
            }
            // The documented limit of the rapier scene (docs/simulate.md).
            if args[0] == "simulate" && err.contains("simulate needs") {
                assert_eq!(code, 2, "{args:?}: {err}");
                continue;
            }
            // A static scenario given as (F_R, M_O) has no CoM to move.
            if args[0] == "region" && err.contains("not `reaction`") {
                assert_eq!(code, 2, "{args:?}: {err}");
                assert!(err.starts_with("error: loads:"), "{args:?}: {err}");
                continue;
            }
            // A static file has no instant to take, a motion needs one.
            if args[0] == "region"
                && matches!(k, Kind::Static | Kind::Motion | Kind::Urdf)
                && !takes.contains(&k)
            {
                assert_eq!(code, 2, "{args:?}: {err}");
                assert!(err.starts_with("error: --at:"), "{args:?}: {err}");
                continue;
            }
            if takes.contains(&k) {
                assert_eq!(code, 0, "{args:?} on a {k:?}: {err}");
                continue;
            }
            // view --step on a static scenario: the flag is refused.
            if args[0] == "view" && k == Kind::Static {
                assert_eq!(code, 2, "{args:?}: {err}");
                assert!(err.contains("--step"), "{args:?}: {err}");
                continue;
            }
            if args[0] == "view" && (k == Kind::Motion || k == Kind::Urdf) {
                continue;
            }
            assert_eq!(code, 2, "{args:?} on a {k:?}: {err}");
            if args[0] == "simulate" && k == Kind::Urdf {
                assert!(err.contains("rapier cross-check"), "{args:?}: {err}");
                assert!(err.contains("`analyze`, `report`"), "{args:?}: {err}");
            } else if args[0] == "view" && k == Kind::Plan {
                assert!(err.contains("plan FILE --view"), "{args:?}: {err}");
            } else {
                assert!(err.contains(reader(k)), "{args:?} on a {k:?}: {err}");
            }
        }
    }
    assert!(ran > 150, "{ran}");
}

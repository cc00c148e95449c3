//! The examples of README.md and the guide (docs/*.md) are what the tool
//! prints: every `$ steadfast …` line of a ```console block is run (from a
//! scratch folder, scenario paths taken from the repository) and every
//! output line shown under it must be a line of what it printed; a line
//! cut short with `…` must begin one, and `…` alone stands for lines left
//! out.

use std::path::PathBuf;

use assert_cmd::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// One documented run: where it is written, the arguments after
/// `steadfast`, and the output lines shown.
struct Example {
    at: String,
    args: Vec<String>,
    shown: Vec<String>,
}

/// The runs of the ```console blocks of one page. A command is written
/// `$ steadfast ARGS`, `$ target/release/steadfast ARGS` or
/// `$ cargo run … -- ARGS`.
fn examples(name: &str, md: &str) -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    let mut in_console = false;
    for (n, line) in md.lines().enumerate() {
        let t = line.trim_end();
        if !in_console {
            in_console = t == "```console";
            continue;
        }
        if t == "```" {
            in_console = false;
        } else if let Some(cmd) = t.strip_prefix("$ ") {
            let words: Vec<&str> = cmd.split_whitespace().collect();
            let args = match words.first() {
                Some(&"steadfast") | Some(&"target/release/steadfast") => &words[1..],
                Some(&"cargo") => {
                    let dashes = words.iter().position(|w| *w == "--").unwrap();
                    &words[dashes + 1..]
                }
                _ => panic!("{name}:{}: not a steadfast command: {t}", n + 1),
            };
            out.push(Example {
                at: format!("{name}:{}", n + 1),
                args: args.iter().map(|a| a.to_string()).collect(),
                shown: Vec::new(),
            });
        } else if let Some(last) = out.last_mut() {
            last.shown.push(t.to_string());
        }
    }
    out
}

/// Why `shown` (the lines a page prints under a command) is not what
/// `printed` holds, if it is not.
fn mismatch(shown: &[String], printed: &str) -> Option<String> {
    let lines: Vec<&str> = printed.lines().map(str::trim_end).collect();
    for want in shown {
        if want.trim() == "…" || want.trim().is_empty() {
            continue;
        }
        let found = match want.split_once('…') {
            Some((head, _)) => lines.iter().any(|l| l.starts_with(head.trim_end())),
            None => lines.contains(&want.as_str()),
        };
        if !found {
            return Some(format!("shown but not printed: {want:?}"));
        }
    }
    None
}

fn pages() -> Vec<(String, String)> {
    let root = root();
    let mut names = vec!["README.md".to_string()];
    for e in std::fs::read_dir(root.join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            names.push(format!("docs/{}", p.file_name().unwrap().to_str().unwrap()));
        }
    }
    names.sort();
    names
        .into_iter()
        .map(|n| {
            let text = std::fs::read_to_string(root.join(&n)).unwrap();
            (n, text)
        })
        .collect()
}

fn has_command(name: &str) -> bool {
    let help = Command::cargo_bin("steadfast")
        .unwrap()
        .arg("--help")
        .output()
        .unwrap();
    String::from_utf8_lossy(&help.stdout)
        .lines()
        .any(|l| l.trim_start().starts_with(&format!("{name} ")))
}

#[test]
fn every_console_example_of_the_readme_and_the_guide_prints_what_it_shows() {
    let root = root();
    let scratch =
        std::env::temp_dir().join(format!("steadfast-doc-examples-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    // Built only with the CLI's `simulate` feature where it has one.
    let simulate = has_command("simulate");
    let mut ran = 0;
    for (name, text) in pages() {
        for ex in examples(&name, &text) {
            if ex.args[0] == "simulate" && !simulate {
                eprintln!("{}: skipped, this build has no simulate command", ex.at);
                continue;
            }
            let args: Vec<String> = ex
                .args
                .iter()
                .map(|a| match a.starts_with("scenarios/") {
                    true => root.join(a).to_string_lossy().into_owned(),
                    false => a.clone(),
                })
                .collect();
            let out = Command::cargo_bin("steadfast")
                .unwrap()
                .args(&args)
                .current_dir(&scratch)
                .output()
                .unwrap();
            let printed = format!(
                "{}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(
                out.status.success(),
                "{}: {:?} failed:\n{printed}",
                ex.at,
                ex.args
            );
            if let Some(why) = mismatch(&ex.shown, &printed) {
                panic!("{}: {:?}: {why}\nprinted:\n{printed}", ex.at, ex.args);
            }
            ran += 1;
        }
    }
    std::fs::remove_dir_all(&scratch).ok();
    assert!(ran >= 12, "only {ran} documented examples found");
}

#[test]
fn a_shown_line_the_tool_did_not_print_is_found() {
    let page = "```console\n$ steadfast efficiency\nfaces  eta inscribed  eta outer\n…\n4      0.6…\n```\n";
    let ex = examples("page.md", page);
    assert_eq!(ex.len(), 1);
    assert_eq!(ex[0].args, ["efficiency"]);
    let printed = "faces  eta inscribed  eta outer\n4      0.636620       1.273240\n";
    assert_eq!(mismatch(&ex[0].shown, printed), None);
    let wrong = "faces  eta inscribed  eta outer\n4      0.736620       1.273240\n";
    assert!(mismatch(&ex[0].shown, wrong).is_some());
    assert!(
        mismatch(&["faces".into()], printed).is_some(),
        "a part of a line is not a line"
    );
}

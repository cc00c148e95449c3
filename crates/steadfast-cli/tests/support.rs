//! What several test modules share: the repository root, the shipped
//! scenarios and the CLI run from the root.

use std::path::{Path, PathBuf};

use assert_cmd::Command;

/// `steadfast ARGS…` run from the repository root, its output captured.
pub fn steadfast(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("steadfast")
        .unwrap()
        .current_dir(root())
        .args(args)
        .output()
        .unwrap()
}

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every shipped scenario file (`.toml`) under scenarios/.
pub fn shipped() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "toml") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(&root().join("scenarios"), &mut out);
    out.sort();
    out
}

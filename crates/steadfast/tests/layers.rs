//! The library's layers (docs/architecture.md) point one way: a room uses
//! only itself and the rooms below it. Read from the sources' `crate::`
//! paths (doc comments and test modules aside), so a new upward import
//! fails here.

use std::fs;
use std::path::Path;

/// Rooms bottom first, each by its top-level modules.
const ROOMS: &[&[&str]] = &[
    &["numerics"],
    &["error", "limits", "loads", "contact", "icubes"],
    &["ground"],
    &["stability", "fast"],
    &["scenario", "analysis", "bench_instance"],
    &["dynamics", "urdf", "motion", "plan", "text"],
];

fn room(module: &str) -> Option<usize> {
    ROOMS.iter().position(|r| r.contains(&module))
}

fn sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The top-level modules a source file names by `crate::…`.
fn imports(text: &str) -> Vec<String> {
    // Test code (after `#[cfg(test)]`, or a whole `#![cfg(test)]` file)
    // may use any room.
    let code = text.split("cfg(test)]").next().unwrap_or("");
    let mut out = Vec::new();
    for line in code.lines().filter(|l| !l.trim_start().starts_with("//")) {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            rest = &rest[i + 7..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            out.push(name);
        }
    }
    out
}

#[test]
fn every_import_points_to_the_same_room_or_below() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut upward = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        let Some(mine) = room(&top) else { continue }; // lib.rs
        for m in imports(&fs::read_to_string(f).unwrap()) {
            let theirs =
                room(&m).unwrap_or_else(|| panic!("{}: crate::{m} is in no room", rel.display()));
            if theirs > mine {
                upward.push(format!("{} uses crate::{m}", rel.display()));
            }
        }
    }
    assert!(upward.is_empty(), "upward imports: {upward:#?}");
}

#[test]
fn the_numerics_room_imports_nothing_from_the_crate_but_itself() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/numerics");
    let mut files = Vec::new();
    sources(&dir, &mut files);
    assert!(files.len() >= 4);
    for f in files {
        for m in imports(&fs::read_to_string(&f).unwrap()) {
            assert_eq!(m, "numerics", "{}", f.display());
        }
    }
}

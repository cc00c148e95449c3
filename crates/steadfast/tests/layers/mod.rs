//! The library's folders are its layers (docs/architecture.md): every file's
//! imports, read in every path form (`crate::`, `super::`, `self::`, nested
//! `use` groups, paths in code, through re-exports), point to its own room or
//! to a room below, and no files import one another in a circle. Test code
//! (`#[cfg(test)]` items, `#![cfg(test)]` files) may use anything. Every other
//! crate under `crates/` is checked for circles too.

mod graph;
mod parse;

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

use graph::{circles, Crate};

/// The library's rooms, bottom first: a room is a folder or a top-level
/// module (`a::b` a folder inside one), and a file belongs to the longest
/// room that holds it. Rooms on one line are siblings: they may not import
/// one another. The crate root (`lib.rs`) is the doorway and in no room.
const ROOMS: &[&[&str]] = &[
    &["numerics"],
    &["error"],
    &["limits"],
    &["loads"],
    &["contact"],
    &["icubes"],
    &["ground"],
    &["stability::unknown"],
    &["stability::potential"],
    &[
        "stability::margin",
        "stability::mu_min",
        "stability::percentage",
        "stability::guaranteed",
        "stability::statical_equivalence",
    ],
    &["stability"],
    &["scenario::statics", "bench_instance"],
    &["analysis"],
    &["dynamics"],
    &["motion"],
    &["urdf"],
    &["text"],
    // The document reads text into every kind of scenario.
    &["scenario"],
];

fn sources(dir: &Path, base: &Path, out: &mut BTreeMap<String, String>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, base, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            let rel = p
                .strip_prefix(base)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            out.insert(rel, fs::read_to_string(&p).unwrap());
        }
    }
}

fn crates_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Each crate under `crates/`, by folder name, with its roots' module trees.
fn all_crates() -> Vec<(String, Vec<Crate>)> {
    let mut out = Vec::new();
    let mut dirs: Vec<_> = fs::read_dir(crates_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    dirs.sort();
    for d in dirs {
        let src = d.join("src");
        if !src.is_dir() {
            continue;
        }
        let mut texts = BTreeMap::new();
        sources(&src, &src, &mut texts);
        let mut roots: Vec<String> = ["lib.rs", "main.rs"]
            .into_iter()
            .filter(|r| texts.contains_key(*r))
            .map(str::to_string)
            .collect();
        roots.extend(
            texts
                .keys()
                .filter(|k| k.starts_with("bin/") && k.matches('/').count() == 1)
                .cloned(),
        );
        let name = d.file_name().unwrap().to_string_lossy().to_string();
        let trees = roots
            .iter()
            .map(|r| Crate::load(r, &texts).unwrap_or_else(|e| panic!("{name}: {e}")))
            .collect();
        out.push((name, trees));
    }
    out
}

/// Each circle of each crate: (crate folder, files, the walk printed).
fn findings() -> Vec<(String, Vec<String>, String)> {
    let mut out = Vec::new();
    for (name, trees) in all_crates() {
        let mut seen = BTreeSet::new();
        for c in &trees {
            for circle in circles(c.files.len(), &c.edges()) {
                let mut files: Vec<String> =
                    circle.members.iter().map(|&f| c.files[f].clone()).collect();
                files.sort();
                let walk: Vec<&str> = circle.walk.iter().map(|&f| c.files[f].as_str()).collect();
                if seen.insert(files.clone()) {
                    out.push((name.clone(), files, walk.join(" → ")));
                }
            }
        }
    }
    out
}

#[test]
fn no_files_import_one_another_in_a_circle() {
    let unexpected: Vec<String> = findings()
        .iter()
        .map(|(krate, files, walk)| format!("crates/{krate}/src: {walk} (of {files:?})"))
        .collect();
    assert!(unexpected.is_empty(), "import circles: {unexpected:#?}");
}

/// The room of a module path (`a::b::c`), as (level, room).
fn room_of(module: &str) -> Option<(usize, &'static str)> {
    let mut best: Option<(usize, &str)> = None;
    for (level, rooms) in ROOMS.iter().enumerate() {
        for &r in *rooms {
            let holds = module == r || module.starts_with(&format!("{r}::"));
            if holds && best.is_none_or(|(_, b)| r.len() > b.len()) {
                best = Some((level, r));
            }
        }
    }
    best
}

/// The imports of `c` that leave their room for one that is not below it.
fn upward(c: &Crate) -> Vec<String> {
    let mut out = Vec::new();
    for (a, b) in c.edges() {
        let (ma, mb) = (c.module(a), c.module(b));
        if ma.is_empty() {
            continue; // the crate root, the doorway
        }
        let here = room_of(&ma).unwrap_or_else(|| panic!("{}: in no room of ROOMS", c.files[a]));
        let there = room_of(&mb).unwrap_or_else(|| panic!("{}: in no room of ROOMS", c.files[b]));
        if there.0 > here.0 || (there.0 == here.0 && there.1 != here.1) {
            out.push(format!(
                "{} ({}) → {} ({})",
                c.files[a], here.1, c.files[b], there.1
            ));
        }
    }
    out
}

#[test]
fn every_import_points_to_its_own_room_or_below() {
    let (_, trees) = all_crates()
        .into_iter()
        .find(|(n, _)| n == "steadfast")
        .unwrap();
    assert!(
        trees[0].files.len() > 40,
        "the library's module tree was not read"
    );
    let up = upward(&trees[0]);
    assert!(up.is_empty(), "imports running up a room: {up:#?}");
}

#[test]
fn the_numerics_room_imports_nothing_from_the_crate_but_itself() {
    let (_, trees) = all_crates()
        .into_iter()
        .find(|(n, _)| n == "steadfast")
        .unwrap();
    let c = &trees[0];
    let numerics: Vec<_> = (0..c.files.len())
        .filter(|&f| c.module(f).starts_with("numerics"))
        .collect();
    assert!(numerics.len() >= 4);
    for (a, b) in c.edges() {
        if numerics.contains(&a) {
            assert!(numerics.contains(&b), "{} uses {}", c.files[a], c.files[b]);
        }
    }
}

/// One concept per file, small enough to read: no file of the library
/// (its unit tests included) is over 650 lines.
#[test]
fn no_library_file_is_over_650_lines() {
    let src = crates_dir().join("steadfast/src");
    let mut texts = BTreeMap::new();
    sources(&src, &src, &mut texts);
    let long: Vec<String> = texts
        .iter()
        .filter(|(_, t)| t.lines().count() > 650)
        .map(|(f, t)| format!("{f}: {} lines", t.lines().count()))
        .collect();
    assert!(long.is_empty(), "split by concept: {long:#?}");
}

/// The parser, resolver, circle finder and room check on planted crates.
mod planted {
    use super::*;

    fn krate(files: &[(&str, &str)]) -> Crate {
        let texts = files
            .iter()
            .map(|(p, t)| (p.to_string(), t.to_string()))
            .collect();
        Crate::load("lib.rs", &texts).unwrap()
    }

    /// The edges as `file → file`, sorted.
    fn arrows(c: &Crate) -> Vec<String> {
        let mut out: Vec<String> = c
            .edges()
            .into_iter()
            .map(|(a, b)| format!("{} → {}", c.files[a], c.files[b]))
            .collect();
        out.sort();
        out
    }

    #[test]
    fn every_path_form_resolves_to_the_file_that_defines_it() {
        let c = krate(&[
            ("lib.rs", "pub mod a; pub mod b; pub use a::x::Thing;"),
            (
                "a/mod.rs",
                "pub mod x; pub mod y; pub use y::Other as Renamed;",
            ),
            ("a/x.rs", "pub struct Thing; use super::y::{self};"),
            ("a/y.rs", "pub struct Other;"),
            (
                "b.rs",
                "mod deep; use crate::{a::{self, Renamed}, Thing}; fn f() { deep::g(); }",
            ),
            (
                "b/deep.rs",
                "pub fn g() { let _ = crate::a::x::Thing; self::super::super::a::y::Other; }",
            ),
        ]);
        assert_eq!(
            arrows(&c),
            [
                "a/x.rs → a/y.rs",    // `use super::y::{self}`
                "b.rs → a/mod.rs",    // `a::{self}`
                "b.rs → a/x.rs",      // `Thing`, through lib.rs's re-export
                "b.rs → a/y.rs",      // `Renamed`, through a's re-export
                "b.rs → b/deep.rs",   // a path in code through a child module
                "b/deep.rs → a/x.rs", // `crate::` in an expression
                "b/deep.rs → a/y.rs", // `self::super::super::`
            ]
        );
    }

    #[test]
    fn comments_strings_and_test_code_are_not_imports() {
        let c = krate(&[
            (
                "lib.rs",
                "mod a; mod b; #[cfg(test)] #[path = \"t.rs\"] mod tests;",
            ),
            (
                "a.rs",
                r##"//! uses crate::b::X
                /* crate::b::X */ const S: &str = "crate::b::X"; const R: &str = r#"crate::b::X"#;
                fn f<'a>(c: char) -> bool { c == '"' }
                #[cfg(test)] mod tests { use crate::b::X; }
                #[cfg(test)] use crate::b::Y;"##,
            ),
            ("b.rs", "#![cfg(test)] use crate::a::f;"),
        ]);
        assert!(arrows(&c).is_empty(), "{:?}", arrows(&c));
        assert_eq!(c.files.len(), 3, "t.rs is test code and is not read");
    }

    #[test]
    fn a_pure_re_export_is_no_import_but_a_used_one_is() {
        let c = krate(&[
            ("lib.rs", "mod a; mod b;"),
            (
                "a.rs",
                "pub use crate::b::X; pub(crate) use crate::b::Y; fn f(_: Y) {}",
            ),
            ("b.rs", "pub struct X; pub struct Y;"),
        ]);
        assert_eq!(arrows(&c), ["a.rs → b.rs"]);
        let d = krate(&[
            ("lib.rs", "mod a; mod b;"),
            ("a.rs", "pub use crate::b::X;"),
            ("b.rs", "pub struct X;"),
        ]);
        assert!(arrows(&d).is_empty());
    }

    #[test]
    fn a_planted_circle_is_found_and_printed() {
        let c = krate(&[
            ("lib.rs", "mod a; mod b; mod c; mod d;"),
            ("a.rs", "use crate::b::B; pub struct A;"),
            ("b.rs", "pub struct B; fn f() { super::c::g(); }"),
            (
                "c.rs",
                "pub fn g() { let _ = crate::a::A; } use crate::d::D;",
            ),
            ("d.rs", "pub struct D;"),
        ]);
        let found = circles(c.files.len(), &c.edges());
        assert_eq!(found.len(), 1);
        let walk: Vec<&str> = found[0].walk.iter().map(|&f| c.files[f].as_str()).collect();
        let members: BTreeSet<&str> = found[0]
            .members
            .iter()
            .map(|&f| c.files[f].as_str())
            .collect();
        assert_eq!(members, BTreeSet::from(["a.rs", "b.rs", "c.rs"]));
        assert_eq!(walk.len(), 4);
        assert_eq!(walk.first(), walk.last());
        let acyclic = krate(&[
            ("lib.rs", "mod a; mod b;"),
            ("a.rs", "use crate::b::B;"),
            ("b.rs", "pub struct B;"),
        ]);
        assert!(circles(acyclic.files.len(), &acyclic.edges()).is_empty());
    }

    #[test]
    fn an_import_up_or_sideways_is_caught() {
        // In ROOMS, `ground` is below `stability`; `scenario::statics`
        // and `bench_instance` are siblings.
        let c = krate(&[
            (
                "lib.rs",
                "mod ground; mod stability; mod scenario; mod bench_instance;",
            ),
            ("ground.rs", "use crate::stability::S;"),
            ("stability.rs", "pub struct S; use crate::ground::G;"),
            ("scenario/mod.rs", "pub mod statics;"),
            ("scenario/statics.rs", "use crate::bench_instance::B;"),
            ("bench_instance.rs", "pub struct B;"),
        ]);
        let mut up = upward(&c);
        up.sort();
        assert_eq!(
            up,
            [
                "ground.rs (ground) → stability.rs (stability)",
                "scenario/statics.rs (scenario::statics) → bench_instance.rs (bench_instance)"
            ]
        );
    }
}

/// Prints every crate's file graph and circles (`cargo test -p steadfast --test integration layers
/// -- --ignored --nocapture`), for redrawing docs/architecture.md.
#[test]
#[ignore]
fn print_the_import_graph() {
    for (name, trees) in all_crates() {
        for c in &trees {
            println!("== crates/{name}/src/{}", c.files[0]);
            for (a, b) in c.edges() {
                println!("{} → {}", c.files[a], c.files[b]);
            }
        }
    }
    for (k, _, walk) in findings() {
        println!("circle in crates/{k}: {walk}");
    }
}

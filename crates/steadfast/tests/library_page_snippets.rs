//! The snippets of the guide's library page (docs/library.md) are doctests:
//! each `rust` block there must appear, line for line, in the crate
//! documentation of src/lib.rs, where `cargo test --doc` compiles and runs it.

use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The ```rust blocks of a markdown text.
fn rust_blocks(md: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<Vec<&str>> = None;
    for line in md.lines() {
        match (&mut current, line.trim_end()) {
            (None, "```rust") => current = Some(Vec::new()),
            (Some(b), "```") => {
                blocks.push(b.join("\n"));
                current = None;
            }
            (Some(b), l) => b.push(l),
            (None, _) => {}
        }
    }
    blocks
}

/// The crate docs' code blocks, hidden (`# `) lines left out.
fn crate_doc_blocks() -> Vec<String> {
    let src = std::fs::read_to_string(root().join("crates/steadfast/src/lib.rs")).unwrap();
    let doc: Vec<&str> = src
        .lines()
        .filter_map(|l| l.strip_prefix("//!"))
        .map(|l| l.strip_prefix(' ').unwrap_or(l))
        .collect();
    let mut blocks = Vec::new();
    let mut current: Option<Vec<&str>> = None;
    for line in doc {
        match (&mut current, line) {
            (None, "```") => current = Some(Vec::new()),
            (Some(b), "```") => {
                blocks.push(b.join("\n"));
                current = None;
            }
            (Some(_), l) if l.starts_with("# ") => {}
            (Some(b), l) => b.push(l),
            (None, _) => {}
        }
    }
    blocks
}

#[test]
fn every_library_page_snippet_is_a_crate_doctest() {
    let docs = crate_doc_blocks();
    let page = std::fs::read_to_string(root().join("docs/library.md")).unwrap();
    let blocks = rust_blocks(&page);
    for block in &blocks {
        assert!(
            docs.contains(block),
            "docs/library.md: this snippet is not a doctest of src/lib.rs:\n{block}"
        );
    }
    assert!(blocks.len() >= 2, "no snippets found");
}

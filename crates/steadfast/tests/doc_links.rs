//! Every relative link of README.md and of the guide (every `.md` under
//! docs/) points at a file that exists, and every `#anchor` at a heading of
//! that file, by mdBook's heading-id rule; a guide page links nowhere
//! outside docs/, the only folder the book serves. `mdbook build` itself
//! does not check links.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    normalise(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."))
}

/// `path` with `.` and `..` resolved lexically.
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// mdBook's id of a heading (`normalize_id`): letters and digits lowercased,
/// `-` and `_` kept, whitespace made `-`, everything else dropped.
fn heading_id(text: &str) -> String {
    text.trim()
        .chars()
        .filter_map(|c| {
            if c.is_alphanumeric() || c == '_' || c == '-' {
                Some(c.to_ascii_lowercase())
            } else if c.is_whitespace() {
                Some('-')
            } else {
                None
            }
        })
        .collect()
}

/// A heading's text as rendered: inline-code ticks, emphasis stars and link
/// targets gone (`[text](url)` shows as `text`).
fn rendered(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find("](") {
        out.push_str(&rest[..i]);
        rest = &rest[i + 2..];
        rest = rest.find(')').map_or("", |j| &rest[j + 1..]);
    }
    out.push_str(rest);
    out.replace(['`', '*', '['], "")
}

/// Lines outside fenced code blocks, with their 1-based numbers.
fn prose(md: &str) -> Vec<(usize, &str)> {
    let mut fenced = false;
    let mut lines = Vec::new();
    for (n, line) in md.lines().enumerate() {
        let t = line.trim_start();
        if t.starts_with("```") || t.starts_with("~~~") {
            fenced = !fenced;
        } else if !fenced {
            lines.push((n + 1, line));
        }
    }
    lines
}

/// The heading ids of a page; a repeated id gets `-1`, `-2`, … as in mdBook.
fn anchors(md: &str) -> BTreeSet<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut ids = BTreeSet::new();
    for (_, line) in prose(md) {
        let hashes = line.chars().take_while(|&c| c == '#').count();
        if !(1..=6).contains(&hashes) || !line[hashes..].starts_with(' ') {
            continue;
        }
        let id = heading_id(&rendered(&line[hashes..]));
        let n = seen.entry(id.clone()).or_insert(0);
        ids.insert(if *n == 0 { id } else { format!("{id}-{n}") });
        *n += 1;
    }
    ids
}

/// The targets of the `[text](target)` and `![alt](target)` links of a
/// page outside code, with their line numbers.
fn links(md: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in prose(md) {
        // Inline code is not a link: drop every `…` span first.
        let plain: String = line.split('`').step_by(2).collect::<Vec<_>>().join(" ");
        let mut rest = plain.as_str();
        while let Some(i) = rest.find("](") {
            rest = &rest[i + 2..];
            let end = rest.find(')').unwrap_or(rest.len());
            let target = rest[..end].split_whitespace().next().unwrap_or("");
            out.push((n, target.to_string()));
            rest = &rest[end..];
        }
    }
    out
}

/// The broken links of the page `page` (a path under `root`): a relative
/// target that does not exist, an anchor no heading of its file has, or,
/// from a page under `root/docs`, a target outside it.
fn broken_links(root: &Path, page: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(page).unwrap();
    let shown = page
        .strip_prefix(root)
        .unwrap_or(page)
        .display()
        .to_string();
    let in_guide = page.starts_with(root.join("docs"));
    let mut broken = Vec::new();
    for (line, target) in links(&text) {
        let scheme = target.split_once(':').is_some_and(|(s, _)| {
            !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '+')
        });
        if scheme || target.is_empty() {
            continue;
        }
        let (path, anchor) = match target.split_once('#') {
            Some((p, a)) => (p, Some(a)),
            None => (target.as_str(), None),
        };
        let file = if path.is_empty() {
            page.to_path_buf()
        } else {
            normalise(&page.parent().unwrap().join(path))
        };
        let at = format!("{shown}:{line}: ({target})");
        if in_guide && !file.starts_with(root.join("docs")) {
            broken.push(format!("{at} leaves docs/, which is all the book serves"));
        } else if !file.exists() {
            broken.push(format!("{at} names a file that does not exist"));
        } else if let Some(anchor) = anchor {
            if file.extension().is_some_and(|e| e == "md") {
                let target_text = std::fs::read_to_string(&file).unwrap();
                if !anchors(&target_text).contains(anchor) {
                    broken.push(format!("{at} names no heading of {}", file.display()));
                }
            }
        }
    }
    broken
}

/// README.md and every `.md` under docs/.
fn pages(root: &Path) -> Vec<PathBuf> {
    let mut pages = vec![root.join("README.md")];
    let mut dirs = vec![root.join("docs")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                pages.push(path);
            }
        }
    }
    pages.sort();
    pages
}

#[test]
fn every_link_of_the_readme_and_the_guide_resolves() {
    let root = root();
    let pages = pages(&root);
    assert!(pages.len() > 10, "the guide has pages: {pages:?}");
    let broken: Vec<String> = pages.iter().flat_map(|p| broken_links(&root, p)).collect();
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn heading_ids_follow_mdbook() {
    assert_eq!(
        heading_id(&rendered(" JSON output of `check`")),
        "json-output-of-check"
    );
    assert_eq!(
        heading_id(&rendered(
            " Large contact sets: `steadfast bench --suite large`"
        )),
        "large-contact-sets-steadfast-bench---suite-large"
    );
    assert_eq!(
        heading_id(&rendered(" The [viewer](viewer.md), *live*")),
        "the-viewer-live"
    );
    let ids = anchors("# Limits\n```\n# not a heading\n```\n## Limits\n#nospace\n");
    let want: BTreeSet<String> = ["limits", "limits-1"].map(String::from).into();
    assert_eq!(ids, want);
}

/// The check finds what it is for: planted broken links, and no false alarm
/// on the good ones beside them.
#[test]
fn planted_broken_links_are_found() {
    let dir = std::env::temp_dir().join(format!("steadfast-doc-links-{}", std::process::id()));
    let docs = dir.join("docs");
    std::fs::create_dir_all(&docs).unwrap();
    std::fs::write(docs.join("b.md"), "# Real heading\n").unwrap();
    std::fs::write(dir.join("outside.md"), "# Outside\n").unwrap();
    let page = docs.join("a.md");
    std::fs::write(
        &page,
        "# Title\n\
         [good](b.md#real-heading) [self](#title) [web](https://example.org/x.md) `[code](gone.md)`\n\
         [missing file](missing.md)\n\
         [missing anchor](b.md#no-such-heading) ![picture](img/none.svg)\n\
         [out of the book](../outside.md)\n\
         ```\n[in a code block](gone.md)\n```\n",
    )
    .unwrap();
    let broken = broken_links(&dir, &page);
    std::fs::remove_dir_all(&dir).unwrap();
    let lines: Vec<&str> = broken
        .iter()
        .map(|b| b.split(": ").next().unwrap())
        .collect();
    assert_eq!(
        lines,
        ["docs/a.md:3", "docs/a.md:4", "docs/a.md:4", "docs/a.md:5"],
        "{broken:#?}"
    );
    assert!(broken[1].contains("names no heading"), "{}", broken[1]);
    assert!(broken[3].contains("leaves docs/"), "{}", broken[3]);
}

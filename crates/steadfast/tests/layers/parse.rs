//! What one source file says about modules: a small Rust lexer (comments,
//! strings and lifetimes dropped), test code dropped, and the file's `mod`
//! declarations, `use` trees (nested groups, `self`, globs, renames) and
//! paths in code.

use std::collections::BTreeSet;

/// A token: an identifier (or keyword), `::`, or one punctuation character.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Ident(String),
    Colons,
    P(char),
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Tokens of a source text without comments, string and char literals and
/// lifetimes (their contents never name a module).
pub fn lex(text: &str) -> Vec<Tok> {
    let s: Vec<char> = text.chars().collect();
    let (mut i, mut out) = (0, Vec::new());
    while i < s.len() {
        let c = s[i];
        let next = s.get(i + 1).copied();
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while i < s.len() && s[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let (mut depth, mut j) = (0, i);
            loop {
                if j + 1 >= s.len() {
                    j = s.len();
                    break;
                }
                if s[j] == '/' && s[j + 1] == '*' {
                    depth += 1;
                    j += 2;
                } else if s[j] == '*' && s[j + 1] == '/' {
                    depth -= 1;
                    j += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    j += 1;
                }
            }
            i = j;
        } else if c == '"' {
            i = skip_string(&s, i + 1, 0);
        } else if (c == 'r' || c == 'b')
            && matches!(next, Some('"') | Some('#') | Some('r'))
            && raw_string_start(&s, i).is_some()
        {
            let (j, hashes) = raw_string_start(&s, i).unwrap();
            i = skip_string(&s, j, hashes);
        } else if c == '\'' {
            if next == Some('\\') {
                i += 2;
                while i < s.len() && s[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if s.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1; // a lifetime: its name is skipped as an identifier below
                while i < s.len() && is_ident(s[i]) {
                    i += 1;
                }
            }
        } else if is_ident(c) {
            let j = (i..s.len()).find(|&j| !is_ident(s[j])).unwrap_or(s.len());
            let word: String = s[i..j].iter().collect();
            if c.is_ascii_digit() {
                out.push(Tok::P('0'));
            } else {
                out.push(Tok::Ident(word.trim_start_matches("r#").to_string()));
            }
            i = j;
        } else if c == ':' && next == Some(':') {
            out.push(Tok::Colons);
            i += 2;
        } else {
            out.push(Tok::P(c));
            i += 1;
        }
    }
    out
}

/// `r"`, `r#"`, `b"`, `br#"`: the index after the opening quote and the
/// number of `#`s, if a (raw or byte) string starts at `i`.
fn raw_string_start(s: &[char], i: usize) -> Option<(usize, usize)> {
    let mut j = i;
    if s[j] == 'b' {
        j += 1;
    }
    let raw = s.get(j) == Some(&'r');
    if raw {
        j += 1;
    }
    let mut hashes = 0;
    while raw && s.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    (s.get(j) == Some(&'"') && (raw || j == i + 1)).then_some((j + 1, if raw { hashes } else { 0 }))
}

/// The index after a string's closing quote (and `hashes` `#`s); escapes
/// count only in non-raw strings (`hashes == 0` is also a plain string, where
/// `\"` does not close: harmless for raw `r"…"`, which cannot hold `\"`).
fn skip_string(s: &[char], mut i: usize, hashes: usize) -> usize {
    while i < s.len() {
        if s[i] == '\\' && hashes == 0 {
            i += 2;
            continue;
        }
        if s[i] == '"' && (0..hashes).all(|k| s.get(i + 1 + k) == Some(&'#')) {
            return i + 1 + hashes;
        }
        i += 1;
    }
    i
}

fn ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(w)) => Some(w),
        _ => None,
    }
}

/// Whether the attribute starting at `i` (`#` `[` or `#` `!` `[`) is
/// `cfg(test)`, and the index after it.
fn attribute(t: &[Tok], i: usize) -> Option<(bool, usize)> {
    let mut j = i + 1;
    if t.get(j) == Some(&Tok::P('!')) {
        j += 1;
    }
    if t.get(j) != Some(&Tok::P('[')) {
        return None;
    }
    let start = j;
    let end = close(t, j)?;
    let test = t[start + 1..end]
        == [
            Tok::Ident("cfg".into()),
            Tok::P('('),
            Tok::Ident("test".into()),
            Tok::P(')'),
        ];
    Some((test, end + 1))
}

/// The index of the bracket closing the one at `i`.
fn close(t: &[Tok], i: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (j, tok) in t.iter().enumerate().skip(i) {
        match tok {
            Tok::P('(' | '[' | '{') => depth += 1,
            Tok::P(')' | ']' | '}') => {
                depth -= 1;
                if depth == 0 {
                    return Some(j);
                }
            }
            _ => {}
        }
    }
    None
}

/// The tokens without test code: an item under `#[cfg(test)]` is dropped
/// (a `#[cfg(test)] mod x;` with it, so its file is never read), a file
/// under `#![cfg(test)]` is dropped whole.
pub fn without_tests(t: &[Tok]) -> Vec<Tok> {
    let (mut out, mut i) = (Vec::new(), 0);
    while i < t.len() {
        if t[i] == Tok::P('#') {
            if let Some((test, after)) = attribute(t, i) {
                if !test {
                    out.extend_from_slice(&t[i..after]);
                    i = after;
                    continue;
                }
                if t.get(i + 1) == Some(&Tok::P('!')) {
                    return Vec::new();
                }
                // Skip the item: further attributes, then up to its `;` or
                // its body's closing brace.
                let mut j = after;
                while t.get(j) == Some(&Tok::P('#')) {
                    j = attribute(t, j).map_or(j + 1, |(_, a)| a);
                }
                let mut depth = 0;
                while j < t.len() {
                    match &t[j] {
                        Tok::P('(' | '[') => depth += 1,
                        Tok::P(')' | ']') => depth -= 1,
                        Tok::P(';') if depth == 0 => break,
                        Tok::P('{') if depth == 0 => {
                            j = close(t, j).unwrap_or(t.len());
                            break;
                        }
                        _ => {}
                    }
                    j += 1;
                }
                i = j + 1;
                continue;
            }
        }
        out.push(t[i].clone());
        i += 1;
    }
    out
}

/// One name a `use` tree binds: its path as written, the name it binds
/// (`None` for a glob), and whether the `use` is `pub` (a re-export).
#[derive(Clone, Debug, PartialEq)]
pub struct Leaf {
    pub path: Vec<String>,
    pub name: Option<String>,
    pub public: bool,
}

/// The parts of one file that matter for the graph.
#[derive(Debug, Default)]
pub struct Parsed {
    /// `mod x;` declarations (name, `#[path]` if any) outside test code.
    pub mods: Vec<(String, Option<String>)>,
    pub uses: Vec<Leaf>,
    /// Paths in code (outside `use` items), at least two segments long.
    pub paths: Vec<Vec<String>>,
    /// Identifiers in code outside `use` items, to tell a re-export the
    /// file itself uses from a pure re-export.
    pub words: BTreeSet<String>,
    /// Inline modules `mod x { … }` outside test code.
    pub inline: Vec<(String, Parsed)>,
}

/// Parses a source file's non-test code.
pub fn parse(text: &str) -> Parsed {
    parse_tokens(&without_tests(&lex(text)))
}

fn parse_tokens(t: &[Tok]) -> Parsed {
    let mut p = Parsed::default();
    let mut i = 0;
    let mut pending_path: Option<String> = None;
    while i < t.len() {
        match &t[i] {
            Tok::P('#') if t.get(i + 1) == Some(&Tok::P('[')) => {
                let end = close(t, i + 1).unwrap_or(t.len() - 1);
                if ident(t.get(i + 2)) == Some("path") {
                    pending_path = Some(String::new()); // `#[path = "…"]`: the literal was lexed away
                }
                i = end + 1;
                continue;
            }
            Tok::Ident(w) if w == "use" => {
                let public = is_pub(t, i);
                let mut j = i + 1;
                let mut leaves = Vec::new();
                tree(t, &mut j, Vec::new(), &mut leaves);
                p.uses.extend(
                    leaves
                        .into_iter()
                        .map(|(path, name)| Leaf { path, name, public }),
                );
                i = j;
                continue;
            }
            Tok::Ident(w) if w == "mod" && t.get(i.wrapping_sub(1)) != Some(&Tok::Colons) => {
                if let Some(name) = ident(t.get(i + 1)) {
                    match t.get(i + 2) {
                        Some(Tok::P(';')) => {
                            p.mods.push((name.to_string(), pending_path.take()));
                            i += 3; // the name declares, it does not use
                            continue;
                        }
                        Some(Tok::P('{')) => {
                            let end = close(t, i + 2).unwrap_or(t.len());
                            p.inline
                                .push((name.to_string(), parse_tokens(&t[i + 3..end])));
                            i = end + 1;
                            continue;
                        }
                        _ => {}
                    }
                }
            }
            Tok::Ident(w) => {
                p.words.insert(w.clone());
                if t.get(i.wrapping_sub(1)) != Some(&Tok::Colons) {
                    let mut path = vec![w.clone()];
                    let mut j = i;
                    while t.get(j + 1) == Some(&Tok::Colons) {
                        match ident(t.get(j + 2)) {
                            Some(n) => path.push(n.to_string()),
                            None => break,
                        }
                        j += 2;
                    }
                    if path.len() > 1 {
                        p.paths.push(path);
                    }
                }
            }
            _ => {}
        }
        if matches!(t[i], Tok::P(';' | '{' | '}')) {
            pending_path = None;
        }
        i += 1;
    }
    p
}

/// Whether the `use` at `i` is `pub` or `pub(…)`.
fn is_pub(t: &[Tok], i: usize) -> bool {
    match t.get(i.wrapping_sub(1)) {
        Some(Tok::Ident(w)) => w == "pub",
        Some(Tok::P(')')) => (0..i)
            .rev()
            .find(|&k| t[k] == Tok::P('('))
            .is_some_and(|k| ident(t.get(k.wrapping_sub(1))) == Some("pub")),
        _ => false,
    }
}

/// Reads a use tree from `*j` up to its end (`,`, `}` or `;`), pushing the
/// (path, bound name) of each leaf.
fn tree(
    t: &[Tok],
    j: &mut usize,
    mut prefix: Vec<String>,
    out: &mut Vec<(Vec<String>, Option<String>)>,
) {
    if t.get(*j) == Some(&Tok::Colons) {
        *j += 1; // a leading `::`: an external crate
        prefix.push("::".into());
    }
    loop {
        match t.get(*j) {
            Some(Tok::Ident(w)) => {
                let w = w.clone();
                *j += 1;
                if t.get(*j) == Some(&Tok::Colons) {
                    *j += 1;
                    prefix.push(w);
                    continue;
                }
                let name = if ident(t.get(*j)) == Some("as") {
                    *j += 2;
                    ident(t.get(*j - 1))
                        .filter(|n| *n != "_")
                        .map(str::to_string)
                } else if w == "self" {
                    prefix.last().cloned()
                } else {
                    Some(w.clone())
                };
                if w != "self" {
                    prefix.push(w);
                }
                out.push((prefix, name));
            }
            Some(Tok::P('*')) => {
                *j += 1;
                out.push((prefix, None));
            }
            Some(Tok::P('{')) => {
                *j += 1;
                while !matches!(t.get(*j), Some(Tok::P('}')) | None) {
                    tree(t, j, prefix.clone(), out);
                    if t.get(*j) == Some(&Tok::P(',')) {
                        *j += 1;
                    }
                }
                *j += 1;
            }
            _ => {}
        }
        return;
    }
}

//! The file-level import graph of a crate, read from its sources: a small
//! Rust lexer (comments, strings and test code dropped), the `mod` tree from
//! the crate root, every `use` tree and every path in code, each resolved
//! through re-exports to the file that defines what it names.

use std::collections::{BTreeMap, BTreeSet, HashMap};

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

/// A crate's files (paths relative to `src`, e.g. `ground/problem.rs`) and
/// their module paths, from the root's `mod` tree.
pub struct Crate {
    pub files: Vec<String>,
    /// Module path → its unit: a file, or an inline module in one.
    modules: HashMap<Vec<String>, usize>,
    units: Vec<Unit>,
}

/// A module's code: the file it is in, its path, what it says.
struct Unit {
    file: usize,
    module: Vec<String>,
    parsed: Parsed,
}

impl Crate {
    /// Follows `mod` declarations from `root` (`lib.rs` or `main.rs`) through
    /// `texts`; files only test code declares are left out.
    pub fn load(root: &str, texts: &BTreeMap<String, String>) -> Result<Crate, String> {
        let mut c = Crate {
            files: Vec::new(),
            modules: HashMap::new(),
            units: Vec::new(),
        };
        let mut todo = vec![(root.to_string(), Vec::<String>::new())];
        while let Some((file, module)) = todo.pop() {
            let text = texts.get(&file).ok_or(format!("{file}: no such file"))?;
            let parsed = parse(text);
            // A child of `a/b.rs` or `a/b/mod.rs` lives in `a/b/`; of the root, beside it.
            let dir = match file.rsplit_once('/') {
                Some((d, f)) if f == "mod.rs" => format!("{d}/"),
                _ if module.is_empty() => String::new(),
                _ => format!("{}/", file.trim_end_matches(".rs")),
            };
            for (name, path) in &parsed.mods {
                if path.is_some() {
                    return Err(format!(
                        "{file}: `#[path] mod {name};` outside test code is not followed"
                    ));
                }
                let flat = format!("{dir}{name}.rs");
                let nested = format!("{dir}{name}/mod.rs");
                let child = if texts.contains_key(&flat) {
                    flat
                } else {
                    nested
                };
                let mut m = module.clone();
                m.push(name.clone());
                todo.push((child, m));
            }
            c.files.push(file);
            c.add(c.files.len() - 1, module, parsed);
        }
        Ok(c)
    }

    fn add(&mut self, file: usize, module: Vec<String>, mut parsed: Parsed) {
        for (name, inner) in std::mem::take(&mut parsed.inline) {
            let mut m = module.clone();
            m.push(name.clone());
            parsed.mods.push((name, None)); // a child, for paths through it
            self.add(file, m, inner);
        }
        self.modules.insert(module.clone(), self.units.len());
        self.units.push(Unit {
            file,
            module,
            parsed,
        });
    }

    /// The module path of file `f`, `a::b` (empty for the root).
    pub fn module(&self, f: usize) -> String {
        let u = self
            .units
            .iter()
            .filter(|u| u.file == f)
            .min_by_key(|u| u.module.len())
            .unwrap();
        u.module.join("::")
    }

    /// The absolute module path `path` (as written in unit `f`) stands for,
    /// or `None` for another crate's path.
    fn absolute(&self, f: usize, path: &[String], depth: usize) -> Option<Vec<String>> {
        let here = &self.units[f].module;
        let (first, mut rest) = path.split_first()?;
        let mut abs = match first.as_str() {
            "crate" | "$crate" => Vec::new(),
            "self" | "super" => {
                let (mut m, mut segs) = (here.clone(), path);
                while let Some((seg, tail)) = segs.split_first() {
                    match seg.as_str() {
                        "self" => {}
                        "super" => {
                            m.pop()?;
                        }
                        _ => break,
                    }
                    segs = tail;
                }
                rest = segs;
                m
            }
            _ if self.units[f].parsed.mods.iter().any(|(m, _)| m == first) => {
                let mut m = here.clone();
                m.push(first.clone());
                m
            }
            _ if depth < 8 => {
                let leaf = self.units[f]
                    .parsed
                    .uses
                    .iter()
                    .find(|l| l.name.as_ref() == Some(first))?;
                self.absolute(f, &leaf.path, depth + 1)?
            }
            _ => return None,
        };
        abs.extend(rest.iter().cloned());
        Some(abs)
    }

    /// The unit defining what absolute path `abs` names, through re-exports.
    fn unit_of(&self, abs: &[String], depth: usize) -> Option<usize> {
        let k = (0..=abs.len())
            .rev()
            .find(|&k| self.modules.contains_key(&abs[..k]))?;
        let g = self.modules[&abs[..k]];
        let Some(name) = abs.get(k) else {
            return Some(g);
        };
        if depth < 16 {
            if let Some(leaf) = self.units[g]
                .parsed
                .uses
                .iter()
                .find(|l| l.name.as_ref() == Some(name))
            {
                if let Some(mut target) = self.absolute(g, &leaf.path, 0) {
                    target.extend(abs[k + 1..].iter().cloned());
                    return self.unit_of(&target, depth + 1).or(Some(g));
                }
            }
        }
        Some(g)
    }

    /// The file path `path` (as written in unit `u`) names.
    fn resolve(&self, u: usize, path: &[String]) -> Option<usize> {
        Some(self.units[self.unit_of(&self.absolute(u, path, 0)?, 0)?].file)
    }

    /// Edges file → file (self-loops dropped). A `pub use` counts only when
    /// the file itself uses the name (a pure re-export is a doorway).
    pub fn edges(&self) -> BTreeSet<(usize, usize)> {
        let mut out = BTreeSet::new();
        for (u, unit) in self.units.iter().enumerate() {
            let (f, p) = (unit.file, &unit.parsed);
            let used = p
                .uses
                .iter()
                .filter(|l| !l.public || l.name.as_ref().is_some_and(|n| p.words.contains(n)));
            let targets = used
                .map(|l| &l.path)
                .chain(&p.paths)
                .filter_map(|path| self.resolve(u, path));
            out.extend(targets.filter(|&g| g != f).map(|g| (f, g)));
        }
        out
    }
}

/// A circle of the graph: a strongly connected component of more than one
/// node (sorted), and one shortest closed walk in it from its first node
/// (`a → b → … → a`).
#[derive(Debug, PartialEq)]
pub struct Circle {
    pub members: Vec<usize>,
    pub walk: Vec<usize>,
}

/// The circles of a graph on `n` nodes.
pub fn circles(n: usize, edges: &BTreeSet<(usize, usize)>) -> Vec<Circle> {
    let mut adj = vec![Vec::new(); n];
    for &(a, b) in edges {
        adj[a].push(b);
    }
    // Tarjan's SCC, iterative.
    let (mut index, mut low, mut on) = (vec![usize::MAX; n], vec![0; n], vec![false; n]);
    let (mut stack, mut sccs, mut next) = (Vec::new(), Vec::new(), 0);
    for s in 0..n {
        if index[s] != usize::MAX {
            continue;
        }
        let mut call = vec![(s, 0usize)];
        index[s] = next;
        low[s] = next;
        next += 1;
        stack.push(s);
        on[s] = true;
        while let Some(&mut (v, ref mut k)) = call.last_mut() {
            if let Some(&w) = adj[v].get(*k) {
                *k += 1;
                if index[w] == usize::MAX {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w);
                    on[w] = true;
                    call.push((w, 0));
                } else if on[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(u, _)) = call.last() {
                    low[u] = low[u].min(low[v]);
                }
                if low[v] == index[v] {
                    let mut scc = Vec::new();
                    while let Some(w) = stack.pop() {
                        on[w] = false;
                        scc.push(w);
                        if w == v {
                            break;
                        }
                    }
                    if scc.len() > 1 {
                        scc.sort();
                        sccs.push(scc);
                    }
                }
            }
        }
    }
    // One concrete cycle per component: a shortest way back to its first node.
    sccs.into_iter()
        .map(|scc| {
            let start = scc[0];
            let mut prev: HashMap<usize, usize> = HashMap::new();
            let mut queue = std::collections::VecDeque::from([start]);
            'bfs: while let Some(v) = queue.pop_front() {
                for &w in &adj[v] {
                    if !scc.contains(&w) {
                        continue;
                    }
                    if w == start {
                        prev.insert(usize::MAX, v);
                        break 'bfs;
                    }
                    if let std::collections::hash_map::Entry::Vacant(e) = prev.entry(w) {
                        e.insert(v);
                        queue.push_back(w);
                    }
                }
            }
            let mut walk = vec![start];
            let mut v = prev[&usize::MAX];
            while v != start {
                walk.push(v);
                v = prev[&v];
            }
            walk[1..].reverse();
            walk.push(start);
            Circle { members: scc, walk }
        })
        .collect()
}

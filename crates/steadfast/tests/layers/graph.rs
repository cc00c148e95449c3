//! The file-level import graph of a crate: the `mod` tree from the crate
//! root, every `use` leaf and every path in code resolved through
//! re-exports to the file that defines what it names, and the graph's
//! circles.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use super::parse::{parse, Parsed};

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
                Some((d, "mod.rs")) => format!("{d}/"),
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

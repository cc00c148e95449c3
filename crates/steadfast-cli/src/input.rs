//! Reading scenario files: TOML by default, JSON for `.json` files (and,
//! for a name without either extension such as `-` or `/dev/stdin`, a
//! document whose first character is `{`). Both formats follow one set of
//! rules (a fixed-size array such as a position takes exactly its number of
//! elements; nothing may follow the document; a leading UTF-8 byte-order
//! mark is skipped), and errors carry the line and column where the parser
//! knows them and the path of the offending field; validation errors (from
//! the library) name the field. Every input is read once (a pipe cannot be
//! read twice), with a cap of [`MAX_INPUT_BYTES`], and parsed from memory.

use std::io::Read;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use steadfast::text::Format;
use steadfast::urdf::UrdfMotionScenario;

use crate::Failure;

/// The largest scenario or CSV file read, bytes (16 MiB): the thesis'
/// scenarios are under 4 kB, and 16 MiB of CSV is about a million samples.
pub const MAX_INPUT_BYTES: u64 = steadfast::text::MAX_TEXT_BYTES as u64;

/// How standard input is named in messages when given as `-`.
pub const STDIN_NAME: &str = "<stdin>";

/// The text of `reader`, named `shown` in messages, read with a limit of
/// [`MAX_INPUT_BYTES`] (so `/dev/zero` or a huge file is refused after
/// 16 MiB, not read whole); a leading byte-order mark is dropped.
fn read_capped(shown: &str, reader: impl Read) -> Result<String, Failure> {
    let mut bytes = Vec::new();
    reader
        .take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(Failure::Input(format!(
            "{shown}: larger than the {} MiB limit on input files",
            MAX_INPUT_BYTES >> 20
        )));
    }
    let mut text = String::from_utf8(bytes).map_err(|e| {
        Failure::Input(format!(
            "{shown}: not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// The text of `path` (a CSV or URDF file a scenario names), read once with
/// a limit of [`MAX_INPUT_BYTES`].
pub fn read_text(path: &Path) -> Result<String, Failure> {
    let shown = path.display().to_string();
    let file = std::fs::File::open(path)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    read_capped(&shown, file)
}

/// A scenario file read once: its name for messages, its text, its format
/// and the folder its relative paths (CSV, URDF) are taken from.
pub struct Source {
    /// The file as given (`<stdin>` for `-`), the prefix of messages.
    pub name: String,
    /// Its text, without a byte-order mark.
    pub text: String,
    json: bool,
    dir: PathBuf,
    /// Read from standard input or a pipe: relative paths are taken from
    /// the current folder.
    piped: bool,
}

impl Source {
    /// Reads `path` once; `-` is standard input. A path that is not a
    /// regular file (`/dev/stdin`, a pipe from `<(…)`) takes its relative
    /// paths from the current folder, as `-` does.
    pub fn read(path: &str) -> Result<Self, Failure> {
        let (name, text) = if path == "-" {
            let text = read_capped(STDIN_NAME, std::io::stdin().lock())?;
            (STDIN_NAME.to_string(), text)
        } else {
            (path.to_string(), read_text(Path::new(path))?)
        };
        let regular = path != "-" && std::fs::metadata(path).is_ok_and(|m| m.is_file());
        let dir = if regular {
            Path::new(path)
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .unwrap_or(Path::new("."))
                .to_path_buf()
        } else {
            PathBuf::from(".")
        };
        // An empty pipe usually means the command feeding it failed: say
        // so, rather than name the first missing field (as for a file).
        if !regular && text.trim().is_empty() {
            return Err(Failure::Input(format!(
                "{name}: empty: no scenario to read"
            )));
        }
        let mut src = Self::from_text(name, text, dir);
        src.piped = !regular;
        Ok(src)
    }

    /// A source from text in memory, named `name` (its extension, else its
    /// first character, gives the format).
    pub fn from_text(name: String, text: String, dir: PathBuf) -> Self {
        let json = is_json(&name, &text);
        Self {
            name,
            text,
            json,
            dir,
            piped: false,
        }
    }

    /// Whether the text is read as JSON (else TOML).
    pub fn is_json(&self) -> bool {
        self.json
    }

    /// The folder relative paths in the scenario are taken from.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// A file the scenario names could not be read: say where relative
    /// paths were looked for when the scenario came through a pipe.
    fn named_file_error(&self, f: Failure) -> Failure {
        match f {
            Failure::Input(m) if self.piped => Failure::Input(format!(
                "{m} (a scenario read from standard input or a pipe takes its relative paths from the current folder)"
            )),
            other => other,
        }
    }

    /// Parses the text as TOML or JSON into `T`.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, Failure> {
        parse_as(&self.name, &self.text, self.json)
    }

    /// The document as a generic value, `None` when it does not parse (the
    /// typed reader then reports the error with its line).
    fn document(&self) -> Option<Document> {
        if self.json {
            serde_json::from_str(&self.text).ok().map(Document::Json)
        } else {
            self.text.parse().ok().map(Document::Toml)
        }
    }

    /// Whether the document has the top-level key `key`.
    pub fn has_key(&self, key: &str) -> bool {
        match self.document() {
            Some(Document::Json(v)) => v.get(key).is_some(),
            Some(Document::Toml(t)) => t.contains_key(key),
            None => false,
        }
    }

    /// Whether the motion scenario describes a URDF robot: its `[robot]`
    /// table has a `urdf` key. A document that does not parse is not one
    /// (its own reader reports the error).
    pub fn is_urdf_motion(&self) -> bool {
        match self.document() {
            Some(Document::Json(v)) => v.get("robot").and_then(|r| r.get("urdf")).is_some(),
            Some(Document::Toml(t)) => t
                .get("robot")
                .and_then(|r| r.as_table())
                .is_some_and(|r| r.contains_key("urdf")),
            None => false,
        }
    }
}

/// A parsed document, for looking at its keys before the typed read.
enum Document {
    Json(serde_json::Value),
    Toml(toml::Table),
}

/// Whether the text of `name` is JSON: by its extension, `.json` or
/// `.toml`, else (`-`, `/dev/stdin`, a name without either) by its first
/// character, since a TOML document cannot begin with `{` and a scenario
/// in JSON must.
fn is_json(name: &str, text: &str) -> bool {
    if name.ends_with(".json") {
        true
    } else if name.ends_with(".toml") {
        false
    } else {
        text.trim_start().starts_with('{')
    }
}

/// One reader for every front end: the library's ([`steadfast::text`]).
fn parse_as<T: DeserializeOwned>(name: &str, text: &str, json: bool) -> Result<T, Failure> {
    let format = if json { Format::Json } else { Format::Toml };
    steadfast::text::parse(text, format).map_err(|e| Failure::Input(e.in_file(name)))
}

/// Parses `text`, the contents of `name`, as [`Source::parse`] does (the
/// fuzz targets' entry point).
pub fn parse<T: DeserializeOwned>(name: &str, text: &str) -> Result<T, Failure> {
    parse_as(name, text, is_json(name, text))
}

/// Reads `path` once (`-`: standard input) and parses it into `T`.
pub fn read<T: DeserializeOwned>(path: &str) -> Result<T, Failure> {
    Source::read(path)?.parse()
}

/// Reads a motion scenario. A `[[motion]]` entry may give its samples in a
/// CSV file instead of inline: `csv = "theta.csv"` (path relative to the
/// scenario file; two columns t (s), q (rad); a header line and `#` comments
/// are allowed) with `interpolation = "linear" | "cubic"`. The file's rows
/// become the entry's `samples`, so the library sees one schema.
pub fn read_motion<T: DeserializeOwned>(src: &Source) -> Result<T, Failure> {
    let path = src.name.as_str();
    if src.is_json() || !src.text.contains("csv") {
        return src.parse();
    }
    let mut doc: toml::Table = match toml::from_str(&src.text) {
        Ok(d) => d,
        Err(_) => return src.parse(),
    };
    let dir = src.dir();
    if let Some(toml::Value::Array(motions)) = doc.get_mut("motion") {
        for (k, m) in motions.iter_mut().enumerate() {
            let Some(table) = m.as_table_mut() else {
                continue;
            };
            let Some(csv) = table.remove("csv") else {
                continue;
            };
            let field = format!("motion[{k}].csv");
            let name = csv
                .as_str()
                .ok_or_else(|| Failure::Input(format!("{path}: {field}: must be a file name")))?;
            let samples = read_csv(&dir.join(name), &field).map_err(|f| src.named_file_error(f))?;
            table.insert("kind".into(), toml::Value::String("samples".into()));
            table.insert("samples".into(), toml::Value::Array(samples));
        }
    }
    steadfast::text::from_toml_table(doc).map_err(|e| Failure::Input(e.in_file(path)))
}

/// `[t, q]` rows of a two-column CSV file: blank lines and `#` comments
/// (whole lines or after the values) are skipped, one header line before
/// the first row is allowed; every value must be finite and t strictly
/// increasing, reported with the file and line.
pub fn read_csv(file: &Path, field: &str) -> Result<Vec<toml::Value>, Failure> {
    let shown = file.display();
    let text = read_text(file).map_err(|f| match f {
        Failure::Input(m) => Failure::Input(format!("{field}: {m}")),
        other => other,
    })?;
    parse_csv(&shown.to_string(), &text)
}

/// The rows of [`read_csv`] from the text of `shown`.
pub fn parse_csv(shown: &str, text: &str) -> Result<Vec<toml::Value>, Failure> {
    let max = steadfast::limits::MAX_TRAJECTORY_SAMPLES;
    let mut rows = Vec::new();
    let mut header_seen = false;
    let mut last_t = f64::NEG_INFINITY;
    for (n, raw) in text.lines().enumerate() {
        let at = n + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse().ok()).collect();
        let v = match parsed {
            Some(v) if v.len() == 2 => v,
            // A header line (names, no number, before the first row) is allowed.
            None if rows.is_empty()
                && !header_seen
                && cells.iter().all(|c| c.parse::<f64>().is_err()) =>
            {
                header_seen = true;
                continue;
            }
            _ => {
                return Err(Failure::Input(format!(
                    "{shown}:{at}: expected two numbers `t, q`, got `{line}`"
                )))
            }
        };
        for (name, x) in [("t", v[0]), ("q", v[1])] {
            if !x.is_finite() {
                return Err(Failure::Input(format!(
                    "{shown}:{at}: {name} must be a finite number, got {x}"
                )));
            }
        }
        if rows.is_empty() && v[0] < 0.0 {
            return Err(Failure::Input(format!(
                "{shown}:{at}: t = {} s is before t = 0: the motion is checked on [0, t_f] \
                 (thesis §5.5), so its start would go unchecked; shift the times to start at t ≥ 0",
                v[0]
            )));
        }
        if v[0] <= last_t {
            return Err(Failure::Input(format!(
                "{shown}:{at}: times must be strictly increasing, got t = {} after t = {last_t}",
                v[0]
            )));
        }
        last_t = v[0];
        if rows.len() == max {
            return Err(Failure::Input(format!(
                "{shown}:{at}: at most {max} samples are supported"
            )));
        }
        rows.push(toml::Value::Array(vec![
            toml::Value::Float(v[0]),
            toml::Value::Float(v[1]),
        ]));
    }
    Ok(rows)
}

/// Most rows a joint-trajectory CSV file may have, checked while reading.
const MAX_CSV_ROWS: usize = 1_000_000;

/// Reads a URDF motion scenario and the URDF text it names (path relative
/// to the scenario file). Its `motion` is a table keyed by joint name, or
/// `motion = { csv = "q.csv", interpolation = "linear" | "cubic" }`: a CSV
/// file (relative to the scenario) whose header is `t` then one column per
/// joint name, one row per sample (`#` comments and blank lines allowed).
pub fn read_urdf_motion(src: &Source) -> Result<(UrdfMotionScenario, String), Failure> {
    let (path, text, dir) = (src.name.as_str(), src.text.as_str(), src.dir());
    let csv_motion = !src.is_json()
        && toml::from_str::<toml::Table>(text).is_ok_and(|t| {
            t.get("motion")
                .and_then(|m| m.as_table())
                .is_some_and(|m| m.get("csv").is_some_and(|c| c.is_str()))
        });
    let sc: UrdfMotionScenario = if csv_motion {
        let mut doc: toml::Table =
            toml::from_str(text).map_err(|e| Failure::Input(format!("{path}: {}", e.message())))?;
        let Some(toml::Value::Table(m)) = doc.get_mut("motion") else {
            return Err(Failure::Input(format!("{path}: motion: must be a table")));
        };
        let name = m.remove("csv").and_then(|c| c.as_str().map(String::from));
        let interpolation = m.remove("interpolation").ok_or_else(|| {
            Failure::Input(format!(
                "{path}: motion.interpolation: missing (\"linear\" or \"cubic\")"
            ))
        })?;
        if let Some(k) = m.keys().next() {
            return Err(Failure::Input(format!(
                "{path}: motion.{k}: a CSV motion takes only `csv` and `interpolation`"
            )));
        }
        let name = name.unwrap_or_default();
        let columns =
            read_joint_csv(&dir.join(&name), &name).map_err(|f| src.named_file_error(f))?;
        for (joint, samples) in columns {
            let mut t = toml::Table::new();
            t.insert("kind".into(), toml::Value::String("samples".into()));
            t.insert("samples".into(), toml::Value::Array(samples));
            t.insert("interpolation".into(), interpolation.clone());
            m.insert(joint, toml::Value::Table(t));
        }
        steadfast::text::from_toml_table(doc).map_err(|e| Failure::Input(e.in_file(path)))?
    } else {
        src.parse()?
    };
    let urdf_path = dir.join(&sc.robot.urdf);
    let urdf = read_text(&urdf_path).map_err(|e| match e {
        Failure::Input(m) => {
            src.named_file_error(Failure::Input(format!("{path}: robot.urdf: {m}")))
        }
        other => other,
    })?;
    Ok((sc, urdf))
}

/// The columns of a joint CSV file: (joint name, `[t, q]` rows).
fn read_joint_csv(
    file: &std::path::Path,
    field: &str,
) -> Result<Vec<(String, Vec<toml::Value>)>, Failure> {
    let shown = file.display();
    let text = read_text(file).map_err(|e| match e {
        Failure::Input(m) => Failure::Input(format!("motion.csv: {field}: {m}")),
        other => other,
    })?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (n0, header) = lines
        .next()
        .ok_or_else(|| Failure::Input(format!("{shown}: empty (needs a header `t,joint,…`)")))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names.first() != Some(&"t") || names.len() < 2 {
        return Err(Failure::Input(format!(
            "{shown}:{n0}: the header must be `t` then one column per joint name, got `{header}`"
        )));
    }
    for (i, n) in names.iter().enumerate().skip(1) {
        if n.is_empty() || names[..i].contains(n) {
            return Err(Failure::Input(format!(
                "{shown}:{n0}: column {}: empty or repeated joint name `{n}`",
                i + 1
            )));
        }
    }
    let mut columns: Vec<Vec<toml::Value>> = vec![Vec::new(); names.len() - 1];
    for (count, (n, line)) in lines.enumerate() {
        if count >= MAX_CSV_ROWS {
            return Err(Failure::Input(format!(
                "{shown}: more than {MAX_CSV_ROWS} rows"
            )));
        }
        let cells: Option<Vec<f64>> = line.split(',').map(|c| c.trim().parse().ok()).collect();
        match cells {
            Some(v) if v.len() == names.len() => {
                for (col, q) in columns.iter_mut().zip(&v[1..]) {
                    col.push(toml::Value::Array(vec![
                        toml::Value::Float(v[0]),
                        toml::Value::Float(*q),
                    ]));
                }
            }
            _ => {
                return Err(Failure::Input(format!(
                    "{shown}:{n}: expected {} numbers (`{header}`), got `{line}`",
                    names.len()
                )))
            }
        }
    }
    Ok(names[1..]
        .iter()
        .map(|s| s.to_string())
        .zip(columns)
        .collect())
}

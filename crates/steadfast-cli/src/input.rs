//! Reading scenario files: TOML by default, JSON for `.json` files. Both
//! formats follow one set of rules (a fixed-size array such as a position
//! takes exactly its number of elements; nothing may follow the document),
//! and errors carry the line and column where the parser knows them and the
//! path of the offending field; validation errors (from the library) name
//! the field. Reads are capped at [`MAX_INPUT_BYTES`].

use std::io::Read;
use std::path::Path;

use serde::de::DeserializeOwned;
use steadfast::text::Format;
use steadfast::urdf::UrdfMotionScenario;

use crate::Failure;

/// The largest scenario or CSV file read, bytes (16 MiB): the thesis'
/// scenarios are under 4 kB, and 16 MiB of CSV is about a million samples.
pub const MAX_INPUT_BYTES: u64 = steadfast::text::MAX_TEXT_BYTES as u64;

/// The text of `path`, read with a limit of [`MAX_INPUT_BYTES`] (so
/// `/dev/zero` or a huge file is refused after 16 MiB, not read whole).
pub fn read_text(path: &Path) -> Result<String, Failure> {
    let shown = path.display();
    let file = std::fs::File::open(path)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(Failure::Input(format!(
            "{shown}: larger than the {} MiB limit on input files",
            MAX_INPUT_BYTES >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        Failure::Input(format!(
            "{shown}: not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Parses `path` as TOML or (by extension) JSON into `T`.
pub fn read<T: DeserializeOwned>(path: &str) -> Result<T, Failure> {
    let text = read_text(Path::new(path))?;
    parse(path, &text)
}

/// Parses `text`, the contents of `path`, as TOML or (by the extension of
/// `path`) JSON into `T`, by the library's one rule set for every front end
/// ([`steadfast::text`]).
pub fn parse<T: DeserializeOwned>(path: &str, text: &str) -> Result<T, Failure> {
    steadfast::text::parse(text, Format::of_path(path)).map_err(|e| Failure::Input(e.in_file(path)))
}

/// Reads a motion scenario. A `[[motion]]` entry may give its samples in a
/// CSV file instead of inline: `csv = "theta.csv"` (path relative to the
/// scenario file; two columns t (s), q (rad); a header line and `#` comments
/// are allowed) with `interpolation = "linear" | "cubic"`. The file's rows
/// become the entry's `samples`, so the library sees one schema.
pub fn read_motion<T: DeserializeOwned>(path: &str) -> Result<T, Failure> {
    let text = read_text(Path::new(path))?;
    if path.ends_with(".json") || !text.contains("csv") {
        return parse(path, &text);
    }
    let mut doc: toml::Table = match toml::from_str(&text) {
        Ok(d) => d,
        Err(_) => return parse(path, &text),
    };
    let dir = Path::new(path).parent().unwrap_or(Path::new("."));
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
            let samples = read_csv(&dir.join(name), &field)?;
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

/// Whether the motion scenario `path` describes a URDF robot: its `[robot]`
/// table has a `urdf` key. A file that does not parse is not one (its own
/// reader reports the error).
pub fn is_urdf_motion(path: &str) -> bool {
    let Ok(text) = read_text(Path::new(path)) else {
        return false;
    };
    if path.ends_with(".json") {
        serde_json::from_str::<serde_json::Value>(&text)
            .is_ok_and(|v| v.get("robot").and_then(|r| r.get("urdf")).is_some())
    } else {
        text.parse::<toml::Table>().is_ok_and(|t| {
            t.get("robot")
                .and_then(|r| r.as_table())
                .is_some_and(|r| r.contains_key("urdf"))
        })
    }
}

/// Reads a URDF motion scenario and the URDF text it names (path relative
/// to the scenario file). Its `motion` is a table keyed by joint name, or
/// `motion = { csv = "q.csv", interpolation = "linear" | "cubic" }`: a CSV
/// file (relative to the scenario) whose header is `t` then one column per
/// joint name, one row per sample (`#` comments and blank lines allowed).
pub fn read_urdf_motion(path: &str) -> Result<(UrdfMotionScenario, String), Failure> {
    let text = read_text(Path::new(path))?;
    let dir = std::path::Path::new(path)
        .parent()
        .unwrap_or(std::path::Path::new("."));
    let csv_motion = !path.ends_with(".json")
        && toml::from_str::<toml::Table>(&text).is_ok_and(|t| {
            t.get("motion")
                .and_then(|m| m.as_table())
                .is_some_and(|m| m.get("csv").is_some_and(|c| c.is_str()))
        });
    let sc: UrdfMotionScenario = if csv_motion {
        let mut doc: toml::Table = toml::from_str(&text)
            .map_err(|e| Failure::Input(format!("{path}: {}", e.message())))?;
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
        for (joint, samples) in read_joint_csv(&dir.join(&name), &name)? {
            let mut t = toml::Table::new();
            t.insert("kind".into(), toml::Value::String("samples".into()));
            t.insert("samples".into(), toml::Value::Array(samples));
            t.insert("interpolation".into(), interpolation.clone());
            m.insert(joint, toml::Value::Table(t));
        }
        steadfast::text::from_toml_table(doc).map_err(|e| Failure::Input(e.in_file(path)))?
    } else {
        read(path)?
    };
    let urdf_path = dir.join(&sc.robot.urdf);
    let urdf = read_text(&urdf_path).map_err(|e| match e {
        Failure::Input(m) => Failure::Input(format!("{path}: robot.urdf: {m}")),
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

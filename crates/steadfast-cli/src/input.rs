//! Reading scenario files: TOML by default, JSON for `.json` files. Parse
//! errors carry line and column and the path of the offending field;
//! validation errors (from the library) name the field.

use serde::de::DeserializeOwned;

use crate::Failure;

/// Parses `path` as TOML or (by extension) JSON into `T`.
pub fn read<T: DeserializeOwned>(path: &str) -> Result<T, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("{path}: cannot read: {e}")))?;
    let field = |p: &serde_path_to_error::Path| {
        let s = p.to_string();
        if s == "." {
            String::new()
        } else {
            format!("{s}: ")
        }
    };
    if path.ends_with(".json") {
        let de = &mut serde_json::Deserializer::from_str(&text);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let (line, col) = (e.inner().line(), e.inner().column());
            Failure::Input(format!(
                "{path}:{line}:{col}: {}{}",
                field(e.path()),
                e.inner()
            ))
        })
    } else {
        let de = toml::Deserializer::parse(&text)
            .map_err(|e| Failure::Input(format!("{path}:{}{}", at(&text, &e), e.message())))?;
        serde_path_to_error::deserialize(de).map_err(|e| {
            Failure::Input(format!(
                "{path}:{}{}{}",
                at(&text, e.inner()),
                field(e.path()),
                e.inner().message()
            ))
        })
    }
}

/// `line:col: ` of a TOML error's span, when it has one.
fn at(text: &str, e: &toml::de::Error) -> String {
    e.span()
        .map(|s| {
            let before = &text[..s.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("{line}:{col}: ")
        })
        .unwrap_or_default()
}

/// Reads a motion scenario. A `[[motion]]` entry may give its samples in a
/// CSV file instead of inline: `csv = "theta.csv"` (path relative to the
/// scenario file; two columns t (s), q (rad); a header line and `#` comments
/// are allowed) with `interpolation = "linear" | "cubic"`. The file's rows
/// become the entry's `samples`, so the library sees one schema.
pub fn read_motion<T: DeserializeOwned>(path: &str) -> Result<T, Failure> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::Input(format!("{path}: cannot read: {e}")))?;
    if path.ends_with(".json") || !text.contains("csv") {
        return read(path);
    }
    let mut doc: toml::Table = match toml::from_str(&text) {
        Ok(d) => d,
        Err(_) => return read(path),
    };
    let dir = std::path::Path::new(path)
        .parent()
        .unwrap_or(std::path::Path::new("."));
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
    let field = |p: &serde_path_to_error::Path| p.to_string();
    serde_path_to_error::deserialize(doc)
        .map_err(|e| Failure::Input(format!("{path}: {}: {}", field(e.path()), e.inner())))
}

/// `[t, q]` rows of a two-column CSV file.
fn read_csv(file: &std::path::Path, field: &str) -> Result<Vec<toml::Value>, Failure> {
    let shown = file.display();
    let text = std::fs::read_to_string(file)
        .map_err(|e| Failure::Input(format!("{field}: {shown}: cannot read: {e}")))?;
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Option<Vec<f64>> = cells.iter().map(|c| c.parse().ok()).collect();
        match parsed {
            Some(v) if v.len() == 2 => rows.push(toml::Value::Array(vec![
                toml::Value::Float(v[0]),
                toml::Value::Float(v[1]),
            ])),
            // A header line (text in the first row) is allowed.
            None if rows.is_empty() && n == 0 => {}
            _ => {
                return Err(Failure::Input(format!(
                    "{shown}:{}: expected two numbers `t, q`, got `{line}`",
                    n + 1
                )))
            }
        }
    }
    Ok(rows)
}

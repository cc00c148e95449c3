//! Scenario text (TOML or JSON) into the library's scenario types: the one
//! reader every front end (the CLI, Python) calls, so that one file means
//! the same everywhere. The library reads no files: this takes the text.
//!
//! Both formats follow one set of rules: a fixed-size array such as a
//! position takes exactly its number of elements (TOML's reader would drop
//! extra ones, `[0, 0, 0, 9]` read as `[0, 0, 0]`), nothing may follow the
//! document, a leading byte-order mark is ignored, and a text over
//! [`MAX_TEXT_BYTES`] is refused before it is parsed. Errors carry the line
//! and column where the parser knows them and the path of the field.

use std::fmt;

use serde::de::DeserializeOwned;

use crate::motion::MotionScenario;
use crate::scenario::Scenario;

/// A TOML document, for [`from_toml_table`] (the CLI edits the table of a
/// motion scenario to put CSV samples in before it is checked).
pub use toml::Table as TomlTable;

/// The largest scenario text accepted, bytes (16 MiB): the thesis'
/// scenarios are under 4 kB, and 16 MiB of samples is about a million.
pub const MAX_TEXT_BYTES: usize = 16 << 20;

/// The format of a scenario text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// TOML, the default.
    Toml,
    /// JSON.
    Json,
}

impl Format {
    /// JSON for a path ending in `.json`, TOML otherwise (the CLI's rule).
    pub fn of_path(path: &str) -> Self {
        if path.ends_with(".json") {
            Format::Json
        } else {
            Format::Toml
        }
    }
}

/// Scenario text that does not read as a scenario: where (when the parser
/// knows), which field (a serde path such as `contacts[0].position`, empty
/// for the document itself) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextError {
    /// 1-based line and column of the error, when known.
    pub location: Option<(usize, usize)>,
    /// The offending field, empty for the document as a whole.
    pub field: String,
    /// Why it was rejected.
    pub reason: String,
}

impl TextError {
    fn new(location: Option<(usize, usize)>, field: String, reason: impl Into<String>) -> Self {
        Self {
            location,
            field,
            reason: reason.into(),
        }
    }

    /// The message for a file: `file:line:col: field: reason` (the parts
    /// that are known).
    pub fn in_file(&self, file: &str) -> String {
        match self.location {
            Some((l, c)) => format!("{file}:{l}:{c}: {}", self.message()),
            None => format!("{file}: {}", self.message()),
        }
    }

    /// `field: reason`, or the reason alone at the document's root.
    pub fn message(&self) -> String {
        if self.field.is_empty() {
            self.reason.clone()
        } else {
            format!("{}: {}", self.field, self.reason)
        }
    }
}

impl fmt::Display for TextError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((l, c)) = self.location {
            write!(f, "{l}:{c}: ")?;
        }
        f.write_str(&self.message())
    }
}

impl std::error::Error for TextError {}

/// A static scenario (contacts and loads) from its text.
pub fn parse_static(text: &str, format: Format) -> Result<Scenario, TextError> {
    parse(text, format)
}

/// A motion scenario (an I-Cubes `[robot]`) from its text.
pub fn parse_motion(text: &str, format: Format) -> Result<MotionScenario, TextError> {
    parse(text, format)
}

/// A scenario text of either kind: a motion if it has a `robot` table.
#[derive(Clone, Debug, PartialEq)]
pub enum AnyScenario {
    /// Contacts and loads (no `robot`).
    Static(Box<Scenario>),
    /// A motion (a `robot` table).
    Motion(Box<MotionScenario>),
}

/// A static or motion scenario from its text, told apart by a top-level
/// `robot` key.
pub fn parse_scenario(text: &str, format: Format) -> Result<AnyScenario, TextError> {
    let text = prepare(text)?;
    let is_motion = match format {
        Format::Json => serde_json::from_str::<serde_json::Value>(text)
            .map(|v| v.get("robot").is_some())
            .map_err(|e| json_error(&e, String::new())),
        Format::Toml => toml::from_str::<toml::Table>(text)
            .map(|t| t.contains_key("robot"))
            .map_err(|e| toml_error(text, &e, String::new())),
    }?;
    Ok(if is_motion {
        AnyScenario::Motion(Box::new(parse(text, format)?))
    } else {
        AnyScenario::Static(Box::new(parse(text, format)?))
    })
}

/// Any scenario type `T` from its text.
pub fn parse<T: DeserializeOwned>(text: &str, format: Format) -> Result<T, TextError> {
    let text = prepare(text)?;
    match format {
        Format::Json => parse_json(text),
        Format::Toml => parse_toml(text),
    }
}

/// `T` from a TOML document already read into a table (and perhaps
/// edited), under the same rules; errors have no line (the table has none).
pub fn from_toml_table<T: DeserializeOwned>(doc: TomlTable) -> Result<T, TextError> {
    let typed: T = serde_path_to_error::deserialize(toml::Value::Table(doc.clone()))
        .map_err(|e| TextError::new(None, field(e.path()), e.inner().to_string()))?;
    check_lengths::<T>(doc)?;
    Ok(typed)
}

/// The size cap, and a leading byte-order mark dropped (editors on Windows
/// write one; neither parser takes it).
fn prepare(text: &str) -> Result<&str, TextError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(TextError::new(
            None,
            String::new(),
            format!(
                "larger than the {} MiB limit on scenario text ({} bytes)",
                MAX_TEXT_BYTES >> 20,
                text.len()
            ),
        ));
    }
    Ok(text.strip_prefix('\u{feff}').unwrap_or(text))
}

/// The field of a serde path, empty at the root.
fn field(p: &serde_path_to_error::Path) -> String {
    let s = p.to_string();
    if s == "." {
        String::new()
    } else {
        s
    }
}

/// serde_json's message without its ` at line L column C` suffix (the
/// location is kept apart, as for TOML).
fn json_message(e: &serde_json::Error) -> String {
    let s = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    s.strip_suffix(&suffix).unwrap_or(&s).to_string()
}

fn json_error(e: &serde_json::Error, field: String) -> TextError {
    let location = (e.line() > 0).then(|| (e.line(), e.column()));
    TextError::new(location, field, json_message(e))
}

/// Deserializes `T` from a document already parsed into a generic value,
/// which checks every fixed-size array for its length both ways (the TOML
/// reader ignores extra elements; serde_json's reader calls them "trailing
/// characters"). Gives (field, reason).
fn strict<T: DeserializeOwned>(value: serde_json::Value) -> Result<T, (String, String)> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let msg = json_message(e.inner());
        let msg = match msg
            .strip_prefix("invalid length ")
            .and_then(|m| m.strip_suffix(", expected fewer elements in array"))
        {
            Some(n) => {
                format!("too many elements ({n}): the array is longer than this field takes")
            }
            None => msg,
        };
        (field(e.path()), msg)
    })
}

fn parse_json<T: DeserializeOwned>(text: &str) -> Result<T, TextError> {
    let de = &mut serde_json::Deserializer::from_str(text);
    match serde_path_to_error::deserialize::<_, T>(&mut *de) {
        Ok(v) => {
            de.end().map_err(|e| {
                TextError::new(
                    Some((e.line(), e.column())),
                    String::new(),
                    "unexpected text after the JSON document",
                )
            })?;
            Ok(v)
        }
        Err(e) => {
            let location = Some((e.inner().line(), e.inner().column()));
            // A document that is valid JSON gets the message TOML would give.
            let (field, reason) = match serde_json::from_str::<serde_json::Value>(text) {
                Ok(v) => strict::<T>(v).err(),
                Err(_) => None,
            }
            .unwrap_or_else(|| (field(e.path()), json_message(e.inner())));
            Err(TextError::new(location, field, reason))
        }
    }
}

fn parse_toml<T: DeserializeOwned>(text: &str) -> Result<T, TextError> {
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, &e, String::new()))?;
    let typed: T = serde_path_to_error::deserialize(de)
        .map_err(|e| toml_error(text, e.inner(), field(e.path())))?;
    // The typed read above gives line and column; this one checks lengths.
    let doc: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e, String::new()))?;
    check_lengths::<T>(doc)?;
    Ok(typed)
}

/// Checks a TOML document against `T` through [`strict`], only for the
/// lengths of its arrays: the value read is the typed one, since a generic
/// JSON value cannot hold the NaN and infinities TOML may write (they are
/// replaced by 0 here, and validation names them as non-finite later).
fn check_lengths<T: DeserializeOwned>(doc: toml::Table) -> Result<(), TextError> {
    fn finite(v: &mut toml::Value) {
        match v {
            toml::Value::Float(x) if !x.is_finite() => *x = 0.0,
            toml::Value::Array(a) => a.iter_mut().for_each(finite),
            toml::Value::Table(t) => t.iter_mut().for_each(|(_, v)| finite(v)),
            _ => {}
        }
    }
    let mut doc = toml::Value::Table(doc);
    finite(&mut doc);
    let value = serde_json::to_value(&doc)
        .map_err(|e| TextError::new(None, String::new(), json_message(&e)))?;
    strict::<T>(value)
        .map(|_| ())
        .map_err(|(field, reason)| TextError::new(None, field, reason))
}

/// A TOML error with the line and column of its span, when it has one.
fn toml_error(text: &str, e: &toml::de::Error, field: String) -> TextError {
    let location = e.span().map(|s| {
        let before = &text[..s.start.min(text.len())];
        let line = before.matches('\n').count() + 1;
        let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
        (line, col)
    });
    TextError::new(location, field, e.message())
}

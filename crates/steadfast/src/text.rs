//! Scenario text (TOML or JSON) into typed values: the one set of reading
//! rules under [`crate::scenario::Document`], which every front end (the
//! CLI, Python) reads a scenario into, so that one file means the same
//! everywhere. The library reads no files: this takes the text.
//!
//! Both formats follow one set of rules: a fixed-size array such as a
//! position takes exactly its number of elements (TOML's reader would drop
//! extra ones, `[0, 0, 0, 9]` read as `[0, 0, 0]`), nothing may follow the
//! document, a leading byte-order mark is ignored, and a text over
//! [`MAX_TEXT_BYTES`] is refused before it is parsed. Errors carry the line
//! and column where the parser knows them and the path of the field.

use std::fmt;

use serde::de::DeserializeOwned;

/// A TOML document, for [`from_toml_table`].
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
    /// JSON for a path ending in `.json`, TOML otherwise.
    pub fn of_path(path: &str) -> Self {
        if path.ends_with(".json") {
            Format::Json
        } else {
            Format::Toml
        }
    }

    /// The format of the text of `name`, for every front end: by its
    /// extension, `.json` or `.toml`, else (`-`, `/dev/stdin`, a name
    /// without either) by its first character, since a TOML document cannot
    /// begin with `{` and a scenario in JSON must.
    pub fn of(name: &str, text: &str) -> Self {
        if name.ends_with(".json") {
            Format::Json
        } else if name.ends_with(".toml") {
            Format::Toml
        } else if text
            .strip_prefix('\u{feff}')
            .unwrap_or(text)
            .trim_start()
            .starts_with('{')
        {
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
    /// The file the error is in when it is not the scenario text itself
    /// but a file the scenario names (a CSV file of samples), as shown.
    pub file: Option<String>,
    /// 1-based line and column of the error, when known.
    pub location: Option<(usize, usize)>,
    /// The offending field, empty for the document as a whole.
    pub field: String,
    /// Why it was rejected.
    pub reason: String,
}

impl TextError {
    pub(crate) fn new(
        location: Option<(usize, usize)>,
        field: String,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            file: None,
            location,
            field,
            reason: reason.into(),
        }
    }

    /// The message for a file: `file:line:col: field: reason` (the parts
    /// that are known); `file` is the scenario's, unless the error is in a
    /// file it names ([`TextError::file`]).
    pub fn in_file(&self, file: &str) -> String {
        let file = self.file.as_deref().unwrap_or(file);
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
        if let Some(file) = &self.file {
            write!(f, "{file}:")?;
        }
        if let Some((l, c)) = self.location {
            write!(f, "{l}:{c}: ")?;
        }
        f.write_str(&self.message())
    }
}

impl std::error::Error for TextError {}

/// Any scenario type `T` from its text.
pub fn parse<T: DeserializeOwned>(text: &str, format: Format) -> Result<T, TextError> {
    let text = prepare(text)?;
    match format {
        Format::Json => parse_json(text),
        Format::Toml => parse_toml(text),
    }
}

/// A scenario text parsed once into a generic document, for looking at its
/// keys before the typed read ([`typed`] then reads `T` from the same text
/// without parsing the document a third time).
#[derive(Clone, Debug)]
pub(crate) enum Generic {
    Toml(toml::Table),
    Json(serde_json::Value),
}

impl Generic {
    /// The text (size cap, byte-order mark dropped) as a generic document.
    pub(crate) fn parse(text: &str, format: Format) -> Result<Self, TextError> {
        let text = prepare(text)?;
        match format {
            Format::Json => {
                let de = &mut serde_json::Deserializer::from_str(text);
                let v = serde::Deserialize::deserialize(&mut *de)
                    .map_err(|e| json_error(&e, String::new()))?;
                de.end().map_err(|e| {
                    TextError::new(
                        Some((e.line(), e.column())),
                        String::new(),
                        "unexpected text after the JSON document",
                    )
                })?;
                Ok(Generic::Json(v))
            }
            Format::Toml => toml::from_str(text)
                .map(Generic::Toml)
                .map_err(|e| toml_error(text, &e, String::new())),
        }
    }

    /// Whether the document has the top-level key `key`.
    pub(crate) fn has(&self, key: &str) -> bool {
        match self {
            Generic::Toml(t) => t.contains_key(key),
            Generic::Json(v) => v.get(key).is_some(),
        }
    }

    /// Whether the top-level table `table` has the key `key`.
    pub(crate) fn has_in(&self, table: &str, key: &str) -> bool {
        match self {
            Generic::Toml(t) => t
                .get(table)
                .and_then(|r| r.as_table())
                .is_some_and(|r| r.contains_key(key)),
            Generic::Json(v) => v.get(table).and_then(|r| r.get(key)).is_some(),
        }
    }
}

/// `T` from `text`, already parsed into `doc` (for the length check and
/// the messages of strict reading); errors carry line and column.
pub(crate) fn typed<T: DeserializeOwned>(text: &str, doc: Generic) -> Result<T, TextError> {
    let text = prepare(text)?;
    match doc {
        Generic::Json(v) => parse_json_with(text, Some(v)),
        Generic::Toml(t) => parse_toml_with(text, Some(t)),
    }
}

/// `T` from a generic document, without the length check (for a part of a
/// document with no fixed-size array); errors have no line.
pub(crate) fn from_generic<T: DeserializeOwned>(doc: Generic) -> Result<T, TextError> {
    match doc {
        Generic::Toml(t) => serde_path_to_error::deserialize(toml::Value::Table(t))
            .map_err(|e| TextError::new(None, field(e.path()), e.inner().message())),
        Generic::Json(v) => serde_path_to_error::deserialize(v)
            .map_err(|e| TextError::new(None, field(e.path()), json_message(e.inner()))),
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
    parse_json_with(text, None)
}

fn parse_json_with<T: DeserializeOwned>(
    text: &str,
    value: Option<serde_json::Value>,
) -> Result<T, TextError> {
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
            let value = value.or_else(|| serde_json::from_str(text).ok());
            let (field, reason) = value
                .and_then(|v| strict::<T>(v).err())
                .unwrap_or_else(|| (field(e.path()), json_message(e.inner())));
            Err(TextError::new(location, field, reason))
        }
    }
}

fn parse_toml<T: DeserializeOwned>(text: &str) -> Result<T, TextError> {
    parse_toml_with(text, None)
}

fn parse_toml_with<T: DeserializeOwned>(
    text: &str,
    table: Option<toml::Table>,
) -> Result<T, TextError> {
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, &e, String::new()))?;
    let typed: T = serde_path_to_error::deserialize(de)
        .map_err(|e| toml_error(text, e.inner(), field(e.path())))?;
    // The typed read above gives line and column; this one checks lengths.
    let doc = match table {
        Some(t) => t,
        None => toml::from_str(text).map_err(|e| toml_error(text, &e, String::new()))?,
    };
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

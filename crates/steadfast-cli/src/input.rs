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

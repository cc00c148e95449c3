//! The `steadfast` command line as a library: each command turns a scenario
//! file into the library's result and renders it ([`render`]); the binary
//! only parses arguments and prints. Tests use this crate directly.

pub mod analyze;
pub mod bench;
pub mod check;
pub mod html;
pub mod input;
pub mod output;
pub mod percentage;
pub mod plan;
mod plan_view;
pub mod plot;
pub mod report;
pub mod simulate;
pub mod view;

/// Rendering the library's results: aligned tables and JSON ([`output`]),
/// SVG figures ([`plot::svg`], pure: data in, text out) and the HTML report
/// ([`report`]).
pub mod render {
    pub use crate::output::{json, num, table, vec, Format};
    pub use crate::plot::svg;
}

/// Why a command failed: bad input (exit 2) or an internal failure (exit 1).
pub enum Failure {
    /// The user's input is wrong; the message names the field.
    Input(String),
    /// Something inside failed.
    Internal(String),
    /// Reading or writing a file or a stream failed (exit 1); the message
    /// names the path.
    Io(String),
}

impl From<steadfast::Error> for Failure {
    fn from(e: steadfast::Error) -> Self {
        Failure::Input(e.to_string())
    }
}

/// A friction model from the command line: `pyramid:N`, `outer:N`, `cone`.
pub fn parse_model(s: &str) -> Result<steadfast::FrictionModel, String> {
    s.parse().map_err(|e: steadfast::Error| e.to_string())
}

/// The two kinds of scenario file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScenarioKind {
    /// A body on its contacts under one load (`loads` or `reaction`).
    Static,
    /// An I-Cubes robot moving (a `[robot]` table).
    Motion,
}

/// Which kind of scenario `src` holds, by its top-level keys; `None` when
/// it does not parse (the reader's error then names the line).
pub fn scenario_kind(src: &input::Source) -> Option<ScenarioKind> {
    if src.has_key("robot") {
        Some(ScenarioKind::Motion)
    } else if src.has_key("loads") || src.has_key("reaction") {
        Some(ScenarioKind::Static)
    } else {
        None
    }
}

/// A static command given a motion scenario, or the reverse: the error
/// that says which command reads it.
pub fn wrong_kind(src: &input::Source, wanted: ScenarioKind) -> Result<(), Failure> {
    let file = &src.name;
    match (scenario_kind(src), wanted) {
        (Some(ScenarioKind::Motion), ScenarioKind::Static) => Err(Failure::Input(format!(
            "{file}: a motion scenario (it has a [robot] table): use `steadfast analyze`"
        ))),
        (Some(ScenarioKind::Static), ScenarioKind::Motion) => Err(Failure::Input(format!(
            "{file}: a static scenario (it has `loads` or `reaction`, no [robot] table): \
             use `steadfast check`"
        ))),
        _ => Ok(()),
    }
}

/// Adds which schema the file was read against to an input error.
pub(crate) fn as_kind(kind: &'static str) -> impl Fn(Failure) -> Failure {
    move |f| match f {
        Failure::Input(m) => Failure::Input(format!("{m} (read as a {kind})")),
        other => other,
    }
}

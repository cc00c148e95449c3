//! The `steadfast` command line as a library: each command turns a scenario
//! file into the library's result and renders it ([`render`]); the binary
//! only parses arguments and prints. Tests use this crate directly.

pub mod analyze;
pub mod bench;
pub mod check;
mod failure;
pub mod html;
pub mod input;
pub mod output;
pub mod percentage;
pub mod plan;
mod plan_view;
pub mod plot;
pub mod region;
pub mod report;
pub mod schema;
pub mod simulate;
pub mod studio;
pub mod view;

pub use failure::Failure;

/// Rendering the library's results: aligned tables and JSON ([`output`]),
/// SVG figures ([`plot::svg`], pure: data in, text out) and the HTML report
/// ([`report`]).
pub mod render {
    pub use crate::output::{json, num, table, vec, Format};
    pub use crate::plot::svg;
}

/// A friction model from the command line: `pyramid:N`, `outer:N`, `cone`.
pub fn parse_model(s: &str) -> Result<steadfast::FrictionModel, String> {
    s.parse().map_err(|e: steadfast::Error| e.to_string())
}

//! Scenario files: the [`Document`] every front end reads a scenario text
//! into (once, by [`crate::text`]'s rules), and the schema of the static
//! scenario ([`Scenario`]). The motion schemas live with their models
//! ([`crate::motion::MotionScenario`], `crate::urdf::UrdfMotionScenario`).

pub mod csv;
mod document;
mod statics;

pub use document::{Document, Header, Kind, NamedText, PlanDocument};
pub use statics::{LoadsSpec, ReactionSpec, Scenario};

//! The integration tests of this crate, gathered in one binary (one link
//! instead of one per file); each module is one former test file, named
//! after what it checks.

mod analyze;
mod analyze_csv;
mod analyze_stream;
mod bench_peers;
mod boundary_cli;
mod check_json;
mod cli;
mod documented_examples;
mod every_command_on_every_scenario;
mod input_once_and_output_hygiene;
mod json_golden;
mod legged;
mod plan_cli;
mod plot_cli;
mod plot_svg;
mod region_cli;
mod schema;
// The rapier cross-check needs the `simulate` feature; without it the
// command is refused, and that is what is checked.
#[cfg(feature = "simulate")]
mod simulate_cli;
#[cfg(not(feature = "simulate"))]
mod simulate_refused_without_the_feature;
// `studio`: refused without its feature, the page with it.
mod studio;
mod support;
mod trust_io;
mod urdf;
mod user_facing;
mod view;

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
mod plan_cli;
mod plot_cli;
mod plot_svg;
mod schema;
mod simulate_cli;
mod trust_io;
mod urdf;
mod user_facing;
mod view;

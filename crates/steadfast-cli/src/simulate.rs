//! `steadfast simulate`: the scenario in the rapier physics engine, and with
//! `--agree` the analysis against it (docs/simulate.md). The engine part
//! needs the `simulate` feature (rapier is most of a full build's time); a
//! build without it keeps the command, its flags and help, and refuses to
//! run it, saying how to rebuild.

use std::process::ExitCode;

use clap::Args;

use crate::output::Format;
#[cfg(feature = "simulate")]
use crate::Failure;

#[cfg(feature = "simulate")]
mod engine;
#[cfg(feature = "simulate")]
pub use engine::Out;

/// How to get a build that simulates, as `simulate` and its help say it.
pub const REBUILD: &str = "cargo install --locked --path crates/steadfast-cli --features simulate";

/// Arguments of `steadfast simulate`.
#[derive(Args)]
// Parsed (the flags stay in every build's help) but unread without the engine.
#[cfg_attr(not(feature = "simulate"), allow(dead_code))]
pub struct SimulateArgs {
    /// Scenario file (.toml, or .json; - reads standard input): static, or a motion (one with `[robot]`).
    file: String,
    /// Simulated time of a static scenario, s (a motion runs over its t_f).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    duration: f64,
    /// Time step, s: 1e-6 … 0.1, and below the simulated time (--duration,
    /// or a motion's t_f).
    #[arg(long, default_value_t = 1.0 / 480.0, allow_negative_numbers = true)]
    dt: f64,
    /// Also run the analysis (under the friction cone, the engine's model)
    /// and compare instant by instant: exit 0 on agreement, 3 on
    /// disagreement.
    #[arg(long)]
    agree: bool,
    /// With --agree: how long after an unstable instant the body may take to
    /// pass the thresholds, s.
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    grace: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

/// Runs the command, prints, and gives the exit code: 0, 3 on disagreement,
/// 2 on bad input, 1 on an internal failure.
#[cfg(feature = "simulate")]
pub fn main(a: &SimulateArgs) -> ExitCode {
    match engine::run(a) {
        Ok((text, ok)) => match crate::output::write_stdout(&text) {
            Ok(()) => ExitCode::from(if ok { 0 } else { 3 }),
            Err(_) => ExitCode::from(1),
        },
        Err(Failure::Input(msg)) => {
            eprintln!("error: {}", crate::output::printable_message(&msg));
            ExitCode::from(2)
        }
        Err(Failure::Internal(msg)) => {
            eprintln!("internal error: {}", crate::output::printable_message(&msg));
            ExitCode::from(1)
        }
        Err(Failure::Io(msg)) => {
            eprintln!("error: {}", crate::output::printable_message(&msg));
            ExitCode::from(1)
        }
    }
}

/// Without the `simulate` feature: the command is refused (exit 2), naming
/// the build that has it.
#[cfg(not(feature = "simulate"))]
pub fn main(_: &SimulateArgs) -> ExitCode {
    eprintln!("error: this build has no simulate command; rebuild with `{REBUILD}`");
    ExitCode::from(2)
}

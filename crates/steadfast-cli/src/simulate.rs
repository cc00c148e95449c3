//! `steadfast simulate`: the scenario in the rapier physics engine, and with
//! `--agree` the analysis against it (docs/simulate.md). The engine part
//! needs the `simulate` feature (rapier is most of a full build's time); a
//! build without it keeps the command, its flags and help, and refuses to
//! run it, saying how to rebuild.

use std::process::ExitCode;

#[cfg(feature = "simulate")]
use crate::Failure;

mod args;
#[cfg(feature = "simulate")]
mod engine;
pub use args::SimulateArgs;
#[cfg(feature = "simulate")]
pub use engine::Out;

/// How to get a build that simulates, as `simulate` and its help say it.
pub const REBUILD: &str = "cargo install --locked --path crates/steadfast-cli --features simulate";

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

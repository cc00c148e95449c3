//! The flags of `steadfast simulate`, in every build (the engine behind
//! them is the `simulate` feature's).

use clap::Args;

use crate::output::Format;

/// Arguments of `steadfast simulate`.
#[derive(Args)]
// Parsed (the flags stay in every build's help) but unread without the engine.
#[cfg_attr(not(feature = "simulate"), allow(dead_code))]
pub struct SimulateArgs {
    /// Scenario file (.toml, or .json; - reads standard input): static, or a motion (one with `[robot]`).
    pub(super) file: String,
    /// Simulated time of a static scenario, s (a motion runs over its t_f).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub(super) duration: f64,
    /// Time step, s: 1e-6 … 0.1, and below the simulated time (--duration,
    /// or a motion's t_f).
    #[arg(long, default_value_t = 1.0 / 480.0, allow_negative_numbers = true)]
    pub(super) dt: f64,
    /// Also run the analysis (under the friction cone, the engine's model)
    /// and compare instant by instant: exit 0 on agreement, 3 on
    /// disagreement.
    #[arg(long)]
    pub(super) agree: bool,
    /// With --agree: how long after an unstable instant the body may take to
    /// pass the thresholds, s.
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub(super) grace: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub(super) format: Format,
}

//! `steadfast`: thin command-line front end of the steadfast library.

mod analyze;
mod check;
mod input;
mod output;
mod percentage;

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use steadfast::FrictionModel;

use crate::output::Format;

/// Does a modular robot stay put on the ground, and how sure is that?
#[derive(Parser)]
#[command(name = "steadfast", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Potential stability of a static scenario: loads, verdict with its
    /// evidence, robustness margin and μ_min.
    Check {
        /// Scenario file (.toml, or .json).
        file: String,
        /// Friction model overriding the scenario's: pyramid:N, outer:N, cone.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// Also report the inscribed pyramid, the cone and the outer pyramid.
        #[arg(long)]
        bounds: bool,
        #[command(flatten)]
        percentage: percentage::PercentageArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// μ_min: the smallest friction coefficient that keeps the body still.
    MuMin {
        /// Scenario file (.toml, or .json).
        file: String,
        /// Friction model overriding the scenario's.
        #[arg(long, value_parser = parse_model)]
        friction: Option<FrictionModel>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Linearisation efficiency η(N) of the inscribed pyramids (Fig. 4.6).
    Efficiency {
        /// Numbers of faces, comma separated.
        #[arg(long, value_delimiter = ',', default_value = "4,6,8,10,12")]
        faces: Vec<usize>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
    },
    /// Stability of a motion: every instant, the intervals of each class.
    Analyze(analyze::AnalyzeArgs),
}

fn parse_model(s: &str) -> Result<FrictionModel, String> {
    s.parse().map_err(|e: steadfast::Error| e.to_string())
}

/// Why a command failed: bad input (exit 2) or an internal failure (exit 1).
pub enum Failure {
    /// The user's input is wrong; the message names the field.
    Input(String),
    /// Something inside failed.
    Internal(String),
}

impl From<steadfast::Error> for Failure {
    fn from(e: steadfast::Error) -> Self {
        Failure::Input(e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check {
            file,
            friction,
            bounds,
            percentage,
            format,
        } => check::check(&file, friction, bounds, &percentage, format),
        Command::MuMin {
            file,
            friction,
            format,
        } => check::mu_min(&file, friction, format),
        Command::Efficiency { faces, format } => check::efficiency(&faces, format),
        Command::Analyze(args) => analyze::run(&args),
    };
    match result {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(Failure::Input(msg)) => {
            eprintln!("error: {msg}");
            ExitCode::from(2)
        }
        Err(Failure::Internal(msg)) => {
            eprintln!("internal error: {msg}");
            ExitCode::from(1)
        }
    }
}

//! `steadfast bench`: the flags, parsed here, and the rows printed; the
//! timing itself is the `steadfast-bench` crate's.

use clap::Args;
use steadfast::FrictionModel;
use steadfast_bench::{large, peers, BenchFlags, BenchOptions, Mode, Suite};

use crate::output::{self, Format};
use crate::{parse_model, Failure};

/// Arguments of `steadfast bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// n_c values of the standard instance, each 4 … 100000, at most 64
    /// (square of side 0.06 m plus grid-cell centres, loads (4.21),
    /// μ = 0.3) [default: 4,64,256,1024; potential and peers suites].
    #[arg(long, value_delimiter = ',')]
    pub contacts: Option<Vec<usize>>,
    /// Friction models, comma separated, at most 64 [default: pyramid:4;
    /// potential suite only].
    #[arg(long, value_delimiter = ',', value_parser = parse_model)]
    pub friction: Option<Vec<FrictionModel>>,
    /// Modes, comma separated, at most 64 [default: one-shot,repeated;
    /// potential suite only].
    #[arg(long, value_enum, value_delimiter = ',')]
    pub mode: Option<Vec<Mode>>,
    /// Which benchmarks.
    #[arg(long, value_enum, default_value_t = Suite::Potential)]
    pub suite: Suite,
    /// Timed samples per row, 1 … 10000 (the median is reported)
    /// [default: 31; not for --suite large].
    #[arg(long)]
    pub samples: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// The arguments that bring a child of the large suite back to it.
const LARGE_CHILD: [&str; 5] = ["bench", "--suite", "large", "--format", "json"];

/// Runs `steadfast bench`: the rows as a table or JSON.
pub fn run(args: &BenchArgs) -> Result<String, Failure> {
    let suite = args.suite;
    // Every flag first, before anything is allocated or timed.
    steadfast_bench::check_flags(&BenchFlags {
        contacts: args.contacts.as_deref(),
        friction: args.friction.as_deref(),
        modes: args.mode.as_deref(),
        suite,
        samples: args.samples,
    })
    .map_err(Failure::Input)?;
    let defaults = BenchOptions::default();
    let samples = args.samples.unwrap_or(defaults.samples);
    let contacts = args.contacts.clone().unwrap_or(defaults.contacts.clone());
    let format = args.format;
    match suite {
        Suite::Peers => {
            let rows =
                peers::run(&contacts, samples).map_err(|e| Failure::Internal(e.to_string()))?;
            render(format, &rows, peers::table)
        }
        Suite::Large => {
            let rows = large::run(&LARGE_CHILD).map_err(Failure::Internal)?;
            render(format, &rows, large::table)
        }
        Suite::Potential => {
            let opts = BenchOptions {
                contacts,
                friction: args.friction.clone().unwrap_or(defaults.friction.clone()),
                modes: args.mode.clone().unwrap_or(defaults.modes.clone()),
                samples,
                ..defaults
            };
            render(format, &steadfast_bench::run(&opts), steadfast_bench::table)
        }
        _ => {
            let rows = steadfast_bench::run_suite(suite, samples).map_err(Failure::Internal)?;
            render(format, &rows, steadfast_bench::task_table)
        }
    }
}

fn render<R: serde::Serialize>(
    format: Format,
    rows: &[R],
    table: fn(&[R]) -> String,
) -> Result<String, Failure> {
    match format {
        Format::Json => output::json(&rows),
        Format::Table => Ok(table(rows)),
    }
}

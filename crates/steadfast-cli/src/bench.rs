//! `steadfast bench`: the flags, parsed here, and the rows printed; the
//! timing itself is the `steadfast-bench` crate's.

use clap::{Args, ValueEnum};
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
    pub mode: Option<Vec<ModeArg>>,
    /// Which benchmarks.
    #[arg(long, value_enum, default_value_t = SuiteArg::Potential)]
    pub suite: SuiteArg,
    /// Timed samples per row, 1 … 10000 (the median is reported)
    /// [default: 31; not for --suite large].
    #[arg(long)]
    pub samples: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `--mode`: what the potential suite times ([`Mode`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModeArg {
    /// New contacts and load every call: the edge simplex loads the contacts
    /// into its workspace, solves and re-checks its evidence.
    OneShot,
    /// Fixed contacts, many loads: one face-matrix query per load (the
    /// simplex, loaded once, where no face matrix exists).
    Repeated,
    /// The general solver (clarabel) with its re-check, for reference.
    General,
}

impl From<ModeArg> for Mode {
    fn from(m: ModeArg) -> Self {
        match m {
            ModeArg::OneShot => Mode::OneShot,
            ModeArg::Repeated => Mode::Repeated,
            ModeArg::General => Mode::General,
        }
    }
}

/// `--suite`: which benchmarks ([`Suite`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SuiteArg {
    /// The potential check on the standard instance (the default).
    Potential,
    /// Exact PS of thesis Case 1, guaranteed stability at n_c = 64, Monte
    /// Carlo with 10⁶ samples at n_c = 8.
    Percentage,
    /// Thesis Case 3 at h = 1 ms (10 001 instants): potential, percentage
    /// and guaranteed stability at each, boundaries refined.
    Motion,
    /// The full static analysis (potential, margin, μ_min, PS, guaranteed)
    /// and each component at n_c = 4, 5 and 8.
    Static,
    /// Batch throughput on every core: `check_many` (re-checked verdicts),
    /// `query_many` (face-matrix answers), `BatchQuery::stable_into` and
    /// `stable_many` (plain wrenches, f32 screen) and, at n_c = 4, the bare
    /// f64 mat-vec loop that bounds `query_many`.
    Batch,
    /// steadfast's side of the native hpp-centroidal-dynamics comparison
    /// (`bench/peers/hpp-cd/run.sh`): one-shot from raw arrays and
    /// repeated queries under a gravity load, over `--contacts`.
    Peers,
    /// The 1024- and 10 000-contact grids of `scenarios/large/`: each item
    /// of `check` timed, with its peak resident memory, in its own process.
    Large,
}

impl From<SuiteArg> for Suite {
    fn from(s: SuiteArg) -> Self {
        match s {
            SuiteArg::Potential => Suite::Potential,
            SuiteArg::Percentage => Suite::Percentage,
            SuiteArg::Motion => Suite::Motion,
            SuiteArg::Static => Suite::Static,
            SuiteArg::Batch => Suite::Batch,
            SuiteArg::Peers => Suite::Peers,
            SuiteArg::Large => Suite::Large,
        }
    }
}

/// The arguments that bring a child of the large suite back to it.
const LARGE_CHILD: [&str; 5] = ["bench", "--suite", "large", "--format", "json"];

/// Runs `steadfast bench`: the rows as a table or JSON.
pub fn run(args: &BenchArgs) -> Result<String, Failure> {
    let suite = Suite::from(args.suite);
    let modes: Option<Vec<Mode>> = args
        .mode
        .as_ref()
        .map(|m| m.iter().map(|&m| m.into()).collect());
    // Every flag first, before anything is allocated or timed.
    steadfast_bench::check_flags(&BenchFlags {
        contacts: args.contacts.as_deref(),
        friction: args.friction.as_deref(),
        modes: modes.as_deref(),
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
                modes: modes.unwrap_or(defaults.modes.clone()),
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

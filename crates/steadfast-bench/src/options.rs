//! What `steadfast bench` is asked to time: the suites, the modes of the
//! potential suite, and the checks every flag passes before anything runs.

use serde::Serialize;
use steadfast::contact::FrictionModel;

/// Which benchmarks: the potential check (the default) or another suite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Suite {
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

/// What is timed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Mode {
    /// New contacts and load every call: the edge simplex loads the contacts
    /// into its workspace, solves and re-checks its evidence.
    OneShot,
    /// Fixed contacts, many loads: one face-matrix query per load (the
    /// simplex, loaded once, where no face matrix exists).
    Repeated,
    /// The general solver (clarabel) with its re-check, for reference.
    General,
}

impl Mode {
    /// The name of the mode, as its flag value and its rows spell it.
    pub fn name(self) -> &'static str {
        match self {
            Mode::OneShot => "one-shot",
            Mode::Repeated => "repeated",
            Mode::General => "general",
        }
    }
}

/// Options of `steadfast bench`.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// n_c values of the standard instance.
    pub contacts: Vec<usize>,
    /// Friction models (`pyramid:N`, `outer:N`, `cone`).
    pub friction: Vec<FrictionModel>,
    /// Modes to time.
    pub modes: Vec<Mode>,
    /// Timed samples per row; the median is reported.
    pub samples: usize,
    /// Target wall time of one sample, µs (short checks are repeated within a
    /// sample so that the clock's resolution does not matter).
    pub sample_us: f64,
}

impl Default for BenchOptions {
    fn default() -> Self {
        Self {
            contacts: vec![4, 64, 256, 1024],
            friction: vec![FrictionModel::Pyramid { faces: 4 }],
            modes: vec![Mode::OneShot, Mode::Repeated],
            samples: 31,
            sample_us: 2000.0,
        }
    }
}

/// The most timed samples per row (`--samples`): a sample lasts at least
/// [`BenchOptions::sample_us`] (2 ms), so 10⁴ is 20 s a row.
pub const MAX_SAMPLES: usize = 10_000;

/// The most values of one list flag (`--contacts`, `--friction`, `--mode`).
pub const MAX_LIST: usize = 64;

/// The flags of `steadfast bench` as given (`None`: not given).
pub struct BenchFlags<'a> {
    /// `--contacts`.
    pub contacts: Option<&'a [usize]>,
    /// `--friction`.
    pub friction: Option<&'a [FrictionModel]>,
    /// `--mode`.
    pub modes: Option<&'a [Mode]>,
    /// `--suite`.
    pub suite: Suite,
    /// `--samples`.
    pub samples: Option<usize>,
}

/// Checks every flag before anything is run or allocated: each within its
/// range, and none that its suite would ignore. The error names the flag
/// and its range (exit 2).
pub fn check_flags(f: &BenchFlags) -> Result<(), String> {
    if let Some(n) = f.samples {
        if !(1..=MAX_SAMPLES).contains(&n) {
            return Err(format!("--samples: must be 1 … {MAX_SAMPLES}, got {n}"));
        }
        if f.suite == Suite::Large {
            return Err(
                "--samples: does not apply to --suite large (each item is timed \
                 in its own process, up to 5 runs)"
                    .into(),
            );
        }
    }
    let potential = f.suite == Suite::Potential;
    for (flag, given, applies, suites) in [
        (
            "--contacts",
            f.contacts.map(<[_]>::len),
            potential || f.suite == Suite::Peers,
            "--suite peers and --suite potential only",
        ),
        (
            "--friction",
            f.friction.map(<[_]>::len),
            potential,
            "--suite potential only",
        ),
        (
            "--mode",
            f.modes.map(<[_]>::len),
            potential,
            "--suite potential only",
        ),
    ] {
        let Some(len) = given else { continue };
        // The other suites time fixed tasks: a flag that would not change
        // them is refused rather than silently ignored.
        if !applies {
            return Err(format!("{flag}: applies to {suites}"));
        }
        if !(1..=MAX_LIST).contains(&len) {
            return Err(format!(
                "{flag}: takes 1 … {MAX_LIST} comma-separated values, got {len}"
            ));
        }
    }
    let max = steadfast::limits::MAX_CONTACTS;
    if let Some(n) = f
        .contacts
        .into_iter()
        .flatten()
        .find(|&&n| !(4..=max).contains(&n))
    {
        return Err(format!(
            "--contacts: the standard instance takes n_c = 4 … {max}, got {n}"
        ));
    }
    Ok(())
}

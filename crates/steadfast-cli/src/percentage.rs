//! Command-line options of percentage stability (thesis §4.3) and their
//! mapping onto the library's [`PercentageOptions`].

use clap::{Args, ValueEnum};
use steadfast::stability::{MethodName, PercentageOptions, Sampling};

use crate::Failure;

/// How PS is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Exact where n_z ≤ 3 (pyramids: n_z ≤ 7), Monte Carlo beyond.
    Auto,
    /// The exact volume ratio, n_z ≤ 7 (a certified interval for the cone).
    Exact,
    /// The thesis' grid search with spacing --hs.
    Grid,
    /// Uniform samples of V_N with a 95 % confidence interval.
    MonteCarlo,
}

/// How Monte Carlo samples V_N.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SamplerArg {
    /// Rejection where a pilot keeps 1 draw in 1000, hit-and-run elsewhere.
    Auto,
    /// Exactly uniform rejection from a bounding box.
    Rejection,
    /// Coordinate hit-and-run with burn-in, thinning and batch means.
    HitAndRun,
}

/// Options shared by every command that reports percentage stability.
#[derive(Args, Clone, Debug)]
pub struct PercentageArgs {
    /// Method for percentage stability.
    #[arg(long, value_enum, default_value_t = MethodArg::Auto)]
    pub method: MethodArg,
    /// Grid spacing h_s in newtons (default: the scenario's `h_s`).
    #[arg(long, allow_negative_numbers = true)]
    pub hs: Option<f64>,
    /// Monte Carlo samples.
    #[arg(long, default_value_t = 100_000)]
    pub samples: u64,
    /// Monte Carlo sampler: rejection (exact, small n_z), hit-and-run
    /// (Markov chain, any n_z) or auto (rejection where it works).
    #[arg(long, value_enum, default_value_t = SamplerArg::Auto)]
    pub sampler: SamplerArg,
    /// Monte Carlo seed (equal seeds give equal results).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Independent normal forces, as 1-based contact numbers (default: the
    /// thesis' F_z4 … F_zn).
    #[arg(long, value_delimiter = ',')]
    pub independent: Option<Vec<usize>>,
    /// Width in PS points of the cone's certified interval.
    #[arg(long, allow_negative_numbers = true, default_value_t = 1e-6)]
    pub cone_width: f64,
}

impl Default for PercentageArgs {
    /// The defaults of the command line.
    fn default() -> Self {
        Self {
            method: MethodArg::Auto,
            hs: None,
            samples: 100_000,
            sampler: SamplerArg::Auto,
            seed: 0,
            independent: None,
            cone_width: 1e-6,
        }
    }
}

impl PercentageArgs {
    /// Checks `--independent` against the number of contacts n_c, whatever
    /// the method (the library's rule: n_z = n_c − 3 distinct contact
    /// numbers in 1 … n_c).
    pub fn check_independent(&self, n_c: usize) -> Result<(), Failure> {
        PercentageOptions {
            independent: self.independent.clone(),
            ..PercentageOptions::default()
        }
        .check_independent(n_c)
        .map_err(flag_error)
    }

    /// The library options, checked by the library's builder; `scenario_hs`
    /// is the scenario's h_s, if any.
    pub fn options(&self, scenario_hs: Option<f64>) -> Result<PercentageOptions, Failure> {
        // A flag given is checked whatever the method; the scenario's h_s
        // only where the grid uses it.
        if let Some(hs) = self.hs {
            PercentageOptions::builder()
                .hs(Some(hs))
                .build()
                .map_err(flag_error)?;
        }
        let method = match self.method {
            MethodArg::Auto => MethodName::Auto,
            MethodArg::Exact => MethodName::Exact,
            MethodArg::Grid => MethodName::Grid,
            MethodArg::MonteCarlo => MethodName::MonteCarlo,
        };
        let hs = match self.method {
            MethodArg::Grid => self.hs.or(scenario_hs),
            _ => self.hs,
        };
        PercentageOptions::builder()
            .method(method)
            .hs(hs)
            .samples(self.samples)
            .seed(self.seed)
            .sampler(match self.sampler {
                SamplerArg::Auto => Sampling::Auto,
                SamplerArg::Rejection => Sampling::Rejection,
                SamplerArg::HitAndRun => Sampling::HitAndRun,
            })
            .cone_width(self.cone_width)
            .independent(self.independent.clone())
            .build()
            .map_err(|e| match (&e, self.method) {
                (steadfast::Error::Invalid { field, .. }, MethodArg::Grid)
                    if field == "hs" && hs.is_none() =>
                {
                    Failure::Input(
                        "--hs: the grid method needs a spacing (or `h_s` in the scenario)".into(),
                    )
                }
                _ => flag_error(e),
            })
    }
}

/// A settings error of the library, named by its flag: the builder's
/// setters are named as the flags (`cone_width` is `--cone-width`).
fn flag_error(e: steadfast::Error) -> Failure {
    match e {
        steadfast::Error::Invalid { field, reason } => {
            Failure::Input(format!("--{}: {reason}", field.replace('_', "-")))
        }
    }
}

/// A progress bar on stderr for percentage stability's Monte Carlo (and
/// `simulate`'s time steps), drawn only when stderr is a terminal and the
/// run is long enough to watch.
pub struct SampleBar {
    bar: Option<indicatif::ProgressBar>,
    terminal: bool,
    from: u64,
    start: std::time::Instant,
    delay: std::time::Duration,
}

/// Fewest Monte Carlo samples that get a bar.
const BAR_FROM: u64 = 100_000;

impl SampleBar {
    /// A bar that appears on the first report of a long enough run.
    pub fn new() -> Self {
        Self::with(BAR_FROM, std::time::Duration::ZERO)
    }

    /// A bar that appears on the first report after `delay`: for work whose
    /// length in units (steps) says little about its time.
    pub fn after(delay: std::time::Duration) -> Self {
        Self::with(0, delay)
    }

    fn with(from: u64, delay: std::time::Duration) -> Self {
        use std::io::IsTerminal;
        Self {
            bar: None,
            terminal: std::io::stderr().is_terminal(),
            from,
            start: std::time::Instant::now(),
            delay,
        }
    }

    /// The library's progress report.
    pub fn update(&mut self, p: steadfast::stability::Progress) {
        if !self.terminal || p.total < self.from {
            return;
        }
        if self.bar.is_none() && self.start.elapsed() < self.delay {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            indicatif::ProgressBar::with_draw_target(
                Some(p.total),
                indicatif::ProgressDrawTarget::stderr(),
            )
        });
        bar.set_position(p.done);
    }
}

impl Default for SampleBar {
    fn default() -> Self {
        Self::new()
    }
}

impl Drop for SampleBar {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

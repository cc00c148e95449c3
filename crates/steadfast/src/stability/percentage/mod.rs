//! Percentage stability PS = vol(S)/vol(V_N) × 100, thesis eq. (4.23), for a
//! body on the ground (§4.3, Case 1 of §6.3): by the thesis' grid, exactly
//! (n_z ≤ 3 by clipping, pyramids up to n_z = 7 by exact polytope volume; a
//! certified interval for the cone) or by Monte Carlo.
//!
//! This module holds the options, the result types and the dispatch; each
//! method lives in its own file.

use serde::Serialize;

use crate::contact::{ContactProblem, FrictionModel};
use crate::error::{Error, Result};
use crate::ground::membership::Membership;
use crate::ground::polytope_volume;
use crate::ground::valid_normal_forces::vertices;
use crate::ground::{Chart, GroundProblem};
use crate::loads::GroundReaction;
use crate::stability::potential::potential_stability;
use crate::stability::unknown::UnknownReason;

mod cone;
mod degenerate;
mod exact;
mod grid;
mod monte_carlo;
mod plot;
mod settings;
mod wilson;

use degenerate::Extent;

pub use cone::ConeInterval;
pub use grid::{Grid, GridPoint};
pub use monte_carlo::Samples;
pub use plot::{segment, Plot, Segment};
pub use settings::{MethodName, PercentageOptionsBuilder};

/// How PS is computed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// [`Method::Exact`] when n_z ≤ 3, and for the pyramid models when
    /// n_z ≤ 7; else (or when the exact volume gives up on too many
    /// vertices) [`Method::MonteCarlo`] with 10⁵ samples and seed 0.
    Auto,
    /// The thesis' search (§4.3, Case 1): grid points k·h_s in the
    /// independent F_z's, counted in V_N and in S.
    Grid {
        /// h_s, N (the thesis prints metres; it is a force step).
        hs: f64,
        /// The independent contacts, as 1-based contact numbers (P1 … Pn,
        /// as everywhere); `None` takes the thesis' F_z4 … F_zn, solving
        /// F_z1, F_z2, F_z3.
        independent: Option<Vec<usize>>,
    },
    /// The exact volume ratio (n_z ≤ 7: clipping for n_z ≤ 3, vertex
    /// enumeration and triangulation beyond). For the cone a certified interval:
    /// for n_z ≤ 2 from witnessed points of S (inner) and cuts of the cone's
    /// support function (outer), refined to `cone_width`; for n_z = 3 from
    /// the inscribed and circumscribed pyramids.
    Exact,
    /// Uniform samples of V_N (exact rejection sampling), with a 95 %
    /// Wilson interval.
    MonteCarlo {
        /// Number of samples of V_N.
        samples: u64,
        /// Seed of the generator: equal seeds give equal results.
        seed: u64,
    },
}

/// The sampler of [`Method::MonteCarlo`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sampling {
    /// Rejection where a pilot keeps at least one box draw in 1000 (exactly
    /// uniform, independent samples), hit-and-run elsewhere.
    Auto,
    /// Always rejection (fails with a typed error when V_N fills too little
    /// of its bounding box).
    Rejection,
    /// Always coordinate hit-and-run (asymptotically uniform; the interval
    /// from batch means).
    HitAndRun,
}

/// Options of [`percentage_stability`]. Build them with
/// [`PercentageOptions::builder`], which checks every setting and names the
/// bad one; options written as a literal are checked by
/// [`PercentageOptions::validate`] when used.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PercentageOptions {
    /// The method.
    pub method: Method,
    /// Largest width (in PS points) of the cone's certified interval.
    pub cone_width: f64,
    /// Most pyramid faces tried while narrowing the cone's interval
    /// (n_z = 3; for n_z ≤ 2 the cone's boundary is located directly).
    pub max_faces: usize,
    /// Most SOCPs spent locating the cone's S (n_z ≤ 2) before the interval
    /// is returned wider than `cone_width`.
    pub cone_max_solves: usize,
    /// How Monte Carlo draws its samples of V_N.
    pub sampling: Sampling,
    /// Independent contacts of the chart used by `Exact` for its plot
    /// coordinates, as 1-based contact numbers (`None`: the thesis'
    /// choice); PS does not depend on it.
    pub independent: Option<Vec<usize>>,
}

impl Default for PercentageOptions {
    fn default() -> Self {
        Self {
            method: Method::Auto,
            cone_width: 1e-6,
            max_faces: crate::limits::MAX_FACES,
            cone_max_solves: 20_000,
            sampling: Sampling::Auto,
            independent: None,
        }
    }
}

impl PercentageOptions {
    /// Default options with the given method.
    pub fn with_method(method: Method) -> Self {
        Self {
            method,
            ..Self::default()
        }
    }
}

/// Monte Carlo samples of [`Method::Auto`].
pub(super) const AUTO_SAMPLES: u64 = 100_000;

/// How a [`Percentage`] was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PercentageMethod {
    /// The exact volume ratio (pyramids, n_z ≤ 7).
    Exact,
    /// The cone's certified interval (n_z ≤ 7).
    ExactBracket,
    /// The thesis' grid search.
    Grid,
    /// Monte Carlo samples of V_N.
    MonteCarlo,
}

impl PercentageMethod {
    /// "exact", "exact_bracket", "grid" or "monte_carlo", as in JSON.
    pub fn label(&self) -> &'static str {
        match self {
            PercentageMethod::Exact => "exact",
            PercentageMethod::ExactBracket => "exact_bracket",
            PercentageMethod::Grid => "grid",
            PercentageMethod::MonteCarlo => "monte_carlo",
        }
    }

    /// True for the exact methods (a volume ratio or a certified interval).
    pub fn is_exact(&self) -> bool {
        matches!(
            self,
            PercentageMethod::Exact | PercentageMethod::ExactBracket
        )
    }
}

impl std::fmt::Display for PercentageMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// The sampler a Monte Carlo [`Samples`] used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SamplerKind {
    /// Rejection from a bounding box: exactly uniform, independent samples.
    Rejection,
    /// Coordinate hit-and-run: a Markov chain, asymptotically uniform.
    HitAndRun,
}

impl SamplerKind {
    /// "rejection" or "hit-and-run", as in JSON.
    pub fn label(&self) -> &'static str {
        match self {
            SamplerKind::Rejection => "rejection",
            SamplerKind::HitAndRun => "hit-and-run",
        }
    }
}

impl std::fmt::Display for SamplerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

/// Whether V_N has positive n_z-volume.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// V_N is full-dimensional: PS is a ratio of volumes.
    Full,
    /// V_N is empty: no normal forces ≥ 0 balance the load, the body tips;
    /// PS = 0 and it is not potentially stable.
    Empty,
    /// V_N is a single point: PS is 100 or 0.
    Point,
    /// V_N is non-empty with zero volume: PS is 100 when all of V_N is
    /// stable, 0 when none is, and undefined (`value: null`) otherwise —
    /// a ratio of n_z-volumes is 0/0 there, and we do not substitute a
    /// lower-dimensional measure the thesis never defines.
    Degenerate,
}

/// A contact index as people number it, 1 … n_c.
pub(super) fn one_based_index<S: serde::Serializer>(
    i: &usize,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.serialize_u64(*i as u64 + 1)
}

/// Contact indices as people number them, 1 … n_c.
pub(super) fn one_based<S: serde::Serializer>(
    v: &[usize],
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    s.collect_seq(v.iter().map(|i| i + 1))
}
/// Percentage stability, eq. (4.23).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Percentage {
    /// PS in percent; `None` only for a degenerate V_N part stable, part not.
    pub value: Option<f64>,
    /// Exact, exact bracket (cone), grid or Monte Carlo.
    pub method: PercentageMethod,
    /// Cone: the certified interval (see [`Method::Exact`]); Monte Carlo: the
    /// 95 % Wilson interval; exact pyramids: [PS, PS]; grid: none.
    pub interval: Option<[f64; 2]>,
    /// S ≠ ∅ (the body can stand; PS may still be 0).
    pub potentially_stable: bool,
    /// S ≠ ∅ with zero volume (exact methods): a face or a point of V_N, as
    /// on a stability boundary. PS = 0 although the body can stand; a small
    /// disturbance decides.
    pub zero_volume_stable_set: bool,
    /// Whether V_N is full-dimensional.
    pub measure: Measure,
    /// n_z = n_c − 3.
    pub dimension: usize,
    /// The friction model.
    pub model: FrictionModel,
    /// Cone with n_z = 3: the N of the bracketing pyramids.
    pub faces: Option<usize>,
    /// Cone with n_z ≤ 2: how its certified interval was obtained.
    pub cone: Option<ConeInterval>,
    /// Grid results.
    pub grid: Option<Grid>,
    /// Monte Carlo counts.
    pub samples: Option<Samples>,
    /// V_N and S for plotting when n_z = 2 (exact method).
    pub plot: Option<Plot>,
    /// Why PS could not be computed, when it could not: a computational
    /// outcome (rejection sampling ran out of draws, no well-conditioned
    /// chart to sample V_N in), not bad input. `value` and `interval` are
    /// then `None`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unknown: Option<UnknownReason>,
}

/// PS of the body on its contacts under `reaction` (thesis §4.3). Errors
/// name the field: `contacts` (not on one plane, fewer than 4),
/// `method.hs`, `method.independent`, `method.samples`, `method` (exact
/// volume beyond n_z = 7, or past its vertex limit).
pub fn percentage_stability(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
) -> Result<Percentage> {
    percentage_stability_with_progress(problem, reaction, options, &mut |_| {})
}

/// How far a Monte Carlo run has got: `done` of `total` samples. The other
/// methods report nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Samples drawn and tested so far.
    pub done: u64,
    /// Samples asked for.
    pub total: u64,
}

/// [`percentage_stability`], telling `progress` every few thousand Monte
/// Carlo samples (and once at the end) how far it has got, for a progress
/// bar; the callback does any I/O, the library none.
pub fn percentage_stability_with_progress(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<Percentage> {
    percentage_stability_tuned(
        problem,
        reaction,
        options,
        progress,
        monte_carlo::Tuning::default(),
    )
}

/// [`percentage_stability_with_progress`] with the many-contact path's
/// thresholds given (tests lower them to compare both paths).
pub(crate) fn percentage_stability_tuned(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
    progress: &mut dyn FnMut(Progress),
    tuning: monte_carlo::Tuning,
) -> Result<Percentage> {
    options.validate()?;
    // Contact numbers to chart indices, once; everything below is 0-based.
    let options = &*options.zero_based();
    let g = GroundProblem::new(problem, reaction)?;
    let nc = g.len();
    if nc < 4 {
        return Err(Error::invalid(
            "contacts",
            format!("percentage stability needs n_c ≥ 4 contacts (n_z = n_c − 3 ≥ 1), got {nc}"),
        ));
    }
    let nz = nc - 3;
    // A given choice of independent contacts is checked whatever the method
    // (Monte Carlo and the exact volume do not depend on it, but a wrong
    // one is still wrong input).
    let given = match &options.method {
        Method::Grid {
            independent: Some(i),
            ..
        } => Some(i.as_slice()),
        _ => options.independent.as_deref(),
    };
    if given.is_some() {
        Chart::new(&g, given)?;
    }
    let model = problem.model();
    let method = match &options.method {
        Method::Auto
            if nz <= 3 || (model != FrictionModel::Cone && nz <= polytope_volume::MAX_DIM) =>
        {
            Method::Exact
        }
        Method::Auto => Method::MonteCarlo {
            samples: AUTO_SAMPLES,
            seed: 0,
        },
        m => m.clone(),
    };
    let base = Percentage {
        value: None,
        method: match method {
            Method::Exact if model == FrictionModel::Cone => PercentageMethod::ExactBracket,
            Method::Exact => PercentageMethod::Exact,
            Method::Grid { .. } => PercentageMethod::Grid,
            _ => PercentageMethod::MonteCarlo,
        },
        interval: None,
        potentially_stable: false,
        zero_volume_stable_set: false,
        measure: Measure::Full,
        dimension: nz,
        model,
        faces: None,
        cone: None,
        grid: None,
        samples: None,
        plot: None,
        unknown: None,
    };
    // Many contacts under Monte Carlo: the sampler's O(n_c) set-up finds a
    // triangle with positive loads, which makes V_N full-dimensional (or
    // leaves PS unknown); the O(n_c³) stream of vertices is skipped.
    let large = matches!(method, Method::MonteCarlo { .. }) && nc >= tuning.large_contacts;
    let extent = if large {
        Extent::Spread
    } else {
        degenerate::extent(&g)
    };
    match extent {
        Extent::Empty => {
            return Ok(Percentage {
                value: Some(0.0),
                interval: Some([0.0, 0.0]),
                measure: Measure::Empty,
                ..base
            })
        }
        Extent::Point(p) => {
            let Some(stable) = Membership::new(&g, model).contains(&g, &p) else {
                return Ok(Percentage {
                    unknown: Some(UnknownReason::ConePointUndecided),
                    measure: Measure::Point,
                    ..base
                });
            };
            let v = if stable { 100.0 } else { 0.0 };
            return Ok(Percentage {
                value: Some(v),
                interval: Some([v, v]),
                potentially_stable: stable,
                measure: Measure::Point,
                ..base
            });
        }
        Extent::Spread => {}
    }
    let mut out = match method {
        Method::Exact => match exact::exact(problem, &g, &vertices(&g), options, base.clone()) {
            // Auto's exact volume gave up (too many vertices): sample.
            Err(_) if options.method == Method::Auto => {
                let request = monte_carlo::Request {
                    samples: AUTO_SAMPLES,
                    seed: 0,
                    sampling: options.sampling,
                    tuning,
                };
                let base = Percentage {
                    method: PercentageMethod::MonteCarlo,
                    ..base
                };
                monte_carlo::monte_carlo(&g, request, base, progress)
            }
            r => r,
        },
        Method::Grid { hs, independent } => grid::grid(
            &g,
            hs,
            independent.as_deref().or(options.independent.as_deref()),
            base,
        ),
        Method::MonteCarlo { samples, seed } => {
            let request = monte_carlo::Request {
                samples,
                seed,
                sampling: options.sampling,
                tuning,
            };
            monte_carlo::monte_carlo(&g, request, base, progress)
        }
        Method::Auto => unreachable!("resolved above"),
    }?;
    // S may be non-empty with zero volume (or missed by every sample): the
    // general solver, with re-checked evidence, settles potential stability.
    if !out.potentially_stable {
        out.potentially_stable = potential_stability(problem, reaction).is_stable();
        if !out.potentially_stable && out.value.is_none() && out.unknown.is_none() {
            out.value = Some(0.0);
            out.interval = Some([0.0, 0.0]);
        }
    }
    out.zero_volume_stable_set = out.potentially_stable
        && out.measure == Measure::Full
        && out.method.is_exact()
        && out.interval.is_some_and(|[_, hi]| hi <= 1e-9);
    Ok(out)
}

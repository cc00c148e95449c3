//! Percentage stability PS = vol(S)/vol(V_N) × 100, thesis eq. (4.23), for a
//! body on the ground (§4.3, Case 1 of §6.3): by the thesis' grid, exactly
//! (n_z ≤ 3 by clipping, pyramids up to n_z = 7 by exact polytope volume; a
//! certified interval for the cone) or by Monte Carlo.
//!
//! This module holds the options, the result types and the dispatch; each
//! method lives in its own file.

use crate::contact::{ContactProblem, FrictionModel};
use crate::error::{Error, Result};
use crate::ground::membership::Membership;
use crate::ground::valid_normal_forces::vertices;
use crate::ground::volume::polytope;
use crate::ground::{Chart, GroundProblem};
use crate::loads::GroundReaction;
use crate::stability::unknown::UnknownReason;

mod chart;
mod cone;
mod degenerate;
mod exact;
mod grid;
mod monte_carlo;
mod options;
mod outcome;
mod plot;
mod settings;
mod wilson;

use degenerate::Extent;

pub use options::{Method, PercentageOptions, Sampling};
pub use outcome::{
    ConeBracketing, ConeInterval, Grid, GridPoint, Measure, Percentage, PercentageDetail,
    PercentageMethod, Plot, Progress, SamplerKind, Samples,
};
pub use plot::{segment, Segment};
pub use settings::{MethodName, PercentageOptionsBuilder};

/// The method `method` stands for on n_z independent forces under `model`:
/// [`Method::Auto`] resolved.
fn resolve(method: &Method, nz: usize, model: FrictionModel) -> Method {
    match method {
        Method::Auto if nz <= 3 || (model != FrictionModel::Cone && nz <= polytope::MAX_DIM) => {
            Method::Exact
        }
        Method::Auto => Method::MonteCarlo {
            samples: AUTO_SAMPLES,
            seed: 0,
        },
        m => m.clone(),
    }
}

impl Percentage {
    /// Nothing computed yet by `method` (resolved), on n_z under `model`.
    fn empty(method: &Method, nz: usize, model: FrictionModel) -> Percentage {
        Percentage {
            value: None,
            detail: match method {
                Method::Exact if model == FrictionModel::Cone => PercentageDetail::ExactBracket {
                    bracket: None,
                    plot: None,
                },
                Method::Exact => PercentageDetail::Exact { plot: None },
                Method::Grid { .. } => PercentageDetail::Grid(None),
                Method::MonteCarlo { .. } | Method::Auto => PercentageDetail::MonteCarlo(None),
            },
            interval: None,
            potentially_stable: false,
            zero_volume_stable_set: false,
            measure: Measure::Full,
            dimension: nz,
            model,
            unknown: None,
        }
    }

    /// PS left unknown for `reason` before `options`' method could report
    /// anything (it stopped with an error on this load).
    pub(crate) fn unknown_for(
        problem: &ContactProblem,
        options: &PercentageOptions,
        reason: UnknownReason,
    ) -> Percentage {
        let nz = problem.contacts().len().saturating_sub(3);
        let model = problem.model();
        Percentage {
            unknown: Some(reason),
            ..Percentage::empty(&resolve(&options.method, nz, model), nz, model)
        }
    }

    /// Whether S is empty, as far as this PS decided it: `Some(false)` with
    /// a proven point of S, `Some(true)` when decided without one, `None`
    /// when unknown without one.
    pub fn stable_set_empty(&self) -> Option<bool> {
        if self.potentially_stable {
            Some(false)
        } else {
            self.unknown.is_none().then_some(true)
        }
    }
}

/// An exact method named for more independent forces than the exact
/// volume handles is an error, known before any load (errors name
/// `method`).
pub(crate) fn exact_method_fits(method: &Method, nz: usize) -> Result<()> {
    if *method == Method::Exact && nz > polytope::MAX_DIM {
        return Err(exact::too_many_dimensions(nz));
    }
    Ok(())
}

/// Monte Carlo samples of [`Method::Auto`].
pub(super) const AUTO_SAMPLES: u64 = 100_000;

/// PS of the body on its contacts under `reaction` (thesis §4.3). Errors
/// name the field: `contacts` (not on one plane, fewer than 4),
/// `method.hs`, `method.samples`, `independent`, `method` (exact
/// volume beyond n_z = 7, or past its vertex limit).
pub fn percentage_stability(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &PercentageOptions,
) -> Result<Percentage> {
    percentage_stability_with_progress(problem, reaction, options, &mut |_| {})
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
    if let Some(given) = options.independent.as_deref() {
        Chart::new(&g, Some(given))?;
    }
    let model = problem.model();
    let method = resolve(&options.method, nz, model);
    let base = Percentage::empty(&method, nz, model);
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
    let run = match method {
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
                    detail: PercentageDetail::MonteCarlo(None),
                    ..base.clone()
                };
                monte_carlo::monte_carlo(&g, request, base, progress)
            }
            r => r,
        },
        Method::Grid { hs } => grid::grid(&g, hs, options.independent.as_deref(), base.clone()),
        Method::MonteCarlo { samples, seed } => {
            let request = monte_carlo::Request {
                samples,
                seed,
                sampling: options.sampling,
                tuning,
            };
            monte_carlo::monte_carlo(&g, request, base.clone(), progress)
        }
        Method::Auto => unreachable!("resolved above"),
    };
    let mut out = match run {
        Ok(out) => out,
        // A method or chart the caller named that cannot run is an input
        // error; the default one that cannot is an unknown PS.
        Err(e) if options.method == Method::Auto && options.independent.is_none() => Percentage {
            unknown: Some(UnknownReason::MethodLimit(e)),
            ..base
        },
        Err(e) => return Err(e),
    };
    // S may be non-empty with zero volume (or missed by every sample): the
    // general solver, with re-checked evidence, settles potential stability.
    if !out.potentially_stable {
        out.potentially_stable =
            crate::fast::potential_stability_fast(problem, reaction).is_stable();
        if !out.potentially_stable && out.value.is_none() && out.unknown.is_none() {
            out.value = Some(0.0);
            out.interval = Some([0.0, 0.0]);
        }
    }
    out.zero_volume_stable_set = out.potentially_stable
        && out.measure == Measure::Full
        && out.method().is_exact()
        && out.interval.is_some_and(|[_, hi]| hi <= 1e-9);
    Ok(out)
}

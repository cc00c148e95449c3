//! Static analysis in one call, the counterpart of the motion orchestrator
//! [`MotionModel::analyze`](crate::motion::MotionModel::analyze): a body on
//! its contacts under one ground reaction (F_R, M_O) of eq. (4.1), assessed
//! by potential stability (§4.1–4.2) with its evidence, the robustness
//! margin, μ_min (Fig. 4.11), percentage stability PS (eq. 4.23) and
//! guaranteed stability (§4.3), and on demand the bounds of the inscribed
//! pyramid, the exact cone and the outer pyramid (§4.2, Fig. 4.6).
//!
//! [`StaticReport`] serialises to the document `steadfast check --format
//! json` prints, field for field.

use std::fmt;

use serde::{Serialize, Serializer};

use crate::contact::{ContactProblem, ContactSet, FrictionModel, Support};
use crate::error::Result;
use crate::fast::{EdgeSimplex, FastAnswer};
use crate::loads::GroundReaction;
use crate::scenario::Scenario;
use crate::stability::potential::load_scale;
use crate::stability::{
    guaranteed_stability, measured_margin, mu_min, percentage_stability_with_progress,
    potential_stability, robustness_margin, Guaranteed, Margin, MuMin, MuMinStatus, Percentage,
    PercentageOptions, Progress, UnknownReason, Verdict, TOLERANCE,
};

/// Options of [`analyze_static`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StaticOptions {
    /// How PS is computed.
    pub percentage: PercentageOptions,
    /// Also assess the inscribed pyramid, the cone and the outer pyramid.
    pub bounds: bool,
}

/// The solver behind a potential-stability verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// The fast path ([`EdgeSimplex`]): a dense revised simplex on the
    /// 6-row LP of eq. (4.7), its witness or Farkas certificate re-checked.
    EdgeSimplex,
    /// The interior-point conic solver Clarabel (an LP for the pyramids, an
    /// SOCP for the cone), which answers when the fast path's evidence does
    /// not survive the re-check.
    Clarabel,
}

impl Solver {
    /// The name printed for it: "clarabel".
    pub fn label(&self) -> &'static str {
        match self {
            Solver::EdgeSimplex => "edge_simplex",
            Solver::Clarabel => "clarabel",
        }
    }
}

impl fmt::Display for Solver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// Potential stability under one friction model, with its evidence.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PotentialReport {
    /// The friction model.
    pub friction: FrictionModel,
    /// The verdict, with witness forces or a certificate, re-checked.
    #[serde(flatten)]
    pub verdict: Verdict,
    /// Who found it.
    pub solver: Solver,
    /// Relative tolerance of the plain-arithmetic re-check.
    pub tolerance: f64,
}

impl PotentialReport {
    /// Potential stability of `reaction` on `problem` by the fast path,
    /// the general solver answering when its evidence fails the re-check.
    pub fn new(problem: &ContactProblem, reaction: &GroundReaction) -> Self {
        let mut lp = EdgeSimplex::new();
        let (verdict, solver) = match lp.check(problem, reaction) {
            FastAnswer::Stable => (
                Verdict::Stable {
                    forces: lp.forces().to_vec(),
                },
                Solver::EdgeSimplex,
            ),
            FastAnswer::Unstable(certificate) => {
                (Verdict::Unstable { certificate }, Solver::EdgeSimplex)
            }
            FastAnswer::Unknown(_) => (potential_stability(problem, reaction), Solver::Clarabel),
        };
        Self {
            friction: problem.model(),
            verdict,
            solver,
            tolerance: TOLERANCE,
        }
    }

    /// Potential stability of `reaction` on `problem` by the general solver
    /// alone.
    pub fn general(problem: &ContactProblem, reaction: &GroundReaction) -> Self {
        Self {
            friction: problem.model(),
            verdict: potential_stability(problem, reaction),
            solver: Solver::Clarabel,
            tolerance: TOLERANCE,
        }
    }
}

/// Where a load lies against the boundary of potential stability, when it
/// lies within the tolerance band of it or its verdict is unknown: the
/// signed robustness margin in the norm of [`MARGIN_NORM`], scale-invariant
/// (moments about the contacts' centroid over L, per unit load).
///
/// Within the band the re-check cannot tell the two sides apart (a witness
/// is accepted with residuals up to [`TOLERANCE`]·s, s = max(‖F_R‖,
/// ‖M_C‖/L)), so the answer is "on the boundary", whatever the evidence
/// found: the verdict's evidence then holds only to that tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Boundary {
    /// The signed margin: the verdict's own margin, or, for an unknown
    /// verdict, the one measured by both margin LPs
    /// ([`measured_margin`]).
    pub margin: f64,
    /// Half-width of the band in the margin's norm: [`TOLERANCE`]·s over
    /// the margin's unit load.
    pub band: f64,
    /// |margin| ≤ band: the load is on the boundary, to tolerance.
    pub within_band: bool,
}

impl Boundary {
    /// The band of `reaction` on `problem`: [`TOLERANCE`]·s in the unit of
    /// the margin (‖F_R‖, or ‖M_C‖/L for a pure moment).
    pub fn band(problem: &ContactProblem, reaction: &GroundReaction) -> f64 {
        let s = load_scale(problem, reaction);
        let c = problem.about_pivot(reaction);
        let f = crate::numerics::vec3::norm(c.force);
        let unit = if f > 0.0 { f } else { s };
        if unit > 0.0 {
            TOLERANCE * s / unit
        } else {
            TOLERANCE
        }
    }

    /// The boundary entry of a report: for an unknown verdict, the margin
    /// measured without it; otherwise the verdict's margin when it lies
    /// within the band; `None` elsewhere (and when no margin could be
    /// measured).
    pub fn of(
        problem: &ContactProblem,
        reaction: &GroundReaction,
        verdict: &Verdict,
        margin: &Margin,
    ) -> Option<Self> {
        let band = Self::band(problem, reaction);
        let m = match (verdict, margin) {
            (Verdict::Unknown { .. }, _) => measured_margin(problem, reaction, band).value()?,
            (_, Margin::Value(m)) if m.abs() <= band => *m,
            _ => return None,
        };
        Some(Self {
            margin: m,
            band,
            within_band: m.abs() <= band,
        })
    }
}

/// Why percentage and guaranteed stability do not apply to a contact set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum NotApplicable {
    /// The contacts are not all on one plane with a common normal.
    NotPlanar,
    /// Fewer than 4 contacts: n_z = n_c − 3 < 1, V_N is at most a point.
    TooFewContacts,
    /// Every contact on one line or at one point ([`Support`]): (4.22)
    /// has rank 2 or 1, so V_N has n_c − 2 or n_c − 1 dimensions and the
    /// charts of (4.24), which solve for three contacts, do not describe it.
    LowerDimensional,
}

impl NotApplicable {
    /// The sentence printed for it.
    pub fn label(&self) -> &'static str {
        match self {
            NotApplicable::NotPlanar => {
                "percentage and guaranteed stability need every contact on one plane (thesis §4.3)"
            }
            NotApplicable::TooFewContacts => {
                "percentage stability needs n_c ≥ 4 contacts (n_z = n_c − 3 ≥ 1, thesis §4.3)"
            }
            NotApplicable::LowerDimensional => {
                "percentage and guaranteed stability need contacts that span a plane (these lie on one line or at one point)"
            }
        }
    }
}

impl fmt::Display for NotApplicable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// Whether percentage and guaranteed stability apply (thesis §4.3): every
/// contact on one plane and n_c ≥ 4. The one place this rule is written.
pub fn percentage_applies(contacts: &ContactSet) -> std::result::Result<(), NotApplicable> {
    if contacts.support() != Support::Area {
        Err(NotApplicable::LowerDimensional)
    } else if !contacts.is_planar_ground() {
        Err(NotApplicable::NotPlanar)
    } else if contacts.len() < 4 {
        Err(NotApplicable::TooFewContacts)
    } else {
        Ok(())
    }
}

/// Percentage and guaranteed stability of a static load.
#[derive(Clone, Debug, PartialEq)]
pub enum PercentageReport {
    /// Both apply and ran. PS may still be unknown (e.g. Monte Carlo whose
    /// sampler gave up): [`Percentage::unknown`] says why; the guaranteed
    /// test, exact, ran anyway.
    Applies {
        /// PS, eq. (4.23).
        percentage: Box<Percentage>,
        /// PS = 100 % exactly, checked on the vertices of V_N.
        guaranteed: Guaranteed,
    },
    /// Percentage stability is not defined for these contacts.
    NotApplicable(NotApplicable),
}

impl PercentageReport {
    /// PS, when it applies (its value may be unknown).
    pub fn percentage(&self) -> Option<&Percentage> {
        match self {
            PercentageReport::Applies { percentage, .. } => Some(percentage),
            PercentageReport::NotApplicable(_) => None,
        }
    }

    /// The guaranteed-stability test, when it applies.
    pub fn guaranteed(&self) -> Option<&Guaranteed> {
        match self {
            PercentageReport::Applies { guaranteed, .. } => Some(guaranteed),
            PercentageReport::NotApplicable(_) => None,
        }
    }

    /// Why percentage stability does not apply, when it does not.
    pub fn not_applicable(&self) -> Option<NotApplicable> {
        match self {
            PercentageReport::Applies { .. } => None,
            PercentageReport::NotApplicable(why) => Some(*why),
        }
    }

    /// Whether S is empty, as far as PS decided it
    /// ([`Percentage::stable_set_empty`]); `None` also when PS does not
    /// apply.
    fn stable_set_empty(&self) -> Option<bool> {
        self.percentage()?.stable_set_empty()
    }
}

/// Everything [`analyze_static`] found about one load on one contact set.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticReport {
    /// The scenario's name, when the caller has one (see
    /// [`Scenario::analyze_static`]).
    pub scenario: Option<String>,
    /// n_c.
    pub contacts: usize,
    /// F_R and M_O about [`Self::reference_point`].
    pub reaction: GroundReaction,
    /// The reference point O of M_O.
    pub reference_point: [f64; 3],
    /// Potential stability under the problem's model.
    pub potential: PotentialReport,
    /// The robustness margin (its norm: [`MARGIN_NORM`]).
    pub margin: Margin,
    /// Present when the load lies within the tolerance band of the
    /// stability boundary or the verdict is unknown: the signed, measured
    /// margin and the band.
    pub boundary: Option<Boundary>,
    /// μ_min under the problem's model.
    pub mu_min: MuMin,
    /// Percentage and guaranteed stability.
    pub percentage: PercentageReport,
    /// With [`StaticOptions::bounds`]: the inscribed pyramid, the cone and
    /// the outer pyramid, in that order.
    pub bounds: Option<Vec<PotentialReport>>,
}

/// The norm of the robustness margin, in words.
pub const MARGIN_NORM: &str =
    "max(|dF|, |dM_C|/L) per unit |F_R|, moments about the contacts' centroid, L = contact radius";
/// The margin's norm when F_R = 0 (a pure moment): per unit |M_C|/L.
pub const MARGIN_NORM_MOMENT: &str =
    "max(|dF|, |dM_C|/L) per unit |M_C|/L (F_R = 0), moments about the contacts' centroid, L = contact radius";

impl StaticReport {
    /// True when the load lies within the tolerance band of the boundary
    /// of potential stability: then the answer is "on the boundary",
    /// neither side (see [`Boundary`]).
    pub fn on_boundary(&self) -> bool {
        self.boundary.is_some_and(|b| b.within_band)
    }

    /// The norm the margin is measured in: per unit |F_R|, or per unit
    /// |M_C|/L when the load is a pure moment.
    pub fn margin_norm(&self) -> &'static str {
        if self.reaction.force == [0.0; 3] {
            MARGIN_NORM_MOMENT
        } else {
            MARGIN_NORM
        }
    }
}

/// The static analysis of `reaction` (about the problem's origin) on
/// `problem`. Errors are for bad input only: options the problem cannot
/// meet (a method named explicitly that cannot run on these contacts, a
/// grid spacing ≤ 0, …), named by field. A PS that the default method
/// cannot compute is an unknown PS ([`Percentage::unknown`]), not an error.
pub fn analyze_static(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &StaticOptions,
) -> Result<StaticReport> {
    analyze_static_with_progress(problem, reaction, options, &mut |_| {})
}

/// [`analyze_static`], telling `progress` how far percentage stability's
/// Monte Carlo has got (see [`percentage_stability_with_progress`]).
pub fn analyze_static_with_progress(
    problem: &ContactProblem,
    reaction: &GroundReaction,
    options: &StaticOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<StaticReport> {
    let popts = &options.percentage;
    let percentage = match percentage_applies(problem.contacts()) {
        Err(why) => PercentageReport::NotApplicable(why),
        Ok(()) => PercentageReport::Applies {
            percentage: Box::new(percentage_stability_with_progress(
                problem, reaction, popts, progress,
            )?),
            guaranteed: guaranteed_stability(problem, reaction)?,
        },
    };
    let mut potential = PotentialReport::new(problem, reaction);
    potential.verdict = reconcile(
        potential.verdict,
        percentage.stable_set_empty(),
        percentage.guaranteed().and_then(|g| g.decided()),
    );
    let margin = robustness_margin(problem, reaction, &potential.verdict);
    let boundary = Boundary::of(problem, reaction, &potential.verdict, &margin);
    let bounds = options.bounds.then(|| {
        let faces = problem.model().faces().unwrap_or(8);
        [
            FrictionModel::Pyramid { faces },
            FrictionModel::Cone,
            FrictionModel::Outer { faces },
        ]
        .into_iter()
        .map(|m| PotentialReport::new(&problem.with_model(m), reaction))
        .collect()
    });
    Ok(StaticReport {
        scenario: None,
        contacts: problem.contacts().len(),
        reaction: *reaction,
        reference_point: problem.origin(),
        potential,
        margin,
        boundary,
        mu_min: mu_min(problem, reaction),
        percentage,
        bounds,
    })
}

/// The one rule by which an assessment's independent answers are made to
/// agree (docs/reliability.md, "One assessor"): the potential verdict
/// stands unless percentage stability found S empty while it says stable,
/// or found S non-empty or a guarantee while it says unstable; then it is
/// [`Verdict::Unknown`], never a side. `stable_set_empty` and `guaranteed`
/// are `None` where they were not computed or are unknown.
pub fn reconcile(
    potential: Verdict,
    stable_set_empty: Option<bool>,
    guaranteed: Option<bool>,
) -> Verdict {
    let contradiction = match &potential {
        Verdict::Unstable { .. } => stable_set_empty == Some(false) || guaranteed == Some(true),
        Verdict::Stable { .. } => stable_set_empty == Some(true),
        Verdict::Unknown { .. } => false,
    };
    if contradiction {
        Verdict::Unknown {
            reason: UnknownReason::Contradiction {
                potential: potential.label(),
            },
        }
    } else {
        potential
    }
}

impl Scenario {
    /// [`analyze_static`] of the scenario under its own friction model, or
    /// under `friction` when given; `h_s` of the scenario is not applied
    /// (it belongs to [`Method::Grid`](crate::stability::Method::Grid) in the options).
    pub fn analyze_static(
        &self,
        friction: Option<FrictionModel>,
        options: &StaticOptions,
    ) -> Result<StaticReport> {
        let problem = self.problem_with(friction.unwrap_or(self.friction))?;
        let reaction = self.reaction(&problem)?;
        let mut report = analyze_static(&problem, &reaction, options)?;
        report.scenario = self.name.clone();
        Ok(report)
    }
}

/// The ground load F_R, M_O (thesis eqs. 4.21) and the point O it is
/// taken about.
#[derive(Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct LoadsWire<'a> {
    #[serde(flatten)]
    reaction: &'a GroundReaction,
    /// O, m: the point the moment M_O is taken about.
    reference_point: [f64; 3],
}

/// The static analysis of one scenario: potential stability with its
/// evidence, the robustness margin, μ_min, percentage and guaranteed
/// stability (thesis ch. 4). Borrowed from a [`StaticReport`].
#[derive(Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct Wire<'a> {
    /// The scenario's `name`, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    scenario: Option<&'a str>,
    /// n_c, the number of contact points.
    contacts: usize,
    /// The load the contacts must balance.
    loads: LoadsWire<'a>,
    /// Potential stability under the scenario's (or --friction's) model.
    potential: &'a PotentialReport,
    /// The robustness margin: how far the load can be pushed, in the norm of
    /// `margin_norm`, before the verdict changes; positive when stable,
    /// negative when not, null when unknown.
    margin: Option<f64>,
    /// Why the margin is unknown, when it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    margin_reason: Option<&'a UnknownReason>,
    /// The norm the margin is measured in.
    #[cfg_attr(feature = "schema", schemars(extend("enum" = [MARGIN_NORM, MARGIN_NORM_MOMENT])))]
    margin_norm: &'static str,
    /// Present when the verdict is unknown: the margin measured and whether
    /// the load lies within the re-check's tolerance band of the stability
    /// boundary.
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary: Option<&'a Boundary>,
    /// μ_min, the smallest friction coefficient that keeps the body still;
    /// null when there is none or it is unknown (`mu_min_status`).
    mu_min: Option<f64>,
    /// Whether μ_min is a value, does not exist, or is unknown.
    mu_min_status: MuMinStatus,
    /// Why μ_min is unknown, when it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    mu_min_reason: Option<&'a UnknownReason>,
    /// Percentage stability PS (thesis §4.3); null when it does not apply
    /// (`percentage_unavailable` says why).
    percentage: Option<&'a Percentage>,
    /// Guaranteed stability (thesis §4.3: PS = 100 %); null when PS does not
    /// apply.
    guaranteed: Option<&'a Guaranteed>,
    /// Why percentage and guaranteed stability are not reported, when not.
    #[serde(skip_serializing_if = "Option::is_none")]
    percentage_unavailable: Option<&'static str>,
    /// With --bounds: potential stability under the inscribed pyramid, the
    /// cone and the outer pyramid, in that order.
    #[serde(skip_serializing_if = "Option::is_none")]
    bounds: Option<&'a [PotentialReport]>,
}

impl Serialize for StaticReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        Wire {
            scenario: self.scenario.as_deref(),
            contacts: self.contacts,
            loads: LoadsWire {
                reaction: &self.reaction,
                reference_point: self.reference_point,
            },
            potential: &self.potential,
            margin: self.margin.value(),
            margin_reason: match &self.margin {
                Margin::Unknown { reason } => Some(reason),
                Margin::Value(_) => None,
            },
            margin_norm: self.margin_norm(),
            boundary: self.boundary.as_ref(),
            mu_min: self.mu_min.value(),
            mu_min_status: self.mu_min.status(),
            mu_min_reason: match &self.mu_min {
                MuMin::Unknown { reason } => Some(reason),
                _ => None,
            },
            percentage: self.percentage.percentage(),
            guaranteed: self.percentage.guaranteed(),
            percentage_unavailable: self.percentage.not_applicable().map(|n| n.label()),
            bounds: self.bounds.as_deref(),
        }
        .serialize(s)
    }
}

/// Its schema: that of the document it serialises as.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for StaticReport {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "StaticReport".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        Wire::json_schema(g)
    }
}

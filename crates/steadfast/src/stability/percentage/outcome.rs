//! What percentage stability answers: PS of eq. (4.23) with how it was
//! obtained, and each method's detail (grid points, Monte Carlo counts, the
//! cone's certified interval, the plot of Fig. 6.3). Below the methods,
//! which build it, and below the dispatch in `mod.rs`.

use serde::Serialize;

use crate::contact::FrictionModel;
use crate::stability::unknown::UnknownReason;

/// How a [`Percentage`] was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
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
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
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
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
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

impl Measure {
    /// "full", "empty", "point" or "degenerate", as in JSON.
    pub fn label(&self) -> &'static str {
        match self {
            Measure::Full => "full",
            Measure::Empty => "empty",
            Measure::Point => "point",
            Measure::Degenerate => "degenerate",
        }
    }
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
#[derive(Clone, Debug, PartialEq)]
pub struct Percentage {
    /// PS in percent; `None` when [`Self::unknown`] says why, or for a
    /// degenerate V_N part stable, part not.
    pub value: Option<f64>,
    /// Cone: the certified interval (see [`Method::Exact`](super::Method::Exact)); Monte Carlo: the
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
    /// The method, with what only it reports.
    pub detail: PercentageDetail,
    /// Why PS could not be computed, when it could not: the one place an
    /// unknown PS is written. A computational outcome (rejection sampling
    /// ran out of draws, undecided samples, no well-conditioned chart to
    /// sample V_N in, the default method's limits), not bad input. `value`
    /// is then `None`; what the method did find (its counts, an interval
    /// with the undecided cases on either side) stays in `detail`.
    pub unknown: Option<UnknownReason>,
}

/// The method that computed a [`Percentage`], with what only it reports.
/// Each part is `None` where V_N left nothing to report (empty, a point,
/// zero volume).
#[derive(Clone, Debug, PartialEq)]
pub enum PercentageDetail {
    /// The exact volume ratio (pyramids, n_z ≤ 7).
    Exact {
        /// V_N and S for plotting when n_z = 2.
        plot: Option<Plot>,
    },
    /// The cone's certified interval.
    ExactBracket {
        /// How the interval was certified.
        bracket: Option<ConeBracketing>,
        /// V_N and S for plotting when n_z = 2.
        plot: Option<Plot>,
    },
    /// The thesis' grid search.
    Grid(Option<Grid>),
    /// Monte Carlo samples of V_N.
    MonteCarlo(Option<Samples>),
}

/// How the cone's PS interval was certified.
#[derive(Clone, Debug, PartialEq)]
pub enum ConeBracketing {
    /// Between the volumes of S under pyramid:N and outer:N (eq. 4.18),
    /// which contain the cone's S between them (n_z ≥ 3, or when the SOCP
    /// bracket could not start).
    Pyramids {
        /// N.
        faces: usize,
    },
    /// The SOCP bracket of inner points and outer cuts (n_z ≤ 2).
    Socp(ConeInterval),
}

impl PercentageDetail {
    /// The method, as [`PercentageMethod`].
    pub fn method(&self) -> PercentageMethod {
        match self {
            PercentageDetail::Exact { .. } => PercentageMethod::Exact,
            PercentageDetail::ExactBracket { .. } => PercentageMethod::ExactBracket,
            PercentageDetail::Grid(_) => PercentageMethod::Grid,
            PercentageDetail::MonteCarlo(_) => PercentageMethod::MonteCarlo,
        }
    }
}

impl Percentage {
    /// Exact, exact bracket (cone), grid or Monte Carlo.
    pub fn method(&self) -> PercentageMethod {
        self.detail.method()
    }

    /// The grid's results, for the grid method.
    pub fn grid(&self) -> Option<&Grid> {
        match &self.detail {
            PercentageDetail::Grid(g) => g.as_ref(),
            _ => None,
        }
    }

    /// The Monte Carlo counts, for that method.
    pub fn samples(&self) -> Option<&Samples> {
        match &self.detail {
            PercentageDetail::MonteCarlo(s) => s.as_ref(),
            _ => None,
        }
    }

    /// V_N and S for plotting (exact methods, n_z = 2).
    pub fn plot(&self) -> Option<&Plot> {
        match &self.detail {
            PercentageDetail::Exact { plot } | PercentageDetail::ExactBracket { plot, .. } => {
                plot.as_ref()
            }
            _ => None,
        }
    }

    /// The cone's SOCP bracket (n_z ≤ 2).
    pub fn cone(&self) -> Option<&ConeInterval> {
        match &self.detail {
            PercentageDetail::ExactBracket {
                bracket: Some(ConeBracketing::Socp(c)),
                ..
            } => Some(c),
            _ => None,
        }
    }

    /// The N of the cone's bracketing pyramids.
    pub fn faces(&self) -> Option<usize> {
        match &self.detail {
            PercentageDetail::ExactBracket {
                bracket: Some(ConeBracketing::Pyramids { faces }),
                ..
            } => Some(*faces),
            _ => None,
        }
    }

    /// The detail's plot slot, for the exact methods that fill it.
    pub(super) fn set_plot(&mut self, p: Option<Plot>) {
        if let PercentageDetail::Exact { plot } | PercentageDetail::ExactBracket { plot, .. } =
            &mut self.detail
        {
            *plot = p;
        }
    }

    /// The detail's bracket slot (the cone).
    pub(super) fn set_bracket(&mut self, b: ConeBracketing) {
        if let PercentageDetail::ExactBracket { bracket, .. } = &mut self.detail {
            *bracket = Some(b);
        }
    }
}

/// Percentage stability, eq. (4.23), as JSON: every method's part named,
/// null where another method ran.
#[derive(Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct PercentageWire<'a> {
    /// PS in percent; null when `unknown` says why, or for a degenerate V_N
    /// part stable, part not.
    value: Option<f64>,
    /// Exact, exact bracket (cone), grid or Monte Carlo.
    method: PercentageMethod,
    /// Cone: the certified interval; Monte Carlo: the 95 % Wilson interval;
    /// exact pyramids: [PS, PS]; grid: none.
    interval: Option<[f64; 2]>,
    /// S ≠ ∅ (the body can stand; PS may still be 0).
    potentially_stable: bool,
    /// S ≠ ∅ with zero volume (exact methods): PS = 0 although the body can
    /// stand.
    zero_volume_stable_set: bool,
    /// Whether V_N is full-dimensional.
    measure: Measure,
    /// n_z = n_c − 3.
    dimension: usize,
    /// The friction model.
    model: FrictionModel,
    /// Cone: the N of the bracketing pyramids, when they certified the
    /// interval.
    faces: Option<usize>,
    /// Cone with n_z ≤ 2: how its SOCP bracket was obtained.
    cone: Option<&'a ConeInterval>,
    /// Grid results.
    grid: Option<&'a Grid>,
    /// Monte Carlo counts.
    samples: Option<&'a Samples>,
    /// V_N and S for plotting when n_z = 2 (exact methods).
    plot: Option<&'a Plot>,
    /// Why PS could not be computed, when it could not.
    #[serde(skip_serializing_if = "Option::is_none")]
    unknown: Option<&'a UnknownReason>,
}

impl Serialize for Percentage {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        PercentageWire {
            value: self.value,
            method: self.method(),
            interval: self.interval,
            potentially_stable: self.potentially_stable,
            zero_volume_stable_set: self.zero_volume_stable_set,
            measure: self.measure,
            dimension: self.dimension,
            model: self.model,
            faces: self.faces(),
            cone: self.cone(),
            grid: self.grid(),
            samples: self.samples(),
            plot: self.plot(),
            unknown: self.unknown.as_ref(),
        }
        .serialize(s)
    }
}

/// Its schema: that of the document it serialises as.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for Percentage {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Percentage".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        PercentageWire::json_schema(g)
    }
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

/// The certified PS interval under the exact cone for n_z ≤ 2 (see
/// `polytope::cone_stable_set`): its lower end is the measure of the hull of
/// points proven in S by friction forces re-checked in plain arithmetic, its
/// upper end that of V_N cut by halfspaces h_F(a) ≥ |a·w_t|, each valid for
/// S by the cone's support function.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ConeInterval {
    /// Width of the interval reached, PS points (≤ `cone_width` unless
    /// `cone_max_solves` ran out).
    pub width: f64,
    /// Whether `cone_width` was reached.
    pub converged: bool,
    /// Certified points of S on the inner hull.
    pub inner_points: usize,
    /// Halfspaces bounding S from outside.
    pub cuts: usize,
    /// SOCPs solved.
    pub solves: usize,
}

/// One grid point of the thesis' search (a row of Table 6.1).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct GridPoint {
    /// The independent F_z's, N.
    pub coordinates: Vec<f64>,
    /// All F_z1 … F_zn, N.
    pub normal_forces: Vec<f64>,
    /// Whether the point is proven to lie in S (false also for an
    /// undecided point, counted in [`Grid::undecided`]).
    pub stable: bool,
    /// Witness friction forces (F_xi, F_yi) in the plane frame, N, for
    /// stable points (when the grid has at most 10⁴ points).
    pub tangential: Option<Vec<[f64; 2]>>,
}

/// The thesis' grid search.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Grid {
    /// h_s, N.
    pub hs: f64,
    /// Grid points in V_N.
    pub points: usize,
    /// Of which stable.
    pub stable: usize,
    /// Of which undecided (the cone only: between the bracketing pyramids,
    /// with neither a re-checked witness nor a separating direction); PS is
    /// then unknown, bracketed by `stable` and `stable + undecided`.
    #[serde(skip_serializing_if = "is_zero_count")]
    pub undecided: usize,
    /// Every grid point in V_N, in lexicographic order of the coordinates.
    pub nodes: Vec<GridPoint>,
}

fn is_zero_count(n: &usize) -> bool {
    *n == 0
}

/// Monte Carlo counts.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Samples {
    /// Samples of V_N.
    pub samples: u64,
    /// Of which stable.
    pub stable: u64,
    /// Box draws needed (rejections included); for hit-and-run, the moves
    /// of the chain (burn-in included).
    pub draws: u64,
    /// Rejection (exactly uniform, independent samples) or hit-and-run (a
    /// Markov chain, for n_z where rejection accepts under 1 draw in 1000;
    /// the interval then comes from batch means).
    pub sampler: SamplerKind,
    /// The seed.
    pub seed: u64,
    /// Independent chains of hit-and-run (each on its own stream of the
    /// seed, fixed by the request, not by the thread count); 1 for
    /// rejection.
    pub chains: u64,
    /// The independent contacts of the sampling chart (0-based; serialised
    /// 1-based, as contacts are numbered for people: P1 … Pn).
    #[serde(serialize_with = "one_based")]
    #[cfg_attr(feature = "schema", schemars(extend("items" = { "type": "integer", "minimum": 1 })))]
    pub independent: Vec<usize>,
    /// Samples whose membership in S stayed undecided (many contacts only:
    /// the tangential LP found no re-checked witness and no row of S ruled
    /// them out). They count as unstable for the interval's lower end and
    /// as stable for its upper end; with any, PS is left unknown.
    #[serde(skip_serializing_if = "is_zero_samples")]
    pub undecided: u64,
}

fn is_zero_samples(n: &u64) -> bool {
    *n == 0
}

/// For plotting Fig. 6.3 (n_z = 2): V_N and S in the chart's coordinates, N.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Plot {
    /// The independent contacts (axes), 0-based (serialised 1-based, as
    /// contacts are numbered for people: P1 … Pn).
    #[serde(serialize_with = "one_based")]
    #[cfg_attr(feature = "schema", schemars(extend("items" = { "type": "integer", "minimum": 1 })))]
    pub independent: Vec<usize>,
    /// Vertices of V_N, counter-clockwise.
    pub valid_normal_forces: Vec<[f64; 2]>,
    /// Vertices of S, counter-clockwise (empty when S has no area).
    pub stable_set: Vec<[f64; 2]>,
}

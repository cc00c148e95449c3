//! The result of a motion analysis (thesis Fig. 6.1) as every front end
//! shows it: the scenario's header, the grid, every instant (t, θ, F_R,
//! M_O, the potential verdict, PS, guaranteed stability, the class), the
//! class intervals and whether the motion is executable. `analyze --format
//! json` is this report serialised, `report` writes it beside its page and
//! Python's motion result is built from its records.
//!
//! Serialising streams: the instants and the intervals are written as the
//! serialiser reaches them, none built ahead, so a long motion's document
//! is never whole in memory.

use serde::{Serialize, Serializer};

use crate::motion::stance::{GroundPenetration, StanceSlip};
use crate::motion::{AnalysisOptions, AssessorKind, MotionAnalysis, MotionModel, RobotDynamics};
use crate::stability::{UnknownReason, Verdict};

/// The labels of an instant's or an interval's class, for the schema.
#[cfg(feature = "schema")]
const CLASSES: [&str; 5] = ["unstable", "partial", "guaranteed", "unknown", "stable"];

/// One instant as reported.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[allow(non_snake_case)]
pub struct InstantReport<'a> {
    /// t_k, s.
    pub t: f64,
    /// The moving joints' positions θ(t_k), rad (or m for a prismatic joint).
    pub theta: &'a [f64],
    /// F_R(t_k), N.
    pub F_R: [f64; 3],
    /// M_O(t_k), N·m about O_0.
    pub M_O: [f64; 3],
    /// The potential-stability verdict's label.
    #[cfg_attr(feature = "schema", schemars(extend("enum" = ["stable", "unstable", "unknown"])))]
    pub potential: &'static str,
    /// PS(t_k), %, when computed.
    pub percentage: Option<f64>,
    /// Guaranteed stability, when computed.
    pub guaranteed: Option<bool>,
    /// The instant's class under the assessor: unstable (PS = 0), partial
    /// (0 < PS < 100 %), guaranteed (PS = 100 %), unknown; `stable` under
    /// the potential-only assessor.
    #[cfg_attr(feature = "schema", schemars(extend("enum" = CLASSES)))]
    pub class: &'static str,
    /// Why something at this instant is unknown, when it is: the potential
    /// verdict's reason, else that of PS or of the guaranteed test.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unknown: Option<&'a UnknownReason>,
}

/// One class interval as reported.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct IntervalReport {
    /// Start, s.
    pub from: f64,
    /// End, s.
    pub to: f64,
    /// The class under the assessor (as an instant's `class`).
    #[cfg_attr(feature = "schema", schemars(extend("enum" = CLASSES)))]
    pub class: &'static str,
    /// The first grid instant inside (not serialised).
    #[serde(skip)]
    pub first_step: usize,
    /// The last grid instant inside (not serialised).
    #[serde(skip)]
    pub last_step: usize,
}

/// A motion analysis as reported (serialisable; see the module doc).
#[derive(Clone, Copy, Debug)]
pub struct MotionReport<'a> {
    name: Option<&'a str>,
    mu: f64,
    model: &'a MotionModel,
    analysis: &'a MotionAnalysis,
    options: &'a AnalysisOptions,
    assessor: AssessorKind,
}

impl<'a> MotionReport<'a> {
    /// The report of `analysis`, run on `model` with `options` by
    /// `assessor`, for the scenario named `name` with common μ `mu`.
    pub fn new(
        name: Option<&'a str>,
        mu: f64,
        model: &'a MotionModel,
        analysis: &'a MotionAnalysis,
        options: &'a AnalysisOptions,
        assessor: AssessorKind,
    ) -> Self {
        Self {
            name,
            mu,
            model,
            analysis,
            options,
            assessor,
        }
    }

    /// The scenario's name.
    pub fn name(&self) -> Option<&'a str> {
        self.name
    }

    /// μ.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The moving joints' names, in the order of θ, for a URDF robot (an
    /// I-Cubes chain numbers its joints θ_2, θ_3, …).
    pub fn joints(&self) -> Option<&'a [String]> {
        match self.model.robot() {
            RobotDynamics::BodySystems(_) => None,
            #[allow(unreachable_patterns)]
            _ => Some(self.model.joint_names()),
        }
    }

    /// The friction model, as written in a scenario.
    pub fn friction(&self) -> String {
        self.model.problem().model().to_string()
    }

    /// The contact points r_i, m.
    pub fn contacts(&self) -> Vec<[f64; 3]> {
        let frames = self.model.problem().contacts().frames();
        frames.iter().map(|f| f.position).collect()
    }

    /// h, s.
    pub fn step(&self) -> f64 {
        self.model.grid().step()
    }

    /// The number of grid instants.
    pub fn instants(&self) -> usize {
        self.model.grid().len()
    }

    /// The bisection tolerance on the class boundaries, s.
    pub fn tolerance(&self) -> f64 {
        self.options.tolerance
    }

    /// Which assessor classed the instants.
    pub fn assessor(&self) -> AssessorKind {
        self.assessor
    }

    /// Instant `k` (of [`MotionReport::instants`]).
    pub fn instant(&self, k: usize) -> Option<InstantReport<'a>> {
        let a = self.analysis;
        let s = a.steps().get(k)?;
        Some(InstantReport {
            t: s.t,
            theta: a.theta(k),
            F_R: s.reaction.force,
            M_O: s.reaction.moment,
            potential: s.assessment.potential.label(),
            percentage: s.assessment.percentage,
            guaranteed: s.assessment.guaranteed,
            class: s.class().label_under(self.assessor),
            unknown: match &s.assessment.potential {
                Verdict::Unknown { reason } => Some(reason),
                _ => s.assessment.unknown.as_ref(),
            },
        })
    }

    /// Every instant, in order.
    pub fn instant_reports(&self) -> impl Iterator<Item = InstantReport<'a>> + 'a {
        let r = *self;
        (0..self.analysis.steps().len()).filter_map(move |k| r.instant(k))
    }

    /// The class intervals, in order.
    pub fn intervals(&self) -> impl Iterator<Item = IntervalReport> + 'a {
        let assessor = self.assessor;
        self.analysis
            .intervals()
            .iter()
            .map(move |i| IntervalReport {
                from: i.from,
                to: i.to,
                class: i.class.label_under(assessor),
                first_step: i.first_step,
                last_step: i.last_step,
            })
    }

    /// Whether the motion is executable: never unstable or unknown, and
    /// no stance contact moved.
    pub fn executable(&self) -> bool {
        self.analysis.executable()
    }

    /// The stance, when the contacts are points of moving links.
    pub fn stance(&self) -> Option<StanceReport<'a>> {
        let s = self.model.stance()?;
        Some(StanceReport {
            tolerance: s.tolerance(),
            relative_tolerance: s.relative_tolerance(),
            links: s.contacts().iter().map(|c| c.link_name.as_str()).collect(),
            largest: self.analysis.stance_largest(),
            slips: self.analysis.stance_slips(),
            clearance_links: s.clearance_links(),
            penetrations: self.analysis.ground_penetrations(),
        })
    }
}

/// The stance as reported: what each contact is and every instant at which
/// one moved.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StanceReport<'a> {
    /// How far a stance contact may move, m.
    pub tolerance: f64,
    /// The same, relative to the stance's size (`stance_tolerance`).
    pub relative_tolerance: f64,
    /// The link of each contact, in the order of `contacts`.
    pub links: Vec<&'a str>,
    /// The largest displacement of a stance contact over the grid, within
    /// the tolerance or not (its first instant).
    pub largest: Option<&'a StanceSlip>,
    /// Every grid instant at which a stance contact moved more than the
    /// tolerance (the worst one), in order; the motion is not executable
    /// while one does.
    pub slips: &'a [StanceSlip],
    /// The other links with collision shapes, checked to stay above the
    /// ground (their boxes' corners, cylinders' rims, spheres).
    pub clearance_links: Vec<&'a str>,
    /// Every grid instant at which one of them went below the ground by
    /// more than the tolerance (the lowest); the motion is not executable
    /// while one does.
    pub penetrations: &'a [GroundPenetration],
}

/// The instants, serialised one at a time.
struct Instants<'a>(MotionReport<'a>);

impl Serialize for Instants<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.instant_reports())
    }
}

#[cfg(feature = "schema")]
impl schemars::JsonSchema for Instants<'_> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Instants".into()
    }
    fn inline_schema() -> bool {
        true
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        Vec::<InstantReport<'static>>::json_schema(g)
    }
}

/// The intervals, serialised one at a time.
struct Intervals<'a>(MotionReport<'a>);

impl Serialize for Intervals<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.intervals())
    }
}

#[cfg(feature = "schema")]
impl schemars::JsonSchema for Intervals<'_> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Intervals".into()
    }
    fn inline_schema() -> bool {
        true
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        Vec::<IntervalReport>::json_schema(g)
    }
}

/// A motion analysed instant by instant (thesis Fig. 6.1): the grid, every
/// instant's load and stability, the class intervals and whether the
/// motion is executable. (Field order is the document's; every shipped
/// scenario's output is pinned by a golden test.)
#[derive(Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct Fields<'a> {
    /// The scenario's `name`, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    scenario: Option<&'a str>,
    /// A URDF robot's moving joints, by name, in the order of each
    /// instant's `theta` (absent for I-Cubes, whose θ are θ_2, θ_3, …).
    #[serde(skip_serializing_if = "Option::is_none")]
    joints: Option<&'a [String]>,
    /// The friction model, as written in a scenario (`pyramid:4`, `cone`, …).
    friction: String,
    /// μ, the common coefficient of static friction.
    mu: f64,
    /// The contact points r_i, m, in the base frame (P1 … Pn).
    contacts: Vec<[f64; 3]>,
    /// The stance, when the contacts are points of moving links (a URDF
    /// robot's `contacts = { links = [...] }`).
    #[serde(skip_serializing_if = "Option::is_none")]
    stance: Option<StanceReport<'a>>,
    /// h, s: the step of the grid of instants (§5.5).
    h: f64,
    /// The number of grid instants (the length of `steps`).
    instants: usize,
    /// The bisection tolerance on each class boundary, s.
    tolerance: f64,
    /// Which assessor classed the instants: complete (potential, percentage
    /// and guaranteed) or potential (--potential-only).
    assessor: AssessorKind,
    /// Every grid instant, in order.
    steps: Instants<'a>,
    /// The intervals of each class, in order, boundaries refined to
    /// `tolerance`.
    intervals: Intervals<'a>,
    /// Whether the motion is executable: never unstable or unknown, and no
    /// stance contact moved.
    executable: bool,
}

impl Serialize for MotionReport<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Fields {
            scenario: self.name,
            joints: self.joints(),
            friction: self.friction(),
            mu: self.mu,
            contacts: self.contacts(),
            stance: self.stance(),
            h: self.step(),
            instants: self.instants(),
            tolerance: self.tolerance(),
            assessor: self.assessor,
            steps: Instants(*self),
            intervals: Intervals(*self),
            executable: self.executable(),
        }
        .serialize(s)
    }
}

/// Its schema: that of the document it serialises as.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for MotionReport<'_> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "MotionReport".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        Fields::json_schema(g)
    }
}

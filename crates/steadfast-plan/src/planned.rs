//! One move of a plan as the planner reports it: the move, its duration and
//! its certificate (the motion analysis of Fig. 6.1), the configuration it
//! leads to, and why a search stopped. Its own file so that the searches,
//! the schedule of simultaneous moves and the off-lattice search build on
//! it without importing each other.

use serde::Serialize;
use steadfast::motion::MotionScenario;

use crate::certify::StabilitySummary;
use crate::lattice::Configuration;
use crate::margins::ComDepth;
use crate::moves::Move;

/// One move of the plan found, with its evidence.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PlannedMove {
    /// The move.
    #[serde(flatten)]
    pub step: Move,
    /// "link N" (1-based, in the start file's order).
    pub module: String,
    /// Signed angle, degrees (0 for attach/detach).
    pub angle: f64,
    /// 90° rotations.
    pub rotations: u32,
    /// Duration, s (0 for attach/detach).
    pub duration: f64,
    /// The motion analysis (rotations only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stability: Option<StabilitySummary>,
    /// How deep the robot's CoM lies in its equilibrium region before and
    /// after the rotation (an executable plan's rotations only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub com_depth: Option<ComDepth>,
    /// The configuration after the move.
    pub after: Configuration,
    /// The motion scenario of a rotation, as `steadfast analyze` reads it.
    #[serde(skip)]
    pub scenario: Option<MotionScenario>,
}

/// Why the search stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// A goal was reached; the plan is optimal for the objective.
    Solved,
    /// Every reachable configuration was expanded: no plan exists in the
    /// model.
    NoPlan,
    /// `limits.max_nodes` was reached.
    NodeLimit,
    /// `limits.max_open` was reached.
    OpenLimit,
    /// `limits.max_seconds` was reached.
    TimeLimit,
    /// A plan was found (by the guided pass of a height goal) but a limit
    /// stopped the proof of its optimality: `lower_bound` is what was
    /// proved, `stopped_by` names the limit.
    Found,
}

impl Outcome {
    /// "solved", "no_plan", "node_limit", "open_limit", "time_limit" or
    /// "found", as in JSON.
    pub fn label(&self) -> &'static str {
        match self {
            Outcome::Solved => "solved",
            Outcome::NoPlan => "no_plan",
            Outcome::NodeLimit => "node_limit",
            Outcome::OpenLimit => "open_limit",
            Outcome::TimeLimit => "time_limit",
            Outcome::Found => "found",
        }
    }
}

//! Reconfiguration planning for I-Cubes with every step certified stable
//! (the thesis' future work, ch. 7: "optimal motion planning of I-Cubes").
//! A lattice model of configurations ([`lattice`], §§3.1–3.4, §5.1), the
//! moves the hardware can make ([`moves`], Figs. 3.2a–c), collision and
//! connectivity ([`constraints`]), each rotation checked as a motion by the
//! analysis of Fig. 6.1 ([`mod@certify`]), a lattice parity invariant that
//! rules goals out before any search ([`parity`]), and the searches:
//! bidirectional A* for one goal configuration ([`bidirectional`]), a guided
//! pass then A* for height goals ([`forward`]), shared parts in
//! [`mod@search`], and the margins of a plan found ([`mod@margins`]). Which
//! search runs is decided here, and whether runs of the plan's rotations
//! are merged into simultaneous moves ([`mod@simultaneous`]) ([`plan`]), above the searches: no search
//! module imports this one or another search. Design notes:
//! docs/planning.md.
//!
//! The planner is its own crate on top of the `steadfast` engine: it uses
//! the engine's I-Cubes catalogue, dynamics and motion analysis, and the
//! engine knows nothing of it.

pub mod bidirectional;
pub mod certify;
pub mod constraints;
pub mod forward;
pub mod lattice;
pub mod margins;
pub mod moves;
pub mod parity;
pub mod planned;
pub mod problem;
pub mod search;
pub mod simultaneous;

pub use certify::{
    certify, configuration_bodies, motion_scenario, scenario_parts, MoveSettings, StabilitySummary,
};
pub use constraints::Joint;
pub use lattice::{Cell, Configuration, Link, Step, Terrain};
pub use margins::{com_depth, margins, ComDepth, Margins};
pub use moves::{apply, successors, Move, Rotation};
pub use problem::{Goal, Limits, Objective, PlanProblem};
pub use search::{Outcome, PlanResult, PlannedMove, SearchStats};
pub use simultaneous::{schedule, Schedule, ScheduledMove, StepScenario};

use steadfast::error::Result;

/// Plans: A* from the start to the goal under the problem's objective
/// (bidirectional, [`mod@bidirectional`], for a target or a
/// translation counted in rotations or moves). Errors only for bad input
/// (the problem is validated first).
pub fn plan(problem: &PlanProblem) -> Result<PlanResult> {
    problem.validate()?;
    let tracked = problem.tracked();
    let problem = &tracked;
    if let Some(why) = parity::unreachable(problem) {
        let mut r = search::result(
            Outcome::NoPlan,
            Vec::new(),
            None,
            None,
            problem.objective,
            SearchStats::default(),
        );
        r.certificate = Some(why);
        return Ok(r);
    }
    let mut r = match bidirectional::goal_configuration(problem) {
        Some(goal) => bidirectional::plan_bidirectional(problem, &goal)?,
        None => forward::plan_forward(problem)?,
    };
    if r.executable {
        for m in r.moves.iter_mut() {
            if let Some(sc) = &m.scenario {
                m.com_depth = Some(margins::com_depth(sc)?);
            }
        }
    }
    if r.executable && problem.margins && problem.objective != Objective::Time {
        let t0 = problem.duration_set()?[0];
        let scenarios: Vec<_> = r.moves.iter().filter_map(|m| m.scenario.clone()).collect();
        r.margins = margins::margins(&scenarios, problem.mu, t0)?;
    }
    if r.executable && problem.simultaneous {
        r.schedule = Some(simultaneous::schedule(problem, &r.moves)?);
    }
    Ok(r)
}

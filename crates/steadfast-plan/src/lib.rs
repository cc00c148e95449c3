//! Reconfiguration planning for I-Cubes with every step certified stable
//! (the thesis' future work, ch. 7: "optimal motion planning of I-Cubes").
//! A lattice model of configurations ([`lattice`], §§3.1–3.4, §5.1), the
//! moves the hardware can make ([`moves`], Figs. 3.2a–c), collision and
//! connectivity ([`constraints`]), each rotation checked as a motion by the
//! analysis of Fig. 6.1 ([`mod@certify`]), a lattice parity invariant that
//! rules goals out before any search ([`parity`]), and the searches:
//! bidirectional A* for one goal configuration ([`bidirectional`]), a guided
//! pass then A* for height goals ([`forward`]), the least-time search
//! over single and simultaneous moves ([`timed`]), shared parts in
//! [`mod@search`], and the margins of a plan found ([`mod@margins`]). Which
//! search runs is decided here ([`plan`]), above the searches, and whether
//! runs of the plan's rotations are merged into simultaneous moves
//! ([`mod@simultaneous`]) or the plan ends with a compensated tilt off the
//! lattice ([`mod@tilt`]), or whether the plan is searched off the lattice
//! altogether ([`poses`], [`pose_moves`], [`pose_search`]: world poses,
//! tilts and swings by multiples of 30°): no search module imports this one
//! or another search. A plan's motions in the order they run ([`mod@motions`]) are what
//! its export, its view and the studio share. Design notes: docs/planning.md.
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
pub mod motions;
pub mod moves;
pub mod parity;
pub mod planned;
pub mod pose_moves;
pub mod pose_search;
pub mod poses;
pub mod problem;
pub mod search;
pub mod simultaneous;
pub mod tilt;
pub mod timed;

pub use certify::{
    certify, configuration_bodies, motion_scenario, scenario_parts, MoveSettings, StabilitySummary,
};
pub use constraints::Joint;
pub use lattice::{Cell, Configuration, Link, Step, Terrain};
pub use margins::{com_depth, margins, ComDepth, Margins};
pub use motions::{motions, PlanMotion};
pub use moves::{apply, successors, Move, Rotation};
pub use problem::{Goal, Limits, Objective, PlanProblem};
pub use search::{Outcome, PlanResult, PlannedMove, SearchStats};
pub use simultaneous::{schedule, Schedule, ScheduledMove, StepScenario};

use steadfast::error::Result;

/// Plans: A* from the start to the goal under the problem's objective
/// (bidirectional, [`mod@bidirectional`], for a target or a
/// translation counted in rotations or moves; over single and
/// simultaneous moves, [`timed`], for the objective `time` with
/// `simultaneous`). Errors only for bad input
/// (the problem is validated first).
pub fn plan(problem: &PlanProblem) -> Result<PlanResult> {
    problem.validate()?;
    solve(&problem.tracked())
}

/// [`plan`] of a problem already validated and tracked
/// ([`PlanProblem::tracked`]): the parity certificate, the search, then
/// what the problem asks of the plan found.
fn solve(problem: &PlanProblem) -> Result<PlanResult> {
    if problem.off_lattice {
        return plan_off_lattice(problem);
    }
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
    let mut r = if problem.simultaneous && problem.objective == Objective::Time {
        plan_together(problem)?
    } else {
        match bidirectional::goal_configuration(problem) {
            Some(goal) => bidirectional::plan_bidirectional(problem, &goal)?,
            None => forward::plan_forward(problem)?,
        }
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
    if r.executable && problem.simultaneous && r.schedule.is_none() {
        r.schedule = Some(simultaneous::schedule(problem, &r.moves)?);
    }
    if r.executable && problem.finish_with_tilt {
        let end = r.moves.last().map_or(&problem.start, |m| &m.after);
        r.tilt = Some(tilt::finish(problem, end)?);
    }
    Ok(r)
}

/// The off-lattice search ([`pose_search`]): the lattice parity
/// certificate does not apply to its moves. The result's `moves` stay
/// empty; `off_lattice` holds the plan, `cost` its motions.
fn plan_off_lattice(problem: &PlanProblem) -> Result<PlanResult> {
    let p = pose_search::plan_poses(problem)?;
    let stats = SearchStats {
        nodes_expanded: p.search.nodes_expanded,
        nodes_generated: p.search.nodes_generated,
        stability_checks: p.search.stability_checks,
        rejected_unstable: p.search.rejected_unstable,
        total_seconds: p.search.total_seconds,
        ..SearchStats::default()
    };
    let cost = p.executable.then_some(p.motions as f64);
    let mut r = search::result(p.outcome, Vec::new(), cost, None, problem.objective, stats);
    r.executable = p.executable;
    r.optimal = false;
    r.total_duration = p.total_duration;
    r.off_lattice = Some(p);
    Ok(r)
}

/// The objective `time` with simultaneous moves: the best sequential plan
/// at the same T and μ first (counted in rotations, T·rotations, by the
/// bidirectional search when the goal is one configuration and T one
/// value; otherwise the sequential time search), merged by [`schedule`]
/// into the plan in hand; then [`timed::plan_timed`], A* over single and
/// simultaneous moves, pruned by that plan's time. The result's
/// `schedule` is the plan to run, its `sequential_time` the sequential
/// plan's time; `moves` lists its joints one at a time, those of a
/// simultaneous move innermost first with the move's analysis (and no
/// scenario of their own); `total_duration` and `cost` are the schedule's
/// time; `search` is the simultaneous search's.
fn plan_together(problem: &PlanProblem) -> Result<PlanResult> {
    let started = web_time::Instant::now();
    let durations = problem.duration_set()?;
    let t = durations[0];
    let settings = problem.settings()?;
    let mut seq_problem = problem.clone();
    seq_problem.simultaneous = false;
    seq_problem.margins = false;
    seq_problem.finish_with_tilt = false;
    let mut counted = seq_problem.clone();
    counted.objective = Objective::Rotations;
    counted.duration = Some(t);
    counted.durations = None;
    if durations.len() == 1 && bidirectional::goal_configuration(&counted).is_some() {
        seq_problem = counted.clone();
    }
    // Already validated and tracked: the sequential search of the same
    // problem, its tops included.
    let seq = solve(&seq_problem)?;
    let sequential_time = if seq.executable {
        seq.total_duration
    } else {
        f64::NAN
    };
    let held = if seq.executable {
        Some(schedule(problem, &seq.moves)?)
    } else {
        None
    };
    let upper = held.as_ref().map(|s| s.total_time);
    // One time limit for both searches.
    let mut limited = problem.clone();
    limited.limits.max_seconds =
        (problem.limits.max_seconds - started.elapsed().as_secs_f64()).max(1e-3);
    let found = match bidirectional::goal_configuration(&counted) {
        Some(goal) if durations.len() == 1 => {
            timed::plan_timed_bidirectional(&limited, &goal, upper)?
        }
        _ => timed::plan_timed(&limited, upper)?,
    };
    let (outcome, bound, stopped_by) = match (&found.plan, &held) {
        (Some((_, c)), _) => (Outcome::Solved, Some(*c), None),
        (None, Some(h)) if found.outcome == Outcome::NoPlan => {
            (Outcome::Solved, Some(h.total_time), None)
        }
        (None, Some(h)) => (
            Outcome::Found,
            Some(found.last_f.min(h.total_time)),
            Some(found.outcome),
        ),
        (None, None) if found.outcome == Outcome::NoPlan => (Outcome::NoPlan, None, None),
        (None, None) => (found.outcome, Some(found.last_f), None),
    };
    let (moves, sched) = match (found.plan, held) {
        (Some((edges, _)), _) => {
            let mut steps = Vec::new();
            let mut flat = Vec::new();
            for e in edges {
                let step = simultaneous::certified_step(
                    &e.from,
                    &problem.terrain,
                    &e.moves,
                    e.duration,
                    &settings,
                )?
                .ok_or_else(|| {
                    steadfast::error::Error::invalid(
                        "plan",
                        "a move of the plan found is not admissible",
                    )
                })?;
                // Innermost first, as `combine` applies them.
                let mut order: Vec<(usize, Move)> = e
                    .moves
                    .iter()
                    .map(|m| {
                        let size = moves::rotation(&e.from, m)
                            .map_or(0, |r| r.moving.iter().filter(|&&b| b).count());
                        (size, *m)
                    })
                    .collect();
                order.sort_by_key(|&(size, _)| size);
                let merged = e.moves.len() > 1;
                let mut c = e.from.clone();
                for (_, m) in order {
                    let after = apply(&c, &m).expect("a move of the plan found");
                    let t = if m.rotations() > 0 { e.duration } else { 0.0 };
                    let mut pm = search::planned_move(
                        &c,
                        m,
                        t,
                        step.stability.clone(),
                        after.clone(),
                        &problem.terrain,
                        &settings,
                    );
                    if merged {
                        pm.scenario = None;
                    }
                    flat.push(pm);
                    c = after;
                }
                steps.push(step);
            }
            (
                flat,
                Some(simultaneous::schedule_of(steps, sequential_time)),
            )
        }
        (None, Some(h)) if matches!(outcome, Outcome::Solved | Outcome::Found) => {
            (seq.moves, Some(h))
        }
        _ => (Vec::new(), None),
    };
    let mut r = search::result(
        outcome,
        moves,
        bound.filter(|_| sched.is_some()),
        bound,
        problem.objective,
        found.stats,
    );
    r.stopped_by = stopped_by;
    if let Some(s) = &sched {
        r.total_duration = s.total_time;
        r.cost = Some(s.total_time);
        r.executable = r.executable && s.executable;
    }
    r.schedule = sched;
    Ok(r)
}

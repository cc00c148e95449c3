//! Forward search from the start, for goals that are not one configuration
//! ("reach height h") and for the objective `time`: A* with lazily
//! certified edges, preceded for a height goal by a guided pass that finds
//! *a* plan fast (anytime search in the manner of ARA*, Likhachev et al.,
//! NIPS 2003, in two rounds).
//!
//! 1. **Guided pass** (height goals): best-first by g + w·G, G an
//!    inadmissible guide in cells ([`guide`]: the cubes' summed distance to
//!    the step top, where the last rotation's passive side has to stand).
//!    Its first goal is a plan, not
//!    an optimum. Given at most half of `limits.max_seconds`; if it empties
//!    its list, every reachable configuration was closed and no plan
//!    exists.
//! 2. **A\*** with the admissible, consistent heuristic of the search
//!    module (the larger of the one-cube displacement bound and the
//!    support bound, [`height_heuristic`], docs/planning.md) for the rest of the limits,
//!    sharing the guided pass's stability cache, pruning every entry whose
//!    f cannot beat the plan in hand. A goal it takes is optimal; an empty
//!    list proves the plan in hand optimal; when a limit stops it the
//!    smallest f left (the f of the last configuration expanded) is the
//!    proved lower bound.

use std::collections::{BinaryHeap, HashSet};
use web_time::Instant;

use steadfast::error::Result;

use crate::certify::{MoveSettings, StabilitySummary};
use crate::lattice::{CanonicalKey, Cell, Configuration, Terrain, UP};
use crate::moves::{apply, rotation, successors, Move};
use crate::problem::{Goal, Objective, PlanProblem};
use crate::search::{
    deficit, goal_cubes, height_heuristic, is_goal, planned_move, reach_per_turn, result,
    turns_bound, Checker, Entry, Outcome, PlanResult, PlannedMove, SearchStats,
};

/// The weight w of the guided pass's g + w·G (G in cells, g in the
/// objective's units): a 90° turn moves the cubes it carries a few cells,
/// so w = 1 already leans hard on G; larger w only makes plans longer.
pub const GUIDE_WEIGHT: f64 = 1.0;

/// The share of `limits.max_seconds` the guided pass may use; the rest is
/// the A* proof's.
pub const GUIDE_SHARE: f64 = 0.5;

/// How a configuration was reached: parent, move, T, the move's analysis.
type Arrival = (usize, Move, f64, Option<StabilitySummary>);

struct Closed {
    config: Configuration,
    parent: Option<Arrival>,
}

/// How a pass orders its open list.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Order {
    /// f = g + h, h admissible and consistent.
    Admissible,
    /// f = g + w·G, G the guide ([`guide`]).
    Guided(f64),
}

/// What a pass ended with.
struct Pass {
    outcome: Outcome,
    /// The plan and its cost, when a goal was taken.
    plan: Option<(Vec<PlannedMove>, f64)>,
    /// The f (g + h) of the last configuration expanded (admissible order).
    last_f: f64,
}

/// The guide of a height goal, in cells: Σ over cubes of the L1 distance
/// to a resting cell of the step top (x ≥ X, z = H), counting the way up
/// and over the edge for a cube below the top beside the step (it must rise
/// to z = H + 1 first: a cube swung at the step face would hit it). Every
/// cube of a goal is at z ≥ h, and for h ≥ 1 the passive side of the last
/// rotation stands on the step top (§5.6), so a plan ends near 0. Without
/// a step: Σ max(0, h − z). Not admissible (one turn moves several cubes
/// by several cells): it orders the guided pass only, never a bound.
pub fn guide(c: &Configuration, terrain: &Terrain, height: i32) -> i32 {
    // A cube whose tracked face is not up needs at least one more turn.
    let faces = c.tops.iter().filter(|&&t| t != UP).count() as i32;
    let Some(s) = terrain.step else {
        return faces + c.cubes.iter().map(|q| (height - q[2]).max(0)).sum::<i32>();
    };
    faces
        + c.cubes
            .iter()
            .map(|q| {
                if q[0] >= s.x {
                    (q[2] - s.height).abs()
                } else if q[2] > s.height {
                    (s.x - q[0]) + (q[2] - s.height)
                } else {
                    (s.x - q[0]) + (s.height + 1 - q[2]) + 1
                }
            })
            .sum::<i32>()
}

/// Forward search: the guided pass (height goals), then A*; see the module
/// documentation.
pub(crate) fn plan_forward(problem: &PlanProblem) -> Result<PlanResult> {
    let settings = problem.settings()?;
    let started = Instant::now();
    let mut stats = SearchStats::default();
    let mut checker = Checker::new(problem.terrain, settings);
    let limit = problem.limits.max_seconds;
    let mut held: Option<(Vec<PlannedMove>, f64)> = None;
    if let Goal::Height { .. } = problem.goal {
        let p = pass(
            problem,
            &settings,
            &mut checker,
            &mut stats,
            Order::Guided(GUIDE_WEIGHT),
            None,
            started,
            GUIDE_SHARE * limit,
        )?;
        stats.guided_nodes = stats.nodes_expanded;
        match p.outcome {
            Outcome::NoPlan => {
                stats.total_seconds = started.elapsed().as_secs_f64();
                return Ok(result(
                    Outcome::NoPlan,
                    Vec::new(),
                    None,
                    None,
                    problem.objective,
                    stats,
                ));
            }
            Outcome::Solved => {
                stats.first_plan_seconds = Some(started.elapsed().as_secs_f64());
                held = p.plan;
            }
            _ => {}
        }
    }
    let upper = held.as_ref().map(|(_, c)| *c);
    let p = pass(
        problem,
        &settings,
        &mut checker,
        &mut stats,
        Order::Admissible,
        upper,
        started,
        limit,
    )?;
    stats.total_seconds = started.elapsed().as_secs_f64();
    let (outcome, plan, bound, stopped_by) = match (p.outcome, held) {
        // A* took a goal: optimal (cheaper than the plan held, if any).
        (Outcome::Solved, _) => {
            let plan = p.plan.expect("a solved pass has a plan");
            let c = plan.1;
            (Outcome::Solved, Some(plan), Some(c), None)
        }
        // Every configuration that could still beat the plan held was
        // expanded without a goal: the plan held is optimal.
        (Outcome::NoPlan, Some((moves, c))) => (Outcome::Solved, Some((moves, c)), Some(c), None),
        (Outcome::NoPlan, None) => (Outcome::NoPlan, None, None, None),
        // A limit: the last f expanded bounds every plan (consistent h).
        (limit, Some((moves, c))) => (
            Outcome::Found,
            Some((moves, c)),
            Some(p.last_f.min(c)),
            Some(limit),
        ),
        (limit, None) => (limit, None, Some(p.last_f), None),
    };
    let (moves, cost) = match plan {
        Some((m, c)) => (m, Some(c)),
        None => (Vec::new(), None),
    };
    let mut r = result(outcome, moves, cost, bound, problem.objective, stats);
    r.stopped_by = stopped_by;
    Ok(r)
}

/// One best-first pass from the start. `upper`: entries with f ≥ upper are
/// not pushed (admissible order; they cannot beat a plan of that cost).
/// The pass stops at `seconds` after `started`, or when the problem's node
/// or open-list limits are reached (expansions counted over all passes).
#[allow(clippy::too_many_arguments)]
fn pass(
    problem: &PlanProblem,
    settings: &MoveSettings,
    checker: &mut Checker,
    stats: &mut SearchStats,
    order: Order,
    upper: Option<f64>,
    started: Instant,
    seconds: f64,
) -> Result<Pass> {
    let durations = problem.duration_set()?;
    let t_min = durations[0];
    let terrain = problem.terrain;
    let target: Option<CanonicalKey> = match &problem.goal {
        Goal::Translate { cells, rise } => {
            Some(problem.start.translated(*cells, *rise).canonical())
        }
        Goal::Target { configuration } => Some(configuration.canonical()),
        Goal::Height { .. } => None,
    };
    let goal_cells: Option<Vec<Cell>> = goal_cubes(problem);
    let per_turn = reach_per_turn(&problem.start);
    // Consistent: a move of cost c moves any cube by at most per_turn · (the
    // 90° turns it makes), which the objective charges at least c for; a
    // height goal adds the support bound of [`height_heuristic`].
    let h = |c: &Configuration| -> f64 {
        match problem.goal {
            Goal::Height { .. } => height_heuristic(c, problem, t_min),
            _ => turns_bound(problem, deficit(c, problem, &goal_cells), per_turn, t_min),
        }
    };
    let prio = |g: f64, c: &Configuration| -> f64 {
        match (order, &problem.goal) {
            (Order::Guided(w), Goal::Height { height, .. }) => {
                g + w * guide(c, &terrain, *height) as f64
            }
            _ => g + h(c),
        }
    };
    let cost = |m: &Move, t: f64| -> f64 {
        match problem.objective {
            Objective::Rotations => m.rotations() as f64,
            Objective::Moves => 1.0,
            Objective::Time => m.rotations() as f64 * t,
        }
    };
    // Integer costs: f ≥ upper cannot beat it; real (time) costs: a margin
    // against rounding.
    let beats = |f: f64| upper.is_none_or(|u| f < u - 1e-9);

    let mut closed: Vec<Closed> = Vec::new();
    let mut closed_keys: HashSet<CanonicalKey> = HashSet::new();
    let mut open: BinaryHeap<Entry> = BinaryHeap::new();
    let mut seq = 0usize;
    // The start enters expanded by a sentinel.
    let mut pending: Option<(Configuration, Option<Arrival>, f64)> =
        Some((problem.start.clone(), None, 0.0));
    let mut outcome = Outcome::NoPlan;
    let mut goal_node: Option<(usize, f64)> = None;
    let mut last_f = h(&problem.start);
    loop {
        let (config, parent, g) = match pending.take() {
            Some(p) => p,
            None => {
                let Some(e) = open.pop() else { break };
                let from = &closed[e.parent].config;
                let Some(next) = apply(from, &e.step) else {
                    continue;
                };
                let key = next.canonical();
                if closed_keys.contains(&key) {
                    continue;
                }
                let mut summary = None;
                if let Some(r) = rotation(from, &e.step) {
                    let s = checker.check(from, &r, e.duration, stats)?;
                    if !s.executable {
                        stats.rejected_unstable += 1;
                        continue;
                    }
                    summary = Some(s);
                }
                (next, Some((e.parent, e.step, e.duration, summary)), e.g)
            }
        };
        let key = config.canonical();
        if closed_keys.contains(&key) {
            continue;
        }
        let idx = closed.len();
        if order == Order::Admissible {
            last_f = g + h(&config);
        }
        let goal = is_goal(&config, problem, &key, &target);
        closed_keys.insert(key);
        closed.push(Closed { config, parent });
        stats.nodes_expanded += 1;
        if goal && beats(g) {
            goal_node = Some((idx, g));
            outcome = Outcome::Solved;
            break;
        }
        if stats.nodes_expanded >= problem.limits.max_nodes {
            outcome = Outcome::NodeLimit;
            break;
        }
        if started.elapsed().as_secs_f64() >= seconds {
            outcome = Outcome::TimeLimit;
            break;
        }
        let here = &closed[idx].config;
        let mut full = false;
        for (m, next, _) in successors(here, &terrain, problem.max_turns) {
            if closed_keys.contains(&next.canonical()) {
                continue;
            }
            let hn = h(&next);
            let ds: &[f64] = if m.rotations() > 0 {
                &durations
            } else {
                &[0.0]
            };
            for &t in ds {
                let gn = g + cost(&m, t);
                if !beats(gn + hn) {
                    continue;
                }
                if open.len() >= problem.limits.max_open {
                    full = true;
                    break;
                }
                seq += 1;
                open.push(Entry {
                    f: prio(gn, &next),
                    g: gn,
                    seq,
                    parent: idx,
                    step: m,
                    duration: t,
                });
                stats.nodes_generated += 1;
            }
            if full {
                break;
            }
        }
        if full {
            outcome = Outcome::OpenLimit;
            break;
        }
    }
    let mut plan = None;
    if let Some((mut idx, g)) = goal_node {
        let mut moves = Vec::new();
        while let Some((p, m, t, s)) = closed[idx].parent.clone() {
            let from = &closed[p].config;
            let after = closed[idx].config.clone();
            moves.push(planned_move(from, m, t, s, after, &terrain, settings));
            idx = p;
        }
        moves.reverse();
        plan = Some((moves, g));
    }
    Ok(Pass {
        outcome,
        plan,
        last_f,
    })
}

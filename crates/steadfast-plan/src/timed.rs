//! A* under the objective `time` with simultaneous moves
//! (`simultaneous = true`): bidirectional (the MM rule, as in
//! [`crate::bidirectional`]) for a goal that is one configuration and one
//! T per 90°, forward otherwise. From each configuration the search
//! expands the single rotations, attaches and detaches of [`successors`]
//! and every pair of rotations that [`combine`] accepts
//! ([`together_successors`]), a pair costing its slowest joint's time,
//! T·max |turns|. Edges are certified lazily, when their entry leaves the
//! open list: a single rotation by the chain analysis of [`mod@crate::certify`]
//! (the search's stability cache), a pair by the analysis of its URDF
//! tree ([`crate::simultaneous::robot`]), cached under the pair's local
//! geometry; unknown counts as not executable.
//!
//! Heuristic: a move of k joints, each of at most |turns| quarter turns,
//! moves a cube at most k·M·max |turns| cells (L1), M the single-turn reach
//! of [`reach_per_turn`] (nested turns compose: each turn of the
//! composition moves a point at most M per quarter turn), so
//! h = ⌈D/(K·M)⌉·T_min (K = [`TOGETHER`], the most joints of a move) is
//! admissible and consistent: a move of cost T·max |turns| lowers D by at
//! most K·M·max |turns|, hence h by at most T_min·max |turns|.
//!
//! The caller may give an upper bound (the time of a plan in hand, the
//! merged sequential plan): entries whose f cannot beat it are not pushed,
//! so an empty list proves the plan in hand optimal over this move set.

use std::collections::{BinaryHeap, HashMap, HashSet};
use web_time::Instant;

use steadfast::error::Result;

use crate::bidirectional::{backward_hops, forward_half, meet, Edges, Meeting};
use crate::certify::{certify_model, MoveSettings, StabilitySummary};
use crate::constraints::{has_cube, has_section};
use crate::lattice::{CanonicalKey, Cell, Configuration, Terrain};
use crate::moves::{apply, rotation, successors, Move};
use crate::problem::{Goal, PlanProblem};
use crate::search::{
    cell_deficit, deficit, goal_cubes, is_goal, local_parts, reach_per_turn, turns_bound, Checker,
    Entry, Outcome, SearchStats,
};
use crate::simultaneous::{combine, robot, scenario, together_successors, Together};

/// The most joints one move of the search turns: pairs. Larger sets
/// ([`crate::simultaneous::MAX_TOGETHER`]) multiply the branching and
/// weaken the heuristic (it divides by K).
pub const TOGETHER: usize = 2;

/// The heuristic of this search, s, for a cube deficit of `deficit` cells
/// (the L1 distance the farthest cube still has to travel to the other
/// end's cubes, or its height deficit): ⌈D/(K·M)⌉·T_min, K = [`TOGETHER`],
/// M = [`reach_per_turn`] of the start, T_min the least T per 90° (module
/// docs: admissible and consistent over single and simultaneous moves).
pub fn timed_heuristic(problem: &PlanProblem, deficit: i32) -> Result<f64> {
    let t_min = problem.duration_set()?[0];
    let reach = TOGETHER as i32 * reach_per_turn(&problem.start);
    Ok(turns_bound(problem, deficit, reach, t_min))
}

/// The cache key of a simultaneous move: every part with the set of
/// rotations that turn it (bits, the rotations sorted), relative to the
/// first axis along x and y, the rotations (axis point, direction, turns),
/// the step and T. The physics does not change under a shift along the
/// ground.
type TogetherKey = (
    Vec<(u8, Cell)>,
    Vec<(u8, Cell, Cell, Cell)>,
    Vec<(Cell, Cell, i32)>,
    Option<[i32; 2]>,
    u64,
);

fn together_key(c: &Configuration, terrain: &Terrain, t: &Together, duration: f64) -> TogetherKey {
    let mut order: Vec<usize> = (0..t.rotations.len()).collect();
    order.sort_by_key(|&i| {
        let r = &t.rotations[i];
        (r.centre, r.axis, r.turns)
    });
    let [dx, dy, _] = t.rotations[order[0]].centre;
    let sh = |p: Cell| [p[0] - dx, p[1] - dy, p[2]];
    let mask = |f: &dyn Fn(&[bool]) -> bool| {
        order.iter().enumerate().fold(0u8, |m, (b, &i)| {
            m | (u8::from(f(&t.rotations[i].moving)) << b)
        })
    };
    let (cubes, secs) = local_parts(
        c,
        t.rotations[order[0]].centre,
        |i| mask(&|s| has_cube(s, i)),
        |l, s| mask(&|side| has_section(c, side, l, s)),
    );
    let rots = order
        .iter()
        .map(|&i| {
            let r = &t.rotations[i];
            (sh(r.centre), r.axis, r.turns)
        })
        .collect();
    (
        cubes,
        secs,
        rots,
        terrain.step.map(|s| [s.x - dx, s.height]),
        duration.to_bits(),
    )
}

/// The motion analyses of both kinds of edge, cached: a single rotation
/// under the search's key ([`Checker`]), a simultaneous move under
/// [`together_key`].
struct Certifier {
    terrain: Terrain,
    settings: MoveSettings,
    checker: Checker,
    pairs: HashMap<TogetherKey, StabilitySummary>,
}

impl Certifier {
    fn new(terrain: Terrain, settings: MoveSettings) -> Self {
        Self {
            terrain,
            settings,
            checker: Checker::new(terrain, settings),
            pairs: HashMap::new(),
        }
    }

    /// The configuration `moves` reach from `from` with T = `t` per 90°,
    /// when they are admissible and every motion is executable.
    fn reach(
        &mut self,
        from: &Configuration,
        moves: &[Move],
        t: f64,
        stats: &mut SearchStats,
    ) -> Result<Option<Configuration>> {
        let ok = |s: &StabilitySummary, stats: &mut SearchStats| {
            if !s.executable {
                stats.rejected_unstable += 1;
            }
            s.executable
        };
        if let [m] = moves {
            let Some(next) = apply(from, m) else {
                return Ok(None);
            };
            if let Some(r) = rotation(from, m) {
                let s = self.checker.check(from, &r, t, stats)?;
                if !ok(&s, stats) {
                    return Ok(None);
                }
            }
            return Ok(Some(next));
        }
        let Some(together) = combine(from, &self.terrain, moves) else {
            return Ok(None);
        };
        let k = together_key(from, &self.terrain, &together, t);
        let s = match self.pairs.get(&k) {
            Some(s) => {
                stats.cache_hits += 1;
                s.clone()
            }
            None => {
                let t0 = Instant::now();
                let sc = scenario(from, &self.terrain, &together, t, &self.settings, "");
                let s = certify_model(&sc.build_robot(robot(from, &together)?)?)?;
                stats.check_seconds += t0.elapsed().as_secs_f64();
                stats.stability_checks += 1;
                self.pairs.insert(k, s.clone());
                s
            }
        };
        Ok(ok(&s, stats).then_some(together.after))
    }
}

/// The edges the search expands from `c`: every move of [`successors`]
/// and every pair of rotations turning the same |turns| that [`combine`]
/// accepts, each with its quarter turns (the slowest joint's) and the
/// configuration it reaches.
pub fn timed_successors(
    c: &Configuration,
    terrain: &Terrain,
    max_turns: i32,
) -> Vec<(Vec<Move>, u32, Configuration)> {
    let singles = successors(c, terrain, max_turns)
        .into_iter()
        .map(|(m, next, _)| (vec![m], m.rotations(), next));
    let pairs = together_successors(c, terrain, max_turns, TOGETHER)
        .into_iter()
        .filter(|t| {
            t.moves
                .iter()
                .all(|m| m.rotations() == t.moves[0].rotations())
        })
        .map(|t| (t.moves.clone(), t.moves[0].rotations(), t.after));
    singles.chain(pairs).collect()
}

/// One edge of the plan found: the configuration it starts from, its
/// moves (one, or the rotations of a simultaneous move), T per 90°.
pub(crate) struct Edge {
    pub(crate) from: Configuration,
    pub(crate) moves: Vec<Move>,
    pub(crate) duration: f64,
}

/// What the search ended with.
pub(crate) struct Found {
    pub(crate) outcome: Outcome,
    /// The edges of the plan and its time, when a goal was taken.
    pub(crate) plan: Option<(Vec<Edge>, f64)>,
    /// The f of the last configuration expanded (a proved lower bound when
    /// a limit stops the search, h being consistent).
    pub(crate) last_f: f64,
    pub(crate) stats: SearchStats,
}

/// How a configuration was reached: the parent, the edge's moves, T.
type Arrival = (usize, Vec<Move>, f64);

/// A* from the start with single and simultaneous moves (module docs);
/// `upper`: the time of a plan in hand, which an entry must beat to be
/// pushed.
pub(crate) fn plan_timed(problem: &PlanProblem, upper: Option<f64>) -> Result<Found> {
    let settings: MoveSettings = problem.settings()?;
    let durations = problem.duration_set()?;
    let t_min = durations[0];
    let terrain = problem.terrain;
    let started = Instant::now();
    let mut stats = SearchStats::default();
    let mut cert = Certifier::new(terrain, settings);
    let target: Option<CanonicalKey> = match &problem.goal {
        Goal::Translate { cells, rise } => {
            Some(problem.start.translated(*cells, *rise).canonical())
        }
        Goal::Target { configuration } => Some(configuration.canonical()),
        Goal::Height { .. } => None,
    };
    let goal_cells = goal_cubes(problem);
    let reach = TOGETHER as i32 * reach_per_turn(&problem.start);
    let h =
        |c: &Configuration| turns_bound(problem, deficit(c, problem, &goal_cells), reach, t_min);
    let beats = |f: f64| upper.is_none_or(|u| f < u - 1e-9);

    let mut closed: Vec<(Configuration, Option<Arrival>)> = Vec::new();
    let mut closed_keys: HashSet<CanonicalKey> = HashSet::new();
    let mut open: BinaryHeap<Entry<Vec<Move>>> = BinaryHeap::new();
    let mut seq = 0usize;
    let mut pending = Some((problem.start.clone(), None, 0.0));
    let mut outcome = Outcome::NoPlan;
    let mut goal_node = None;
    let mut last_f = h(&problem.start);
    loop {
        let (config, parent, g) = match pending.take() {
            Some(p) => p,
            None => {
                let Some(e) = open.pop() else { break };
                let from = &closed[e.parent].0;
                let Some(next) = cert.reach(from, &e.step, e.duration, &mut stats)? else {
                    continue;
                };
                (next, Some((e.parent, e.step, e.duration)), e.g)
            }
        };
        let key = config.canonical();
        if closed_keys.contains(&key) {
            continue;
        }
        let idx = closed.len();
        last_f = g + h(&config);
        let goal = is_goal(&config, problem, &key, &target);
        closed_keys.insert(key);
        closed.push((config, parent));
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
        if started.elapsed().as_secs_f64() >= problem.limits.max_seconds {
            outcome = Outcome::TimeLimit;
            break;
        }
        let here = &closed[idx].0;
        let mut full = false;
        for (moves, turns, next) in timed_successors(here, &terrain, problem.max_turns) {
            if closed_keys.contains(&next.canonical()) {
                continue;
            }
            let hn = h(&next);
            let ds: &[f64] = if turns > 0 { &durations } else { &[0.0] };
            for &t in ds {
                let gn = g + turns as f64 * t;
                if !beats(gn + hn) {
                    continue;
                }
                if open.len() >= problem.limits.max_open {
                    full = true;
                    break;
                }
                seq += 1;
                open.push(Entry {
                    f: gn + hn,
                    g: gn,
                    seq,
                    parent: idx,
                    step: moves.clone(),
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
    let plan = goal_node.map(|(mut idx, g)| {
        let mut edges = Vec::new();
        while let Some((p, moves, duration)) = closed[idx].1.clone() {
            edges.push(Edge {
                from: closed[p].0.clone(),
                moves,
                duration,
            });
            idx = p;
        }
        edges.reverse();
        (edges, g)
    });
    stats.total_seconds = started.elapsed().as_secs_f64();
    Ok(Found {
        outcome,
        plan,
        last_f,
        stats,
    })
}

/// Bidirectional A* with the MM rule (as [`crate::bidirectional`]) over
/// the edges of [`timed_successors`], for a goal that is one configuration
/// and one T per 90°. Backward search is sound: a simultaneous move whose
/// joints all turn the same |turns| has an inverse from its end (every
/// joint turned back, the same sides), which [`combine`] accepts from
/// there (the same passive set, the same swept path backwards, a valid
/// start), and which is executable exactly when the move is: the tree's
/// ground load depends on q, q̈ and on q̇ only through products q̇_i q̇_j,
/// and every joint's quintic run backwards over the same T has the same q
/// and q̈ and −q̇ at the mirrored grid instant (eq. 5.32 is symmetric about
/// T/2). The plan is rebuilt from the start, each backward edge found again
/// as a forward edge of the same cost; the caller re-certifies every edge.
pub(crate) fn plan_timed_bidirectional(
    problem: &PlanProblem,
    goal: &Configuration,
    upper: Option<f64>,
) -> Result<Found> {
    let settings = problem.settings()?;
    let t = problem.duration_set()?[0];
    let terrain = problem.terrain;
    let started = Instant::now();
    let mut stats = SearchStats::default();
    let mut cert = Certifier::new(terrain, settings);
    let reach = TOGETHER as i32 * reach_per_turn(&problem.start);
    // As [`timed_heuristic`].
    let h = |c: &Configuration, toward: &[Cell]| {
        turns_bound(problem, cell_deficit(c, toward), reach, t)
    };
    let cap = upper.map_or(f64::INFINITY, |u| u - 1e-9);
    let mut edges = Edges {
        from: |c: &Configuration| {
            timed_successors(c, &terrain, problem.max_turns)
                .into_iter()
                .map(|(moves, turns, next)| (moves, turns as f64 * t, next))
                .collect()
        },
        reach: |c: &Configuration, moves: &Vec<Move>| match moves.as_slice() {
            [m] => apply(c, m),
            _ => combine(c, &terrain, moves).map(|t| t.after),
        },
        certified: |c: &Configuration, moves: &Vec<Move>, stats: &mut SearchStats| {
            Ok(cert.reach(c, moves, t, stats)?.is_some())
        },
    };
    let Meeting {
        outcome,
        best,
        bound,
        nodes: sides,
    } = meet(
        [&problem.start, goal],
        &problem.limits,
        cap,
        started,
        &mut stats,
        &mut edges,
        h,
    )?;
    let last_f = best.as_ref().map_or(bound, |b| bound.min(b.0));
    let Some((total, f, b, bridge)) = best.filter(|_| outcome == Outcome::Solved) else {
        stats.total_seconds = started.elapsed().as_secs_f64();
        return Ok(Found {
            outcome,
            plan: None,
            last_f,
            stats,
        });
    };
    // The forward half, parents back to the start; then the meeting edge
    // and the backward half, each found again as a forward edge of the
    // same cost from the configuration reached.
    let mut hops: Vec<(CanonicalKey, f64)> = forward_half(&sides[0], f)
        .into_iter()
        .map(|(_, _, i)| {
            let n = &sides[0][i];
            (n.config.canonical(), n.parent.as_ref().expect("a child").2)
        })
        .collect();
    hops.extend(backward_hops(&sides[1], b, bridge));
    let mut edges = Vec::new();
    let mut here = problem.start.clone();
    for (want, c) in hops {
        let mut found = None;
        for (moves, turns, next) in timed_successors(&here, &terrain, problem.max_turns) {
            if (turns as f64 * t - c).abs() < 1e-9
                && next.canonical() == want
                && cert.reach(&here, &moves, t, &mut stats)?.is_some()
            {
                found = Some((moves, next));
                break;
            }
        }
        let Some((moves, next)) = found else {
            // The symmetry of moves finds it; anything else is an error,
            // never a plan.
            return Err(steadfast::error::Error::invalid(
                "plan",
                "an edge of the bidirectional search has no executable forward move",
            ));
        };
        edges.push(Edge {
            from: here.clone(),
            moves,
            duration: t,
        });
        here = next;
    }
    stats.total_seconds = started.elapsed().as_secs_f64();
    Ok(Found {
        outcome,
        plan: Some((edges, total)),
        last_f: total,
        stats,
    })
}

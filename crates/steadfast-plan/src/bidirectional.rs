//! Bidirectional heuristic search for a goal that is one configuration (a
//! target, or the start translated by k·d): A* from the start and from the
//! goal at once, meeting in the middle (the MM rule of Holte et al., 2016:
//! each side expands by priority max(g + h, 2g), h the admissible
//! front-to-end bound of [`crate::search`]).
//!
//! Why backward search is sound here: every move has an inverse (the same
//! joint turned back, attach ↔ detach) that the move generator produces
//! from the result under the same geometric checks, and the inverse of a
//! rotation is executable exactly when the rotation is: with one joint
//! moving (§5.1) the ground loads depend on θ, θ̇² and θ̈ only, and the
//! quintic run backwards, θ(T − t), has the same θ, θ̇² and θ̈ at mirrored
//! instants (eq. 5.32 is symmetric), so the §5.5 grid sees the same loads.
//! The plan is still re-analyzed move by move from the start side.
//!
//! Optimality: with μ the cheapest meeting found, the search stops when
//! μ ≤ max(C, fmin_F, fmin_B, gmin_F + gmin_B), C the smaller top
//! priority; the same maximum is the proved lower bound when a limit stops
//! it (attach and detach cost 0, so ε = 0).
//!
//! The search itself (`meet`) is generic over its edges: single moves here,
//! single and simultaneous moves under the objective `time`
//! ([`crate::timed`]), each with its own costs and certification.

use std::collections::{BinaryHeap, HashMap};
use web_time::Instant;

use steadfast::error::Result;

use crate::lattice::{CanonicalKey, Cell, Configuration};
use crate::moves::{apply, rotation, successors, Move};
use crate::problem::{Goal, Limits, Objective, PlanProblem};
use crate::search::{
    cell_deficit, planned_move, reach_per_turn, result, turns_bound, Checker, Entry, Multiset,
    Outcome, PlanResult, SearchStats,
};

/// The single goal configuration, when the bidirectional search applies:
/// a target or a translation, counted in rotations or moves.
pub fn goal_configuration(p: &PlanProblem) -> Option<Configuration> {
    if p.objective == Objective::Time {
        return None;
    }
    match &p.goal {
        Goal::Translate { cells, rise } => Some(p.start.translated(*cells, *rise)),
        Goal::Target { configuration } => Some(configuration.clone()),
        Goal::Height { .. } => None,
    }
}

/// One closed configuration of a side, with the edge that reached it.
pub(crate) struct Node<E> {
    pub(crate) config: Configuration,
    pub(crate) g: f64,
    /// (parent node, the edge from the parent, its cost)
    pub(crate) parent: Option<(usize, E, f64)>,
}

/// One direction: its closed nodes and open entries (priority in `f`,
/// g + h in `duration`), the multisets of open g and g + h, and the cells
/// the other end has its cubes in (the heuristic's goal).
struct Side<E> {
    nodes: Vec<Node<E>>,
    index: HashMap<CanonicalKey, usize>,
    open: BinaryHeap<Entry<E>>,
    gs: Multiset,
    fs: Multiset,
    toward: Vec<Cell>,
}

/// What the search from both ends ended with.
pub(crate) struct Meeting<E> {
    pub(crate) outcome: Outcome,
    /// The cheapest meeting: (cost, forward node, backward node, the cost
    /// of the edge between them, `None` when they are one configuration).
    pub(crate) best: Option<(f64, usize, usize, Option<f64>)>,
    /// max(C, fmin_F, fmin_B, gmin_F + gmin_B) when it stopped (module docs).
    pub(crate) bound: f64,
    /// The closed nodes of the forward side, then the backward side's.
    pub(crate) nodes: [Vec<Node<E>>; 2],
}

/// The forward half of a meeting at forward node `f`, from the start: per
/// edge, (parent node, edge, node).
pub(crate) fn forward_half<E: Clone>(nodes: &[Node<E>], f: usize) -> Vec<(usize, E, usize)> {
    let mut chain = Vec::new();
    let mut i = f;
    while let Some((p, e, _)) = &nodes[i].parent {
        chain.push((*p, e.clone(), i));
        i = *p;
    }
    chain.reverse();
    chain
}

/// The way on from a meeting at backward node `b`: the meeting edge (of
/// cost `bridge`, when the two nodes differ), then the backward half to
/// the goal, each as the configuration it reaches and its cost (to be
/// found again as forward edges: the backward ones are their inverses).
pub(crate) fn backward_hops<E>(
    nodes: &[Node<E>],
    b: usize,
    bridge: Option<f64>,
) -> Vec<(CanonicalKey, f64)> {
    let mut hops = Vec::new();
    if let Some(c) = bridge {
        hops.push((nodes[b].config.canonical(), c));
    }
    let mut i = b;
    while let Some((p, _, c)) = &nodes[i].parent {
        hops.push((nodes[*p].config.canonical(), *c));
        i = *p;
    }
    hops
}

/// How the search from both ends expands and certifies its edges.
pub(crate) struct Edges<S, R, C> {
    /// The edges from a configuration: (edge, cost, the configuration it
    /// reaches), not yet certified.
    pub(crate) from: S,
    /// The configuration an edge reaches, when the move set admits it.
    pub(crate) reach: R,
    /// Whether an edge the move set admits is executable.
    pub(crate) certified: C,
}

/// The MM search (module docs) between `ends[0]` and `ends[1]`, over any
/// edges whose inverses are as executable: `h(c, toward)` the admissible
/// front-to-end bound toward the other end's cubes; no meeting at `cap` or
/// above (a plan in hand: an empty list then proves it optimal).
pub(crate) fn meet<E, S, R, C>(
    ends: [&Configuration; 2],
    limits: &Limits,
    cap: f64,
    started: Instant,
    stats: &mut SearchStats,
    edges: &mut Edges<S, R, C>,
    h: impl Fn(&Configuration, &[Cell]) -> f64,
) -> Result<Meeting<E>>
where
    E: Clone + PartialEq,
    S: FnMut(&Configuration) -> Vec<(E, f64, Configuration)>,
    R: FnMut(&Configuration, &E) -> Option<Configuration>,
    C: FnMut(&Configuration, &E, &mut SearchStats) -> Result<bool>,
{
    let mut sides = ends.map(|c| Side {
        nodes: vec![Node {
            config: c.clone(),
            g: 0.0,
            parent: None,
        }],
        index: HashMap::new(),
        open: BinaryHeap::new(),
        gs: Multiset::default(),
        fs: Multiset::default(),
        toward: Vec::new(),
    });
    sides[0].toward = ends[1].cubes.clone();
    sides[1].toward = ends[0].cubes.clone();
    for s in sides.iter_mut() {
        let k = s.nodes[0].config.canonical();
        s.index.insert(k, 0);
    }
    let mut best: Option<(f64, usize, usize, Option<f64>)> = None;
    if sides[0].nodes[0].config.canonical() == sides[1].nodes[0].config.canonical() {
        best = Some((0.0, 0, 0, None));
    }
    let mut pending: [Vec<usize>; 2] = [vec![0], vec![0]];
    let mut seq = 0usize;
    let mut outcome = Outcome::NoPlan;
    let mut bound = 0.0f64;
    loop {
        // Expand what was just closed.
        for d in 0..2 {
            while let Some(idx) = pending[d].pop() {
                stats.nodes_expanded += 1;
                let here = sides[d].nodes[idx].config.clone();
                let g = sides[d].nodes[idx].g;
                for (m, c, next) in (edges.from)(&here) {
                    let key = next.canonical();
                    let gn = g + c;
                    if sides[d].index.contains_key(&key) {
                        continue;
                    }
                    let limit = best.as_ref().map_or(cap, |b| b.0.min(cap));
                    if let Some(&o) = sides[1 - d].index.get(&key) {
                        // A meeting across one edge: certified now (the
                        // backward edge's inverse is as executable).
                        let total = gn + sides[1 - d].nodes[o].g;
                        if total < limit && (edges.certified)(&here, &m, stats)? {
                            let (fw, bw) = if d == 0 { (idx, o) } else { (o, idx) };
                            best = Some((total, fw, bw, Some(c)));
                        }
                        continue;
                    }
                    let hn = h(&next, &sides[d].toward);
                    if gn + hn >= limit {
                        continue;
                    }
                    if sides[0].open.len() + sides[1].open.len() >= limits.max_open {
                        outcome = Outcome::OpenLimit;
                        break;
                    }
                    seq += 1;
                    sides[d].open.push(Entry {
                        f: (gn + hn).max(2.0 * gn),
                        g: gn,
                        seq,
                        parent: idx,
                        step: m,
                        duration: gn + hn,
                    });
                    sides[d].gs.insert(gn);
                    sides[d].fs.insert(gn + hn);
                    stats.nodes_generated += 1;
                }
                if outcome == Outcome::OpenLimit {
                    break;
                }
            }
        }
        if outcome == Outcome::OpenLimit {
            break;
        }
        let pr = [0, 1].map(|d| sides[d].open.peek().map_or(f64::INFINITY, |e| e.f));
        bound = bound.max(
            pr[0]
                .min(pr[1])
                .max(sides[0].fs.min())
                .max(sides[1].fs.min())
                .max(sides[0].gs.min() + sides[1].gs.min()),
        );
        if let Some(b) = &best {
            if b.0 <= bound {
                outcome = Outcome::Solved;
                break;
            }
        }
        // Nothing left that could beat the plan in hand.
        if bound >= cap || (pr[0].is_infinite() && pr[1].is_infinite()) {
            break;
        }
        if stats.nodes_expanded >= limits.max_nodes {
            outcome = Outcome::NodeLimit;
            break;
        }
        if started.elapsed().as_secs_f64() >= limits.max_seconds {
            outcome = Outcome::TimeLimit;
            break;
        }
        let d = if pr[0] <= pr[1] { 0 } else { 1 };
        let e = sides[d].open.pop().expect("a finite priority");
        sides[d].gs.remove(e.g);
        sides[d].fs.remove(e.duration);
        let from = sides[d].nodes[e.parent].config.clone();
        let Some(next) = (edges.reach)(&from, &e.step) else {
            continue;
        };
        let key = next.canonical();
        if sides[d].index.contains_key(&key) || !(edges.certified)(&from, &e.step, stats)? {
            continue;
        }
        let idx = sides[d].nodes.len();
        let c = e.g - sides[d].nodes[e.parent].g;
        sides[d].nodes.push(Node {
            config: next,
            g: e.g,
            parent: Some((e.parent, e.step, c)),
        });
        sides[d].index.insert(key.clone(), idx);
        if let Some(&o) = sides[1 - d].index.get(&key) {
            let total = e.g + sides[1 - d].nodes[o].g;
            if best.as_ref().is_none_or(|b| total < b.0) {
                best = Some(if d == 0 {
                    (total, idx, o, None)
                } else {
                    (total, o, idx, None)
                });
            }
        }
        pending[d].push(idx);
    }
    let [f, b] = sides;
    Ok(Meeting {
        outcome,
        best,
        bound,
        nodes: [f.nodes, b.nodes],
    })
}

/// Plans a target or translation goal by bidirectional search.
pub fn plan_bidirectional(problem: &PlanProblem, goal: &Configuration) -> Result<PlanResult> {
    let settings = problem.settings()?;
    let t = problem.duration_set()?[0];
    let terrain = problem.terrain;
    let started = Instant::now();
    let mut stats = SearchStats::default();
    let mut checker = Checker::new(terrain, settings);
    let per_turn = reach_per_turn(&problem.start);
    let h = |c: &Configuration, toward: &[[i32; 3]]| {
        turns_bound(problem, cell_deficit(c, toward), per_turn, t)
    };
    let cost = |m: &Move| match problem.objective {
        Objective::Moves => 1.0,
        _ => m.rotations() as f64,
    };
    let mut edges = Edges {
        from: |c: &Configuration| {
            successors(c, &terrain, problem.max_turns)
                .into_iter()
                .map(|(m, next, _)| (m, cost(&m), next))
                .collect()
        },
        reach: |c: &Configuration, m: &Move| apply(c, m),
        certified: |c: &Configuration, m: &Move, stats: &mut SearchStats| match rotation(c, m) {
            Some(r) => {
                let s = checker.check(c, &r, t, stats)?;
                if !s.executable {
                    stats.rejected_unstable += 1;
                }
                Ok(s.executable)
            }
            None => Ok(true),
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
        f64::INFINITY,
        started,
        &mut stats,
        &mut edges,
        h,
    )?;
    stats.total_seconds = started.elapsed().as_secs_f64();
    if outcome != Outcome::Solved {
        let lb = match outcome {
            Outcome::NoPlan => None,
            _ => Some(best.as_ref().map_or(bound, |b| bound.min(b.0))),
        };
        return Ok(result(
            outcome,
            Vec::new(),
            None,
            lb,
            problem.objective,
            stats,
        ));
    }
    let Some((total, f, b, bridge)) = best else {
        unreachable!("solved only with a meeting")
    };
    let chain = forward_half(&sides[0], f);
    let mut moves = Vec::new();
    let mut here = problem.start.clone();
    for (p, m, i) in chain {
        let from = sides[0][p].config.clone();
        let after = sides[0][i].config.clone();
        moves.push(forward_move(
            &mut checker,
            &from,
            m,
            t,
            after,
            problem,
            &mut stats,
        )?);
        here = sides[0][i].config.clone();
    }
    // The meeting edge, then the backward half: each backward edge found
    // again as a forward move from the current configuration, re-analyzed.
    let hops = backward_hops(&sides[1], b, bridge);
    let mut consistent = true;
    for (want, c) in hops {
        let mut found = None;
        for (m, next, _) in successors(&here, &terrain, problem.max_turns) {
            if cost(&m) == c && next.canonical() == want {
                let pm = forward_move(&mut checker, &here, m, t, next, problem, &mut stats)?;
                let ok = pm.stability.as_ref().is_none_or(|s| s.executable);
                if ok || found.is_none() {
                    found = Some(pm);
                }
                if ok {
                    break;
                }
            }
        }
        // Found by the symmetry of moves; anything else is reported as a
        // plan that is not executable, never hidden.
        let Some(pm) = found else {
            consistent = false;
            break;
        };
        here = pm.after.clone();
        moves.push(pm);
    }
    stats.total_seconds = started.elapsed().as_secs_f64();
    let mut r = result(
        outcome,
        moves,
        Some(total),
        Some(total),
        problem.objective,
        stats,
    );
    r.executable &= consistent;
    Ok(r)
}

/// A forward move of the plan, re-analyzed from its own start.
fn forward_move(
    checker: &mut Checker,
    from: &Configuration,
    m: Move,
    t: f64,
    after: Configuration,
    problem: &PlanProblem,
    stats: &mut SearchStats,
) -> Result<crate::search::PlannedMove> {
    let s = match rotation(from, &m) {
        Some(r) => Some(checker.check(from, &r, t, stats)?),
        None => None,
    };
    let settings = problem.settings()?;
    Ok(planned_move(
        from,
        m,
        t,
        s,
        after,
        &problem.terrain,
        &settings,
    ))
}

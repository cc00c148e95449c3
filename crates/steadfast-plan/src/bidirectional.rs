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

use std::collections::{BTreeMap, BinaryHeap, HashMap};
use web_time::Instant;

use steadfast::error::Result;

use crate::lattice::{CanonicalKey, Configuration};
use crate::moves::{apply, rotation, successors, Move};
use crate::problem::{Goal, Objective, PlanProblem};
use crate::search::{
    cell_deficit, planned_move, reach_per_turn, result, turns_bound, Checker, Entry, Outcome,
    PlanResult, SearchStats,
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

/// A multiset of non-negative f64 values (by their bit patterns, which
/// sort like the values).
#[derive(Default)]
struct Multiset(BTreeMap<u64, usize>);

impl Multiset {
    fn insert(&mut self, v: f64) {
        *self.0.entry(v.to_bits()).or_default() += 1;
    }
    fn remove(&mut self, v: f64) {
        let k = v.to_bits();
        if let Some(n) = self.0.get_mut(&k) {
            *n -= 1;
            if *n == 0 {
                self.0.remove(&k);
            }
        }
    }
    fn min(&self) -> f64 {
        self.0
            .keys()
            .next()
            .map_or(f64::INFINITY, |&k| f64::from_bits(k))
    }
}

struct Node {
    config: Configuration,
    g: f64,
    /// (parent node, move from the parent, cost)
    parent: Option<(usize, Move, f64)>,
}

/// One direction: its closed nodes and open entries (priority in `f`).
struct Side {
    nodes: Vec<Node>,
    index: HashMap<CanonicalKey, usize>,
    open: BinaryHeap<Entry>,
    gs: Multiset,
    fs: Multiset,
    /// The cells the other end has its cubes in (the heuristic's goal).
    toward: Vec<[i32; 3]>,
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
    let mut sides = [problem.start.clone(), goal.clone()].map(|c| Side {
        nodes: vec![Node {
            config: c,
            g: 0.0,
            parent: None,
        }],
        index: HashMap::new(),
        open: BinaryHeap::new(),
        gs: Multiset::default(),
        fs: Multiset::default(),
        toward: Vec::new(),
    });
    sides[0].toward = goal.cubes.clone();
    sides[1].toward = problem.start.cubes.clone();
    for s in sides.iter_mut() {
        let k = s.nodes[0].config.canonical();
        s.index.insert(k, 0);
    }
    // μ: the cheapest meeting, (cost, forward node, backward node, cost of
    // the edge between them, None when they are one configuration).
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
                for (m, next, _) in successors(&here, &terrain, problem.max_turns) {
                    let key = next.canonical();
                    let gn = g + cost(&m);
                    if sides[d].index.contains_key(&key) {
                        continue;
                    }
                    if let Some(&o) = sides[1 - d].index.get(&key) {
                        // A meeting across one edge: certify it now (the
                        // backward move's inverse is as executable).
                        let total = gn + sides[1 - d].nodes[o].g;
                        if best.as_ref().is_none_or(|b| total < b.0) {
                            let ok = match rotation(&here, &m) {
                                Some(r) => {
                                    let s = checker.check(&here, &r, t, &mut stats)?;
                                    if !s.executable {
                                        stats.rejected_unstable += 1;
                                    }
                                    s.executable
                                }
                                None => true,
                            };
                            if ok {
                                let (fw, bw) = if d == 0 { (idx, o) } else { (o, idx) };
                                best = Some((total, fw, bw, Some(cost(&m))));
                            }
                        }
                        continue;
                    }
                    let hn = h(&next, &sides[d].toward);
                    if best.as_ref().is_some_and(|b| gn + hn >= b.0) {
                        continue;
                    }
                    if sides[0].open.len() + sides[1].open.len() >= problem.limits.max_open {
                        outcome = Outcome::OpenLimit;
                        break;
                    }
                    seq += 1;
                    let pr = (gn + hn).max(2.0 * gn);
                    sides[d].open.push(Entry {
                        f: pr,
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
        if pr[0].is_infinite() && pr[1].is_infinite() {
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
        let d = if pr[0] <= pr[1] { 0 } else { 1 };
        let e = sides[d].open.pop().expect("a finite priority");
        sides[d].gs.remove(e.g);
        sides[d].fs.remove(e.duration);
        let from = sides[d].nodes[e.parent].config.clone();
        let Some(next) = apply(&from, &e.step) else {
            continue;
        };
        let key = next.canonical();
        if sides[d].index.contains_key(&key) {
            continue;
        }
        if let Some(r) = rotation(&from, &e.step) {
            let s = checker.check(&from, &r, t, &mut stats)?;
            if !s.executable {
                stats.rejected_unstable += 1;
                continue;
            }
        }
        let idx = sides[d].nodes.len();
        sides[d].nodes.push(Node {
            config: next,
            g: e.g,
            parent: Some((e.parent, e.step, cost(&e.step))),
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
    // Forward half: parents back to the start.
    let mut chain = Vec::new();
    let mut i = f;
    while let Some((p, m, _)) = sides[0].nodes[i].parent {
        chain.push((p, m, i));
        i = p;
    }
    chain.reverse();
    let mut moves = Vec::new();
    let mut here = problem.start.clone();
    for (p, m, i) in chain {
        let from = sides[0].nodes[p].config.clone();
        let after = sides[0].nodes[i].config.clone();
        moves.push(forward_move(
            &mut checker,
            &from,
            m,
            t,
            after,
            problem,
            &mut stats,
        )?);
        here = sides[0].nodes[i].config.clone();
    }
    // The meeting edge, then the backward half: each backward edge found
    // again as a forward move from the current configuration, re-analyzed.
    let mut hops = Vec::new();
    if let Some(c) = bridge {
        hops.push((sides[1].nodes[b].config.canonical(), c));
    }
    let mut i = b;
    while let Some((p, _, c)) = sides[1].nodes[i].parent {
        hops.push((sides[1].nodes[p].config.canonical(), c));
        i = p;
    }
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

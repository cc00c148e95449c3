//! Planning off the lattice (`off_lattice = true`): a weighted A* over
//! [`PoseConfiguration`]s with the moves of [`crate::pose_moves`], every
//! motion certified by the tree dynamics before its end is expanded.
//!
//! The lattice parity invariant ([`crate::parity`]) no longer holds once a
//! tilt by 30° moves a cube one cell up and √3 d along, so a height goal
//! the lattice proves unreachable (4L4C onto a step of height d) is
//! searched here. Each motion is a URDF tree (as [`crate::tilt`] writes one): its
//! joints' quintics (eq. 5.32) from 0 to their angles over T·|angle|/90°,
//! the passive cubes' contacts (§5.6, clipped to the step top), analysed
//! at every grid instant; a move is kept only when every instant is
//! potentially stable (unknown is not executable). Certification is lazy:
//! when an entry leaves the open list.
//!
//! The cost is the number of motions (attach and detach cost nothing);
//! f = g + [`WEIGHT`]·h with h per cube not yet on the step top 1 + its
//! cells to the step's edge / 2 + its cells from the top's level / 2. The
//! weight makes the search greedy: a plan found is certified, not proved
//! shortest.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::FRAC_PI_2;

use serde::Serialize;
use steadfast::dynamics::TrajectorySpec;
use steadfast::error::{Error, Result};
use steadfast::urdf::UrdfMotionScenario;
use web_time::Instant;

use crate::certify::{certify_model, MoveSettings, StabilitySummary};
use crate::planned::Outcome;
use crate::pose_moves::{groups, successors, PoseMove};
use crate::poses::{metres, PoseConfiguration, PoseKey};
use crate::problem::{Goal, PlanProblem};
use crate::simultaneous::{link_joint_name, tree_robot_of, tree_scenario, tree_text, WorldJoint};

/// The heuristic's weight (see the module documentation).
pub const WEIGHT: f64 = 10.0;

/// One joint a certified motion turns.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PoseJointTurn {
    /// Its URDF name ("link2_J1").
    pub name: String,
    /// Its angle at the start, degrees (the exported q0: 0).
    pub from: f64,
    /// Its angle at the end, degrees, relative to its carrier.
    pub to: f64,
}

/// A move of an off-lattice plan with its evidence.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PoseStep {
    /// The move.
    #[serde(rename = "move")]
    pub step: PoseMove,
    /// The joints it turns (none for attach and detach).
    pub joints: Vec<PoseJointTurn>,
    /// T·|largest angle|/90°, s.
    pub duration: f64,
    /// The motion analysis (none for attach and detach).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stability: Option<StabilitySummary>,
    /// The configuration it reaches.
    pub after: PoseConfiguration,
    /// The motion scenario analysed (its `robot.urdf` names `move.urdf`).
    #[serde(skip)]
    pub scenario: Option<UrdfMotionScenario>,
    /// The URDF text of its tree.
    #[serde(skip)]
    pub urdf: String,
}

/// Statistics of the off-lattice search.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PoseSearchStats {
    /// Configurations expanded.
    pub nodes_expanded: usize,
    /// Entries pushed on the open list.
    pub nodes_generated: usize,
    /// Motion analyses run.
    pub stability_checks: usize,
    /// Motions the analysis found not executable.
    pub rejected_unstable: usize,
    /// Seconds in all.
    pub total_seconds: f64,
}

/// An off-lattice plan.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PosePlan {
    /// `solved` (a plan, certified, not proved shortest), or the limit
    /// that stopped the search, or `no_plan` when every configuration the
    /// moves reach was expanded.
    pub outcome: Outcome,
    /// The moves.
    pub moves: Vec<PoseStep>,
    /// Motions (moves other than attach and detach).
    pub motions: usize,
    /// Σ durations, s.
    pub total_duration: f64,
    /// True when a plan was found (every motion in it is executable).
    pub executable: bool,
    /// Search statistics.
    pub search: PoseSearchStats,
}

/// Certifies motion `m` from `c` at T = `duration` per 90°: its step, or
/// `None` when it is no move of `c`. Attach and detach are steps without
/// analysis.
pub fn certify_pose_move(
    c: &PoseConfiguration,
    problem: &PlanProblem,
    m: &PoseMove,
    after: PoseConfiguration,
    duration: f64,
    settings: &MoveSettings,
) -> Result<Option<PoseStep>> {
    let Some(gs) = groups(c, m) else {
        return Ok(None);
    };
    if gs.is_empty() {
        return Ok(Some(PoseStep {
            step: *m,
            joints: Vec::new(),
            duration: 0.0,
            stability: None,
            after,
            scenario: None,
            urdf: String::new(),
        }));
    }
    let names: Vec<String> = gs
        .iter()
        .map(|g| link_joint_name(g.joint.0, g.joint.1))
        .collect();
    let joints: Vec<WorldJoint> = gs
        .iter()
        .zip(&names)
        .map(|(g, name)| WorldJoint {
            name,
            centre: metres(g.centre),
            axis: g.axis,
            moving: &g.moving,
            parent: g.parent,
        })
        .collect();
    let robot = tree_robot_of(&c.bodies(), c.cubes.len(), &joints)?;
    let urdf = tree_text(&robot);
    let largest = gs.iter().map(|g| g.angle.abs()).fold(0.0, f64::max);
    let t_f = duration * largest / FRAC_PI_2;
    let motion = gs
        .iter()
        .zip(&names)
        .map(|(g, n)| {
            (
                n.clone(),
                TrajectorySpec::Quintic {
                    q0: 0.0,
                    qf: g.angle,
                    t_f,
                },
            )
        })
        .collect();
    let quarters = (largest / FRAC_PI_2 - 1e-9).ceil().max(1.0) as usize;
    let turns: Vec<PoseJointTurn> = gs
        .iter()
        .zip(&names)
        .map(|(g, n)| PoseJointTurn {
            name: n.clone(),
            from: 0.0,
            to: (g.angle.to_degrees() * 1e9).round() / 1e9,
        })
        .collect();
    let description = turns
        .iter()
        .map(|j| format!("{} by {}°", j.name, j.to))
        .collect::<Vec<_>>()
        .join(", ");
    let scenario = tree_scenario(
        "planned move off the lattice",
        format!("{description} at once, written by `steadfast plan` (off_lattice)."),
        "move.urdf",
        motion,
        settings.steps_per_turn * quarters,
        settings,
        c.passive_contacts(&problem.terrain, &gs[0].moving),
    );
    let stability = certify_model(&scenario.build_robot(robot)?)?;
    Ok(Some(PoseStep {
        step: *m,
        joints: turns,
        duration: t_f,
        stability: Some(stability),
        after,
        scenario: Some(scenario),
        urdf,
    }))
}

/// The step height the goal asks cubes to rest on, and how many.
fn goal_level(problem: &PlanProblem) -> Result<(i32, usize)> {
    let step = problem.terrain.step.ok_or_else(|| {
        Error::invalid(
            "terrain.step",
            "off_lattice plans climb onto a step: give one",
        )
    })?;
    match problem.goal {
        Goal::Height { height, cubes } if height >= 1 && height <= step.height => {
            Ok((step.height, cubes.unwrap_or(problem.start.cubes.len())))
        }
        Goal::Height { .. } => Err(Error::invalid(
            "goal.height",
            "off_lattice: must be from 1 to the step's height (cubes end on the step top)",
        )),
        _ => Err(Error::invalid(
            "goal.kind",
            "off_lattice plans need a height goal (cubes onto the step top)",
        )),
    }
}

/// The goal's h: of the cubes not on the step top, the `wanted` cheapest
/// still missing, each 1 + its cells to the step's edge / 2 + its cells
/// from the top's level / 2.
fn heuristic(c: &PoseConfiguration, problem: &PlanProblem, (level, wanted): (i32, usize)) -> f64 {
    let x0 = problem.terrain.step.map_or(0.0, |s| f64::from(s.x));
    let on = c.cubes_on_step_top(&problem.terrain);
    let mut off: Vec<f64> = (0..c.cubes.len())
        .filter(|&i| !c.on_step_top(i, &problem.terrain))
        .map(|i| {
            let q = c.cubes[i];
            1.0 + (x0 - q[0]).max(0.0) / 2.0 + (q[2] - f64::from(level)).abs() / 2.0
        })
        .collect();
    off.sort_by(f64::total_cmp);
    off.iter().take(wanted.saturating_sub(on)).sum()
}

struct Entry {
    f: f64,
    g: u32,
    seq: usize,
    parent: usize,
    step: PoseMove,
    end: PoseConfiguration,
    key: PoseKey,
}

impl PartialEq for Entry {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f).then(o.seq.cmp(&self.seq))
    }
}

/// The off-lattice plan of `problem` (validated): see the module
/// documentation. The search runs in stages, one cube more on the step top
/// each: stage k searches from the previous stage's end for k cubes there
/// (h counting the next cube only), and the plan is the stages' moves in
/// order. Greedy again: a stage's end may leave the next cube no way up.
pub fn plan_poses(problem: &PlanProblem) -> Result<PosePlan> {
    let started = Instant::now();
    let (top, wanted) = goal_level(problem)?;
    let mut stats = PoseSearchStats::default();
    let mut at = PoseConfiguration::from(&problem.start);
    let mut moves: Vec<PoseStep> = Vec::new();
    let mut outcome = Outcome::Solved;
    for k in at.cubes_on_step_top(&problem.terrain) + 1..=wanted {
        let (o, stage) = search_stage(problem, &at, (top, k), started, &mut stats)?;
        if o != Outcome::Solved {
            outcome = o;
            moves.clear();
            break;
        }
        if let Some(last) = stage.last() {
            at = last.after.clone();
        }
        moves.extend(stage);
        if at.cubes_on_step_top(&problem.terrain) >= wanted {
            break;
        }
    }
    stats.total_seconds = started.elapsed().as_secs_f64();
    Ok(PosePlan {
        outcome,
        motions: moves.iter().filter(|m| m.stability.is_some()).count(),
        total_duration: moves.iter().map(|m| m.duration).sum(),
        executable: outcome == Outcome::Solved,
        moves,
        search: stats,
    })
}

/// One stage of [`plan_poses`]: weighted A* from `start` until `level.1`
/// cubes rest on the step top, within the problem's limits (counted over
/// all stages from `started`).
fn search_stage(
    problem: &PlanProblem,
    start: &PoseConfiguration,
    level: (i32, usize),
    started: Instant,
    stats: &mut PoseSearchStats,
) -> Result<(Outcome, Vec<PoseStep>)> {
    let settings = problem.settings()?;
    let t = problem.duration_set()?[0];
    let terrain = &problem.terrain;
    // Closed nodes: configuration, parent, the step that reached it.
    let mut nodes: Vec<(PoseConfiguration, usize, Option<PoseStep>)> = Vec::new();
    let mut closed: HashMap<PoseKey, usize> = HashMap::new();
    let mut best: HashMap<PoseKey, u32> = HashMap::new();
    let mut open = BinaryHeap::new();
    let root = Entry {
        f: WEIGHT * heuristic(start, problem, level),
        g: 0,
        seq: 0,
        parent: usize::MAX,
        step: PoseMove::Attach { link: 0, end: 0 },
        end: start.clone(),
        key: start.key(),
    };
    open.push(root);
    let mut seq = 1;
    let outcome = loop {
        let Some(e) = open.pop() else {
            break Outcome::NoPlan;
        };
        let key = e.key;
        if closed.contains_key(&key) {
            continue;
        }
        let step = if e.parent == usize::MAX {
            None
        } else {
            let from = &nodes[e.parent].0;
            stats.stability_checks += usize::from(e.step.is_motion());
            let s = certify_pose_move(from, problem, &e.step, e.end.clone(), t, &settings)?
                .ok_or_else(|| Error::invalid("off_lattice", "a generated move is no move"))?;
            if s.stability.as_ref().is_some_and(|r| !r.executable) {
                stats.rejected_unstable += 1;
                best.remove(&key);
                continue;
            }
            Some(s)
        };
        let id = nodes.len();
        closed.insert(key, id);
        nodes.push((e.end, e.parent, step));
        stats.nodes_expanded += 1;
        let c = &nodes[id].0;
        if c.cubes_on_step_top(terrain) >= level.1 {
            break Outcome::Solved;
        }
        if stats.nodes_expanded >= problem.limits.max_nodes {
            break Outcome::NodeLimit;
        }
        if started.elapsed().as_secs_f64() > problem.limits.max_seconds {
            break Outcome::TimeLimit;
        }
        if open.len() >= problem.limits.max_open {
            break Outcome::OpenLimit;
        }
        for (m, end) in successors(c, terrain) {
            let k = end.key();
            let g = e.g + u32::from(m.is_motion());
            if closed.contains_key(&k) || best.get(&k).is_some_and(|&b| b <= g) {
                continue;
            }
            best.insert(k.clone(), g);
            let f = f64::from(g) + WEIGHT * heuristic(&end, problem, level);
            open.push(Entry {
                f,
                g,
                seq,
                parent: id,
                step: m,
                end,
                key: k,
            });
            seq += 1;
            stats.nodes_generated += 1;
        }
    };
    let mut moves = Vec::new();
    if outcome == Outcome::Solved {
        let mut at = nodes.len() - 1;
        while let Some(s) = nodes[at].2.take() {
            moves.push(s);
            at = nodes[at].1;
        }
        moves.reverse();
    }
    Ok((outcome, moves))
}

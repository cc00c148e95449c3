//! The search: A* over configurations with lazily certified edges. The
//! geometric constraints are checked when a successor is generated; the
//! stability of a rotation (a motion analysis, the expensive part) only when
//! its entry is taken from the open list, and cached: the same move from
//! the same local configuration recurs. With an admissible, consistent
//! heuristic, the first goal taken off the list is optimal; when a limit
//! stops the search, the smallest f on the open list is a proved lower
//! bound on the optimum.

use std::cmp::Ordering;
use std::collections::HashMap;
use web_time::Instant;

use serde::Serialize;
use steadfast::error::Result;

use crate::certify::{certify, motion_scenario, MoveSettings, StabilitySummary};
use crate::constraints::{has_cube, has_section};
use crate::lattice::{CanonicalKey, Cell, Configuration, Terrain};
use crate::margins::Margins;
use crate::moves::{Move, Rotation};
pub use crate::planned::PlannedMove;
use crate::problem::{Goal, Objective, PlanProblem};

pub use crate::planned::Outcome;

/// Search statistics.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct SearchStats {
    /// Configurations expanded.
    pub nodes_expanded: usize,
    /// Successor entries pushed on the open list.
    pub nodes_generated: usize,
    /// Motion analyses run (cache misses).
    pub stability_checks: usize,
    /// Stability answers taken from the cache.
    pub cache_hits: usize,
    /// Rotations rejected as not executable.
    pub rejected_unstable: usize,
    /// Seconds spent in motion analyses.
    pub check_seconds: f64,
    /// Seconds in all.
    pub total_seconds: f64,
    /// Seconds until the guided pass of a height goal held its plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_plan_seconds: Option<f64>,
    /// Configurations the guided pass expanded (included in
    /// `nodes_expanded`).
    pub guided_nodes: usize,
    /// check_seconds / total_seconds.
    pub check_share: f64,
}

/// The result of a search.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct PlanResult {
    /// Why the search stopped.
    pub outcome: Outcome,
    /// The moves, in order (empty unless solved).
    pub moves: Vec<PlannedMove>,
    /// Σ 90° rotations.
    pub total_rotations: u32,
    /// Σ durations, s.
    pub total_duration: f64,
    /// The objective's value of the plan.
    pub cost: Option<f64>,
    /// True when a plan was found and every move is executable.
    pub executable: bool,
    /// True when the plan is proved optimal.
    pub optimal: bool,
    /// A proved lower bound on the optimal cost (= cost when optimal;
    /// `None` when no plan exists).
    pub lower_bound: Option<f64>,
    /// The objective.
    pub objective: Objective,
    /// Why no plan exists, when proved before any search by the lattice
    /// parity invariant ([`crate::parity`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certificate: Option<String>,
    /// The limit that stopped the optimality proof of a plan found
    /// (outcome `found`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stopped_by: Option<Outcome>,
    /// Search statistics.
    pub search: SearchStats,
    /// The smallest μ and T per 90° at which every move stays executable
    /// (executable plans, when the problem asks for them).
    pub margins: Option<Margins>,
    /// The plan with simultaneous moves (when the problem asks for them):
    /// runs of the plan's rotations merged, or under the objective `time`
    /// the plan the search found over single and simultaneous moves.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub schedule: Option<crate::simultaneous::Schedule>,
    /// The compensated tilt that ends the plan (with `finish_with_tilt`,
    /// for an executable plan).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tilt: Option<crate::tilt::TiltFinish>,
    /// The plan off the lattice (with `off_lattice`): its moves, each
    /// motion with its analysis.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub off_lattice: Option<crate::pose_search::PosePlan>,
}

/// An open-list entry: an edge not yet certified (one move, or under the
/// objective `time` the rotations of a simultaneous move). `f` orders the
/// list (the bidirectional searches put their priority there and g + h in
/// `duration`, their T being fixed).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Entry<E = Move> {
    pub(crate) f: f64,
    pub(crate) g: f64,
    pub(crate) seq: usize,
    pub(crate) parent: usize,
    pub(crate) step: E,
    pub(crate) duration: f64,
}

impl<E: PartialEq> Eq for Entry<E> {}
impl<E: PartialEq> Ord for Entry<E> {
    fn cmp(&self, o: &Self) -> Ordering {
        // Smallest f first, then deepest g, then oldest.
        o.f.total_cmp(&self.f)
            .then(self.g.total_cmp(&o.g))
            .then(o.seq.cmp(&self.seq))
    }
}
impl<E: PartialEq> PartialOrd for Entry<E> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// A multiset of non-negative f64 values (by their bit patterns, which
/// sort like the values): the open g and g + h of a bidirectional side.
#[derive(Default)]
pub(crate) struct Multiset(std::collections::BTreeMap<u64, usize>);

impl Multiset {
    pub(crate) fn insert(&mut self, v: f64) {
        *self.0.entry(v.to_bits()).or_default() += 1;
    }
    pub(crate) fn remove(&mut self, v: f64) {
        let k = v.to_bits();
        if let Some(n) = self.0.get_mut(&k) {
            *n -= 1;
            if *n == 0 {
                self.0.remove(&k);
            }
        }
    }
    /// The least value (∞ when empty).
    pub(crate) fn min(&self) -> f64 {
        self.0
            .keys()
            .next()
            .map_or(f64::INFINITY, |&k| f64::from_bits(k))
    }
}

/// The cache key of a rotation: what is passive and what moves, relative
/// to the axis along x and y (the physics does not change under a shift
/// along the ground; the step is shifted with it), the axis, the angle and
/// T.
type CheckKey = (
    Vec<(bool, Cell)>,
    Vec<(bool, Cell, Cell, Cell)>,
    (i32, Cell),
    Option<[i32; 2]>,
    i32,
    u64,
);

/// The parts of `c` shifted along the ground so that `origin` is at x = y
/// = 0, each with what `moves` says of it (cube i, section s of link l),
/// sorted: the local geometry a cache key holds, labels forgotten.
#[allow(clippy::type_complexity)]
pub(crate) fn local_parts<M: Ord + Copy>(
    c: &Configuration,
    origin: Cell,
    cube: impl Fn(usize) -> M,
    section: impl Fn(usize, usize) -> M,
) -> (Vec<(M, Cell)>, Vec<(M, Cell, Cell, Cell)>) {
    let [dx, dy, _] = origin;
    let sh = |p: Cell| [p[0] - dx, p[1] - dy, p[2]];
    let mut cubes: Vec<_> = c
        .cubes
        .iter()
        .enumerate()
        .map(|(i, &q)| (cube(i), sh(q)))
        .collect();
    cubes.sort_unstable();
    let mut secs = Vec::with_capacity(2 * c.links.len());
    for (l, k) in c.links.iter().enumerate() {
        for (s, (p, q, n)) in [(k.a, k.j2, k.na), (k.j2, k.b, k.nb)]
            .into_iter()
            .enumerate()
        {
            let (p, q) = (sh(p), sh(q));
            let (p, q) = if p <= q { (p, q) } else { (q, p) };
            secs.push((section(l, s), p, q, n));
        }
    }
    secs.sort_unstable();
    (cubes, secs)
}

fn check_key(c: &Configuration, terrain: &Terrain, r: &Rotation, duration: f64) -> CheckKey {
    let [dx, _, _] = r.centre;
    let (cubes, secs) = local_parts(
        c,
        r.centre,
        |i| has_cube(&r.moving, i),
        |l, s| has_section(c, &r.moving, l, s),
    );
    let step = terrain.step.map(|s| [s.x - dx, s.height]);
    (
        cubes,
        secs,
        (r.centre[2], r.axis),
        step,
        r.turns,
        duration.to_bits(),
    )
}

/// Lattice moves a single 90° turn can give a cube, at most (L1, cells): a
/// point at L∞ distance r from the axis moves by at most 2r in L1 (in the
/// plane normal to the axis (a, b) → (−b, a)), and a cube is within L∞
/// distance 3 of a joint of its own link (2 across the link, 1 through the
/// connector) and 4 more per further link (1 + 2 + 1), so r ≤ 4 n_l. Also
/// r ≤ 2 n_c − 1: the turning side reaches its cubes through the end of the
/// joint's link on that side, the cube there is within 3, and every further
/// cube is a chain of links away inside that side, each joining cells 2
/// apart in L∞ (2 s1, 2 (s1 − na), −2 na, `plan::parity`); the side holds at
/// most n_c − 1 cubes (the other side keeps a supported one), so at most
/// n_c − 2 such hops. M = 2 min(4 n_l, 2 n_c − 1).
pub fn reach_per_turn(c: &Configuration) -> i32 {
    let links = 4 * c.links.len() as i32;
    let cubes = 2 * c.cubes.len() as i32 - 1;
    (2 * links.min(cubes)).max(1)
}

/// The cells of the goal, for the heuristic (`None` for a height goal).
pub(crate) fn goal_cubes(p: &PlanProblem) -> Option<Vec<Cell>> {
    match &p.goal {
        Goal::Translate { cells, rise } => Some(p.start.translated(*cells, *rise).cubes),
        Goal::Target { configuration } => Some(configuration.cubes.clone()),
        Goal::Height { .. } => None,
    }
}

/// The L1 distance, in cells, the farthest cube still has to travel; at
/// least 1 while a tracked face is not up (`same_faces_up`): that cube must
/// still turn, and one turn changes this by at most 1 ≤ M.
pub(crate) fn deficit(c: &Configuration, p: &PlanProblem, goal: &Option<Vec<Cell>>) -> i32 {
    let cells = cells_deficit(c, p, goal);
    if c.faces_up() {
        cells
    } else {
        cells.max(1)
    }
}

fn cells_deficit(c: &Configuration, p: &PlanProblem, goal: &Option<Vec<Cell>>) -> i32 {
    match (&p.goal, goal) {
        (Goal::Height { height, .. }, _) => c
            .cubes
            .iter()
            .map(|q| (height - q[2]).max(0))
            .max()
            .unwrap_or(0),
        (_, Some(cells)) => cell_deficit(c, cells),
        _ => 0,
    }
}

pub(crate) fn is_goal(
    c: &Configuration,
    p: &PlanProblem,
    key: &CanonicalKey,
    target: &Option<CanonicalKey>,
) -> bool {
    match &p.goal {
        Goal::Height { height, .. } => c.faces_up() && c.cubes.iter().all(|q| q[2] >= *height),
        _ => target.as_ref() == Some(key),
    }
}

/// The motion analyses of the search, cached under [`check_key`].
pub(crate) struct Checker {
    terrain: Terrain,
    settings: MoveSettings,
    cache: HashMap<CheckKey, StabilitySummary>,
}

impl Checker {
    pub(crate) fn new(terrain: Terrain, settings: MoveSettings) -> Self {
        Self {
            terrain,
            settings,
            cache: HashMap::new(),
        }
    }

    /// The analysis of rotation `r` from `from` with T = `t` per 90°.
    pub(crate) fn check(
        &mut self,
        from: &Configuration,
        r: &Rotation,
        t: f64,
        stats: &mut SearchStats,
    ) -> Result<StabilitySummary> {
        let k = check_key(from, &self.terrain, r, t);
        if let Some(s) = self.cache.get(&k) {
            stats.cache_hits += 1;
            return Ok(s.clone());
        }
        let t0 = Instant::now();
        let sc = motion_scenario(from, &self.terrain, r, t, &self.settings);
        let s = certify(&sc)?;
        stats.check_seconds += t0.elapsed().as_secs_f64();
        stats.stability_checks += 1;
        self.cache.insert(k, s.clone());
        Ok(s)
    }
}

/// The heuristic of the objective for a cube deficit of `deficit` cells
/// (see [`reach_per_turn`]); consistent: a move of cost c moves any cube
/// by at most `per_turn` · (its 90° turns), which costs at least c.
pub(crate) fn turns_bound(problem: &PlanProblem, deficit: i32, per_turn: i32, t_min: f64) -> f64 {
    let turns = (deficit + per_turn - 1) / per_turn;
    match problem.objective {
        Objective::Rotations => turns as f64,
        Objective::Moves => ((turns + problem.max_turns - 1) / problem.max_turns) as f64,
        Objective::Time => turns as f64 * t_min,
    }
}

/// The admissible, consistent heuristic of a height goal "reach h ≥ 1"
/// over a step (x ≥ X, z < H), in the objective's units: the larger of the
/// one-cube displacement bound ⌈D/M⌉ (D the largest height deficit) and
/// the **support bound** 1 + ⌈d/M⌉ (one unit of the objective for the
/// last move, ⌈d/M⌉ 90° turns before it), while some cube is below h; 0
/// at a goal. M = 2 min(4 n_l, 2 n_c − 1) (the most one 90° turn moves a
/// cube, in L1); d is the least L1 distance from a
/// cube with z ≡ H (mod 2) to a step-top cell {x ≥ X, z = H}:
/// max(0, X − x) + |z − H|.
///
/// Admissible: while a cube is below h, a last rotation u → v remains.
/// Its passive side does not move and must hold a cube that rests on the
/// ground or the step (`moves::passive_supported`, §5.1, §5.6); in v that
/// cube is at z ≥ h ≥ 1, so it rests on the step top, in u already. It is
/// passive in the last rotation, so the rotations before it carried it from
/// its cell now to the step top: in L1 at least d (a cube of the other
/// parity never gets there, `plan::parity`), at most M per 90° turn. The
/// last rotation costs at least one unit (1 rotation, 1 move, T_min).
///
/// Consistent: attach and detach move nothing and leave the bound as it
/// is. A rotation of k quarter turns (cost ≥ k, 1 move, k·T_min) into a
/// goal starts from a configuration with a cube on the step top (above),
/// where the bound is one unit; into a non-goal it changes d by at most
/// M·k, so ⌈d/M⌉ by at most k, and the bound by at most the cost
/// (turns are rounded up to moves subadditively). A maximum of
/// consistent heuristics is consistent.
pub fn height_heuristic(c: &Configuration, problem: &PlanProblem, t_min: f64) -> f64 {
    let Goal::Height { height, .. } = problem.goal else {
        return 0.0;
    };
    let per_turn = reach_per_turn(&problem.start);
    let base = turns_bound(problem, deficit(c, problem, &None), per_turn, t_min);
    if height < 1 || c.cubes.iter().all(|q| q[2] >= height) {
        return base;
    }
    let Some(s) = problem.terrain.step else {
        return base;
    };
    let to_top = c
        .cubes
        .iter()
        .filter(|q| (q[2] - s.height).rem_euclid(2) == 0)
        .map(|q| (s.x - q[0]).max(0) + (q[2] - s.height).abs())
        .min();
    let Some(d) = to_top else { return base };
    let last = match problem.objective {
        Objective::Rotations | Objective::Moves => 1.0,
        Objective::Time => t_min,
    };
    base.max(last + turns_bound(problem, d, per_turn, t_min))
}

/// The L1 distance, in cells, the farthest cube of `c` has to travel to
/// the nearest of `cells`.
pub(crate) fn cell_deficit(c: &Configuration, cells: &[Cell]) -> i32 {
    c.cubes
        .iter()
        .map(|q| {
            cells
                .iter()
                .map(|g| (0..3).map(|i| (g[i] - q[i]).abs()).sum::<i32>())
                .min()
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}

/// One move of a plan with its evidence and its motion scenario.
pub(crate) fn planned_move(
    from: &Configuration,
    m: Move,
    t: f64,
    stability: Option<StabilitySummary>,
    after: Configuration,
    terrain: &Terrain,
    settings: &MoveSettings,
) -> PlannedMove {
    let scenario =
        crate::moves::rotation(from, &m).map(|r| motion_scenario(from, terrain, &r, t, settings));
    PlannedMove {
        step: m,
        module: format!("link {}", m.link() + 1),
        angle: match m {
            Move::Rotate { turns, .. } => 90.0 * turns as f64,
            _ => 0.0,
        },
        rotations: m.rotations(),
        duration: t * m.rotations() as f64,
        stability,
        com_depth: None,
        after,
        scenario,
    }
}

/// The result of a search that stopped with `outcome`.
pub(crate) fn result(
    outcome: Outcome,
    moves: Vec<PlannedMove>,
    cost: Option<f64>,
    lower_bound: Option<f64>,
    objective: Objective,
    mut search: SearchStats,
) -> PlanResult {
    search.check_share = if search.total_seconds > 0.0 {
        search.check_seconds / search.total_seconds
    } else {
        0.0
    };
    let solved = matches!(outcome, Outcome::Solved | Outcome::Found);
    PlanResult {
        outcome,
        stopped_by: None,
        certificate: None,
        total_rotations: moves.iter().map(|m| m.rotations).sum(),
        total_duration: moves.iter().map(|m| m.duration).sum(),
        cost,
        executable: solved
            && moves
                .iter()
                .all(|m| m.stability.as_ref().is_none_or(|s| s.executable)),
        optimal: outcome == Outcome::Solved,
        lower_bound,
        objective,
        search,
        moves,
        margins: None,
        schedule: None,
        tilt: None,
        off_lattice: None,
    }
}

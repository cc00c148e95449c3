//! The planner against brute force, the detour forced by stability, the
//! lattice rotation against the dynamics' forward kinematics, limits and
//! bad input.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use steadfast::motion::MotionScenario;
use steadfast_plan::lattice::CanonicalKey;
use steadfast_plan::{
    certify, motion_scenario, plan, successors, Configuration, Goal, Outcome, PlanProblem,
};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/planning/");

fn load(name: &str) -> PlanProblem {
    let text = std::fs::read_to_string(format!("{ROOT}{name}")).unwrap();
    toml::from_str(&text).unwrap()
}

/// Exact Dijkstra in 90° rotations over every configuration reachable from
/// the start, by the library's move generator, with (or without) the motion
/// check of every rotation: the brute-force optimum of every target up to
/// `horizon` rotations (the space of a group that can travel is unbounded).
fn brute_force(
    p: &PlanProblem,
    stable: bool,
    horizon: u32,
) -> HashMap<CanonicalKey, (u32, Configuration)> {
    let settings = p.settings().unwrap();
    let t = p.duration.unwrap();
    let mut best: HashMap<_, (u32, Configuration)> = HashMap::new();
    let mut heap = BinaryHeap::new();
    let mut store = vec![p.start.clone()];
    heap.push(Reverse((0u32, 0usize)));
    best.insert(p.start.canonical(), (0, p.start.clone()));
    while let Some(Reverse((d, i))) = heap.pop() {
        let c = store[i].clone();
        if best[&c.canonical()].0 < d {
            continue;
        }
        for (m, n, r) in successors(&c, &p.terrain, p.max_turns) {
            if let (Some(r), true) = (&r, stable) {
                let s = certify(&motion_scenario(&c, &p.terrain, r, t, &settings)).unwrap();
                if !s.executable {
                    continue;
                }
            }
            let nd = d + m.rotations();
            if nd > horizon {
                continue;
            }
            let k = n.canonical();
            if best.get(&k).is_none_or(|x| x.0 > nd) {
                best.insert(k, (nd, n.clone()));
                store.push(n);
                heap.push(Reverse((nd, store.len() - 1)));
            }
        }
    }
    best
}

/// One cube and one link with a free end (1C1L, the thesis' Case 2 pair):
/// the link can roam over the cube's faces, the cube can never move (a
/// step far away keeps the goal open to the parity invariant).
const ONE_CUBE_ONE_LINK: &str = r#"
mu = 0.5
duration = 2.0
margins = false
[start]
cubes = [[0, 0, 0]]
[[start.links]]
a = [0, 0, 1]
j2 = [1, 0, 1]
b = [2, 0, 1]
na = [0, 0, -1]
nb = [0, 0, -1]
attached = [true, false]
[terrain]
step = { x = 50, height = 2 }
[goal]
kind = "height"
height = 2
"#;

#[test]
fn exhaustive_search_of_a_finite_space_expands_its_brute_force_reach() {
    let p: PlanProblem = toml::from_str(ONE_CUBE_ONE_LINK).unwrap();
    let reach = brute_force(&p, true, u32::MAX);
    let geometric = brute_force(&p, false, u32::MAX);
    // Some of the free link's swings tip the lone cube.
    assert!(reach.len() < geometric.len());
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::NoPlan);
    assert_eq!(r.search.nodes_expanded, reach.len());
    assert_eq!(r.lower_bound, None);
    assert_eq!(r.certificate, None);
    // Without the step, no support is high enough: proved before search.
    let mut flat = p.clone();
    flat.terrain.step = None;
    let r = plan(&flat).unwrap();
    assert_eq!(r.outcome, Outcome::NoPlan);
    assert_eq!(r.search.nodes_expanded, 0);
    assert!(r.certificate.is_some());
}

#[test]
fn optimal_plans_match_brute_force_on_small_targets() {
    for (file, horizon, every) in [("3l3c-detour.toml", 3, 23)] {
        let mut p = load(file);
        p.margins = false;
        let reach = brute_force(&p, true, horizon);
        let mut targets: Vec<_> = reach.values().collect();
        targets.sort_by_key(|(d, c)| (*d, format!("{c:?}")));
        let picked: Vec<_> = targets
            .iter()
            .enumerate()
            .filter(|(i, (d, _))| *d <= 1 || i % every == 0)
            .map(|(_, t)| *t)
            .collect();
        assert!(picked.len() >= 10 && picked.iter().any(|(d, _)| *d >= 3));
        for (d, c) in picked {
            p.goal = Goal::Target {
                configuration: c.clone(),
            };
            let r = plan(&p).unwrap();
            assert_eq!(r.outcome, Outcome::Solved, "target {c:?}");
            assert!(r.optimal && r.executable);
            assert_eq!(r.total_rotations, *d, "target {c:?}");
            assert_eq!(r.lower_bound, Some(*d as f64));
            let end = r.moves.last().map_or(&p.start, |m| &m.after);
            assert_eq!(end.canonical(), c.canonical());
        }
    }
}

#[test]
fn shortest_plan_is_not_executable_so_the_planner_takes_a_longer_one() {
    let p = load("3l3c-detour.toml");
    let Goal::Target { configuration } = &p.goal else {
        unreachable!()
    };
    let geometric = brute_force(&p, false, 4);
    assert_eq!(
        geometric[&configuration.canonical()].0,
        3,
        "3 rotations without stability"
    );
    let stable = brute_force(&p, true, 4);
    assert_eq!(stable[&configuration.canonical()].0, 4);
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Solved);
    assert_eq!(r.total_rotations, 4);
    assert!(r.optimal && r.executable);
    assert!(r.search.rejected_unstable > 0);
    for m in &r.moves {
        if let Some(s) = &m.stability {
            assert!(s.executable && s.unstable_instants == 0 && s.unknown_instants == 0);
        }
    }
    // The margins are bisected on the plan's own moves: at μ_min and at
    // T_min every move is executable, just below them one is not.
    let g = r.margins.unwrap();
    assert!(g.mu_min > 0.0 && g.mu_min < p.mu && g.duration_min < 2.0);
    let settings = p.settings().unwrap();
    let ok = |mu: f64, t: f64| {
        let mut from = p.start.clone();
        let mut all = true;
        for m in &r.moves {
            if let Some(rot) = steadfast_plan::moves::rotation(&from, &m.step) {
                let s = steadfast_plan::MoveSettings { mu, ..settings };
                all &= certify(&motion_scenario(&from, &p.terrain, &rot, t, &s))
                    .unwrap()
                    .executable;
            }
            from = m.after.clone();
        }
        all
    };
    assert!(ok(g.mu_min, 2.0) && !ok(g.mu_min - 2.0 * g.mu_tolerance - 1e-9, 2.0));
    assert!(
        ok(0.5, g.duration_min) && !ok(0.5, g.duration_min - 2.0 * g.duration_tolerance - 1e-9)
    );
}

#[test]
fn exported_rotations_end_where_the_lattice_move_puts_the_cubes() {
    let p = load("3l3c-detour.toml");
    let r = plan(&p).unwrap();
    let d = 0.06;
    for m in r.moves.iter().filter(|m| m.rotations > 0) {
        let sc: &MotionScenario = m.scenario.as_ref().unwrap();
        // Through TOML, as `--export` writes it.
        let sc: MotionScenario = toml::from_str(&toml::to_string(sc).unwrap()).unwrap();
        let model = sc.build().unwrap();
        let mut ws = model.workspace();
        let t_f = model.grid().time(model.grid().len() - 1).unwrap();
        let poses = model.body_poses(&mut ws, t_f).unwrap();
        let cubes: Vec<_> = poses
            .iter()
            .filter(|b| (b.mass - 0.205).abs() < 1e-12)
            .collect();
        let mut centres: Vec<[i64; 3]> = cubes
            .iter()
            .map(|b| {
                let v = b.center.map(|x| x / d - 0.5);
                for x in v {
                    assert!((x - x.round()).abs() < 1e-9, "off the lattice: {v:?}");
                }
                v.map(|x| x.round() as i64)
            })
            .collect();
        let mut expected: Vec<[i64; 3]> = m.after.cubes.iter().map(|c| c.map(i64::from)).collect();
        centres.sort_unstable();
        expected.sort_unstable();
        assert_eq!(centres, expected, "move {:?}", m.step);
    }
}

#[test]
fn a_node_limit_is_reported_with_a_proved_lower_bound() {
    let mut p = load("3l3c-detour.toml");
    p.limits.max_nodes = 3;
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::NodeLimit);
    assert!(!r.optimal && !r.executable && r.moves.is_empty());
    let bound = r.lower_bound.unwrap();
    assert!(bound <= 4.0, "the optimum is 4, the bound {bound}");
    assert_eq!(r.search.nodes_expanded, 3);
}

#[test]
fn an_open_list_limit_is_reported() {
    let mut p = load("3l3c-detour.toml");
    p.limits.max_open = 2;
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::OpenLimit);
    assert!(r.lower_bound.unwrap() <= 4.0);
}

#[test]
fn bad_problems_name_the_field() {
    let base = load("3l3c-detour.toml");
    type Edit = Box<dyn Fn(&mut PlanProblem)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|p| p.start.links[0].j2 = [5, 5, 5]),
            "start.links[0]",
        ),
        (
            Box::new(|p| p.start.links[0].na = [0, 1, 0]),
            "start.links[0]",
        ),
        (
            Box::new(|p| p.start.links[0].attached = [false, false]),
            "start",
        ),
        (Box::new(|p| p.start.cubes[1] = [0, 0, 0]), "start.cubes[1]"),
        (
            Box::new(|p| p.start.cubes[0] = [0, 0, -1]),
            "start.cubes[0]",
        ),
        (Box::new(|p| p.mu = f64::NAN), "mu"),
        (Box::new(|p| p.mu = -0.1), "mu"),
        (Box::new(|p| p.duration = Some(0.0)), "duration"),
        (Box::new(|p| p.duration = None), "duration"),
        (Box::new(|p| p.limits.max_nodes = 0), "limits.max_nodes"),
        (
            Box::new(|p| p.limits.max_open = usize::MAX),
            "limits.max_open",
        ),
        (
            Box::new(|p| p.limits.max_seconds = -1.0),
            "limits.max_seconds",
        ),
        (Box::new(|p| p.max_turns = 3), "max_turns"),
        (Box::new(|p| p.steps_per_turn = 0), "steps_per_turn"),
        (Box::new(|p| p.start.cubes = vec![[0, 0, 0]; 30]), "start"),
        (
            Box::new(|p| p.start.tops = vec![[0, 0, 1]; 3]),
            "start.tops",
        ),
        (
            Box::new(|p| {
                let mut c = p.start.clone();
                c.tops = vec![[0, 0, 1]; 3];
                p.goal = Goal::Target { configuration: c };
            }),
            "goal.configuration.tops",
        ),
        (
            Box::new(|p| {
                p.goal = Goal::Target {
                    configuration: Configuration {
                        cubes: vec![[0, 0, 0]],
                        links: vec![],
                        tops: vec![],
                    },
                }
            }),
            "goal.configuration",
        ),
    ];
    for (edit, field) in cases {
        let mut p = base.clone();
        edit(&mut p);
        let e = plan(&p).unwrap_err();
        assert_eq!(e.field(), field, "{e}");
    }
}

#[test]
fn least_time_picks_per_move_the_fastest_executable_duration() {
    let mut p = load("3l3c-detour.toml");
    p.objective = steadfast_plan::Objective::Time;
    p.duration = None;
    p.durations = Some(vec![2.0, 0.5]);
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Solved);
    assert!(r.optimal && r.executable);
    assert!((r.cost.unwrap() - r.total_duration).abs() < 1e-12);
    let settings = p.settings().unwrap();
    let mut from = p.start.clone();
    for m in &r.moves {
        if let Some(rot) = steadfast_plan::moves::rotation(&from, &m.step) {
            let t = m.duration / m.rotations as f64;
            assert!(t == 0.5 || t == 2.0);
            // A slower move is only taken where the fast one is not executable.
            if t == 2.0 {
                let fast = certify(&motion_scenario(&from, &p.terrain, &rot, 0.5, &settings));
                assert!(!fast.unwrap().executable);
            }
        }
        from = m.after.clone();
    }
    // No plan can be faster than four 90° turns (the stable optimum) at
    // the fastest T.
    assert!(r.total_duration >= 4.0 * 0.5 - 1e-12);
}

/// A small deterministic generator (no dependency): xorshift64*.
fn next(state: &mut u64) -> u64 {
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    state.wrapping_mul(0x2545_f491_4f6c_dd1d)
}

#[test]
fn every_move_keeps_each_cubes_cell_parity() {
    use steadfast_plan::parity::{parity, signature};
    let mut checked = 0usize;
    for (file, seed) in [
        ("3l3c-translate.toml", 1u64),
        ("4l4c-step-2d.toml", 2),
        ("3l3c-detour.toml", 3),
    ] {
        let p = load(file);
        let start = signature(&p.start);
        let mut rng = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        // Random walks over the geometric move set: every successor of
        // every state visited is checked, cube by cube (labels survive a
        // move: `apply` keeps the order).
        for _ in 0..8 {
            let mut c = p.start.clone();
            for _ in 0..60 {
                let next_states = successors(&c, &p.terrain, 2);
                assert!(!next_states.is_empty());
                for (m, n, _) in &next_states {
                    for (a, b) in c.cubes.iter().zip(&n.cubes) {
                        assert_eq!(parity(*a), parity(*b), "{file}: {m:?} from {c:?}");
                    }
                    assert_eq!(signature(n), start);
                    checked += 1;
                }
                let k = (next(&mut rng) % next_states.len() as u64) as usize;
                c = next_states[k].1.clone();
            }
        }
    }
    assert!(checked > 10_000, "{checked} moves checked");
}

#[test]
fn a_step_of_odd_height_is_proved_unclimbable_on_the_lattice_without_search() {
    // On the lattice; off it the same step is climbed (tests/off_lattice.rs).
    let mut p = load("4l4c-step.toml");
    p.off_lattice = false;
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::NoPlan);
    assert_eq!(r.lower_bound, None);
    assert_eq!(r.search.nodes_expanded, 0);
    assert!(r.certificate.unwrap().contains("parity"));
    // A translation by an odd number of cells, likewise.
    let mut t = load("3l3c-translate.toml");
    t.goal = Goal::Translate { cells: 3, rise: 0 };
    let r = plan(&t).unwrap();
    assert_eq!(r.outcome, Outcome::NoPlan);
    assert!(r.certificate.is_some());
    // The same start, unchanged, is reachable by an even translation: the
    // invariant rules out nothing it should not.
    t.goal = Goal::Translate { cells: 4, rise: 0 };
    assert!(steadfast_plan::parity::unreachable(&t).is_none());
    let step2 = load("4l4c-step-2d.toml");
    assert!(steadfast_plan::parity::unreachable(&step2).is_none());
}

/// Two cubes and one link beside a step of height 2d: the smallest climb.
const TINY_CLIMB: &str = r#"
mu = 0.5
duration = 2.0
margins = false
[terrain]
step = { x = 3, height = 2 }
[start]
cubes = [[0, 0, 0], [2, 0, 0]]
[[start.links]]
a = [0, 0, 1]
j2 = [1, 0, 1]
b = [2, 0, 1]
na = [0, 0, -1]
nb = [0, 0, -1]
[goal]
kind = "height"
height = 2
"#;

/// The last leg of the 4L4C climb of a step of height 2d (the
/// configuration 13 rotations into the plan the guided pass finds): small
/// enough for brute force.
const LAST_LEG_OF_THE_CLIMB: &str = r#"
mu = 0.5
duration = 2.0
margins = false
[terrain]
step = { x = 7, height = 2 }
[start]
cubes = [[8, 0, 4], [8, 0, 2], [6, 2, 2], [6, 0, 0]]
[[start.links]]
a = [8, 0, 3]
j2 = [7, 0, 3]
b = [8, 0, 3]
na = [0, 0, 1]
nb = [0, 0, -1]
attached = [true, true]
[[start.links]]
a = [8, 1, 2]
j2 = [7, 1, 2]
b = [7, 2, 2]
na = [0, -1, 0]
nb = [-1, 0, 0]
attached = [true, true]
[[start.links]]
a = [6, 1, 2]
j2 = [6, 1, 1]
b = [6, 0, 1]
na = [0, 1, 0]
nb = [0, 0, -1]
attached = [true, true]
[[start.links]]
a = [10, -1, 4]
j2 = [9, -1, 4]
b = [8, -1, 4]
na = [0, 1, 0]
nb = [0, 1, 0]
attached = [false, true]
[goal]
kind = "height"
height = 2
"#;

#[test]
fn guided_plans_and_their_proof_match_brute_force_on_height_goals() {
    for (text, horizon) in [(LAST_LEG_OF_THE_CLIMB, 3u32), (TINY_CLIMB, 6)] {
        let p: PlanProblem = toml::from_str(text).unwrap();
        let Goal::Height { height, .. } = p.goal else {
            unreachable!()
        };
        let reach = brute_force(&p, true, horizon);
        let optimum = reach
            .values()
            .filter(|(_, c)| c.cubes.iter().all(|q| q[2] >= height))
            .map(|(d, _)| *d)
            .min();
        let r = plan(&p).unwrap();
        match optimum {
            Some(d) => {
                // The guided pass holds a plan, the A* pass proves the
                // optimum (or finds it).
                assert_eq!(r.outcome, Outcome::Solved);
                assert!(r.optimal && r.executable);
                assert_eq!(r.total_rotations, d);
                assert_eq!(r.lower_bound, Some(d as f64));
                let end = r.moves.last().map_or(&p.start, |m| &m.after);
                assert!(end.cubes.iter().all(|q| q[2] >= height));
            }
            None => {
                // Nothing within the horizon: no plan cheaper than it.
                assert!(r.total_rotations > horizon || r.outcome == Outcome::NoPlan);
                if let Some(b) = r.lower_bound {
                    assert!(b <= r.total_rotations.max(horizon + 1) as f64);
                }
            }
        }
    }
}

#[test]
fn one_turn_moves_no_cube_farther_than_the_reach_bound() {
    use steadfast_plan::search::reach_per_turn;
    let mut checked = 0usize;
    for (file, seed) in [
        ("3l3c-translate.toml", 11u64),
        ("4l4c-step-2d.toml", 12),
        ("3l3c-detour.toml", 13),
    ] {
        let p = load(file);
        let reach = reach_per_turn(&p.start);
        let mut rng = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        for _ in 0..8 {
            let mut c = p.start.clone();
            for _ in 0..60 {
                let next_states = successors(&c, &p.terrain, 2);
                for (m, n, _) in &next_states {
                    for (a, b) in c.cubes.iter().zip(&n.cubes) {
                        let l1: i32 = (0..3).map(|i| (a[i] - b[i]).abs()).sum();
                        assert!(
                            l1 <= reach * m.rotations() as i32,
                            "{file}: {m:?} moves a cube {l1} cells (reach {reach})"
                        );
                    }
                    checked += 1;
                }
                let k = (next(&mut rng) % next_states.len() as u64) as usize;
                c = next_states[k].1.clone();
            }
        }
    }
    assert!(checked > 10_000, "{checked} moves checked");
}

#[test]
fn height_heuristic_is_consistent_on_every_successor_of_random_walks() {
    use steadfast_plan::search::height_heuristic;
    use steadfast_plan::Objective;
    let step_2d = std::fs::read_to_string(format!("{ROOT}4l4c-step-2d.toml")).unwrap();
    let faces_up = std::fs::read_to_string(format!("{ROOT}4l4c-step-2d-faces-up.toml")).unwrap();
    let mut checked = 0usize;
    let mut support_bound_above_one = 0usize;
    for (text, seed) in [
        (step_2d.as_str(), 21u64),
        (TINY_CLIMB, 22),
        (LAST_LEG_OF_THE_CLIMB, 23),
        (faces_up.as_str(), 24),
    ] {
        for objective in [Objective::Rotations, Objective::Moves, Objective::Time] {
            // With `same_faces_up`, the walks carry every cube's top face.
            let mut p: PlanProblem = toml::from_str::<PlanProblem>(text).unwrap().tracked();
            p.objective = objective;
            p.max_turns = 2;
            let t = 0.75;
            let cost = |turns: u32| match objective {
                Objective::Rotations => turns as f64,
                Objective::Moves => 1.0,
                Objective::Time => turns as f64 * t,
            };
            let mut rng = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
            for _ in 0..6 {
                let mut c = p.start.clone();
                for _ in 0..40 {
                    let hu = height_heuristic(&c, &p, t);
                    if hu > cost(1) {
                        support_bound_above_one += 1;
                    }
                    let next_states = successors(&c, &p.terrain, p.max_turns);
                    for (m, n, _) in &next_states {
                        let c_uv = if m.rotations() > 0 {
                            cost(m.rotations())
                        } else {
                            0.0
                        };
                        let hv = height_heuristic(n, &p, t);
                        assert!(
                            hu <= c_uv + hv + 1e-12,
                            "h(u) = {hu} > {c_uv} + h(v) = {hv}: {m:?} from {c:?}"
                        );
                        checked += 1;
                    }
                    let k = (next(&mut rng) % next_states.len() as u64) as usize;
                    c = next_states[k].1.clone();
                }
            }
        }
    }
    assert!(checked > 10_000, "{checked} moves checked");
    // The support bound is at work (the displacement bound alone is one
    // move on all of these walks).
    assert!(support_bound_above_one > 0);
}

#[test]
fn height_heuristic_never_exceeds_the_brute_force_optimum() {
    use steadfast_plan::search::height_heuristic;
    for (text, horizon) in [(LAST_LEG_OF_THE_CLIMB, 3u32), (TINY_CLIMB, 6)] {
        let p: PlanProblem = toml::from_str(text).unwrap();
        let Goal::Height { height, .. } = p.goal else {
            unreachable!()
        };
        let t = p.duration.unwrap();
        // Geometric reach (no motion check): its optimum is the smallest,
        // the strictest test of admissibility.
        let reach = brute_force(&p, false, horizon);
        let optimum = reach
            .values()
            .filter(|(_, c)| c.cubes.iter().all(|q| q[2] >= height))
            .map(|(d, _)| *d)
            .min();
        let h = height_heuristic(&p.start, &p, t);
        match optimum {
            Some(d) => assert!(h <= d as f64, "h(start) = {h} > optimum {d}"),
            None => assert!(h <= (horizon + 1) as f64),
        }
        // Every configuration within the horizon: the bound from the start
        // through it, g + h, never exceeds a plan's cost through it when the
        // configuration is itself a goal (h = 0 there).
        for (_, c) in reach.values() {
            if c.cubes.iter().all(|q| q[2] >= height) {
                assert_eq!(height_heuristic(c, &p, t), 0.0);
            }
        }
    }
    // The 2d climb's start: no cube on the step top, so two rotations at
    // least (the displacement bound alone gives one).
    let p = load("4l4c-step-2d.toml");
    assert_eq!(height_heuristic(&p.start, &p, 2.0), 2.0);
}

/// Distance from q to the nearest edge of the convex hull of `points`
/// (positive inside), by a hull of the test's own (monotone chain).
fn hull_depth(points: &[[f64; 2]], q: [f64; 2]) -> f64 {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    p.dedup();
    let turn = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &x in iter {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], x) <= 1e-15
            {
                hull.pop();
            }
            hull.push(x);
        }
        hull.pop();
    }
    (0..hull.len())
        .map(|k| {
            let (a, b) = (hull[k], hull[(k + 1) % hull.len()]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            turn(a, b, q) / len
        })
        .fold(f64::INFINITY, f64::min)
}

/// Between moves the joints are at rest and nothing pushes sideways, so the
/// equilibrium region of each state is its support polygon: the CoM depth
/// the plan reports is the CoM's distance to that polygon's nearest edge.
#[test]
fn com_depth_of_each_state_is_its_distance_to_the_support_polygon_edge() {
    let p = load("3l3c-detour.toml");
    let r = plan(&p).unwrap();
    assert!(r.executable);
    let mut states = 0;
    for m in &r.moves {
        let (Some(d), Some(sc)) = (m.com_depth, &m.scenario) else {
            assert!(m.scenario.is_none(), "a rotation without its CoM depth");
            continue;
        };
        let model = sc.build().unwrap();
        let mut ws = model.workspace();
        let end = model.grid().t_f();
        for (t, depth) in [(0.0, d.before), (end, d.after)] {
            let loads = model.loads_at(&mut ws, t).unwrap();
            let frames = model.problem().contacts().frames();
            assert!(frames.iter().all(|f| f.normal == [0.0, 0.0, 1.0]));
            let points: Vec<[f64; 2]> = frames
                .iter()
                .map(|f| [f.position[0], f.position[1]])
                .collect();
            let c = loads.center_of_mass;
            let want = hull_depth(&points, [c[0], c[1]]);
            let got = depth.expect("a polygon region at a resting state");
            assert!(
                got > 0.0,
                "a resting state's CoM on or beyond its region's edge"
            );
            assert!(
                (got - want).abs() <= 1e-9 * model.problem().contacts().length(),
                "depth {got} m, support polygon says {want} m"
            );
            // At rest on flat ground nothing loads the contacts sideways:
            // the guaranteed region is the equilibrium region, and so is
            // the CoM's depth in it.
            let g = if t == 0.0 {
                d.guaranteed_before
            } else {
                d.guaranteed_after
            };
            assert_eq!(g, Some(got), "guaranteed depth at t = {t}");
            states += 1;
        }
    }
    assert!(states >= 8, "only {states} states");
}

/// Each cube's tracked face after every move of `moves`, replayed with a
/// float rotation matrix (Rodrigues) about each rotation's axis, not with
/// the lattice quarter turns the planner applies.
fn replay_tops(p: &PlanProblem, moves: &[steadfast_plan::PlannedMove]) -> Vec<Vec<[f64; 3]>> {
    let mut c = p.start.clone();
    let mut tops: Vec<[f64; 3]> = vec![[0.0, 0.0, 1.0]; c.cubes.len()];
    let mut out = Vec::new();
    for m in moves {
        if let Some(r) = steadfast_plan::moves::rotation(&c, &m.step) {
            let k = r.axis.map(f64::from);
            let (s, co) = r.angle().sin_cos();
            for (i, t) in tops.iter_mut().enumerate() {
                if !r.moving[i] {
                    continue;
                }
                let v = *t;
                let kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
                let kxv = [
                    k[1] * v[2] - k[2] * v[1],
                    k[2] * v[0] - k[0] * v[2],
                    k[0] * v[1] - k[1] * v[0],
                ];
                *t = std::array::from_fn(|j| v[j] * co + kxv[j] * s + k[j] * kv * (1.0 - co));
            }
        }
        c = m.after.clone();
        out.push(tops.clone());
    }
    out
}

fn all_up(tops: &[[f64; 3]]) -> bool {
    tops.iter().all(|t| (t[2] - 1.0).abs() < 1e-9)
}

/// The planner's tracked faces (`after.tops`) equal the float replay after
/// every move, and the replay ends with every face up.
fn assert_faces_replayed_up(p: &PlanProblem, r: &steadfast_plan::PlanResult) {
    let replay = replay_tops(p, &r.moves);
    for (m, tops) in r.moves.iter().zip(&replay) {
        assert_eq!(m.after.tops.len(), tops.len());
        for (lattice, float) in m.after.tops.iter().zip(tops) {
            for j in 0..3 {
                assert!((f64::from(lattice[j]) - float[j]).abs() < 1e-9, "{m:?}");
            }
        }
    }
    // No move at all: the start, every face up.
    assert!(replay.last().is_none_or(|t| all_up(t)));
}

#[test]
fn keeping_the_faces_up_makes_the_3l3c_translation_two_rotations_longer() {
    let p = load("3l3c-translate-faces-up.toml");
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Solved);
    assert!(r.optimal && r.executable);
    assert_eq!(r.total_rotations, 12);
    assert_faces_replayed_up(&p, &r);
    let end = &r.moves.last().unwrap().after;
    assert_eq!(
        end.canonical(),
        p.tracked().start.translated(4, 0).canonical()
    );
    // Without the requirement the optimum is 10 rotations, and it leaves a
    // cube with its start top face elsewhere.
    let mut plain = p.clone();
    plain.same_faces_up = false;
    plain.margins = false;
    let r0 = plan(&plain).unwrap();
    assert!(r0.optimal && r0.executable);
    assert_eq!(r0.total_rotations, 10);
    assert!(r0.moves.iter().all(|m| m.after.tops.is_empty()));
    assert!(!all_up(replay_tops(&plain, &r0.moves).last().unwrap()));
}

#[test]
fn the_4l4c_climb_with_the_same_faces_up_ends_on_the_step_with_every_start_top_face_up() {
    let mut p = load("4l4c-step-2d-faces-up.toml");
    p.margins = false;
    // The guided pass finds its plan after 24 296 expansions; a node limit
    // (not a clock) stops the A* that follows, so the figures are the same
    // on every machine.
    p.limits.max_nodes = 30_000;
    p.limits.max_seconds = 3600.0;
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Found);
    assert!(r.executable);
    assert_eq!(r.total_rotations, 21);
    assert_eq!(r.search.guided_nodes, 24_296);
    assert!(r.lower_bound.is_some_and(|b| b <= 21.0));
    assert_faces_replayed_up(&p, &r);
    for m in &r.moves {
        assert!(steadfast_plan::constraints::connected(&m.after), "{m:?}");
    }
    let end = &r.moves.last().unwrap().after;
    assert!(end.cubes.iter().all(|q| q[2] >= 2), "{end:?}");
}

#[test]
fn faces_up_optima_match_brute_force_over_tracked_states() {
    let mut p = load("3l3c-detour.toml");
    p.margins = false;
    p.same_faces_up = true;
    let tracked = p.tracked();
    let reach = brute_force(&tracked, true, 3);
    let plain: HashMap<_, _> = brute_force(&load("3l3c-detour.toml"), true, 3);
    let mut targets: Vec<_> = reach.values().filter(|(_, c)| c.faces_up()).collect();
    targets.sort_by_key(|(d, c)| (*d, format!("{c:?}")));
    let mut dearer = 0;
    for (i, (d, c)) in targets.iter().enumerate() {
        if *d > 1 && i % 7 != 0 {
            continue;
        }
        let mut bare = c.clone();
        bare.tops.clear();
        if plain.get(&bare.canonical()).is_some_and(|(d0, _)| d0 < d) {
            dearer += 1;
        }
        p.goal = Goal::Target {
            configuration: bare,
        };
        let r = plan(&p).unwrap();
        assert_eq!(r.outcome, Outcome::Solved, "target {c:?}");
        assert!(r.optimal && r.executable);
        assert_eq!(r.total_rotations, *d, "target {c:?}");
        assert_faces_replayed_up(&p, &r);
    }
    // Some targets cost more with the faces up than without.
    assert!(dearer > 0, "{} targets", targets.len());
}

#[test]
fn the_least_time_search_with_simultaneous_moves_keeps_the_faces_up() {
    // Its sequential first stage solves the tracked problem as it is: the
    // planner's own `tops` are not refused as a problem file's would be.
    let mut p = load("3l3c-detour.toml");
    p.objective = steadfast_plan::Objective::Time;
    p.duration = None;
    p.durations = Some(vec![1.0, 2.0]);
    p.simultaneous = true;
    p.same_faces_up = true;
    let r = plan(&p).unwrap();
    assert!(r.executable, "{:?}", r.outcome);
    let s = r.schedule.as_ref().unwrap();
    assert!(s.executable && s.total_time <= s.sequential_time, "{s:?}");
    let end = &s.moves.last().unwrap().after;
    assert_eq!(end.tops.len(), end.cubes.len());
    assert!(end.faces_up(), "{end:?}");
    let Goal::Target { configuration } = p.tracked().goal else {
        panic!("a target")
    };
    assert_eq!(end.canonical(), configuration.canonical());
}

//! Plans replayed in the real geometry, apart from the planner's lattice:
//! every rotation's exported motion scenario is posed by the engine's
//! forward kinematics (§5.2.1) on a grid fine enough that no point of any
//! body moves more than half of a stated ε between two poses, and at every
//! pose
//! - no two bodies (cubes d³, sub-links d_l1 × d_l2 × d_l3, §5.1.2)
//!   interpenetrate by more than ε, by a separating-axis test of the tests' own (tests/common),
//!   the two sub-links of one link excepted (they meet at J2);
//! - no body enters the ground or the step by more than ε;
//! - every attached end is on a cube face: the cube's centre lies one d
//!   beyond the end's joint along the connector, which is normal to one of
//!   the cube's faces, within ε.
//!
//! In every state no face carries two attached ends, and the plan ends at
//! its goal.

mod common;

use common::{check_pose, load, sweep, tree_poses, Box3};
use steadfast_plan::lattice::Configuration;
use steadfast_plan::moves::rotation;
use steadfast_plan::simultaneous::StepKind;
use steadfast_plan::{plan, scenario_parts, Goal, Move, PlanProblem, PlanResult, StepScenario};

/// The part (cube i, or sub-link n_cubes + 2l + s) behind each posed body.
fn posed(model: &steadfast::motion::MotionModel, parts: &[usize], t: f64) -> Vec<(usize, Box3)> {
    let mut ws = model.workspace();
    let poses = model.body_poses(&mut ws, t).unwrap();
    assert_eq!(poses.len(), parts.len());
    let mut out: Vec<(usize, Box3)> = parts
        .iter()
        .zip(&poses)
        .map(|(&p, b)| (p, Box3::from_pose(b)))
        .collect();
    out.sort_by_key(|(p, _)| *p);
    out
}

/// The plan's end `c` meets the goal of `p`.
fn assert_goal(p: &PlanProblem, c: &Configuration) {
    match &p.goal {
        Goal::Height { height, .. } => assert!(c.cubes.iter().all(|q| q[2] >= *height)),
        Goal::Translate { cells, rise } => assert_eq!(
            c.canonical(),
            p.tracked().start.translated(*cells, *rise).canonical()
        ),
        Goal::Target { .. } => {
            let Goal::Target { configuration } = p.tracked().goal else {
                unreachable!()
            };
            assert_eq!(c.canonical(), configuration.canonical());
        }
    }
}

/// No face of `c` carries two attached ends.
fn assert_one_end_per_face(c: &Configuration, what: &str) {
    let mut faces = Vec::new();
    for l in &c.links {
        for end in 0..2 {
            if l.attached[end] {
                let face = (l.faces()[end], [l.na, l.nb][end]);
                assert!(!faces.contains(&face), "{what}: two ends on {face:?}");
                faces.push(face);
            }
        }
    }
}

/// The whole replay of plan `r` of problem `p`; returns the poses checked.
fn replay(file: &str, p: &PlanProblem, r: &PlanResult) -> usize {
    assert!(r.executable);
    let mut c = p.start.clone();
    let mut checked = 0;
    for (k, m) in r.moves.iter().enumerate() {
        assert_one_end_per_face(&m.after, &format!("{file}, move {k}"));
        let Some(rot) = rotation(&c, &m.step) else {
            c = m.after.clone();
            continue;
        };
        let sc = m.scenario.as_ref().expect("a rotation's scenario");
        let model = sc.build().unwrap();
        let [passive, active] = scenario_parts(&c, &rot);
        let parts: Vec<usize> = passive.into_iter().chain(active).collect();
        let times: Vec<f64> = model.grid().times().collect();
        checked += sweep(
            &times,
            |t| posed(&model, &parts, t),
            |bodies, t| check_pose(&c, p, bodies, &format!("{file}, move {k} at t = {t}")),
        );
        c = m.after.clone();
    }
    assert_goal(p, &c);
    checked
}

/// The replay of a plan's schedule (simultaneous moves): a single
/// rotation posed as in [`replay`], a simultaneous move by the engine's
/// tree (each body carried by its URDF link); returns the poses checked.
fn replay_schedule(file: &str, p: &PlanProblem, r: &PlanResult) -> usize {
    let s = r.schedule.as_ref().expect("a schedule");
    assert!(s.executable);
    let mut c = p.tracked().start;
    let mut checked = 0;
    for (k, m) in s.moves.iter().enumerate() {
        assert_one_end_per_face(&m.after, &format!("{file}, step {k}"));
        let what = |t: f64| format!("{file}, step {k} at t = {t}");
        match (&m.kind, &m.scenario) {
            (StepKind::Rotate, Some(StepScenario::Chain(sc))) => {
                let j = &m.joints[0];
                let turns = ((j.to - j.from) / 90.0).round() as i32;
                let step = Move::Rotate {
                    link: j.link,
                    joint: j.joint,
                    turns,
                    side: j.side,
                };
                let rot = rotation(&c, &step).expect("the rotation of the step");
                let model = sc.build().unwrap();
                let [passive, active] = scenario_parts(&c, &rot);
                let parts: Vec<usize> = passive.into_iter().chain(active).collect();
                let times: Vec<f64> = model.grid().times().collect();
                checked += sweep(
                    &times,
                    |t| posed(&model, &parts, t),
                    |bodies, t| check_pose(&c, p, bodies, &what(t)),
                );
            }
            (StepKind::Simultaneous, Some(StepScenario::Tree(sc, urdf))) => {
                let model = sc.build(urdf).unwrap();
                let times: Vec<f64> = model.grid().times().collect();
                checked += sweep(
                    &times,
                    |t| tree_poses(&model, &c, t),
                    |bodies, t| check_pose(&c, p, bodies, &what(t)),
                );
            }
            (StepKind::Attach | StepKind::Detach, None) => {}
            other => panic!("{file}, step {k}: {:?} with {}", other.0, other.1.is_some()),
        }
        c = m.after.clone();
    }
    assert_goal(p, &c);
    checked
}

#[test]
fn simultaneous_schedules_replay_without_interpenetration_and_with_every_end_on_a_face() {
    // Merged from the sequential plan, and searched for least time.
    for file in [
        "3l3c-translate-simultaneous.toml",
        "3l3c-translate-time.toml",
    ] {
        let mut p = load(file);
        p.margins = false;
        let r = plan(&p).unwrap();
        let s = r.schedule.as_ref().unwrap();
        assert!(s.simultaneous_moves >= 2, "{file}");
        let poses = replay_schedule(file, &p, &r);
        assert!(poses > 100 * s.moves.len(), "{file}: {poses} poses");
    }
}

#[test]
fn the_shipped_plans_replay_without_interpenetration_and_with_every_end_on_a_face() {
    for (file, nodes) in [
        ("3l3c-detour.toml", None),
        ("3l3c-translate.toml", None),
        ("3l3c-translate-faces-up.toml", None),
        // The guided pass's plan (1 141 expansions), not A*'s bound.
        ("4l4c-step-2d.toml", Some(1_200)),
    ] {
        let mut p = load(file);
        p.margins = false;
        if let Some(n) = nodes {
            p.limits.max_nodes = n;
            p.limits.max_seconds = 3600.0;
        }
        let r = plan(&p).unwrap();
        let poses = replay(file, &p, &r);
        assert!(
            poses > 100 * r.total_rotations as usize,
            "{file}: {poses} poses"
        );
    }
}

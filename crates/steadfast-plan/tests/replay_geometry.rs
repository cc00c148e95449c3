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

use common::{check_pose, load, sweep, Box3};
use steadfast_plan::moves::rotation;
use steadfast_plan::{plan, scenario_parts, Goal, PlanProblem, PlanResult};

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

/// The whole replay of plan `r` of problem `p`; returns the poses checked.
fn replay(file: &str, p: &PlanProblem, r: &PlanResult) -> usize {
    assert!(r.executable);
    let mut c = p.start.clone();
    let mut checked = 0;
    for (k, m) in r.moves.iter().enumerate() {
        // No face carries two attached ends.
        let mut faces = Vec::new();
        for l in &m.after.links {
            for end in 0..2 {
                if l.attached[end] {
                    let face = (l.faces()[end], [l.na, l.nb][end]);
                    assert!(
                        !faces.contains(&face),
                        "{file}, move {k}: two ends on {face:?}"
                    );
                    faces.push(face);
                }
            }
        }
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
    match &p.goal {
        Goal::Height { height } => assert!(c.cubes.iter().all(|q| q[2] >= *height)),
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
    checked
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

//! Plans onto a step of height d off the lattice (src/pose_search.rs),
//! replayed apart from the planner: every motion's URDF tree is read back
//! from its text and posed by the engine's forward kinematics on a grid
//! fine enough that no point moves more than ε/2 between poses, and at
//! every pose no two bodies interpenetrate, none enters the ground or the
//! step, and every attached end sits on a cube face (tests/common); each
//! motion ends where the plan says, each state is one connected graph with
//! one end per face, and the goal's cubes end with their bottoms on the
//! step top, which no lattice plan reaches.

mod common;

use common::{check_pose_ends, load, sweep, tree_poses_of, Box3, EPS};
use steadfast::icubes::CUBE_EDGE;
use steadfast_plan::certify::certify_model;
use steadfast_plan::pose_moves::PoseMove;
use steadfast_plan::poses::PoseConfiguration;
use steadfast_plan::{configuration_bodies, plan, Goal, Outcome};

fn attached_ends(c: &PoseConfiguration) -> Vec<(usize, usize)> {
    c.links
        .iter()
        .enumerate()
        .flat_map(|(l, k)| (0..2).filter(|&e| k.attached[e]).map(move |e| (l, e)))
        .collect()
}

/// No face carries two attached ends: two ends on one face share their
/// joint point and connector direction (a folded link's two ends share the
/// point, facing opposite ways).
fn assert_one_end_per_face(c: &PoseConfiguration, what: &str) {
    let ends: Vec<[f64; 6]> = attached_ends(c)
        .into_iter()
        .map(|(l, e)| {
            let (p, n) = (c.links[l].joints[2 * e], c.links[l].normals[e]);
            [p[0], p[1], p[2], n[0], n[1], n[2]]
        })
        .collect();
    for (i, a) in ends.iter().enumerate() {
        for b in &ends[i + 1..] {
            let gap = (0..6).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt();
            assert!(gap > 1e-3, "{what}: two ends on one face at {a:?}");
        }
    }
}

/// The replay of the off-lattice plan of `file`; returns the cubes that
/// end on the step top and the motions that are tilts.
fn replay(file: &str) -> (usize, usize) {
    let p = load(file);
    assert!(p.off_lattice);
    let Goal::Height { cubes, .. } = p.goal else {
        panic!("a height goal")
    };
    let wanted = cubes.unwrap_or(p.start.cubes.len());
    let r = plan(&p).unwrap();
    assert_eq!(r.outcome, Outcome::Solved);
    assert!(r.executable);
    let pl = r.off_lattice.expect("the plan off the lattice");
    let nc = p.start.cubes.len();
    let mut c = PoseConfiguration::from(&p.start);
    let (mut checked, mut tilts) = (0, 0);
    for (k, m) in pl.moves.iter().enumerate() {
        let what = |t: f64| format!("move {} at t = {t}", k + 1);
        assert!(m.after.connected(), "move {}: the group splits", k + 1);
        assert_one_end_per_face(&m.after, &format!("move {}", k + 1));
        match (&m.scenario, m.step) {
            (Some(sc), _) => {
                let model = sc.build(&m.urdf).unwrap();
                assert!(certify_model(&model).unwrap().executable);
                let bodies = c.bodies();
                let ends = attached_ends(&c);
                let times: Vec<f64> = model.grid().times().collect();
                checked += sweep(
                    &times,
                    |t| tree_poses_of(&model, &bodies, nc, t),
                    |posed, t| check_pose_ends(nc, &ends, &p, posed, &what(t)),
                );
                // It ends where the plan says.
                let end = tree_poses_of(&model, &bodies, nc, *times.last().unwrap());
                let planned = m.after.bodies();
                for (part, b) in &end {
                    let q = planned[*part].center_of_mass;
                    let gap = (0..3).map(|i| (b.c[i] - q[i]).powi(2)).sum::<f64>().sqrt();
                    assert!(gap < 1e-9, "move {}: part {part} ends {gap} m off", k + 1);
                }
                tilts += usize::from(matches!(m.step, PoseMove::Tilt { .. }));
            }
            (None, PoseMove::Attach { .. } | PoseMove::Detach { .. }) => {
                assert_eq!(m.after.cubes, c.cubes, "move {}: nothing moves", k + 1);
            }
            (None, other) => panic!("move {}: {other:?} without its motion", k + 1),
        }
        c = m.after.clone();
    }
    // The goal's cubes with their bottoms on the step top, whole.
    let s = p.terrain.step.unwrap();
    let posed: Vec<Box3> = c.bodies()[..nc]
        .iter()
        .map(|b| Box3 {
            c: b.center_of_mass,
            h: [CUBE_EDGE / 2.0; 3],
            u: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        })
        .collect();
    let on_top = posed
        .iter()
        .filter(|b| {
            (b.c[2] - b.h[2] - f64::from(s.height) * CUBE_EDGE).abs() < EPS
                && b.c[0] - b.h[0] >= f64::from(s.x) * CUBE_EDGE - EPS
        })
        .count();
    assert!(on_top >= wanted, "{file}: {on_top} cubes on the step top");
    assert!(checked > 100, "{file}: {checked} poses checked");
    assert_eq!(
        pl.motions,
        pl.moves.iter().filter(|m| m.scenario.is_some()).count()
    );
    (on_top, tilts)
}

#[test]
fn the_4l4c_group_climbs_the_step_of_height_d_off_the_lattice() {
    let (on_top, tilts) = replay("4l4c-step.toml");
    assert_eq!(on_top, 4);
    // A tilt leaves the lattice: without one no cube reaches z = 1.
    assert!(tilts >= 4, "{tilts} tilts");
}

#[test]
fn a_4l4c_cube_reaches_the_top_of_the_step_of_height_d_off_the_lattice() {
    let (on_top, tilts) = replay("4l4c-step-off-lattice.toml");
    assert!(on_top >= 1);
    assert!(tilts >= 1);
}

#[test]
fn a_lattice_configuration_off_the_lattice_has_the_same_bodies() {
    let p = load("4l4c-step-first-cube.toml");
    let off = PoseConfiguration::from(&p.start).bodies();
    let on = configuration_bodies(&p.start);
    assert_eq!(off, on);
}

#[test]
fn off_lattice_refuses_what_it_does_not_plan_naming_the_field() {
    for (field, set) in [
        (
            "simultaneous",
            (|p| p.simultaneous = true) as fn(&mut steadfast_plan::PlanProblem),
        ),
        ("same_faces_up", |p| p.same_faces_up = true),
        ("finish_with_tilt", |p| p.finish_with_tilt = true),
    ] {
        let mut p = load("4l4c-step.toml");
        set(&mut p);
        let e = plan(&p).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
    let mut p = load("3l3c-translate.toml");
    p.off_lattice = true;
    let e = plan(&p).unwrap_err().to_string();
    assert!(e.contains("terrain.step"), "{e}");
    // A count of cubes asks for the off-lattice search, and a possible one.
    let mut p = load("4l4c-step-off-lattice.toml");
    p.off_lattice = false;
    assert!(plan(&p).unwrap_err().to_string().contains("goal.cubes"));
    p.off_lattice = true;
    p.goal = Goal::Height {
        height: 1,
        cubes: Some(5),
    };
    assert!(plan(&p).unwrap_err().to_string().contains("goal.cubes"));
}

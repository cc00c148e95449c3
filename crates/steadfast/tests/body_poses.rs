//! Body poses (forward kinematics of §5.2.1) against the Newton–Euler state:
//! the mass-weighted mean of each system's posed bodies is that system's
//! mass centre P_k (eq. 5.19), rotations stay proper, and the passive bodies
//! stay where the scenario put them, at every instant of every thesis case.

use crate::motion_support;

use nalgebra::{Matrix3, Vector3};
use steadfast::dynamics::{BodySystemId, NewtonEulerWorkspace};
use steadfast::motion::{MotionModel, MotionWorkspace};

fn chain_state(ws: &MotionWorkspace) -> &NewtonEulerWorkspace {
    match ws {
        MotionWorkspace::BodySystems(w) => w,
        #[allow(unreachable_patterns)]
        _ => panic!("an I-Cubes model"),
    }
}

fn check_instant(name: &str, model: &MotionModel, ws: &mut MotionWorkspace, t: f64) {
    let poses = model.body_poses(ws, t).unwrap();
    let spec = motion_support::scenario(name).robot;
    let passive: Vec<_> = poses
        .iter()
        .filter(|p| p.system == BodySystemId::Passive)
        .collect();
    assert_eq!(passive.len(), spec.passive.bodies.len(), "{name}");
    for (p, b) in passive.iter().zip(&spec.passive.bodies) {
        assert_eq!(
            p.center, b.center_of_mass,
            "{name}: passive bodies do not move"
        );
    }
    for k in 0..model.joint_count() {
        let bodies: Vec<_> = poses
            .iter()
            .filter(|p| p.system == BodySystemId::Active { index: k })
            .collect();
        assert_eq!(bodies.len(), spec.active[k].bodies.len(), "{name}");
        let m: f64 = bodies.iter().map(|p| p.mass).sum();
        let g = bodies
            .iter()
            .map(|p| Vector3::from(p.center) * p.mass)
            .sum::<Vector3<f64>>()
            / m;
        let com = chain_state(ws).link(k).unwrap().com;
        assert!((g - com).norm() < 1e-12, "{name} t = {t}: {g} vs {com}");
        for p in &bodies {
            let r = Matrix3::from_fn(|i, j| p.rotation[i][j]);
            assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-12);
            assert!((r.determinant() - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn posed_bodies_reproduce_each_systems_mass_centre() {
    for name in motion_support::CASES {
        let model = motion_support::scenario(name).build().unwrap();
        let mut ws = model.workspace();
        let t_f = model.grid().t_f();
        for i in 0..=20 {
            check_instant(name, &model, &mut ws, t_f * i as f64 / 20.0);
        }
    }
}

#[test]
fn case3_link_bodies_turn_rigidly_about_the_joint_axis() {
    // Case 3 (§6.5): θ_2 goes from q(0) to q(t_f) about u_3^(1) through
    // O_2 = P_01, so every active body's centre and axes turn by exactly
    // that angle about that axis; the passive bodies stay put.
    let model = motion_support::scenario("case3-2c1l.toml").build().unwrap();
    let mut ws = model.workspace();
    let t_f = model.grid().t_f();
    let turn = model.trajectories()[0].eval(t_f).q - model.trajectories()[0].eval(0.0).q;
    let start = model.body_poses(&mut ws, 0.0).unwrap();
    let end = model.body_poses(&mut ws, t_f).unwrap();
    let o = Vector3::from(model.chain().unwrap().passive_origin());
    let axis = nalgebra::Unit::new_normalize(chain_state(&ws).link(0).unwrap().axis);
    let r = nalgebra::Rotation3::from_axis_angle(&axis, turn);
    let mut active = 0;
    for (a, b) in start.iter().zip(&end) {
        if a.system == BodySystemId::Passive {
            assert_eq!(a, b);
            continue;
        }
        active += 1;
        let expected = o + r * (Vector3::from(a.center) - o);
        assert!((expected - Vector3::from(b.center)).norm() < 1e-12);
        let (ra, rb) = (
            Matrix3::from_fn(|i, j| a.rotation[i][j]),
            Matrix3::from_fn(|i, j| b.rotation[i][j]),
        );
        assert!((r.matrix() * ra - rb).norm() < 1e-12);
    }
    assert!(active > 0 && turn.abs() > 1.0);
}

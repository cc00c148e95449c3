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

/// A URDF link whose collision geometry is one box is drawn as that box:
/// the link frame carries the box's own origin and rotation; a link with a
/// cylinder, or with two shapes, has no box to draw.
#[cfg(feature = "urdf")]
#[test]
fn a_urdf_links_one_collision_box_is_posed_by_its_frame() {
    use steadfast::urdf::UrdfMotionScenario;
    let urdf = r#"<?xml version="1.0"?>
<robot name="boxes">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="turn" type="continuous">
    <origin xyz="0.1 0 0.1" rpy="0 0 0.2"/>
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0.05 0 0.02"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0.05 0 0.02" rpy="0.3 0 0"/><geometry><box size="0.1 0.02 0.04"/></geometry></collision>
  </link>
  <joint name="roller_mount" type="fixed">
    <origin xyz="0.1 0 0"/><parent link="arm"/><child link="roller"/>
  </joint>
  <link name="roller">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><cylinder radius="0.01" length="0.02"/></geometry></collision>
  </link>
  <joint name="pair_mount" type="fixed">
    <origin xyz="-0.1 0 0.1"/><parent link="base"/><child link="pair"/>
  </joint>
  <link name="pair">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
  </link>
</robot>
"#;
    let doc = r#"{"robot": {"urdf": "boxes.urdf"},
        "motion": {"turn": {"kind": "quintic", "q0": 0.0, "qf": 1.0, "t_f": 1.0}},
        "discretisation": {"h": 0.1, "t_f": 1.0}, "mu": 0.5, "contacts": "geometry"}"#;
    let sc: UrdfMotionScenario = serde_json::from_str(doc).unwrap();
    let model = sc.build(urdf).unwrap();
    let mut ws = model.workspace();
    let rz = |a: f64| Matrix3::new(a.cos(), -a.sin(), 0.0, a.sin(), a.cos(), 0.0, 0.0, 0.0, 1.0);
    let rx = |a: f64| Matrix3::new(1.0, 0.0, 0.0, 0.0, a.cos(), -a.sin(), 0.0, a.sin(), a.cos());
    for t in [0.0, 0.4, 1.0] {
        let mut q = [0.0];
        model.joint_angles(t, &mut q);
        let poses = model.link_poses(&mut ws, t).unwrap();
        let by = |n: &str| poses.iter().find(|p| p.name == n).unwrap();
        let base = by("base").collision_box.unwrap();
        assert_eq!(
            (base.dims, base.center),
            ([0.3, 0.2, 0.1], [0.0, 0.0, 0.05])
        );
        let frame = rz(0.2 + q[0]);
        let want_c = Vector3::new(0.1, 0.0, 0.1) + frame * Vector3::new(0.05, 0.0, 0.02);
        let want_r = frame * rx(0.3);
        let arm = by("arm").collision_box.unwrap();
        assert_eq!(arm.dims, [0.1, 0.02, 0.04]);
        for i in 0..3 {
            assert!(
                (arm.center[i] - want_c[i]).abs() < 1e-12,
                "t {t}: {:?}",
                arm.center
            );
            for j in 0..3 {
                assert!((arm.rotation[i][j] - want_r[(i, j)]).abs() < 1e-12, "t {t}");
            }
        }
        assert_eq!(by("roller").collision_box, None, "a cylinder");
        assert_eq!(by("pair").collision_box, None, "two shapes");
    }
}

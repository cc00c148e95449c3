//! Bad URDF input is an error naming the joint or link and its URDF line,
//! never a panic or a silent default; the contacts from geometry for each
//! shape kind.
#![cfg(feature = "urdf")]

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use steadfast::dynamics::TrajectorySpec;
use steadfast::motion::DiscretisationSpec;
use steadfast::urdf::{
    ground_contacts, CollisionShape, Shape, UrdfContactsSpec, UrdfMotionScenario, UrdfRobot,
    UrdfRobotSpec, CIRCLE_VERTICES,
};

/// A two-link robot: a base box on the ground and an arm on joint `j1`.
fn robot(joint: &str, extra: &str) -> String {
    format!(
        r#"<robot name="two">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="j1" type="{joint}">
    <origin xyz="0 0 0.1"/>
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    {extra}
  </joint>
</robot>
"#
    )
}

fn scenario(motion: &[&str]) -> UrdfMotionScenario {
    let motion: BTreeMap<String, TrajectorySpec> = motion
        .iter()
        .map(|n| {
            (
                n.to_string(),
                TrajectorySpec::Quintic {
                    q0: 0.0,
                    qf: 1.0,
                    t_f: 1.0,
                },
            )
        })
        .collect();
    UrdfMotionScenario {
        name: None,
        description: None,
        robot: UrdfRobotSpec {
            urdf: "two.urdf".into(),
            base_xyz: [0.0; 3],
            base_rpy: [0.0; 3],
            gravity: 9.81,
            posture: Default::default(),
            base: Default::default(),
        },
        motion,
        discretisation: DiscretisationSpec {
            h: Some(0.1),
            n_d: None,
            t_f: None,
        },
        mu: 0.5,
        friction: "pyramid:4".parse().unwrap(),
        contacts: UrdfContactsSpec::Geometry,
        contact_tolerance: 1e-6,
        h_s: None,
        stance_tolerance: None,
    }
}

fn err(text: &str) -> String {
    UrdfRobot::parse(text).unwrap_err().to_string()
}

#[test]
fn the_two_link_robot_builds_with_its_four_base_corners() {
    let m = scenario(&["j1"]).build(&robot("revolute", "")).unwrap();
    assert_eq!(m.joint_names(), ["j1"]);
    assert_eq!(m.problem().contacts().len(), 4);
}

#[test]
fn unsupported_joint_types_name_the_joint_and_its_line() {
    for kind in ["floating", "planar"] {
        let e = err(&robot(kind, ""));
        assert!(e.contains("joint \"j1\" (line 9)"), "{e}");
        assert!(e.contains(&format!("`{kind}` is not supported")), "{e}");
    }
}

#[test]
fn mimic_is_an_error_not_ignored() {
    let e = err(&robot("revolute", r#"<mimic joint="j0"/>"#));
    assert!(
        e.contains("joint \"j1\" (line 9)") && e.contains("<mimic>"),
        "{e}"
    );
}

#[test]
fn a_missing_link_two_roots_and_two_parents_are_errors() {
    let text = robot("revolute", "").replace(r#"<child link="arm"/>"#, r#"<child link="hand"/>"#);
    assert!(
        err(&text).contains("child link \"hand\" does not exist"),
        "{}",
        err(&text)
    );
    let text = robot("revolute", "").replace("<joint name=\"j1\"", "<joint name=\"j0\" type=\"fixed\"><parent link=\"arm\"/><child link=\"base\"/></joint>\n  <joint name=\"j1\"");
    let e = err(&text);
    assert!(
        e.contains("root link") || e.contains("already has the parent"),
        "{e}"
    );
    let extra = "<link name=\"loose\"/>\n</robot>";
    let e = err(&robot("revolute", "").replace("</robot>", extra));
    assert!(
        e.contains("more than one root link") && e.contains("link \"loose\" (line 16)"),
        "{e}"
    );
}

#[test]
fn bad_inertials_name_the_link() {
    let e = err(&robot("revolute", "").replacen(
        r#"<mass value="0.2"/>"#,
        r#"<mass value="-0.2"/>"#,
        1,
    ));
    assert!(e.contains("link \"arm\" (line 6): inertial.mass"), "{e}");
    let e = err(&robot("revolute", "").replacen(r#"ixx="0.001""#, r#"ixx="0.01""#, 1));
    assert!(
        e.contains("link \"arm\" (line 6): inertial.inertia") && e.contains("triangle"),
        "{e}"
    );
    let e = err(&robot("revolute", "").replacen(r#"xyz="0.1 0 0""#, r#"xyz="nan 0 0""#, 1));
    assert!(e.contains("link \"arm\" (line 6): inertial.origin"), "{e}");
    let e = err(&robot("revolute", "").replace(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="0 0 0"/>"#));
    assert!(e.contains("joint \"j1\" (line 9): axis"), "{e}");
    let e = err("<robot name=\"x\"><link name=\"a\"></robot>");
    assert!(e.starts_with("urdf: not a valid URDF robot"), "{e}");
}

#[test]
fn trajectories_must_match_the_moving_joints() {
    let text = robot("revolute", "");
    let e = scenario(&[]).build(&text).unwrap_err().to_string();
    assert!(
        e.contains("motion.j1: missing") && e.contains("URDF line 9"),
        "{e}"
    );
    let e = scenario(&["j1", "j9"])
        .build(&text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("motion.j9: is not a joint"), "{e}");
    let e = scenario(&["j1"])
        .build(&robot("fixed", ""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("motion.j1: is a fixed joint"), "{e}");
}

#[test]
fn a_joint_held_by_the_posture_stands_still_and_its_entries_are_checked() {
    let text = robot("revolute", "");
    let mut held = scenario(&[]);
    held.discretisation.t_f = Some(1.0);
    held.robot.posture.insert("j1".into(), 0.7);
    let m = held.build(&text).unwrap();
    // The same robot moved by a quintic from 0.7 to 0.7: the same model.
    let mut moved = scenario(&[]);
    moved.discretisation.t_f = Some(1.0);
    moved.motion.insert(
        "j1".into(),
        TrajectorySpec::Quintic {
            q0: 0.7,
            qf: 0.7,
            t_f: 1.0,
        },
    );
    let n = moved.build(&text).unwrap();
    let (mut wm, mut wn) = (m.workspace(), n.workspace());
    let weight = 1.2 * 9.81;
    for k in 0..=10 {
        let t = k as f64 / 10.0;
        let (a, b) = (
            m.ground_reaction(&mut wm, t).unwrap(),
            n.ground_reaction(&mut wn, t).unwrap(),
        );
        assert_eq!(a, b, "t = {t}");
        // Held still: the ground carries the weight, nothing else.
        assert!((a.force[2] - weight).abs() < 1e-12 * weight, "{a:?}");
        assert!(
            a.force[0].abs() + a.force[1].abs() < 1e-12 * weight,
            "{a:?}"
        );
    }
    let named = |sc: &UrdfMotionScenario| sc.build(&text).unwrap_err().to_string();
    let mut both = scenario(&["j1"]);
    both.robot.posture.insert("j1".into(), 0.7);
    let e = named(&both);
    assert!(
        e.contains("robot.posture.j1: the joint also has a trajectory")
            && e.contains("URDF line 9"),
        "{e}"
    );
    let mut stranger = held.clone();
    stranger.robot.posture.insert("j9".into(), 0.0);
    assert!(
        named(&stranger).contains("robot.posture.j9: is not a joint"),
        "{}",
        named(&stranger)
    );
    let mut nan = held.clone();
    nan.robot.posture.insert("j1".into(), f64::NAN);
    assert!(
        named(&nan).starts_with("robot.posture.j1"),
        "{}",
        named(&nan)
    );
    let e = named(&scenario(&[]));
    assert!(
        e.contains("motion.j1: missing") && e.contains("robot.posture"),
        "{e}"
    );
    let fixed = robot("fixed", "");
    let e = held.build(&fixed).unwrap_err().to_string();
    assert!(e.contains("robot.posture.j1: is a fixed joint"), "{e}");
}

#[test]
fn a_massless_robot_is_an_error() {
    let text = robot("revolute", "")
        .replace(r#"<mass value="1"/>"#, r#"<mass value="0"/>"#)
        .replace(r#"<mass value="0.2"/>"#, r#"<mass value="0"/>"#);
    let e = scenario(&["j1"]).build(&text).unwrap_err().to_string();
    assert!(e.contains("total mass must be positive"), "{e}");
}

#[test]
fn a_base_in_the_ground_or_above_it_or_a_mesh_is_an_error() {
    let mut sc = scenario(&["j1"]);
    sc.robot.base_xyz = [0.0, 0.0, -0.01];
    let e = sc.build(&robot("revolute", "")).unwrap_err().to_string();
    assert!(
        e.contains("contacts: link \"base\": collision[0]") && e.contains("below the ground"),
        "{e}"
    );
    sc.robot.base_xyz = [0.0, 0.0, 0.01];
    let e = sc.build(&robot("revolute", "")).unwrap_err().to_string();
    assert!(e.contains("no point lies on the ground"), "{e}");
    let mesh = robot("revolute", "").replace(
        r#"<box size="0.2 0.2 0.1"/>"#,
        r#"<mesh filename="base.stl"/>"#,
    );
    let e = scenario(&["j1"]).build(&mesh).unwrap_err().to_string();
    assert!(e.contains("a mesh gives no contact points"), "{e}");
}

fn shape(rotation: Matrix3<f64>, z: f64, geometry: Shape) -> CollisionShape {
    CollisionShape {
        rotation,
        translation: Vector3::new(0.0, 0.0, z),
        geometry,
    }
}

#[test]
fn cylinders_and_spheres_give_their_ground_points() {
    let id = Matrix3::identity();
    let up = ground_contacts(
        "b",
        &[shape(
            id,
            0.1,
            Shape::Cylinder {
                radius: 0.05,
                length: 0.2,
            },
        )],
        &id,
        &Vector3::zeros(),
        1e-9,
    )
    .unwrap();
    assert_eq!(up.len(), CIRCLE_VERTICES);
    assert!(up
        .iter()
        .all(|p| ((p[0].hypot(p[1])) - 0.05).abs() < 1e-12 && p[2] == 0.0));
    // On its side (axis along x): the segment under it.
    let side = steadfast::urdf::rpy_rotation([0.0, std::f64::consts::FRAC_PI_2, 0.0]);
    let lying = ground_contacts(
        "b",
        &[shape(
            side,
            0.05,
            Shape::Cylinder {
                radius: 0.05,
                length: 0.2,
            },
        )],
        &id,
        &Vector3::zeros(),
        1e-9,
    )
    .unwrap();
    assert_eq!(lying.len(), 2, "{lying:?}");
    assert!((lying[0][0] + 0.1).abs() < 1e-12 && (lying[1][0] - 0.1).abs() < 1e-12);
    let ball = ground_contacts(
        "b",
        &[shape(id, 0.03, Shape::Sphere(0.03))],
        &id,
        &Vector3::zeros(),
        1e-9,
    )
    .unwrap();
    assert_eq!(ball, [[0.0, 0.0, 0.0]]);
}

/// A chain of `n` links on fixed joints, one link and one joint per line
/// (link k on line 2k + 2, joint k on line 2k + 3); `mass(k)` is link k's mass.
fn long_chain(n: usize, mass: impl Fn(usize) -> String) -> String {
    let inertia = r#"<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>"#;
    let mut t = String::from("<robot name=\"chain\">\n");
    for k in 0..n {
        t += &format!(
            "  <link name=\"l{k}\"><inertial><mass value=\"{}\"/>{inertia}</inertial></link>\n",
            mass(k)
        );
        if k > 0 {
            t += &format!(
                "  <joint name='j{k}' type=\"fixed\"><origin xyz=\"0 0 0.01\"/><parent link=\"l{}\"/><child link=\"l{k}\"/></joint>\n",
                k - 1
            );
        } else {
            t += "\n";
        }
    }
    t + "</robot>\n"
}

#[test]
fn line_numbers_in_errors_stay_right_deep_in_a_big_urdf() {
    let n = 3000;
    let ok = long_chain(n, |_| "1".into());
    assert_eq!(UrdfRobot::parse(&ok).unwrap().links.len(), n);
    let bad = long_chain(n, |k| if k == 2717 { "-1".into() } else { "1".into() });
    let e = err(&bad);
    assert!(
        e.starts_with("link \"l2717\" (line 5436): inertial.mass"),
        "{e}"
    );
    // A joint's line (single-quoted name), deep in the file.
    let bad = ok.replace(
        "<joint name='j2999' type=\"fixed\"><origin xyz=\"0 0 0.01\"/>",
        "<joint name='j2999' type=\"fixed\"><origin xyz=\"0 0 nan\"/>",
    );
    assert!(
        err(&bad).starts_with("joint \"j2999\" (line 6001): origin.xyz[2]"),
        "{}",
        err(&bad)
    );
    assert_eq!(steadfast::urdf::line_of(&ok, "joint", "j1500"), Some(3003));
    assert_eq!(steadfast::urdf::line_of(&ok, "link", "l0"), Some(2));
    assert_eq!(steadfast::urdf::line_of(&ok, "link", "j1500"), None);
}

#[test]
fn a_second_link_of_one_name_is_shown_at_its_own_line() {
    let text = robot("revolute", "").replace("</robot>", "<link name=\"arm\"/>\n</robot>");
    let e = err(&text);
    assert!(
        e.contains("link \"arm\" (line 16)") && e.contains("a second link"),
        "{e}"
    );
}

#[test]
fn urdf_numbers_beyond_the_supported_ranges_name_the_element_and_line() {
    let base = robot("revolute", "");
    let cases = [
        // (replace, with, the error's start, its range)
        (
            r#"<mass value="0.2"/>"#,
            r#"<mass value="1e13"/>"#,
            "link \"arm\" (line 6): inertial.mass",
            "[-1e12, 1e12] kg",
        ),
        (
            r#"<mass value="0.2"/>"#,
            r#"<mass value="1e300"/>"#,
            "link \"arm\" (line 6): inertial.mass",
            "[-1e12, 1e12] kg",
        ),
        (
            r#"ixx="0.001""#,
            r#"ixx="1e308""#,
            "link \"arm\" (line 6): inertial.inertia.ixx",
            "[-1e28, 1e28] kg·m²",
        ),
        (
            r#"<origin xyz="0 0 0.1"/>"#,
            r#"<origin xyz="0 1e200 0.1"/>"#,
            "joint \"j1\" (line 9): origin.xyz[1]",
            "[-1e8, 1e8] m",
        ),
        (
            r#"<origin xyz="0.1 0 0"/>"#,
            r#"<origin xyz="1e9 0 0"/>"#,
            "link \"arm\" (line 6): inertial.origin.xyz[0]",
            "[-1e8, 1e8] m",
        ),
        (
            r#"<origin xyz="0 0 0.05"/>"#,
            r#"<origin xyz="0 0 1e9"/>"#,
            "link \"base\" (line 2): collision[0].origin.xyz[2]",
            "[-1e8, 1e8] m",
        ),
        (
            r#"<box size="0.2 0.2 0.1"/>"#,
            r#"<box size="0.2 2e8 0.1"/>"#,
            "link \"base\" (line 2): collision[0].geometry",
            "[-1e8, 1e8] m",
        ),
    ];
    for (from, to, start, range) in cases {
        let text = base.replacen(from, to, 1);
        assert_ne!(text, base, "{from}");
        let e = err(&text);
        assert!(e.starts_with(start) && e.contains(range), "{e}");
    }
    // The largest values in range are accepted.
    let text = base.replacen(r#"<mass value="0.2"/>"#, r#"<mass value="1e12"/>"#, 1);
    assert!(UrdfRobot::parse(&text).is_ok());
}

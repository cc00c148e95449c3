//! Shared helpers of the URDF tests: an I-Cubes body-system chain written
//! as URDF (each body a link on a fixed joint, its orientation Γ^(ai) as the
//! inertial rpy), and the pose algebra it needs.
#![allow(dead_code)]

use std::fmt::Write;

use nalgebra::{Matrix3, Rotation3, Vector3};
use steadfast::dynamics::BodySystemChainSpec;
use steadfast::icubes::{box_centroidal_inertia, Body, BodyInertia};

/// A rigid pose (R, p): x ↦ R x + p.
#[derive(Clone, Copy, Debug)]
pub struct Pose {
    pub r: Matrix3<f64>,
    pub p: Vector3<f64>,
}

impl Pose {
    pub fn identity() -> Self {
        Pose {
            r: Matrix3::identity(),
            p: Vector3::zeros(),
        }
    }
    pub fn rot(r: Matrix3<f64>) -> Self {
        Pose {
            r,
            p: Vector3::zeros(),
        }
    }
    pub fn trans(p: Vector3<f64>) -> Self {
        Pose {
            r: Matrix3::identity(),
            p,
        }
    }
    pub fn then(&self, o: &Pose) -> Pose {
        Pose {
            r: self.r * o.r,
            p: self.p + self.r * o.p,
        }
    }
}

pub fn rot_z(t: f64) -> Matrix3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), t).into_inner()
}

pub fn rot_x(t: f64) -> Matrix3<f64> {
    Rotation3::from_axis_angle(&Vector3::x_axis(), t).into_inner()
}

/// `xyz="…" rpy="…"` of a pose, every number in its round-trip form.
pub fn origin(p: &Pose) -> String {
    let (r, pi, y) = Rotation3::from_matrix_unchecked(p.r).euler_angles();
    format!(
        r#"<origin xyz="{:?} {:?} {:?}" rpy="{r:?} {pi:?} {y:?}"/>"#,
        p.p.x, p.p.y, p.p.z
    )
}

fn body_link(out: &mut String, name: &str, parent: &str, at: &Pose, b: &Body) {
    let j = match &b.inertia {
        BodyInertia::Box { dims } => box_centroidal_inertia(name, b.mass, *dims).unwrap(),
        BodyInertia::PointMass => [0.0; 3],
        BodyInertia::Tensor { .. } => panic!("the catalogue has box inertias"),
    };
    let g = Matrix3::from_fn(|i, k| b.orientation[i][k]);
    let pose = Pose {
        r: g,
        p: Vector3::from(b.center_of_mass),
    };
    let _ = write!(
        out,
        "  <joint name=\"{name}_fixed\" type=\"fixed\">\n    {}\n    <parent link=\"{parent}\"/>\n    <child link=\"{name}\"/>\n  </joint>\n",
        origin(at)
    );
    let _ = write!(
        out,
        "  <link name=\"{name}\">\n    <inertial>\n      {}\n      <mass value=\"{:?}\"/>\n      <inertia ixx=\"{:?}\" ixy=\"0\" ixz=\"0\" iyy=\"{:?}\" iyz=\"0\" izz=\"{:?}\"/>\n    </inertial>\n  </link>\n",
        origin(&pose),
        b.mass,
        j[0],
        j[1],
        j[2]
    );
}

/// The chain as URDF: base link `passive` = F_0 with a collision box per
/// passive cube; moving joint k (named `joint_k`, axis z) carries link
/// `active_k`, whose frame is F_(k−1)·Trans_z(s)·R_z(θ + q), so that
/// F_k = active_k · Trans_x(a) · R_x(α) (the D-H step of §5.1.1).
pub fn chain_urdf(name: &str, spec: &BodySystemChainSpec) -> String {
    let mut out = format!("<?xml version=\"1.0\"?>\n<!-- {name}, generated from the I-Cubes scenario by tests/urdf_icubes.rs -->\n<robot name=\"{name}\">\n  <link name=\"passive\">\n");
    for b in &spec.passive.bodies {
        if let BodyInertia::Box { dims } = b.inertia {
            let _ = write!(
                out,
                "    <collision>\n      <origin xyz=\"{:?} {:?} {:?}\"/>\n      <geometry><box size=\"{:?} {:?} {:?}\"/></geometry>\n    </collision>\n",
                b.center_of_mass[0], b.center_of_mass[1], b.center_of_mass[2], dims[0], dims[1], dims[2]
            );
        }
    }
    out.push_str("  </link>\n");
    for (i, b) in spec.passive.bodies.iter().enumerate() {
        body_link(
            &mut out,
            &format!("passive_body_{i}"),
            "passive",
            &Pose::identity(),
            b,
        );
    }
    let ps = &spec.passive;
    // F_1 in F_0 (eq. 5.10 with P_01).
    let mut x =
        Pose::trans(Vector3::from(ps.origin)).then(&Pose::rot(rot_z(ps.theta) * rot_x(ps.alpha)));
    let mut parent = "passive".to_string();
    for (k, a) in spec.active.iter().enumerate() {
        let j = a.joint;
        let at = x
            .then(&Pose::trans(Vector3::new(0.0, 0.0, j.s)))
            .then(&Pose::rot(rot_z(j.theta)));
        let link = format!("active_{}", k + 1);
        let _ = write!(
            out,
            "  <joint name=\"joint_{}\" type=\"continuous\">\n    {}\n    <parent link=\"{parent}\"/>\n    <child link=\"{link}\"/>\n    <axis xyz=\"0 0 1\"/>\n  </joint>\n  <link name=\"{link}\"/>\n",
            k + 1,
            origin(&at)
        );
        x = Pose::trans(Vector3::new(j.a, 0.0, 0.0)).then(&Pose::rot(rot_x(j.alpha)));
        for (i, b) in a.bodies.iter().enumerate() {
            body_link(&mut out, &format!("{link}_body_{i}"), &link, &x, b);
        }
        parent = link;
    }
    out.push_str("</robot>\n");
    out
}

//! A moving base as a tree (`robot.base.kind = "trajectory"`): the URDF's
//! links behind six massless virtual links from F_0, one joint per base
//! coordinate ([`BASE_COORDINATES`]), so that the tree's Newton–Euler
//! recursion (§5.2–5.3) runs unchanged from a root at rest and its root
//! wrench is the ground reaction.

use nalgebra::{Matrix3, Vector3};

use crate::dynamics::kinematic_tree::{rpy_rotation, JointKind, TreeJoint, TreeLink};
use crate::error::{Error, Result};
use crate::urdf::parse::UrdfRobot;

/// The coordinates of a moving base, as `motion` names them, in the order
/// of the virtual joints that carry the base: translations along x, y, z of
/// F_0 (m), then the URDF roll–pitch–yaw angles applied as
/// Rz(yaw) Ry(pitch) Rx(roll) (rad).
pub const BASE_COORDINATES: [&str; 6] = [
    "base_x",
    "base_y",
    "base_z",
    "base_yaw",
    "base_pitch",
    "base_roll",
];

/// The URDF links behind six massless virtual links that carry a moving
/// base ([`BASE_COORDINATES`]): prismatic along x, y, z from `xyz`, then
/// revolute about z, y, x from the fixed rotations of `rpy`, so that at
/// offsets (dx, dy, dz, dψ, dθ, dφ) the base frame is at xyz + (dx, dy, dz)
/// with rotation Rz(ψ + dψ) Ry(θ + dθ) Rx(φ + dφ), the URDF convention.
pub(crate) fn floating_base(
    robot: &UrdfRobot,
    xyz: [f64; 3],
    rpy: [f64; 3],
) -> Result<Vec<TreeLink>> {
    let n = BASE_COORDINATES.len();
    if let Some(j) = robot
        .links
        .iter()
        .filter_map(|l| l.joint.as_ref())
        .find(|j| BASE_COORDINATES.contains(&j.name.as_str()))
    {
        return Err(Error::invalid(
            format!("robot.urdf: joint \"{}\"", j.name),
            "its name is that of a base coordinate of a moving base: rename it",
        ));
    }
    let axes = [
        Vector3::x(),
        Vector3::y(),
        Vector3::z(),
        Vector3::z(),
        Vector3::y(),
        Vector3::x(),
    ];
    let fixed = [
        Matrix3::identity(),
        Matrix3::identity(),
        Matrix3::identity(),
        rpy_rotation([0.0, 0.0, rpy[2]]),
        rpy_rotation([0.0, rpy[1], 0.0]),
        rpy_rotation([rpy[0], 0.0, 0.0]),
    ];
    let joint = |k: usize| TreeJoint {
        name: BASE_COORDINATES[k].to_string(),
        kind: if k < 3 {
            JointKind::Prismatic
        } else {
            JointKind::Continuous
        },
        parent: k,
        rotation: fixed[k],
        translation: if k == 0 {
            Vector3::from(xyz)
        } else {
            Vector3::zeros()
        },
        axis: axes[k],
        coordinate: None,
    };
    let massless = |name: String, joint: Option<TreeJoint>| TreeLink {
        name,
        joint,
        mass: 0.0,
        com: Vector3::zeros(),
        inertia: Matrix3::zeros(),
    };
    let mut links = Vec::with_capacity(robot.links.len() + n);
    links.push(massless("world".into(), None));
    for (k, name) in BASE_COORDINATES[..n - 1].iter().enumerate() {
        links.push(massless(format!("({name})"), Some(joint(k))));
    }
    for (i, l) in robot.links.iter().enumerate() {
        let mut l = l.clone();
        l.joint = Some(match l.joint {
            None if i == 0 => joint(n - 1),
            Some(mut j) => {
                j.parent += n;
                j
            }
            None => {
                return Err(Error::invalid(
                    "robot.urdf",
                    "a link other than the base has no joint",
                ))
            }
        });
        links.push(l);
    }
    Ok(links)
}

//! A kinematic tree of rigid links and its ground loads by the recursive
//! Newton–Euler formulation: the thesis' §5.2–5.3 scheme (forward
//! recursion of ω_k, α_k, a_k, eqs. 5.10–5.23; backward recursion of the
//! forces and moments, eqs. 5.24–5.31) generalised from one serial chain of
//! revolute joints to a tree with revolute, continuous, prismatic and fixed
//! joints, as the thesis suggests for "other types of modular robots" (§7).
//!
//! The base link rests on the ground (ω = α = a = 0). Everything is computed
//! in F_0, and the backward recursion sums each link's inertial wrench about
//! O_0 into its parent, so the wrench a joint carries is the sum over its
//! subtree and the base's is the ground load (F_R, M_O) of eqs. (5.24),
//! (5.28). [`KinematicTree`] is the immutable model; [`TreeWorkspace`] holds
//! the per-instant state, so evaluating an instant never allocates.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use crate::dynamics::trajectory::{check_joint_state, joint_state_in_range, joint_states_at};
use crate::dynamics::{JointState, LinkState, Trajectory};
use crate::error::{bounded, finite, Error, Result, MAX_MASS};
use crate::loads::GroundReaction;

/// How a joint moves its child link relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation q about the axis (URDF `revolute`; limits are not checked).
    Revolute,
    /// Rotation q about the axis without limits (URDF `continuous`).
    Continuous,
    /// Translation q along the axis (URDF `prismatic`).
    Prismatic,
    /// No motion (URDF `fixed`).
    Fixed,
}

impl JointKind {
    /// True for the joints that take a trajectory.
    pub fn is_moving(&self) -> bool {
        !matches!(self, JointKind::Fixed)
    }
}

/// The joint that carries a link: its frame at q = 0 relative to the parent
/// link's frame, and its axis in that joint frame (a unit vector).
#[derive(Clone, Debug, PartialEq)]
pub struct TreeJoint {
    /// The joint's name.
    pub name: String,
    /// Its kind.
    pub kind: JointKind,
    /// The parent link (index into [`KinematicTree::links`]).
    pub parent: usize,
    /// Rotation of the joint frame in the parent link frame.
    pub rotation: Matrix3<f64>,
    /// Origin of the joint frame in the parent link frame, m.
    pub translation: Vector3<f64>,
    /// The unit axis in the joint frame (unused for a fixed joint).
    pub axis: Vector3<f64>,
    /// Index of the joint among the moving joints (trajectory order), if it
    /// moves.
    pub coordinate: Option<usize>,
}

/// A rigid link: mass m_k, mass centre and centroidal inertia in its frame.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeLink {
    /// The link's name.
    pub name: String,
    /// The joint from its parent; `None` for the base.
    pub joint: Option<TreeJoint>,
    /// m_k, kg (≥ 0; a massless link carries no inertia).
    pub mass: f64,
    /// The mass centre in the link frame, m.
    pub com: Vector3<f64>,
    /// The centroidal inertia in the link frame, kg·m².
    pub inertia: Matrix3<f64>,
}

/// The immutable tree: links in topological order (every parent before its
/// children), link 0 the base, which rests on the ground with its frame at
/// `base_rotation`, `base_translation` in F_0.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicTree {
    links: Vec<TreeLink>,
    joint_names: Vec<String>,
    base_rotation: Matrix3<f64>,
    base_translation: Vector3<f64>,
    gravity: f64,
}

/// Reusable per-instant storage for a [`KinematicTree`].
#[derive(Clone, Debug, PartialEq)]
pub struct TreeWorkspace {
    links: Vec<LinkState>,
    joints: Vec<JointState>,
}

impl TreeWorkspace {
    /// The state of link `k` after the last evaluation.
    pub fn link(&self, k: usize) -> Option<&LinkState> {
        self.links.get(k)
    }
}

/// The rotation by `angle` about the unit `axis`.
pub(crate) fn axis_rotation(axis: &Vector3<f64>, angle: f64) -> Matrix3<f64> {
    Rotation3::from_axis_angle(&Unit::new_unchecked(*axis), angle).into_inner()
}

/// The URDF roll–pitch–yaw rotation Rz(y) Ry(p) Rx(r).
pub fn rpy_rotation(rpy: [f64; 3]) -> Matrix3<f64> {
    Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]).into_inner()
}

/// The URDF roll, pitch, yaw of the unit quaternion (w, x, y, z), the
/// inverse of [`rpy_rotation`] (any non-zero length is normalised). An error
/// in words for a zero or non-finite quaternion, and within 1e-6 of pitch
/// ±90°, where roll and yaw are not defined apart.
pub fn rpy_from_quaternion(q: [f64; 4]) -> std::result::Result<[f64; 3], String> {
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(n.is_finite() && n > 0.0) {
        return Err(format!("the quaternion {q:?} has no direction"));
    }
    let u = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        q[0], q[1], q[2], q[3],
    ));
    let (roll, pitch, yaw) = u.euler_angles();
    if pitch.cos() < 1e-6 {
        return Err(format!(
            "pitch {pitch} rad is at ±90°, where roll and yaw are not defined apart: give base_roll, base_pitch, base_yaw"
        ));
    }
    Ok([roll, pitch, yaw])
}

impl KinematicTree {
    /// Checks the links (topological order, base first, one base) and builds
    /// the model; the moving joints are numbered in link order.
    pub fn new(
        mut links: Vec<TreeLink>,
        base_rotation: Matrix3<f64>,
        base_translation: Vector3<f64>,
        gravity: f64,
    ) -> Result<Self> {
        let gravity = finite("gravity", gravity)?;
        if links.is_empty() {
            return Err(Error::invalid("links", "needs at least the base link"));
        }
        let mut joint_names = Vec::new();
        let mut total = 0.0;
        for (k, link) in links.iter_mut().enumerate() {
            let field = format!("link \"{}\"", link.name);
            let m = bounded(&format!("{field}.mass"), link.mass, MAX_MASS, " kg")?;
            if m < 0.0 {
                return Err(Error::invalid(
                    format!("{field}.mass"),
                    "must not be negative",
                ));
            }
            total += m;
            match (k, &mut link.joint) {
                (0, Some(_)) => {
                    return Err(Error::invalid(field, "the base link has no parent joint"))
                }
                (0, None) => {}
                (_, None) => return Err(Error::invalid(field, "needs a parent joint")),
                (_, Some(j)) => {
                    if j.parent >= k {
                        return Err(Error::invalid(
                            format!("joint \"{}\"", j.name),
                            "its parent must come before its child (links in tree order)",
                        ));
                    }
                    if j.kind.is_moving() {
                        let n = j.axis.norm();
                        if !(n.is_finite() && n > 1e-12) {
                            return Err(Error::invalid(
                                format!("joint \"{}\".axis", j.name),
                                "must be a non-zero vector",
                            ));
                        }
                        j.axis /= n;
                        j.coordinate = Some(joint_names.len());
                        joint_names.push(j.name.clone());
                    } else {
                        j.coordinate = None;
                    }
                }
            }
        }
        if total <= 0.0 {
            return Err(Error::invalid(
                "links",
                "the total mass must be positive (no <inertial> with a mass?)",
            ));
        }
        Ok(Self {
            links,
            joint_names,
            base_rotation,
            base_translation,
            gravity,
        })
    }

    /// The links, base first, parents before children.
    pub fn links(&self) -> &[TreeLink] {
        &self.links
    }

    /// The names of the moving joints, in trajectory order.
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// Number of moving joints.
    pub fn joint_count(&self) -> usize {
        self.joint_names.len()
    }

    /// g, m/s², along −z of F_0.
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Total mass, kg.
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.mass).sum()
    }

    /// The whole tree's mass centre in F_0 after the last evaluation of
    /// `ws` (each link's mass centre weighted by its mass); `None` for a
    /// massless tree.
    pub fn center_of_mass(&self, ws: &TreeWorkspace) -> Option<[f64; 3]> {
        let mut sum = Vector3::zeros();
        for (l, s) in self.links.iter().zip(&ws.links) {
            sum += s.com * l.mass;
        }
        let m = self.total_mass();
        (m > 0.0).then(|| (sum / m).into())
    }

    /// The base frame in F_0: (rotation, origin).
    pub fn base_pose(&self) -> (Matrix3<f64>, Vector3<f64>) {
        (self.base_rotation, self.base_translation)
    }

    /// A workspace sized for this model.
    pub fn workspace(&self) -> TreeWorkspace {
        TreeWorkspace {
            links: vec![LinkState::default(); self.links.len()],
            joints: vec![JointState::default(); self.joint_count()],
        }
    }

    /// F_R, M_O about O_0: the load the ground applies to the base for the
    /// joint states `joints` (one per moving joint, in trajectory order).
    pub fn ground_loads(
        &self,
        ws: &mut TreeWorkspace,
        joints: &[JointState],
    ) -> Result<GroundReaction> {
        if joints.len() != self.joint_count() || ws.links.len() != self.links.len() {
            return Err(Error::invalid(
                "joints",
                format!(
                    "expected {} joint states (and a workspace of this model)",
                    self.joint_count()
                ),
            ));
        }
        for (k, j) in joints.iter().enumerate() {
            // The common case formats no field names.
            if !joint_state_in_range(j) {
                check_joint_state(&format!("joint \"{}\"", self.joint_names[k]), j)?;
            }
        }
        Ok(self.newton_euler(&mut ws.links, joints))
    }

    /// [`Self::ground_loads`] at time `t` of `motion` (one trajectory per
    /// moving joint).
    pub fn ground_loads_at(
        &self,
        ws: &mut TreeWorkspace,
        motion: &[Trajectory],
        t: f64,
    ) -> Result<GroundReaction> {
        let mut joints = std::mem::take(&mut ws.joints);
        let r = joint_states_at(&mut joints, motion, self.joint_count(), t)
            .and_then(|()| self.ground_loads(ws, &joints));
        ws.joints = joints;
        r
    }

    fn newton_euler(&self, st: &mut [LinkState], joints: &[JointState]) -> GroundReaction {
        let g = Vector3::new(0.0, 0.0, -self.gravity);
        // Forward recursion (cf. eqs. 5.10–5.23): the base is at rest.
        for k in 0..self.links.len() {
            let l = &self.links[k];
            let s = match &l.joint {
                None => LinkState {
                    rotation: self.base_rotation,
                    origin: self.base_translation,
                    ..Default::default()
                },
                Some(j) => {
                    let p = st[j.parent];
                    let q = j.coordinate.map_or(JointState::default(), |c| joints[c]);
                    let frame = p.rotation * j.rotation;
                    let u = frame * j.axis;
                    let mut rotation = frame;
                    let mut r = p.rotation * j.translation;
                    let (mut omega, mut alpha) = (p.omega, p.alpha);
                    // Transport of the parent's motion to the new origin.
                    let mut acc = p.origin_acceleration
                        + p.alpha.cross(&r)
                        + p.omega.cross(&p.omega.cross(&r));
                    match j.kind {
                        JointKind::Revolute | JointKind::Continuous => {
                            rotation = frame * axis_rotation(&j.axis, q.q);
                            omega += u * q.qd;
                            alpha += u * q.qdd + p.omega.cross(&(u * q.qd));
                        }
                        JointKind::Prismatic => {
                            let d = u * q.q;
                            r += d;
                            acc += p.alpha.cross(&d)
                                + p.omega.cross(&p.omega.cross(&d))
                                + p.omega.cross(&(u * q.qd)) * 2.0
                                + u * q.qdd;
                        }
                        JointKind::Fixed => {}
                    }
                    LinkState {
                        rotation,
                        origin: p.origin + r,
                        omega,
                        alpha,
                        origin_acceleration: acc,
                        axis: u,
                        ..Default::default()
                    }
                }
            };
            st[k] = s;
        }
        // Each link's inertial wrench about O_0 (cf. eqs. 5.25, 5.29):
        // F = m (a_G − g), M = G × F + I ω̇ + ω × I ω.
        for (l, s) in self.links.iter().zip(st.iter_mut()) {
            let c = s.rotation * l.com;
            s.com = s.origin + c;
            s.com_acceleration =
                s.origin_acceleration + s.alpha.cross(&c) + s.omega.cross(&s.omega.cross(&c));
            let iw = s.rotation * l.inertia * s.rotation.transpose();
            s.force = (s.com_acceleration - g) * l.mass;
            s.moment = s.com.cross(&s.force) + iw * s.alpha + s.omega.cross(&(iw * s.omega));
        }
        // Backward recursion: every subtree's wrench into its parent, leaves
        // first (children come after their parents).
        for k in (1..self.links.len()).rev() {
            if let Some(j) = &self.links[k].joint {
                let (f, m) = (st[k].force, st[k].moment);
                st[j.parent].force += f;
                st[j.parent].moment += m;
            }
        }
        GroundReaction {
            force: st[0].force.into(),
            moment: st[0].moment.into(),
        }
    }

    /// The generalised force joint `k` (trajectory order) transmits after the
    /// last evaluation of `ws`: the torque about its axis (revolute), or the
    /// force along it (prismatic).
    pub fn joint_effort(&self, ws: &TreeWorkspace, k: usize) -> Option<f64> {
        let (i, l) = self
            .links
            .iter()
            .enumerate()
            .find(|(_, l)| l.joint.as_ref().and_then(|j| j.coordinate) == Some(k))?;
        let s = ws.links.get(i)?;
        let j = l.joint.as_ref()?;
        Some(match j.kind {
            JointKind::Prismatic => s.force.dot(&s.axis),
            _ => (s.moment - s.origin.cross(&s.force)).dot(&s.axis),
        })
    }
}

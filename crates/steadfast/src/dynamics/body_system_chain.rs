//! The passive body system (PBS, fixed to the ground) and a serial chain of
//! active body systems (ABS), each rotating about its joint axis; the ground
//! loads F_R(t), M_O(t) by the recursive Newton–Euler formulation of §5.2–5.3.
//!
//! With one active body system and a = s = 0 this is exactly the thesis'
//! scheme: eqs. (5.10)–(5.23) forward, (5.24)–(5.31) backward. Everything is
//! computed in F_0 (the thesis projects onto F_k; the vectors are the same).
//! [`BodySystemChain`] is the immutable model; [`NewtonEulerWorkspace`]
//! holds the per-instant state, so evaluating an instant never allocates.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::dynamics::denavit_hartenberg::{rot_x, rot_z, DhJoint};
use crate::dynamics::trajectory::{
    check_joint_state, joint_state_in_range, joint_states_at, JointState, Trajectory,
};
use crate::error::{bounded, bounded3, finite, Error, Result, MAX_GRAVITY, MAX_LENGTH};
use crate::icubes::body::{Body, BodyInertia};
use crate::icubes::body_system::RigidBody;
use crate::limits::MAX_ACTIVE_BODY_SYSTEMS;
use crate::loads::GroundReaction;

/// g = 9.81 m/s², the value that reproduces the thesis' printed numbers
/// (e.g. F_Rz = 3.924 N = 0.4 kg × 9.81 in Table 6.2).
pub const THESIS_GRAVITY: f64 = 9.81;

fn thesis_gravity() -> f64 {
    THESIS_GRAVITY
}

/// The passive body system (thesis §5.1): its bodies, with Ḡ_pi^(0) in F_0,
/// and the frame F_1(O_1) fixed to it: O_1 = P_01 and Ĉ^(0,1) from the D-H
/// angles θ_1, α_1 (eq. 5.10).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct PassiveBodySystem {
    /// The passive bodies (G_pi in F_0).
    pub bodies: Vec<Body>,
    /// P̄_01^(0), the origin O_1 of F_1, m.
    pub origin: [f64; 3],
    /// α_1, rad.
    pub alpha: f64,
    /// θ_1, rad (constant: the PBS does not move).
    #[serde(default)]
    pub theta: f64,
}

/// An active body system k (thesis §5.1): the joint J_k that moves it
/// relative to body system k−1 and its bodies with Ḡ_ai^(k) in F_k.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ActiveBodySystem {
    /// J_k: α_k, the constant part of θ_k, and optional a_k, s_k.
    pub joint: DhJoint,
    /// The active bodies (G_ai in F_k).
    pub bodies: Vec<Body>,
}

/// Input of a [`BodySystemChain`]: the thesis inputs I-1 and I-4.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct BodySystemChainSpec {
    /// Body system 1, fixed to the ground.
    pub passive: PassiveBodySystem,
    /// Body systems 2, 3, …, each carried by the one before (the thesis has
    /// exactly one).
    pub active: Vec<ActiveBodySystem>,
    /// g, m/s², along −u_3^(0) (eq. 5.27); 9.81 when omitted.
    #[serde(default = "thesis_gravity")]
    pub gravity: f64,
}

/// One body as given (kept for posing it, `body_poses`), in the frame of its body system (F_0 for the passive
/// system, F_k for active system k).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BodyShape {
    pub(crate) mass: f64,
    pub(crate) center: Vector3<f64>,
    pub(crate) orientation: Matrix3<f64>,
    pub(crate) dims: Option<[f64; 3]>,
}

impl BodyShape {
    /// The shape of a body already checked by [`Body::resolved`].
    pub(crate) fn of(body: &Body) -> Self {
        Self {
            mass: body.mass,
            center: Vector3::from(body.center_of_mass),
            orientation: Matrix3::from_fn(|i, j| body.orientation[i][j]),
            dims: match body.inertia {
                BodyInertia::Box { dims } => Some(dims),
                _ => None,
            },
        }
    }
}

/// One active body system of the model, reduced to a rigid body in F_k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainLink {
    /// The joint J_k.
    pub joint: DhJoint,
    /// m_k, Ḡ_k^(k), Î_k^(k) (eqs. 5.2, 5.5).
    pub body: RigidBody,
    rot_alpha: Matrix3<f64>,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// The immutable model: PBS + serial chain of ABS.
#[derive(Clone, Debug, PartialEq)]
pub struct BodySystemChain {
    passive: RigidBody,
    p01: Vector3<f64>,
    phi1: Matrix3<f64>,
    g1: Vector3<f64>,
    links: Vec<ChainLink>,
    gravity: f64,
    /// The bodies themselves, per body system (passive first), for posing.
    shapes: Vec<Vec<BodyShape>>,
}

/// Kinematic and kinetic state of one moving body at one instant, in F_0
/// (the thesis' quantities before projection onto F_k): an active body
/// system k of a [`BodySystemChain`], or a link of a URDF kinematic tree
/// (`urdf::KinematicTree`, where `force` and `moment` are the wrench the
/// parent applies to the link's whole subtree, the moment about O_0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkState {
    /// Φ̂_k = Ĉ^(0,k) (§5.2.1).
    pub rotation: Matrix3<f64>,
    /// P_Ok, the origin O_k (eq. 5.16).
    pub origin: Vector3<f64>,
    /// ω_k (eq. 5.12).
    pub omega: Vector3<f64>,
    /// α_k (eq. 5.14).
    pub alpha: Vector3<f64>,
    /// a_Ok, the acceleration of O_k (eq. 5.22).
    pub origin_acceleration: Vector3<f64>,
    /// P_k, the mass centre (eq. 5.19).
    pub com: Vector3<f64>,
    /// a_k, the mass-centre acceleration (eq. 5.23).
    pub com_acceleration: Vector3<f64>,
    /// F_(k−1)k, the force of body system k−1 on k at O_(k−1) (eq. 5.25);
    /// in a tree, the parent's force on the subtree (the base's: F_R).
    pub force: Vector3<f64>,
    /// M_(k−1)k, the moment of body system k−1 on k (eq. 5.29); in a tree,
    /// the parent's moment on the subtree about O_0 (the base's: M_O).
    pub moment: Vector3<f64>,
    /// u_3^(k−1), the axis of J_k (in a tree, the joint axis; zero for the
    /// base).
    pub axis: Vector3<f64>,
}

impl Default for LinkState {
    fn default() -> Self {
        Self {
            rotation: Matrix3::identity(),
            origin: Vector3::zeros(),
            omega: Vector3::zeros(),
            alpha: Vector3::zeros(),
            origin_acceleration: Vector3::zeros(),
            com: Vector3::zeros(),
            com_acceleration: Vector3::zeros(),
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
            axis: Vector3::zeros(),
        }
    }
}

/// Reusable per-instant storage for [`BodySystemChain`] (the Data of a
/// Model/Data split): build once with [`BodySystemChain::workspace`].
#[derive(Clone, Debug)]
pub struct NewtonEulerWorkspace {
    links: Vec<LinkState>,
    joints: Vec<JointState>,
}

impl NewtonEulerWorkspace {
    /// The state of active body system `k` (0-based: thesis body system k+2)
    /// after the last evaluation.
    pub fn link(&self, k: usize) -> Option<&LinkState> {
        self.links.get(k)
    }

    /// τ_k = M_(k−1)k · u_3^(k−1), the torque joint J_k transmits, after the
    /// last evaluation (0-based like [`Self::link`]).
    pub fn joint_torque(&self, k: usize) -> Option<f64> {
        self.links.get(k).map(|l| l.moment.dot(&l.axis))
    }
}

impl BodySystemChain {
    /// Checks the spec and reduces every body system to one rigid body.
    pub fn new(spec: &BodySystemChainSpec) -> Result<Self> {
        let gravity = bounded("gravity", spec.gravity, MAX_GRAVITY, " m/s²")?;
        let ps = &spec.passive;
        let passive = RigidBody::combine("passive.bodies", &ps.bodies)?;
        let p01 = Vector3::from(bounded3("passive.origin", ps.origin, MAX_LENGTH, " m")?);
        let phi1 =
            rot_z(finite("passive.theta", ps.theta)?) * rot_x(finite("passive.alpha", ps.alpha)?);
        if spec.active.len() > MAX_ACTIVE_BODY_SYSTEMS {
            return Err(Error::invalid(
                "active",
                format!(
                    "at most {MAX_ACTIVE_BODY_SYSTEMS} active body systems are supported, got {}",
                    spec.active.len()
                ),
            ));
        }
        let mut links = Vec::with_capacity(spec.active.len());
        for (k, a) in spec.active.iter().enumerate() {
            let f = format!("active[{k}].joint");
            let j = a.joint;
            finite(&format!("{f}.alpha"), j.alpha)?;
            finite(&format!("{f}.theta"), j.theta)?;
            bounded(&format!("{f}.a"), j.a, MAX_LENGTH, " m")?;
            bounded(&format!("{f}.s"), j.s, MAX_LENGTH, " m")?;
            let body = RigidBody::combine(&format!("active[{k}].bodies"), &a.bodies)?;
            links.push(ChainLink {
                joint: j,
                body,
                rot_alpha: rot_x(j.alpha),
                com: Vector3::from(body.center_of_mass),
                inertia: Matrix3::from_fn(|r, c| body.inertia[r][c]),
            });
        }
        let shapes = std::iter::once(&ps.bodies)
            .chain(spec.active.iter().map(|a| &a.bodies))
            .map(|bodies| bodies.iter().map(BodyShape::of).collect())
            .collect();
        Ok(Self {
            passive,
            p01,
            phi1,
            g1: Vector3::from(passive.center_of_mass),
            links,
            gravity,
            shapes,
        })
    }

    /// The PBS as one rigid body (Ḡ_1^(0), eq. 5.1; its inertia is the
    /// thesis' "dummy" Î_1: the PBS does not move).
    pub fn passive(&self) -> &RigidBody {
        &self.passive
    }

    /// The active body systems, in chain order.
    pub fn links(&self) -> &[ChainLink] {
        &self.links
    }

    /// P̄_01^(0).
    pub fn passive_origin(&self) -> [f64; 3] {
        self.p01.into()
    }

    /// Φ̂_1 = Ĉ^(0,1), rows.
    pub fn passive_rotation(&self) -> [[f64; 3]; 3] {
        self.phi1.transpose().into()
    }

    /// g, m/s².
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Total mass m_p + Σ m_a, kg.
    pub fn total_mass(&self) -> f64 {
        self.passive.mass + self.links.iter().map(|l| l.body.mass).sum::<f64>()
    }

    /// Number of moving joints.
    pub fn joint_count(&self) -> usize {
        self.links.len()
    }

    /// The whole robot's mass centre in F_0 after the last evaluation of
    /// `ws` (eq. 5.1's Ḡ_1^(0) and each active body system's P_k, eq. 5.19,
    /// weighted by their masses); `None` for a massless robot.
    pub fn center_of_mass(&self, ws: &NewtonEulerWorkspace) -> Option<[f64; 3]> {
        let mut sum = self.g1 * self.passive.mass;
        for (l, s) in self.links.iter().zip(&ws.links) {
            sum += s.com * l.body.mass;
        }
        let m = self.total_mass();
        (m > 0.0).then(|| (sum / m).into())
    }

    pub(crate) fn shapes(&self) -> &[Vec<BodyShape>] {
        &self.shapes
    }

    /// A workspace sized for this model.
    pub fn workspace(&self) -> NewtonEulerWorkspace {
        NewtonEulerWorkspace {
            links: vec![LinkState::default(); self.links.len()],
            joints: vec![JointState::default(); self.links.len()],
        }
    }

    /// F_R = F_01 and M_O = M_01 about O_0 (eqs. 5.24–5.31): the force and
    /// moment the ground applies to the PBS, for the joint states `joints`
    /// (one per active body system). Does not allocate on success.
    pub fn ground_loads(
        &self,
        ws: &mut NewtonEulerWorkspace,
        joints: &[JointState],
    ) -> Result<GroundReaction> {
        if joints.len() != self.links.len() || ws.links.len() != self.links.len() {
            return Err(Error::invalid(
                "joints",
                format!(
                    "expected {} joint states (and a workspace of this model)",
                    self.links.len()
                ),
            ));
        }
        for (k, j) in joints.iter().enumerate() {
            // The common case formats no field names.
            if !joint_state_in_range(j) {
                check_joint_state(&format!("joints[{k}]"), j)?;
            }
        }
        Ok(self.newton_euler(&mut ws.links, joints))
    }

    /// [`Self::ground_loads`] at time `t` of `motion` (one trajectory per
    /// active body system).
    pub fn ground_loads_at(
        &self,
        ws: &mut NewtonEulerWorkspace,
        motion: &[Trajectory],
        t: f64,
    ) -> Result<GroundReaction> {
        let mut joints = std::mem::take(&mut ws.joints);
        let r = joint_states_at(&mut joints, motion, self.links.len(), t)
            .and_then(|()| self.ground_loads(ws, &joints));
        ws.joints = joints;
        r
    }

    fn newton_euler(&self, st: &mut [LinkState], joints: &[JointState]) -> GroundReaction {
        let g = Vector3::new(0.0, 0.0, -self.gravity);
        // Forward recursion (§5.2): PBS at rest, so ω_1 = α_1 = a_O1 = 0.
        let (mut rot, mut origin) = (self.phi1, self.p01);
        let (mut omega, mut alpha, mut acc_o) =
            (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
        for ((s, l), j) in st.iter_mut().zip(&self.links).zip(joints) {
            let z = rot.column(2).into_owned();
            let sz = z * l.joint.s;
            let new_rot = rot * rot_z(l.joint.theta + j.q) * l.rot_alpha;
            let new_omega = omega + z * j.qd;
            let new_alpha = alpha + z * j.qdd + omega.cross(&(z * j.qd));
            let ax = new_rot.column(0) * l.joint.a;
            let new_origin = origin + sz + ax;
            acc_o += alpha.cross(&sz)
                + omega.cross(&omega.cross(&sz))
                + new_alpha.cross(&ax)
                + new_omega.cross(&new_omega.cross(&ax));
            let c = new_rot * l.com;
            *s = LinkState {
                rotation: new_rot,
                origin: new_origin,
                omega: new_omega,
                alpha: new_alpha,
                origin_acceleration: acc_o,
                com: new_origin + c,
                com_acceleration: acc_o
                    + new_alpha.cross(&c)
                    + new_omega.cross(&new_omega.cross(&c)),
                force: Vector3::zeros(),
                moment: Vector3::zeros(),
                axis: z,
            };
            (rot, origin, omega, alpha) = (new_rot, new_origin, new_omega, new_alpha);
        }
        // Backward recursion (§5.3), about each G_k:
        // F_(k−1)k = F_k(k+1) + m_k (a_k − g)                       (5.25)
        // M_(k−1)k = M_k(k+1) − ρ*_k × F_(k−1)k + ρ_k × F_k(k+1)
        //            + Î_k α_k + ω_k × Î_k ω_k                      (5.29)
        // with ρ_k = O_k − G_k, ρ*_k = O_(k−1) − G_k (5.31).
        let (mut f_next, mut m_next) = (Vector3::zeros(), Vector3::zeros());
        for k in (0..st.len()).rev() {
            let o_prev = if k == 0 { self.p01 } else { st[k - 1].origin };
            let l = &self.links[k];
            let s = &mut st[k];
            let iw = s.rotation * l.inertia * s.rotation.transpose();
            let f = f_next + (s.com_acceleration - g) * l.body.mass;
            let m = m_next - (o_prev - s.com).cross(&f)
                + (s.origin - s.com).cross(&f_next)
                + iw * s.alpha
                + s.omega.cross(&(iw * s.omega));
            s.force = f;
            s.moment = m;
            (f_next, m_next) = (f, m);
        }
        // The PBS (body system 1): a_1 = ω_1 = α_1 = 0, ρ*_1 = −G_1,
        // ρ_1 = P_01 − G_1.
        let f01 = f_next - g * self.passive.mass;
        let m01 = m_next + self.g1.cross(&f01) + (self.p01 - self.g1).cross(&f_next);
        GroundReaction {
            force: f01.into(),
            moment: m01.into(),
        }
    }
}

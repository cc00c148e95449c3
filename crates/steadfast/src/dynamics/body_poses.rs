//! Where every body of the robot is at an instant: the forward kinematics of
//! §5.2.1 (Φ̂_k = Ĉ^(0,k), P_Ok, eq. 5.16) applied to each body's mass centre
//! Ḡ_ai^(k) and orientation Γ^(ai) (§5.1.2, input I-4).
//!
//! Newton–Euler only needs each body system reduced to one rigid body; the
//! viewer, the physics cross-check and the planner need the bodies
//! themselves, so [`BodySystemChain`] keeps their shapes and this module
//! poses them from the state the last evaluation left in the workspace.

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use crate::dynamics::body_system_chain::{BodyShape, BodySystemChain, NewtonEulerWorkspace};

/// Which body system a body belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BodySystemId {
    /// The passive body system (thesis body system 1, fixed to the ground).
    Passive,
    /// Active body system `index` (0-based; thesis body system index + 2).
    Active {
        /// 0-based position in the chain.
        index: usize,
    },
}

/// The pose of one body in F_0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct BodyPose {
    /// The body system it belongs to.
    pub system: BodySystemId,
    /// Its index in that system's `bodies` list (0-based).
    pub body: usize,
    /// m_pi or m_ai, kg.
    pub mass: f64,
    /// The mass centre G in F_0, m.
    pub center: [f64; 3],
    /// Ĉ^(0,ai), rows: column j is the body's axis j in F_0.
    pub rotation: [[f64; 3]; 3],
    /// The box edges along the body axes, m, when its inertia is a box.
    pub dims: Option<[f64; 3]>,
}

fn pose(
    system: BodySystemId,
    body: usize,
    s: &BodyShape,
    rot: &Matrix3<f64>,
    origin: &Vector3<f64>,
) -> BodyPose {
    let r = rot * s.orientation;
    BodyPose {
        system,
        body,
        mass: s.mass,
        center: (origin + rot * s.center).into(),
        rotation: std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)])),
        dims: s.dims,
    }
}

impl BodySystemChain {
    /// Every body's pose after the last evaluation of `ws` (e.g. by
    /// [`BodySystemChain::ground_loads`]): passive bodies first, then each
    /// active body system in chain order.
    pub fn body_poses(&self, ws: &NewtonEulerWorkspace) -> Vec<BodyPose> {
        let mut out = Vec::with_capacity(self.shapes().iter().map(Vec::len).sum());
        let (id, origin) = (Matrix3::identity(), Vector3::zeros());
        for (i, s) in self.shapes()[0].iter().enumerate() {
            out.push(pose(BodySystemId::Passive, i, s, &id, &origin));
        }
        for (k, shapes) in self.shapes()[1..].iter().enumerate() {
            let Some(l) = ws.link(k) else { break };
            for (i, s) in shapes.iter().enumerate() {
                out.push(pose(
                    BodySystemId::Active { index: k },
                    i,
                    s,
                    &l.rotation,
                    &l.origin,
                ));
            }
        }
        out
    }
}

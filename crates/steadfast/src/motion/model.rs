//! The motion to be checked, thesis Fig. 6.1: the robot (the I-Cubes model
//! of inputs I-1, I-2, I-4, or a kinematic tree from URDF), one joint motion
//! per moving joint and the time grid (I-3), and the contact problem (I-5)
//! on which every instant is judged.

use crate::contact::{ContactProblem, ContactSet, FrictionModel};
use crate::dynamics::{BodyPose, BodySystemChain, NewtonEulerWorkspace, TimeGrid, Trajectory};
use crate::error::{Error, Result};
use crate::loads::{GroundReaction, Loads, PointForce};
use crate::motion::assessment::unjudgeable_load;
use crate::motion::stance::{GroundPenetration, Stance, StanceSlip};
use crate::numerics::vec3::{add, cross, scale};

/// O_0, the origin of F_0: the Newton–Euler recursion gives M_O about it
/// (eqs. 5.28–5.31), so the contact problem takes its moments there too.
pub const GROUND_ORIGIN: [f64; 3] = [0.0, 0.0, 0.0];

/// One link of a URDF robot with mass, posed ([`MotionModel::link_poses`]).
#[cfg(feature = "urdf")]
#[derive(Clone, Debug, PartialEq)]
pub struct LinkPose {
    /// Its index in the tree's links.
    pub link: usize,
    /// Its URDF name.
    pub name: String,
    /// Its mass, kg.
    pub mass: f64,
    /// Its mass centre in F_0, m.
    pub center: [f64; 3],
    /// Its orientation in F_0, rows (column j is the link's axis j).
    pub rotation: [[f64; 3]; 3],
    /// Its collision geometry when that is one box, posed in F_0 (what a
    /// picture draws; the analysis does not use it).
    pub collision_box: Option<PosedBox>,
}

/// A box posed in F_0: its edge lengths along its axes, its centre, and its
/// orientation (rows; column j is the box's axis j).
#[cfg(feature = "urdf")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosedBox {
    /// Edge lengths, m.
    pub dims: [f64; 3],
    /// Centre in F_0, m.
    pub center: [f64; 3],
    /// Orientation in F_0, rows.
    pub rotation: [[f64; 3]; 3],
}

/// A link's single collision box in its own frame: rotation, centre, edge
/// lengths.
#[cfg(feature = "urdf")]
pub(crate) type LinkBox = (nalgebra::Matrix3<f64>, nalgebra::Vector3<f64>, [f64; 3]);

/// What gives the ground reaction (F_R, M_O) at an instant: the seam
/// between the motion analysis and the robot's dynamics.
#[derive(Clone, Debug, PartialEq)]
pub enum RobotDynamics {
    /// The I-Cubes body-system chain of chapter 5.
    BodySystems(BodySystemChain),
    /// A kinematic tree (a URDF robot).
    #[cfg(feature = "urdf")]
    Tree(crate::dynamics::kinematic_tree::KinematicTree),
}

impl RobotDynamics {
    fn joint_count(&self) -> usize {
        match self {
            RobotDynamics::BodySystems(c) => c.joint_count(),
            #[cfg(feature = "urdf")]
            RobotDynamics::Tree(t) => t.joint_count(),
        }
    }

    /// The bodies the Newton–Euler recursion evaluates at each instant:
    /// the passive and the active body systems, or the tree's links.
    pub(crate) fn body_count(&self) -> usize {
        match self {
            RobotDynamics::BodySystems(c) => c.links().len() + 1,
            #[cfg(feature = "urdf")]
            RobotDynamics::Tree(t) => t.links().len(),
        }
    }
}

/// Per-instant storage of a [`MotionModel`], from [`MotionModel::workspace`].
#[derive(Clone, Debug)]
pub enum MotionWorkspace {
    /// For [`RobotDynamics::BodySystems`].
    BodySystems(NewtonEulerWorkspace),
    /// For [`RobotDynamics::Tree`].
    #[cfg(feature = "urdf")]
    Tree(crate::dynamics::kinematic_tree::TreeWorkspace),
}

impl MotionWorkspace {
    /// The Newton–Euler state of an I-Cubes model after the last evaluation
    /// (each active body system's pose, velocities and loads).
    pub fn body_systems(&self) -> Option<&NewtonEulerWorkspace> {
        match self {
            MotionWorkspace::BodySystems(w) => Some(w),
            #[cfg(feature = "urdf")]
            _ => None,
        }
    }
}

/// An immutable motion model; evaluate instants with a
/// [`MotionWorkspace`] from [`MotionModel::workspace`].
#[derive(Clone, Debug, PartialEq)]
pub struct MotionModel {
    robot: RobotDynamics,
    joint_names: Vec<String>,
    motion: Vec<Trajectory>,
    grid: TimeGrid,
    problem: ContactProblem,
    stance: Option<Stance>,
    /// Per tree link, its collision box if it has exactly one (URDF robots;
    /// empty otherwise).
    #[cfg(feature = "urdf")]
    link_boxes: Vec<Option<LinkBox>>,
}

impl MotionModel {
    /// The model: `motion` holds θ_k(t) for each active body system of
    /// `chain`, in chain order; the contact problem takes M_O about O_0.
    pub fn new(
        chain: BodySystemChain,
        motion: Vec<Trajectory>,
        grid: TimeGrid,
        contacts: ContactSet,
        model: FrictionModel,
    ) -> Result<Self> {
        if motion.len() != chain.joint_count() {
            return Err(Error::invalid(
                "motion",
                format!(
                    "expected one trajectory per moving joint ({} in `robot.active`), got {}",
                    chain.joint_count(),
                    motion.len()
                ),
            ));
        }
        // theta_1, theta_2, … by moving joint (the thesis' θ_2, θ_3, …).
        let joint_names = (0..motion.len())
            .map(|k| format!("theta_{}", k + 1))
            .collect();
        Self::with_robot(
            RobotDynamics::BodySystems(chain),
            joint_names,
            motion,
            grid,
            contacts,
            model,
        )
    }

    /// The model of any robot: `motion` holds one trajectory per moving
    /// joint, named by `joint_names`, in the robot's joint order.
    pub fn with_robot(
        robot: RobotDynamics,
        joint_names: Vec<String>,
        motion: Vec<Trajectory>,
        grid: TimeGrid,
        contacts: ContactSet,
        model: FrictionModel,
    ) -> Result<Self> {
        if motion.len() != robot.joint_count() || joint_names.len() != motion.len() {
            return Err(Error::invalid(
                "motion",
                format!(
                    "expected one trajectory and one name per moving joint ({}), got {} and {}",
                    robot.joint_count(),
                    motion.len(),
                    joint_names.len()
                ),
            ));
        }
        let problem = ContactProblem::new(contacts, model).with_origin(GROUND_ORIGIN)?;
        Ok(Self {
            robot,
            joint_names,
            motion,
            grid,
            problem,
            stance: None,
            #[cfg(feature = "urdf")]
            link_boxes: Vec::new(),
        })
    }

    /// The same model with each tree link's collision box (by link index),
    /// for [`Self::link_poses`] to pose.
    #[cfg(feature = "urdf")]
    pub(crate) fn with_link_boxes(self, link_boxes: Vec<Option<LinkBox>>) -> Self {
        Self { link_boxes, ..self }
    }

    /// The same model whose contacts are `stance`'s, checked to stay where
    /// they were at t = 0 at every instant ([`crate::motion::stance`]).
    pub fn with_stance(self, stance: Stance) -> Self {
        Self {
            stance: Some(stance),
            ..self
        }
    }

    /// The stance contacts, when the contacts are points of moving links.
    pub fn stance(&self) -> Option<&Stance> {
        self.stance.as_ref()
    }

    /// The stance contact that moved most by time `t`, and the lowest
    /// other link if it went below the ground, after
    /// [`Self::ground_reaction`] at `t` has posed the links in `ws`.
    pub(crate) fn stance_at(
        &self,
        ws: &MotionWorkspace,
        t: f64,
    ) -> (Option<StanceSlip>, Option<GroundPenetration>) {
        let Some(stance) = self.stance.as_ref() else {
            return (None, None);
        };
        match ws {
            #[cfg(feature = "urdf")]
            MotionWorkspace::Tree(w) => {
                let pose = |k| {
                    w.link(k)
                        .map(|s: &crate::dynamics::LinkState| (s.rotation, s.origin))
                };
                (stance.worst(t, pose), stance.penetration(t, pose))
            }
            _ => (None, None),
        }
    }

    /// The robot's dynamics.
    pub fn robot(&self) -> &RobotDynamics {
        &self.robot
    }

    /// The body-system chain, for an I-Cubes model.
    pub fn chain(&self) -> Option<&BodySystemChain> {
        match &self.robot {
            RobotDynamics::BodySystems(c) => Some(c),
            #[cfg(feature = "urdf")]
            RobotDynamics::Tree(_) => None,
        }
    }

    /// The names of the moving joints: `theta_1`, `theta_2`, … for the
    /// I-Cubes (the thesis' θ_2, θ_3, …), the URDF joint names for a tree.
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// θ_k(t), one per moving joint.
    pub fn trajectories(&self) -> &[Trajectory] {
        &self.motion
    }

    /// The instants t = 0, h, …, t_f of §5.5.
    pub fn grid(&self) -> &TimeGrid {
        &self.grid
    }

    /// The contact problem (M_O about O_0).
    pub fn problem(&self) -> &ContactProblem {
        &self.problem
    }

    /// Number of moving joints.
    pub fn joint_count(&self) -> usize {
        self.motion.len()
    }

    /// A Newton–Euler workspace for this model.
    pub fn workspace(&self) -> MotionWorkspace {
        match &self.robot {
            RobotDynamics::BodySystems(c) => MotionWorkspace::BodySystems(c.workspace()),
            #[cfg(feature = "urdf")]
            RobotDynamics::Tree(t) => MotionWorkspace::Tree(t.workspace()),
        }
    }

    /// F_R(t), M_O(t) about O_0 (eqs. 5.24–5.31), at any time t, not only
    /// the grid's. Does not allocate. A load that cannot be judged
    /// ([`unjudgeable_load`]: not finite or
    /// beyond the supported range) comes back as computed, not denoised
    /// (denoising an infinite component would zero the finite ones and it).
    #[inline]
    pub fn ground_reaction(&self, ws: &mut MotionWorkspace, t: f64) -> Result<GroundReaction> {
        let denoised = |r: GroundReaction| match unjudgeable_load(&r) {
            None => self.problem.denoised(r),
            Some(_) => r,
        };
        match (&self.robot, ws) {
            (RobotDynamics::BodySystems(c), MotionWorkspace::BodySystems(w)) => {
                c.ground_loads_at(w, &self.motion, t).map(denoised)
            }
            #[cfg(feature = "urdf")]
            (RobotDynamics::Tree(tree), MotionWorkspace::Tree(w)) => {
                tree.ground_loads_at(w, &self.motion, t).map(denoised)
            }
            #[cfg(feature = "urdf")]
            _ => Err(Error::invalid("workspace", "not a workspace of this model")),
        }
    }

    /// The motion at time t as a static load (eq. 4.1), for the questions
    /// that move the centre of mass (the equilibrium region): the robot's
    /// mass m, its mass centre C_m(t), gravity, and the rest of the ground
    /// reaction of eqs. 5.24–5.31, the inertial terms, as one force at C_m(t)
    /// and one free moment: F_ex = −F_R − m g (the d'Alembert force
    /// −Σ m_k a_k) and M_ex = −M_O + C_m × F_R (−Σ (G_k × m_k a_k + dH_k/dt)
    /// shifted to C_m(t)), both about O_0. At C_m(t) these loads give back
    /// [`Self::ground_reaction`] at t exactly; moving the CoM across gravity
    /// then moves the weight only, the inertial force and moment staying
    /// where the motion puts them at t.
    ///
    /// # Errors
    /// t outside [0, t_f] (field `t`), a massless robot (field `robot`), and
    /// those of [`Self::ground_reaction`].
    pub fn loads_at(&self, ws: &mut MotionWorkspace, t: f64) -> Result<Loads> {
        let t_f = self.grid.t_f();
        if !(0.0..=t_f).contains(&t) {
            return Err(Error::invalid(
                "t",
                format!("{t} s is outside the motion, which runs over [0, {t_f}] s"),
            ));
        }
        let reaction = self.ground_reaction(ws, t)?;
        let (mass, com, g) = match (&self.robot, &*ws) {
            (RobotDynamics::BodySystems(c), MotionWorkspace::BodySystems(w)) => {
                (c.total_mass(), c.center_of_mass(w), c.gravity())
            }
            #[cfg(feature = "urdf")]
            (RobotDynamics::Tree(tree), MotionWorkspace::Tree(w)) => {
                (tree.total_mass(), tree.center_of_mass(w), tree.gravity())
            }
            #[cfg(feature = "urdf")]
            _ => return Err(Error::invalid("workspace", "not a workspace of this model")),
        };
        let Some(com) = com else {
            return Err(Error::invalid(
                "robot",
                "a massless robot has no centre of mass to move",
            ));
        };
        let gravity = [0.0, 0.0, -g];
        let force = scale(add(reaction.force, scale(gravity, mass)), -1.0);
        let moment = add(scale(reaction.moment, -1.0), cross(com, reaction.force));
        Ok(Loads {
            mass,
            center_of_mass: com,
            gravity,
            forces: vec![PointForce { force, point: com }],
            moments: vec![moment],
            com_acceleration: [0.0; 3],
            angular_momentum_rate: [0.0; 3],
        })
    }

    /// Every body's pose at time t (forward kinematics of §5.2.1): passive
    /// bodies first, then each active body system in chain order.
    /// Available for the I-Cubes body systems; a URDF tree has no boxes to
    /// pose (its links are drawn from their own geometry, not modelled here).
    pub fn body_poses(&self, ws: &mut MotionWorkspace, t: f64) -> Result<Vec<BodyPose>> {
        self.ground_reaction(ws, t)?;
        match (&self.robot, ws) {
            (RobotDynamics::BodySystems(c), MotionWorkspace::BodySystems(w)) => Ok(c.body_poses(w)),
            #[cfg(feature = "urdf")]
            _ => Err(Error::invalid(
                "robot.urdf",
                "body poses are available for I-Cubes body systems only",
            )),
        }
    }

    /// A URDF robot's links with mass, posed at time t by the forward
    /// recursion of the instant's Newton–Euler evaluation (eqs. 5.10–5.23
    /// as the tree generalises them): its mass centre and orientation in
    /// F_0. The tree keeps no link geometry, so these are what a picture can
    /// draw (the viewer and the studio: spheres at the mass centres).
    #[cfg(feature = "urdf")]
    pub fn link_poses(&self, ws: &mut MotionWorkspace, t: f64) -> Result<Vec<LinkPose>> {
        self.ground_reaction(ws, t)?;
        let (RobotDynamics::Tree(tree), MotionWorkspace::Tree(w)) = (&self.robot, ws) else {
            return Err(Error::invalid(
                "robot",
                "link poses are available for URDF robots only (I-Cubes: body poses)",
            ));
        };
        let mut out = Vec::new();
        for (k, l) in tree.links().iter().enumerate() {
            if let Some(s) = w.link(k).filter(|_| l.mass > 0.0) {
                let collision_box =
                    self.link_boxes
                        .get(k)
                        .copied()
                        .flatten()
                        .map(|(r, c, dims)| {
                            let (rot, at) = (s.rotation * r, s.origin + s.rotation * c);
                            PosedBox {
                                dims,
                                center: std::array::from_fn(|i| at[i]),
                                rotation: std::array::from_fn(|i| {
                                    std::array::from_fn(|j| rot[(i, j)])
                                }),
                            }
                        });
                out.push(LinkPose {
                    link: k,
                    name: l.name.clone(),
                    mass: l.mass,
                    center: std::array::from_fn(|i| s.com[i]),
                    rotation: std::array::from_fn(|i| std::array::from_fn(|j| s.rotation[(i, j)])),
                    collision_box,
                });
            }
        }
        Ok(out)
    }

    /// θ_k(t) of every moving joint into `out` (as many as joints).
    pub fn joint_angles(&self, t: f64, out: &mut [f64]) {
        for (o, m) in out.iter_mut().zip(&self.motion) {
            *o = m.eval(t).q;
        }
    }

    /// The same model with another time grid (e.g. a finer step h).
    pub fn with_grid(&self, grid: TimeGrid) -> Self {
        Self {
            grid,
            ..self.clone()
        }
    }

    /// The same model under another friction model.
    pub fn with_friction(&self, model: FrictionModel) -> Self {
        Self {
            problem: self.problem.with_model(model),
            ..self.clone()
        }
    }
}

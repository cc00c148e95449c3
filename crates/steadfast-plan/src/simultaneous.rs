//! Simultaneous moves (thesis §3.4: the hand sequences have "several time
//! intervals, where multiple links move simultaneously", which "probably
//! result in faster group movement"): several joints turning at once, of
//! one link or of several, analysed as one motion.
//!
//! Rotations may run together when their turning sides form a tree
//! ([`combine`]): any two are disjoint (independent, each joint on the
//! passive parts), or one holds the other whole with its joint (a link
//! turning on a cube that another joint carries, §3.4: "a link moves on a
//! pivot cube held in the air by another cube"); what none of them moves
//! still stands on the ground; and the parts of all of them, swept
//! together, hit nothing. The robot is then a kinematic tree: the passive
//! bodies form the base resting on the ground, each turning side hangs
//! from its carrier (or the base) by its own revolute joint.
//! It is written as URDF ([`urdf`]) and analysed by the tree Newton–Euler
//! of the URDF robots (the §5.2–5.3 recursion over a tree), each joint its
//! quintic of eq. (5.32) from the same start, the move lasting as long as
//! its slowest joint; contacts and the instant checks are those of a single
//! rotation ([`mod@crate::certify`]). The exported pair (scenario and URDF)
//! is what was certified, so `steadfast analyze` re-checks it on its own.
//!
//! [`schedule`] merges runs of consecutive rotations of a sequential plan
//! into such moves, by dynamic programming over the plan: a run is merged
//! only when the merged move reaches the very configuration the run
//! reaches and is certified executable; otherwise its rotations stay apart.

use std::collections::BTreeMap;
use std::fmt::Write;

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;
use steadfast::dynamics::TrajectorySpec;
use steadfast::error::{Error, Result};
use steadfast::icubes::{box_centroidal_inertia, Body, BodyInertia};
use steadfast::motion::DiscretisationSpec;
use steadfast::urdf::{
    CollisionShape, JointKind, Shape, TreeJoint as UrdfJoint, TreeLink, UrdfContactsSpec,
    UrdfMotionScenario, UrdfRobot, UrdfRobotSpec,
};

use crate::certify::{certify, motion_scenario};
use crate::certify::{
    certify_model, configuration_bodies, passive_contacts, MoveSettings, StabilitySummary,
};
use crate::constraints::{connected, lattice_ok, sweep_clear_together, Joint, TurningGroup};
use crate::lattice::{Cell, Configuration, Terrain};
use crate::moves::{
    apply, lock_move, passive_supported, rotation, rotation_candidates, turned, within_range, Move,
    Rotation,
};
use crate::planned::PlannedMove;
use crate::problem::PlanProblem;

/// Most rotations merged into one move: it bounds the DP's work (runs of
/// more than two are rare: each needs its own side or carrier).
pub const MAX_TOGETHER: usize = 4;

/// Most attaches and detaches between the rotations of a run: each is
/// tried before or after the merged move (2^k orders).
const MAX_LOCKS: usize = 8;

/// The parts whose joint edge a rotation turns about: the part on either
/// side of joint `joint` of link `link` (cube i, or section n_cubes + 2l + s).
fn joint_parts(c: &Configuration, link: usize, joint: Joint) -> Option<[usize; 2]> {
    let nc = c.cubes.len();
    let k = &c.links[link];
    let sec = |s: usize| nc + 2 * link + s;
    Some(match joint {
        Joint::J1 => [c.cube_at(k.faces()[0])?, sec(0)],
        Joint::J2 => [sec(0), sec(1)],
        Joint::J3 => [c.cube_at(k.faces()[1])?, sec(1)],
    })
}

/// Rotations run together as one move: the tree of their joints.
#[derive(Clone, Debug, PartialEq)]
pub struct Together {
    /// The rotations, as given.
    pub moves: Vec<Move>,
    /// What each does from the move's start.
    pub rotations: Vec<Rotation>,
    /// The rotation whose turning side carries each one's joint (its
    /// parent in the tree), or `None` when the joint stands on the passive
    /// parts.
    pub parents: Vec<Option<usize>>,
    /// The configuration reached.
    pub after: Configuration,
}

impl Together {
    /// The joints of its tree, named as the URDF names them.
    fn joints(&self) -> Vec<TreeJoint> {
        self.moves
            .iter()
            .zip(&self.rotations)
            .zip(&self.parents)
            .map(|((m, r), &parent)| TreeJoint {
                name: joint_name(m),
                centre: r.centre,
                axis: r.axis,
                moving: r.moving.clone(),
                parent,
            })
            .collect()
    }

    /// Membership of each part in some turning side.
    fn moving(&self) -> Vec<bool> {
        let n = self.rotations.first().map_or(0, |r| r.moving.len());
        (0..n)
            .map(|p| self.rotations.iter().any(|r| r.moving[p]))
            .collect()
    }

    /// The rotations, carriers before the ones they carry.
    fn outer_first(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.moves.len()).collect();
        order.sort_by_key(|&i| std::cmp::Reverse(parts(&self.rotations[i].moving)));
        order
    }
}

fn parts(side: &[bool]) -> usize {
    side.iter().filter(|&&b| b).count()
}

fn subset(a: &[bool], b: &[bool]) -> bool {
    a.iter().zip(b).all(|(&x, &y)| !x || y)
}

/// The rotations `moves` run together from `c` as one move, when they
/// form a tree (module docs); `None` otherwise. Each must be a rotation of
/// `c` within J2's range; any two turning sides are disjoint, or one holds
/// the other whole together with the joint it turns about (a link turning
/// on a part that another joint carries, §3.4); each joint stands on the
/// parts of its carrier, or on the passive parts; something passive rests
/// on the ground or the step; the result, each side turned about its axis
/// in `c`, innermost first ([`turned`]), is a valid lattice configuration,
/// still connected; and the parts, swept together, hit
/// nothing ([`sweep_clear_together`]).
pub fn combine(c: &Configuration, terrain: &Terrain, moves: &[Move]) -> Option<Together> {
    if moves.is_empty() {
        return None;
    }
    let mut rots = Vec::with_capacity(moves.len());
    for m in moves {
        let bend = c.links.get(m.link())?.bend().unwrap_or(0);
        if !within_range(bend, m) {
            return None;
        }
        rots.push(rotation(c, m)?);
    }
    let nm = moves.len();
    for i in 0..nm {
        for j in i + 1..nm {
            let (a, b) = (&rots[i].moving, &rots[j].moving);
            let meet = a.iter().zip(b).any(|(&x, &y)| x && y);
            if meet && (a == b || !(subset(a, b) || subset(b, a))) {
                return None;
            }
        }
    }
    let mut parents = Vec::with_capacity(nm);
    for (i, m) in moves.iter().enumerate() {
        let Move::Rotate { link, joint, .. } = *m else {
            return None;
        };
        let carriers = |p: usize| {
            (0..nm)
                .filter(|&j| j != i && rots[j].moving[p])
                .min_by_key(|&j| parts(&rots[j].moving))
        };
        // The joint's two parts: the one that turns is in this side, the
        // other is where the joint stands, on its carrier or passive.
        let [p, q] = joint_parts(c, link, joint)?;
        let (turning, standing) = if rots[i].moving[p] { (p, q) } else { (q, p) };
        if !rots[i].moving[turning] || rots[i].moving[standing] {
            return None;
        }
        let parent = carriers(standing);
        let holds_side = parent.is_none_or(|j| subset(&rots[i].moving, &rots[j].moving));
        // No other side holds part of this one without holding its joint.
        if !holds_side || carriers(turning) != parent {
            return None;
        }
        parents.push(parent);
    }
    let mut t = Together {
        moves: moves.to_vec(),
        rotations: rots,
        parents,
        after: c.clone(),
    };
    if !passive_supported(c, terrain, &t.moving()) {
        return None;
    }
    // Innermost first, each turning its parts about its axis in `c`: the
    // tree's conditions above keep every axis off the sides turned before
    // it, so this is the composed motion. (The graph of an intermediate
    // configuration is not consulted: two parts may pass through one cell
    // there, and the sweep below checks the real path.)
    let mut next = c.clone();
    for &i in t.outer_first().iter().rev() {
        next = turned(&next, &t.rotations[i]);
    }
    if !lattice_ok(&next, terrain) || !connected(&next) {
        return None;
    }
    let groups: Vec<TurningGroup> = t
        .rotations
        .iter()
        .zip(&t.parents)
        .map(|(r, &parent)| TurningGroup {
            parts: &r.moving,
            centre: r.centre,
            axis: r.axis,
            angle: r.angle(),
            parent,
        })
        .collect();
    if !sweep_clear_together(c, terrain, &groups) {
        return None;
    }
    t.after = next;
    Some(t)
}

/// The URDF joint name of a rotation: `link{L}_{J}` (L 1-based).
pub fn joint_name(m: &Move) -> String {
    match m {
        Move::Rotate { link, joint, .. } => link_joint_name(*link, *joint),
        _ => String::new(),
    }
}

/// The URDF name of joint `joint` of link `link` (0-based): `link{L}_{J}`.
pub fn link_joint_name(link: usize, joint: Joint) -> String {
    format!("link{}_{}", link + 1, joint.label())
}

/// URDF roll, pitch, yaw of the rotation `g` (rows), g = Rz(y) Ry(p) Rx(r);
/// at p = ±90° the roll is taken as 0.
fn rpy(g: &[[f64; 3]; 3]) -> [f64; 3] {
    let sp = (-g[2][0]).clamp(-1.0, 1.0);
    let r = if sp.abs() > 1.0 - 1e-12 {
        [0.0, sp.asin(), (-g[0][1]).atan2(g[1][1])]
    } else {
        [g[2][1].atan2(g[2][2]), sp.asin(), g[1][0].atan2(g[0][0])]
    };
    // No "-0" in the file.
    r.map(|v| v + 0.0)
}

/// One body as a link of its own on a fixed joint to link `parent` (a URDF
/// link has one inertial): its mass centre relative to the parent's frame,
/// whose axes are F_0's, and its inertia tensor there, Γ J Γᵀ (eq. 5.3's
/// box inertia turned into the world axes; the bodies' Γ are signed
/// permutations, so the tensor is exact). Its box is its collision
/// geometry, centred on the mass centre with the body's axes, so that a
/// URDF tool (and `steadfast view`) shows the move's parts.
fn body_link(
    name: &str,
    parent: usize,
    origin: [f64; 3],
    b: &Body,
) -> Result<(TreeLink, CollisionShape)> {
    let (j, dims) = match &b.inertia {
        BodyInertia::Box { dims } => (box_centroidal_inertia(name, b.mass, *dims)?, *dims),
        _ => return Err(Error::invalid(name, "the I-Cubes bodies have box inertias")),
    };
    let g = &b.orientation;
    let com = Vector3::from_fn(|i, _| b.center_of_mass[i] - origin[i]);
    let link = TreeLink {
        name: name.to_string(),
        joint: Some(UrdfJoint {
            name: format!("{name}_fixed"),
            kind: JointKind::Fixed,
            parent,
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
            axis: Vector3::z(),
            coordinate: None,
        }),
        mass: b.mass,
        com,
        inertia: Matrix3::from_fn(|r, s| (0..3).map(|k| g[r][k] * j[k] * g[s][k]).sum()),
    };
    let shape = CollisionShape {
        rotation: Matrix3::from_fn(|r, s| g[r][s]),
        translation: com,
        geometry: Shape::Box(dims),
    };
    Ok((link, shape))
}

/// The robot as URDF text, every number written to round trip: read back,
/// it is the same robot (links in the same order).
fn urdf_text(robot: &UrdfRobot, comment: &str) -> String {
    let v = |x: &Vector3<f64>| format!("{:?} {:?} {:?}", x[0], x[1], x[2]);
    let rows = |m: &Matrix3<f64>| std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
    let mut out = format!(
        "<?xml version=\"1.0\"?>\n<!-- {comment} -->\n<robot name=\"{}\">\n",
        robot.name
    );
    for (l, shapes) in robot.links.iter().zip(&robot.collisions) {
        if let Some(j) = &l.joint {
            let r = rpy(&rows(&j.rotation));
            let (kind, axis) = match j.kind {
                JointKind::Fixed => ("fixed", String::new()),
                _ => (
                    "continuous",
                    format!("\n    <axis xyz=\"{}\"/>", v(&j.axis)),
                ),
            };
            let _ = write!(
                out,
                "  <joint name=\"{}\" type=\"{kind}\">\n    <origin xyz=\"{}\" rpy=\"{:?} {:?} {:?}\"/>\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>{axis}\n  </joint>\n",
                j.name,
                v(&j.translation),
                r[0],
                r[1],
                r[2],
                robot.links[j.parent].name,
                l.name
            );
        }
        if l.mass == 0.0 && shapes.is_empty() {
            let _ = writeln!(out, "  <link name=\"{}\"/>", l.name);
            continue;
        }
        let _ = writeln!(out, "  <link name=\"{}\">", l.name);
        if l.mass > 0.0 {
            let i = &l.inertia;
            let _ = write!(
                out,
                "    <inertial>\n      <origin xyz=\"{}\"/>\n      <mass value=\"{:?}\"/>\n      <inertia ixx=\"{:?}\" ixy=\"{:?}\" ixz=\"{:?}\" iyy=\"{:?}\" iyz=\"{:?}\" izz=\"{:?}\"/>\n    </inertial>\n",
                v(&l.com),
                l.mass,
                i[(0, 0)],
                i[(0, 1)],
                i[(0, 2)],
                i[(1, 1)],
                i[(1, 2)],
                i[(2, 2)]
            );
        }
        for c in shapes {
            if let Shape::Box(d) = c.geometry {
                let r = rpy(&rows(&c.rotation));
                let _ = write!(
                    out,
                    "    <collision>\n      <origin xyz=\"{}\" rpy=\"{:?} {:?} {:?}\"/>\n      <geometry><box size=\"{:?} {:?} {:?}\"/></geometry>\n    </collision>\n",
                    v(&c.translation),
                    r[0],
                    r[1],
                    r[2],
                    d[0],
                    d[1],
                    d[2]
                );
            }
        }
        out.push_str("  </link>\n");
    }
    out.push_str("</robot>\n");
    out
}

/// The kinematic tree of a move `t` from `c`, as URDF: base link
/// `passive` at F_0 carrying every body that does not turn; per rotation a
/// continuous joint named [`joint_name`] on its carrier's link (or the
/// base), origin at the joint's lattice point, axis its lattice direction
/// (every frame has F_0's axes at the start), carrying the bodies that turn
/// with it and with no joint it carries. The bodies are those of
/// [`configuration_bodies`] (cube i, then sub-links), each named by its
/// part.
pub fn urdf(c: &Configuration, t: &Together) -> Result<String> {
    tree_urdf(c, &t.joints())
}

/// The robot [`urdf`] writes, built directly ([`tree_robot`]): what a
/// move is certified on.
pub fn robot(c: &Configuration, t: &Together) -> Result<UrdfRobot> {
    tree_robot(c, &t.joints())
}

/// One revolute joint of a move's kinematic tree.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeJoint {
    /// Its URDF name.
    pub name: String,
    /// Its lattice point at the move's start.
    pub centre: Cell,
    /// Its lattice direction there.
    pub axis: Cell,
    /// The parts (cubes, then sections) that turn with it, those of the
    /// joints it carries included.
    pub moving: Vec<bool>,
    /// The joint whose side carries this one, or `None` when it stands on
    /// the passive parts.
    pub parent: Option<usize>,
}

/// The kinematic tree of turning joints `joints` from `c`, as URDF (see
/// [`urdf`]): any angles, since the joints are continuous; a compensated
/// tilt ([`crate::tilt`]) is written with it too.
pub fn tree_urdf(c: &Configuration, joints: &[TreeJoint]) -> Result<String> {
    Ok(tree_text(&tree_robot(c, joints)?))
}

/// The URDF text of a move's robot ([`tree_robot`], [`robot`]): what is
/// exported beside its scenario, the robot it was certified on written out.
pub fn tree_text(robot: &UrdfRobot) -> String {
    urdf_text(
        robot,
        "A simultaneous I-Cubes move written by `steadfast plan`: the passive bodies on the base, each turning side on its joint.",
    )
}

/// The robot [`tree_urdf`] writes, built directly: what the planner
/// certifies ([`UrdfMotionScenario::build_robot`]), the same model as read
/// from the text (`tests/simultaneous.rs` checks that).
pub fn tree_robot(c: &Configuration, joints: &[TreeJoint]) -> Result<UrdfRobot> {
    let joints: Vec<WorldJoint> = joints
        .iter()
        .map(|j| WorldJoint {
            name: &j.name,
            centre: crate::constraints::world(j.centre),
            axis: j.axis.map(f64::from),
            moving: &j.moving,
            parent: j.parent,
        })
        .collect();
    tree_robot_of(&configuration_bodies(c), c.cubes.len(), &joints)
}

/// A revolute joint of a move's tree in world coordinates: what
/// [`tree_robot_of`] takes, for moves on the lattice and off it alike.
pub(crate) struct WorldJoint<'a> {
    /// Its URDF name.
    pub(crate) name: &'a str,
    /// A point of its axis at the move's start, m.
    pub(crate) centre: [f64; 3],
    /// Its unit direction there.
    pub(crate) axis: [f64; 3],
    /// The parts that turn with it (cubes, then sections).
    pub(crate) moving: &'a [bool],
    /// The joint whose side carries this one.
    pub(crate) parent: Option<usize>,
}

/// The kinematic tree of `joints` over `bodies` (the first `n_cubes` of
/// them cubes, then two sections per link): the passive bodies on the
/// base, each turning side hanging from its carrier by its joint.
pub(crate) fn tree_robot_of(
    bodies: &[Body],
    n_cubes: usize,
    joints: &[WorldJoint],
) -> Result<UrdfRobot> {
    let nc = n_cubes;
    let part = |p: usize| {
        if p < nc {
            format!("cube{}", p + 1)
        } else {
            format!("link{}_section{}", (p - nc) / 2 + 1, (p - nc) % 2 + 1)
        }
    };
    // The joint a part turns with directly: the smallest side holding it.
    let innermost = |p: usize| {
        (0..joints.len())
            .filter(|&i| joints[i].moving[p])
            .min_by_key(|&i| parts(joints[i].moving))
    };
    let massless = |name: String, joint: Option<UrdfJoint>| TreeLink {
        name,
        joint,
        mass: 0.0,
        com: Vector3::zeros(),
        inertia: Matrix3::zeros(),
    };
    // Each link with its collision shapes (a body's box; none for the
    // base and the joints' side links).
    let mut links = vec![(massless("passive".to_string(), None), Vec::new())];
    for (p, b) in bodies.iter().enumerate() {
        if innermost(p).is_none() {
            let (l, c) = body_link(&part(p), 0, [0.0; 3], b)?;
            links.push((l, vec![c]));
        }
    }
    // Carriers before the joints they carry: the larger side first.
    let mut order: Vec<usize> = (0..joints.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(parts(joints[i].moving)));
    let mut side_link = vec![0; joints.len()];
    for i in order {
        let r = &joints[i];
        let o = r.centre;
        let (parent, at) = match r.parent {
            Some(j) => (side_link[j], joints[j].centre),
            None => (0, [0.0; 3]),
        };
        side_link[i] = links.len();
        let joint = UrdfJoint {
            name: r.name.to_string(),
            kind: JointKind::Continuous,
            parent,
            rotation: Matrix3::identity(),
            translation: Vector3::from_fn(|k, _| o[k] - at[k]),
            axis: Vector3::from_fn(|k, _| r.axis[k]),
            coordinate: None,
        };
        links.push((
            massless(format!("{}_side", r.name), Some(joint)),
            Vec::new(),
        ));
        for (p, b) in bodies.iter().enumerate() {
            if innermost(p) == Some(i) {
                let (l, c) = body_link(&part(p), side_link[i], o, b)?;
                links.push((l, vec![c]));
            }
        }
    }
    let (links, collisions) = links.into_iter().unzip();
    Ok(UrdfRobot {
        name: "simultaneous_move".to_string(),
        links,
        collisions,
    })
}

/// The motion scenario of move `t` from `c`, to go with [`urdf`] (named
/// `urdf_file` beside it): every joint its quintic (eq. 5.32) from 0 to
/// its angle over T·|turns|, all starting at t = 0, a nested joint's angle
/// relative to its carrier; the grid N_d per 90° over the slowest; the
/// contacts of the passive cubes (§5.6).
pub fn scenario(
    c: &Configuration,
    terrain: &Terrain,
    t: &Together,
    duration: f64,
    settings: &MoveSettings,
    urdf_file: &str,
) -> UrdfMotionScenario {
    let turns = t
        .rotations
        .iter()
        .map(|r| r.turns.unsigned_abs() as usize)
        .max()
        .unwrap_or(1);
    let motion: BTreeMap<String, TrajectorySpec> = t
        .moves
        .iter()
        .zip(&t.rotations)
        .map(|(m, r)| {
            (
                joint_name(m),
                TrajectorySpec::Quintic {
                    q0: 0.0,
                    qf: r.angle(),
                    t_f: duration * r.turns.unsigned_abs() as f64,
                },
            )
        })
        .collect();
    let names: Vec<String> = t.moves.iter().map(joint_name).collect();
    tree_scenario(
        "planned simultaneous move",
        format!(
            "Joints {} turning at once, written by `steadfast plan`.",
            names.join(", ")
        ),
        urdf_file,
        motion,
        settings.steps_per_turn * turns,
        settings,
        passive_contacts(c, terrain, &t.moving()),
    )
}

/// A tree move's motion scenario as the planner writes it: the URDF file
/// `urdf_file` at F_0 under the thesis' gravity, the joints' trajectories
/// `motion`, `n_d` grid intervals, the contacts `contacts` at the default
/// contact tolerance.
pub(crate) fn tree_scenario(
    name: &str,
    description: String,
    urdf_file: &str,
    motion: BTreeMap<String, TrajectorySpec>,
    n_d: usize,
    settings: &MoveSettings,
    contacts: Vec<steadfast::contact::Contact>,
) -> UrdfMotionScenario {
    UrdfMotionScenario {
        name: Some(name.into()),
        description: Some(description),
        robot: UrdfRobotSpec {
            urdf: urdf_file.into(),
            base_xyz: [0.0; 3],
            base_rpy: [0.0; 3],
            gravity: steadfast::dynamics::THESIS_GRAVITY,
            posture: BTreeMap::new(),
            base: Default::default(),
        },
        motion,
        discretisation: DiscretisationSpec {
            h: None,
            n_d: Some(n_d),
            t_f: None,
        },
        mu: settings.mu,
        friction: settings.friction,
        contacts: UrdfContactsSpec::List(contacts),
        contact_tolerance: steadfast::urdf::DEFAULT_CONTACT_TOLERANCE,
        stance_tolerance: None,
        h_s: None,
    }
}

/// One joint a rotation move turns.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct JointTurn {
    /// The link (0-based, as in `moves[]`).
    pub link: usize,
    /// "link N" (1-based).
    pub module: String,
    /// The joint.
    pub joint: Joint,
    /// Which side of the joint moves (as in `moves[]`).
    pub side: usize,
    /// The joint's name in the exported scenario (a simultaneous move's URDF).
    pub name: String,
    /// Its angle at the start of the move, degrees (the exported q0).
    pub from: f64,
    /// Its angle at the end, degrees (the exported qf).
    pub to: f64,
    /// How long it turns, s (T·|turns|, eq. 5.32).
    pub duration: f64,
}

/// What a step of the schedule does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum StepKind {
    /// One joint turns.
    Rotate,
    /// Several joints turn at once, one motion.
    Simultaneous,
    /// An end locks into a cube face.
    Attach,
    /// An end releases its cube face.
    Detach,
}

/// The motion scenario of a step, as it is exported.
#[derive(Clone, Debug, PartialEq)]
pub enum StepScenario {
    /// A single rotation: the I-Cubes motion scenario.
    Chain(Box<steadfast::motion::MotionScenario>),
    /// A simultaneous move: the URDF scenario and the URDF text.
    Tree(Box<UrdfMotionScenario>, String),
}

/// One step of a schedule.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ScheduledMove {
    /// What it does.
    pub kind: StepKind,
    /// Attach and detach: the link (0-based).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub link: Option<usize>,
    /// Attach and detach: the end (0 = a, 1 = b).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end: Option<usize>,
    /// Rotations: every joint it turns.
    pub joints: Vec<JointTurn>,
    /// s: the slowest joint's (0 for attach and detach).
    pub duration: f64,
    /// The motion analysis of the whole move (rotations only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stability: Option<StabilitySummary>,
    /// The configuration after the step.
    pub after: Configuration,
    /// The scenario `steadfast analyze` re-checks.
    #[serde(skip)]
    pub scenario: Option<StepScenario>,
}

/// A plan with simultaneous moves: a sequential plan with runs of
/// rotations merged, or the plan of the least-time search over single and
/// simultaneous moves.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Schedule {
    /// The steps, in order.
    pub moves: Vec<ScheduledMove>,
    /// Σ step durations, s.
    pub total_time: f64,
    /// The sequential plan's Σ durations, s (the same T per 90° and μ): the
    /// plan merged, or, for the least-time search, the best sequential
    /// plan found first (fewest rotations, times T).
    pub sequential_time: f64,
    /// 1 − total_time / sequential_time.
    pub saving: f64,
    /// Steps that turn several joints at once.
    pub simultaneous_moves: usize,
    /// Merged moves analysed (each a motion analysis; 0 for the plan of
    /// the least-time search, whose analyses are in `search`).
    pub merges_tried: usize,
    /// Every step's motion executable.
    pub executable: bool,
}

pub(crate) fn turn_of(m: &Move, duration: f64) -> JointTurn {
    let Move::Rotate {
        link,
        joint,
        turns,
        side,
    } = *m
    else {
        unreachable!("a rotation")
    };
    JointTurn {
        link,
        module: format!("link {}", link + 1),
        joint,
        side,
        name: joint_name(m),
        from: 0.0,
        to: 90.0 * turns as f64,
        duration: duration * turns.unsigned_abs() as f64,
    }
}

pub(crate) fn lock_step(m: &Move, after: Configuration) -> ScheduledMove {
    let (kind, link, end) = match *m {
        Move::Attach { link, end } => (StepKind::Attach, link, end),
        Move::Detach { link, end } => (StepKind::Detach, link, end),
        Move::Rotate { .. } => unreachable!("a lock move"),
    };
    ScheduledMove {
        kind,
        link: Some(link),
        end: Some(end),
        joints: Vec::new(),
        duration: 0.0,
        stability: None,
        after,
        scenario: None,
    }
}

/// A run merged: the locks moved before it, the move, the locks after.
struct Merged {
    before: Vec<(Move, Configuration)>,
    step: ScheduledMove,
    after: Vec<(Move, Configuration)>,
}

/// Applies the lock moves in order, each admissible where it is made.
fn locks(mut c: Configuration, ms: &[Move]) -> Option<Vec<(Move, Configuration)>> {
    let mut out = Vec::with_capacity(ms.len());
    for m in ms {
        c = lock_move(&c, m)?;
        out.push((*m, c.clone()));
    }
    Some(out)
}

/// Tries to merge the rotations among `plan[from..=to]` (the rest of that
/// range are attaches and detaches) from configuration `c`, the plan's
/// configuration before `plan[from]`: each lock move goes before or after
/// the merged move (their order kept), and the result must be the plan's
/// configuration after `plan[to]`. `Ok(None)` when no order gives
/// independent rotations or the merged move is not executable.
fn merge(
    problem: &PlanProblem,
    c: &Configuration,
    plan: &[PlannedMove],
    from: usize,
    to: usize,
    tried: &mut usize,
) -> Result<Option<Merged>> {
    let settings = problem.settings()?;
    let t = problem.duration_set()?[0];
    let steps: Vec<Move> = plan[from..=to].iter().map(|m| m.step).collect();
    let rotations: Vec<Move> = steps
        .iter()
        .filter(|m| matches!(m, Move::Rotate { .. }))
        .copied()
        .collect();
    let lock_moves: Vec<Move> = steps
        .iter()
        .filter(|m| !matches!(m, Move::Rotate { .. }))
        .copied()
        .collect();
    if lock_moves.len() > MAX_LOCKS {
        return Ok(None);
    }
    let goal = &plan[to].after;
    for mask in 0..1u32 << lock_moves.len() {
        let (pre, post): (Vec<_>, Vec<_>) = lock_moves
            .iter()
            .enumerate()
            .partition(|(i, _)| mask >> i & 1 == 0);
        let pre: Vec<Move> = pre.into_iter().map(|(_, m)| *m).collect();
        let post: Vec<Move> = post.into_iter().map(|(_, m)| *m).collect();
        let Some(before) = locks(c.clone(), &pre) else {
            continue;
        };
        let start = before.last().map_or(c, |(_, s)| s);
        let Some(together) = combine(start, &problem.terrain, &rotations) else {
            continue;
        };
        let next = together.after.clone();
        let Some(after) = locks(next.clone(), &post) else {
            continue;
        };
        if after.last().map_or(&next, |(_, s)| s) != goal {
            continue;
        }
        let sc = scenario(start, &problem.terrain, &together, t, &settings, "");
        *tried += 1;
        let r = robot(start, &together)?;
        let text = tree_text(&r);
        let stability = certify_model(&sc.build_robot(r)?)?;
        if !stability.executable {
            // Another order of the locks may leave other parts passive.
            continue;
        }
        let joints: Vec<JointTurn> = rotations.iter().map(|m| turn_of(m, t)).collect();
        let duration = joints.iter().map(|j| j.duration).fold(0.0, f64::max);
        return Ok(Some(Merged {
            before,
            step: ScheduledMove {
                kind: StepKind::Simultaneous,
                link: None,
                end: None,
                joints,
                duration,
                stability: Some(stability),
                after: next,
                scenario: Some(StepScenario::Tree(Box::new(sc), text)),
            },
            after,
        }));
    }
    Ok(None)
}

/// Merges runs of consecutive rotations of the executable sequential plan
/// `plan` (from `problem.start`) into simultaneous moves, least total time
/// first, then fewest steps: dynamic programming over the rotations, a run
/// of up to [`MAX_TOGETHER`] ending at each, every run certified as one
/// motion (`merge`). A run's ends are configurations of the sequential
/// plan, so runs combine freely. Single rotations keep their own analysis.
pub fn schedule(problem: &PlanProblem, plan: &[PlannedMove]) -> Result<Schedule> {
    let t = problem.duration_set()?[0];
    let rot_at: Vec<usize> = (0..plan.len())
        .filter(|&i| matches!(plan[i].step, Move::Rotate { .. }))
        .collect();
    let before = |i: usize| {
        if i == 0 {
            &problem.start
        } else {
            &plan[i - 1].after
        }
    };
    let n = rot_at.len();
    // best[k]: (time, steps, where the last run starts) covering rotations
    // 0..k; the locks between runs stay where the plan has them.
    let mut best: Vec<(f64, usize, usize)> = vec![(f64::INFINITY, usize::MAX, 0); n + 1];
    best[0] = (0.0, 0, 0);
    let mut runs: BTreeMap<(usize, usize), Merged> = BTreeMap::new();
    let mut tried = 0;
    for k in 1..=n {
        for a in k.saturating_sub(MAX_TOGETHER)..k {
            let cost = if a + 1 == k {
                plan[rot_at[a]].duration
            } else {
                match merge(
                    problem,
                    before(rot_at[a]),
                    plan,
                    rot_at[a],
                    rot_at[k - 1],
                    &mut tried,
                )? {
                    Some(m) => {
                        let d = m.step.duration;
                        runs.insert((a, k), m);
                        d
                    }
                    None => continue,
                }
            };
            let cand = (best[a].0 + cost, best[a].1 + 1, a);
            if cand.0 < best[k].0 - 1e-9 || (cand.0 <= best[k].0 + 1e-9 && cand.1 < best[k].1) {
                best[k] = cand;
            }
        }
    }
    let mut cuts = vec![n];
    while let Some(&k) = cuts.last() {
        if k == 0 {
            break;
        }
        cuts.push(best[k].2);
    }
    cuts.reverse();
    let mut moves = Vec::new();
    let mut next_plan = 0;
    for w in cuts.windows(2) {
        let (a, k) = (w[0], w[1]);
        for m in &plan[next_plan..rot_at[a]] {
            moves.push(lock_step(&m.step, m.after.clone()));
        }
        if a + 1 == k {
            let m = &plan[rot_at[a]];
            moves.push(ScheduledMove {
                kind: StepKind::Rotate,
                link: None,
                end: None,
                joints: vec![turn_of(&m.step, t)],
                duration: m.duration,
                stability: m.stability.clone(),
                after: m.after.clone(),
                scenario: m.scenario.clone().map(|s| StepScenario::Chain(Box::new(s))),
            });
        } else {
            let r = runs.remove(&(a, k)).expect("a run the DP chose was merged");
            moves.extend(r.before.into_iter().map(|(m, c)| lock_step(&m, c)));
            moves.push(r.step);
            moves.extend(r.after.into_iter().map(|(m, c)| lock_step(&m, c)));
        }
        next_plan = rot_at[k - 1] + 1;
    }
    for m in &plan[next_plan..] {
        moves.push(lock_step(&m.step, m.after.clone()));
    }
    let sequential_time: f64 = plan.iter().map(|m| m.duration).sum();
    Ok(Schedule {
        merges_tried: tried,
        ..schedule_of(moves, sequential_time)
    })
}

/// Every set of 2 to `most` rotations of `c` that [`combine`] accepts (each
/// joint of a link turning ±1 … ±`max_turns` quarter turns within J2's
/// range, either side), as simultaneous moves: the successors the search
/// adds under the objective `time`. A rotation joins a set only when its
/// turning side and every other one's are disjoint or one holds the other
/// whole, and when the parts it leaves still stand on something; a single
/// rotation need not be admissible alone (moving together, two sides may
/// clear each other's way).
pub fn together_successors(
    c: &Configuration,
    terrain: &Terrain,
    max_turns: i32,
    most: usize,
) -> Vec<Together> {
    let mut cands: Vec<(Move, Vec<bool>)> = Vec::new();
    for link in 0..c.links.len() {
        rotation_candidates(c, terrain, max_turns, link, |m, moving| {
            cands.push((m, moving.to_vec()));
        });
    }
    // Two sides may run together when disjoint or strictly nested, and
    // not on the same joint.
    let fits = |i: usize, j: usize| {
        let (a, b) = (&cands[i], &cands[j]);
        if a.0.link() == b.0.link() && joint_of(&a.0) == joint_of(&b.0) {
            return false;
        }
        let meet = a.1.iter().zip(&b.1).any(|(&x, &y)| x && y);
        !meet || (a.1 != b.1 && (subset(&a.1, &b.1) || subset(&b.1, &a.1)))
    };
    let mut out = Vec::new();
    let mut set: Vec<usize> = Vec::new();
    fn grow(
        from: usize,
        set: &mut Vec<usize>,
        n: usize,
        most: usize,
        fits: &dyn Fn(usize, usize) -> bool,
        visit: &mut dyn FnMut(&[usize]),
    ) {
        for i in from..n {
            if set.iter().all(|&j| fits(j, i)) {
                set.push(i);
                if set.len() >= 2 {
                    visit(set);
                }
                if set.len() < most {
                    grow(i + 1, set, n, most, fits, visit);
                }
                set.pop();
            }
        }
    }
    let mut visit = |s: &[usize]| {
        let moves: Vec<Move> = s.iter().map(|&i| cands[i].0).collect();
        if let Some(t) = combine(c, terrain, &moves) {
            out.push(t);
        }
    };
    grow(
        0,
        &mut set,
        cands.len(),
        most.min(MAX_TOGETHER),
        &fits,
        &mut visit,
    );
    out
}

fn joint_of(m: &Move) -> Option<Joint> {
    match *m {
        Move::Rotate { joint, .. } => Some(joint),
        _ => None,
    }
}

/// The step of a schedule that makes `moves` from `c` (T = `t` per 90°),
/// certified here: an attach or a detach; one rotation, analysed as the
/// I-Cubes chain scenario; several, run together ([`combine`]) and
/// analysed as one motion of their URDF tree. `Ok(None)` when the moves
/// are not admissible from `c`.
pub fn certified_step(
    c: &Configuration,
    terrain: &Terrain,
    moves: &[Move],
    t: f64,
    settings: &MoveSettings,
) -> Result<Option<ScheduledMove>> {
    match moves {
        [m @ (Move::Attach { .. } | Move::Detach { .. })] => {
            Ok(lock_move(c, m).map(|after| lock_step(m, after)))
        }
        [m] => {
            let (Some(r), Some(after)) = (rotation(c, m), apply(c, m)) else {
                return Ok(None);
            };
            let sc = motion_scenario(c, terrain, &r, t, settings);
            let stability = certify(&sc)?;
            let joint = turn_of(m, t);
            Ok(Some(ScheduledMove {
                kind: StepKind::Rotate,
                link: None,
                end: None,
                duration: joint.duration,
                joints: vec![joint],
                stability: Some(stability),
                after,
                scenario: Some(StepScenario::Chain(Box::new(sc))),
            }))
        }
        _ => {
            let Some(together) = combine(c, terrain, moves) else {
                return Ok(None);
            };
            let sc = scenario(c, terrain, &together, t, settings, "");
            let r = robot(c, &together)?;
            let text = tree_text(&r);
            let stability = certify_model(&sc.build_robot(r)?)?;
            let joints: Vec<JointTurn> = moves.iter().map(|m| turn_of(m, t)).collect();
            let duration = joints.iter().map(|j| j.duration).fold(0.0, f64::max);
            Ok(Some(ScheduledMove {
                kind: StepKind::Simultaneous,
                link: None,
                end: None,
                joints,
                duration,
                stability: Some(stability),
                after: together.after,
                scenario: Some(StepScenario::Tree(Box::new(sc), text)),
            }))
        }
    }
}

/// A schedule of the steps `moves` (each certified by [`certified_step`])
/// against a sequential plan of `sequential_time` s.
pub(crate) fn schedule_of(moves: Vec<ScheduledMove>, sequential_time: f64) -> Schedule {
    let total_time: f64 = moves.iter().map(|m| m.duration).sum();
    Schedule {
        simultaneous_moves: moves
            .iter()
            .filter(|m| m.kind == StepKind::Simultaneous)
            .count(),
        executable: moves
            .iter()
            .all(|m| m.stability.as_ref().is_none_or(|s| s.executable)),
        saving: if sequential_time > 0.0 {
            1.0 - total_time / sequential_time
        } else {
            0.0
        },
        merges_tried: 0,
        moves,
        total_time,
        sequential_time,
    }
}

#[cfg(test)]
mod tests {
    use super::rpy;
    use steadfast::urdf::rpy_rotation;

    /// Every orientation a lattice body can have (the 24 signed permutations
    /// of determinant 1, pitch ±90° among them) reads back from its URDF
    /// roll, pitch, yaw.
    #[test]
    fn every_lattice_orientation_reads_back_from_its_rpy() {
        let mut seen = 0;
        for perm in [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ] {
            for signs in 0..8 {
                let g: [[f64; 3]; 3] = std::array::from_fn(|i| {
                    std::array::from_fn(|j| match (perm[i] == j, signs >> i & 1) {
                        (true, 0) => 1.0,
                        (true, _) => -1.0,
                        _ => 0.0,
                    })
                });
                let det = g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1])
                    - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
                    + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0]);
                if det < 0.0 {
                    continue;
                }
                let back = rpy_rotation(rpy(&g));
                for i in 0..3 {
                    for j in 0..3 {
                        assert!((back[(i, j)] - g[i][j]).abs() < 1e-12, "{g:?}: {back}");
                    }
                }
                seen += 1;
            }
        }
        assert_eq!(seen, 24);
    }
}

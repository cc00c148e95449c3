//! The motion scenario of a URDF robot (TOML or JSON; the CLI reads the
//! files, the library validates): the robot's URDF text takes the place of
//! the I-Cubes inputs I-1, I-2, I-4 of thesis Fig. 6.1, the joint motions
//! (I-3) are given by joint name, and the contacts (I-5) come from the base
//! link's collision geometry or are listed.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use serde::de::Deserializer;
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

use crate::contact::{Contact, ContactSet, FrictionModel};
use crate::dynamics::kinematic_tree::{rpy_rotation, KinematicTree};
use crate::dynamics::{Discretisation, TimeGrid, Trajectory, TrajectorySpec, THESIS_GRAVITY};
use crate::error::{bounded, bounded3, finite, finite3, Error, Result, MAX_GRAVITY, MAX_LENGTH};
use crate::motion::scenario::keyword_or_contacts;
use crate::motion::{DiscretisationSpec, MotionModel, RobotDynamics};
use crate::urdf::ground_contacts::ground_contacts;
use crate::urdf::parse::{line_of, UrdfRobot};

/// Default height tolerance of the ground contacts from geometry, m.
pub const DEFAULT_CONTACT_TOLERANCE: f64 = 1e-6;

fn thesis_gravity() -> f64 {
    THESIS_GRAVITY
}

fn default_tolerance() -> f64 {
    DEFAULT_CONTACT_TOLERANCE
}

/// `[robot]` of a URDF motion scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct UrdfRobotSpec {
    /// The URDF file, relative to the scenario file (read by the CLI).
    pub urdf: String,
    /// The base link frame's origin in F_0, m (the ground is z = 0); the
    /// base frame is F_0 when omitted.
    #[serde(default)]
    pub base_xyz: [f64; 3],
    /// The base link frame's roll, pitch, yaw in F_0, rad (URDF convention).
    #[serde(default)]
    pub base_rpy: [f64; 3],
    /// g, m/s², along −z; 9.81 when omitted.
    #[serde(default = "thesis_gravity")]
    pub gravity: f64,
    /// The standing posture: joint name → value (rad, or m for a prismatic
    /// joint) of the joints that do not move. A moving joint has a
    /// trajectory in `motion` instead; every joint has one or the other.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub posture: BTreeMap<String, f64>,
}

/// The contacts of a URDF motion scenario.
#[derive(Clone, Debug, PartialEq)]
pub enum UrdfContactsSpec {
    /// `contacts = "geometry"`: from the base link's collision shapes.
    Geometry,
    /// `[[contacts]]`, as in the static scenario.
    List(Vec<Contact>),
}

impl Serialize for UrdfContactsSpec {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            UrdfContactsSpec::Geometry => s.serialize_str("geometry"),
            UrdfContactsSpec::List(list) => list.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for UrdfContactsSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        Ok(match keyword_or_contacts(d, "geometry")? {
            None => UrdfContactsSpec::Geometry,
            Some(list) => UrdfContactsSpec::List(list),
        })
    }
}

/// Its schema: the keyword `geometry` or a list of contacts.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for UrdfContactsSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "UrdfContactsSpec".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let list = g.subschema_for::<Vec<Contact>>();
        schemars::json_schema!({
            "description": "The contacts: the keyword \"geometry\" or a list of contacts, as in the static scenario.",
            "anyOf": [
                { "const": "geometry", "description": "The base link's collision shapes' lowest points within contact_tolerance of the ground." },
                list
            ]
        })
    }
}

/// A motion scenario of a URDF robot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct UrdfMotionScenario {
    /// Short title.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The robot: URDF file, base pose, g.
    pub robot: UrdfRobotSpec,
    /// One joint motion per moving joint, by joint name (the CLI turns a
    /// `motion = { csv = "…" }` table into these).
    pub motion: BTreeMap<String, TrajectorySpec>,
    /// h or N_d, and t_f (§5.5).
    pub discretisation: DiscretisationSpec,
    /// μ, the common coefficient of static friction.
    pub mu: f64,
    /// Friction model (default `pyramid:4`).
    #[serde(default)]
    pub friction: FrictionModel,
    /// `"geometry"` or a list of contacts.
    pub contacts: UrdfContactsSpec,
    /// Height tolerance of the contacts from geometry, m (default 1e-6).
    #[serde(default = "default_tolerance")]
    pub contact_tolerance: f64,
    /// h_s: the grid spacing of the percentage-stability computation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h_s: Option<f64>,
}

impl UrdfMotionScenario {
    /// The robot of `urdf` (the text of the file `robot.urdf`) as a tree.
    pub fn tree(&self, urdf: &str) -> Result<(UrdfRobot, KinematicTree)> {
        let robot = UrdfRobot::parse(urdf).map_err(|e| under("robot.urdf: ", e))?;
        let r = &self.robot;
        let xyz = bounded3("robot.base_xyz", r.base_xyz, MAX_LENGTH, " m")?;
        let rpy = finite3("robot.base_rpy", r.base_rpy)?;
        let gravity = bounded("robot.gravity", r.gravity, MAX_GRAVITY, " m/s²")?;
        let tree = KinematicTree::new(
            robot.links.clone(),
            rpy_rotation(rpy),
            Vector3::from(xyz),
            gravity,
        )
        .map_err(|e| under("robot.urdf: ", e))?;
        Ok((robot, tree))
    }

    /// Checks every field and builds the motion model; `urdf` is the text
    /// of the file `robot.urdf`.
    pub fn build(&self, urdf: &str) -> Result<MotionModel> {
        let (robot, tree) = self.tree(urdf)?;
        let names = tree.joint_names().to_vec();
        self.check_posture(urdf, &tree, &names)?;
        for name in self.motion.keys() {
            if !names.contains(name) {
                let what = match tree
                    .links()
                    .iter()
                    .find(|l| l.joint.as_ref().is_some_and(|j| &j.name == name))
                {
                    Some(_) => "is a fixed joint: it takes no trajectory",
                    None => "is not a joint of the URDF robot",
                };
                return Err(Error::invalid(format!("motion.{name}"), what));
            }
        }
        if let Some(name) = names
            .iter()
            .find(|n| !self.motion.contains_key(*n) && !self.robot.posture.contains_key(*n))
        {
            let line = line_of(urdf, "joint", name)
                .map_or_else(String::new, |l| format!(" (URDF line {l})"));
            return Err(Error::invalid(
                format!("motion.{name}"),
                format!(
                    "missing: every joint needs a trajectory, or a value in `robot.posture` \
                     if it is held still{line}"
                ),
            ));
        }
        let grid = self.grid()?;
        let mut motion = Vec::with_capacity(names.len());
        for name in &names {
            let (field, spec) = match self.motion.get(name) {
                Some(spec) => (format!("motion.{name}"), spec.clone()),
                // Held at its posture value over the whole grid: the quintic
                // from q to q (eq. 5.32) is constant, with zero rates.
                None => {
                    let q = self.robot.posture[name];
                    let spec = TrajectorySpec::Quintic {
                        q0: q,
                        qf: q,
                        t_f: grid.t_f(),
                    };
                    (format!("robot.posture.{name}"), spec)
                }
            };
            motion.push(trajectory(&field, &spec)?);
        }
        // Before anything per instant: the work and the output grow as
        // joints × instants and links × instants (crate::limits).
        crate::limits::check_motion_size(
            self.discretisation.grid_field(),
            grid.len(),
            names.len(),
            tree.links().len(),
        )?;
        if let Some(h_s) = self.h_s {
            if finite("h_s", h_s)? <= 0.0 {
                return Err(Error::invalid("h_s", "must be positive"));
            }
        }
        let contacts = match &self.contacts {
            UrdfContactsSpec::List(list) => list.clone(),
            UrdfContactsSpec::Geometry => {
                let (rot, origin) = tree.base_pose();
                ground_contacts(
                    robot.base(),
                    &robot.base_collisions,
                    &rot,
                    &origin,
                    self.contact_tolerance,
                )
                .map_err(|e| under("contacts: ", e))?
                .into_iter()
                .map(Contact::ground)
                .collect()
            }
        };
        let set = ContactSet::new(&contacts, self.mu)?;
        MotionModel::with_robot(
            RobotDynamics::Tree(tree),
            names,
            motion,
            grid,
            set,
            self.friction,
        )
    }

    /// Every posture entry names a moving joint of the tree that has no
    /// trajectory, and is finite.
    fn check_posture(&self, urdf: &str, tree: &KinematicTree, names: &[String]) -> Result<()> {
        for (name, &q) in &self.robot.posture {
            let field = format!("robot.posture.{name}");
            if !names.contains(name) {
                let what = if tree
                    .links()
                    .iter()
                    .any(|l| l.joint.as_ref().is_some_and(|j| &j.name == name))
                {
                    "is a fixed joint: it has no posture value"
                } else {
                    "is not a joint of the URDF robot"
                };
                return Err(Error::invalid(field, what));
            }
            if self.motion.contains_key(name) {
                let line = line_of(urdf, "joint", name)
                    .map_or_else(String::new, |l| format!(" (URDF line {l})"));
                return Err(Error::invalid(
                    field,
                    format!(
                        "the joint also has a trajectory in `motion`: give one or the other{line}"
                    ),
                ));
            }
            finite(&field, q)?;
        }
        Ok(())
    }

    /// The end of the longest joint motion, s.
    fn motion_end(&self) -> f64 {
        self.motion
            .values()
            .map(|m| match m {
                TrajectorySpec::Quintic { t_f, .. } => *t_f,
                TrajectorySpec::Samples { samples, .. } => samples.last().map_or(0.0, |s| s[0]),
            })
            .fold(0.0, f64::max)
    }

    /// The instants of §5.5 (as in the I-Cubes scenario).
    pub fn grid(&self) -> Result<TimeGrid> {
        let d = &self.discretisation;
        let t_f = d.t_f.unwrap_or_else(|| self.motion_end());
        let disc = match (d.h, d.n_d) {
            (Some(_), Some(_)) => {
                return Err(Error::invalid(
                    "discretisation",
                    "give either `h` or `n_d`, not both",
                ))
            }
            (None, None) => {
                return Err(Error::invalid(
                    "discretisation",
                    "missing `h` (step, s) or `n_d` (number of intervals)",
                ))
            }
            (Some(h), None) => Discretisation::Step(h),
            (None, Some(n)) => Discretisation::Intervals(n),
        };
        TimeGrid::new(t_f, disc).map_err(|e| {
            let field = if e.field() == "N_d" { "n_d" } else { e.field() };
            under_field(format!("discretisation.{field}"), e)
        })
    }
}

fn trajectory(field: &str, spec: &TrajectorySpec) -> Result<Trajectory> {
    if let TrajectorySpec::Quintic { q0, qf, t_f } = *spec {
        crate::dynamics::Quintic { q0, qf, t_f }.validate(field)?;
    }
    spec.build().map_err(|e| under(&format!("{field}."), e))
}

fn under(prefix: &str, e: Error) -> Error {
    match e {
        Error::Invalid { field, reason } => Error::invalid(format!("{prefix}{field}"), reason),
    }
}

fn under_field(field: String, e: Error) -> Error {
    match e {
        Error::Invalid { reason, .. } => Error::invalid(field, reason),
    }
}

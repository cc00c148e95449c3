//! The motion scenario of a URDF robot (TOML or JSON; the CLI reads the
//! files, the library validates): the robot's URDF text takes the place of
//! the I-Cubes inputs I-1, I-2, I-4 of thesis Fig. 6.1, the joint motions
//! (I-3) are given by joint name, and the contacts (I-5) come from the base
//! link's collision geometry or are listed.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use serde::de::Deserializer;
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

use crate::contact::{Contact, ContactSet, FrictionModel};
use crate::dynamics::kinematic_tree::{rpy_rotation, KinematicTree};
use crate::dynamics::{Discretisation, TimeGrid, Trajectory, TrajectorySpec, THESIS_GRAVITY};
use crate::error::{bounded, bounded3, finite, finite3, Error, Result, MAX_GRAVITY, MAX_LENGTH};
use crate::motion::{
    DiscretisationSpec, MotionModel, RobotDynamics, Stance, StanceContact, DEFAULT_STANCE_TOLERANCE,
};
use crate::urdf::floating_base::floating_base;
pub use crate::urdf::floating_base::BASE_COORDINATES;
use crate::urdf::ground_contacts::{ground_contacts, ground_features, lowest_features};
use crate::urdf::parse::{line_of, Shape, UrdfRobot};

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
    /// Whether the base rests on the ground (`fixed`, the default) or moves.
    #[serde(default, skip_serializing_if = "BaseSpec::is_fixed")]
    pub base: BaseSpec,
}

/// `[robot.base]`: how the base link moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct BaseSpec {
    /// `fixed` or `trajectory`.
    pub kind: BaseKind,
}

impl BaseSpec {
    fn is_fixed(&self) -> bool {
        self.kind == BaseKind::Fixed
    }
}

/// How the base link moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum BaseKind {
    /// At rest at `base_xyz`, `base_rpy` (the thesis' passive body system
    /// on the ground, §5.1).
    #[default]
    Fixed,
    /// A floating base: its six coordinates [`BASE_COORDINATES`] move as
    /// joints of `motion`, each an offset added to `base_xyz` / `base_rpy`
    /// (held at zero when it has no trajectory). The ground reaction is then
    /// the whole robot's rate of change of momentum minus gravity.
    Trajectory,
}

/// The contacts of a URDF motion scenario.
#[derive(Clone, Debug, PartialEq)]
pub enum UrdfContactsSpec {
    /// `contacts = "geometry"`: from the base link's collision shapes.
    Geometry,
    /// `[[contacts]]`, as in the static scenario.
    List(Vec<Contact>),
    /// `contacts = { links = ["FL_foot", …] }`: the named links' collision
    /// shapes where they touch the ground at t = 0, kept there for the
    /// whole motion (a stance, [`crate::motion::stance`]).
    Links(Vec<String>),
}

impl Serialize for UrdfContactsSpec {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            UrdfContactsSpec::Geometry => s.serialize_str("geometry"),
            UrdfContactsSpec::List(list) => list.serialize(s),
            UrdfContactsSpec::Links(links) => LinksTable {
                links: links.clone(),
            }
            .serialize(s),
        }
    }
}

/// `{ links = [...] }`.
#[derive(Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
struct LinksTable {
    /// The links that stand on the ground, by URDF name.
    links: Vec<String>,
}

impl<'de> Deserialize<'de> for UrdfContactsSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
        use serde::de::{self, MapAccess, SeqAccess, Visitor};
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = UrdfContactsSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(r#""geometry", a list of contacts, or { links = [...] }"#)
            }
            fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<Self::Value, E> {
                match v {
                    "geometry" => Ok(UrdfContactsSpec::Geometry),
                    _ => Err(E::invalid_value(de::Unexpected::Str(v), &self)),
                }
            }
            fn visit_seq<A: SeqAccess<'de>>(
                self,
                seq: A,
            ) -> std::result::Result<Self::Value, A::Error> {
                Vec::<Contact>::deserialize(SeqAccessDeserializer::new(seq))
                    .map(UrdfContactsSpec::List)
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                map: A,
            ) -> std::result::Result<Self::Value, A::Error> {
                let t = LinksTable::deserialize(MapAccessDeserializer::new(map))?;
                Ok(UrdfContactsSpec::Links(t.links))
            }
        }
        d.deserialize_any(V)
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
        let links = g.subschema_for::<LinksTable>();
        schemars::json_schema!({
            "description": "The contacts: the keyword \"geometry\", a list of contacts as in the static scenario, or the links that stand on the ground.",
            "anyOf": [
                { "const": "geometry", "description": "The base link's collision shapes' lowest points within contact_tolerance of the ground." },
                list,
                links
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
    /// How far a stance contact (`contacts = { links = [...] }`) may move,
    /// relative to the stance's size ([`crate::motion::Stance::new`];
    /// default 1e-3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stance_tolerance: Option<f64>,
    /// h_s: the grid spacing of the percentage-stability computation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h_s: Option<f64>,
}

impl UrdfMotionScenario {
    /// The robot of `urdf` (the text of the file `robot.urdf`) as a tree.
    /// A moving base is carried by six massless virtual links from F_0, one
    /// joint per base coordinate ([`BASE_COORDINATES`]), so the tree's
    /// Newton–Euler recursion (§5.2–5.3) runs unchanged from a root at rest
    /// and its root wrench is the ground reaction. The URDF links follow
    /// them, from index [`Self::link_offset`].
    pub fn tree(&self, urdf: &str) -> Result<(UrdfRobot, KinematicTree)> {
        // The parser names the text itself `urdf`: here that is `robot.urdf`.
        let robot = UrdfRobot::parse(urdf).map_err(|e| match e {
            Error::Invalid { field, reason } if field == "urdf" => {
                Error::invalid("robot.urdf", reason)
            }
            e => under("robot.urdf: ", e),
        })?;
        self.tree_of(robot)
    }

    /// As [`Self::tree`], for a robot given as [`UrdfRobot`] rather than as
    /// text (links in topological order, base first).
    pub fn tree_of(&self, robot: UrdfRobot) -> Result<(UrdfRobot, KinematicTree)> {
        let r = &self.robot;
        let xyz = bounded3("robot.base_xyz", r.base_xyz, MAX_LENGTH, " m")?;
        let rpy = finite3("robot.base_rpy", r.base_rpy)?;
        let gravity = bounded("robot.gravity", r.gravity, MAX_GRAVITY, " m/s²")?;
        let built = if r.base.kind == BaseKind::Trajectory {
            let links = floating_base(&robot, xyz, rpy)?;
            KinematicTree::new(links, Matrix3::identity(), Vector3::zeros(), gravity)
        } else {
            KinematicTree::new(
                robot.links.clone(),
                rpy_rotation(rpy),
                Vector3::from(xyz),
                gravity,
            )
        };
        let tree = built.map_err(|e| under("robot.urdf: ", e))?;
        Ok((robot, tree))
    }

    /// The index of the URDF's base link in [`Self::tree`]'s links: 6 after
    /// the virtual links of a moving base, else 0.
    pub fn link_offset(&self) -> usize {
        match self.robot.base.kind {
            BaseKind::Fixed => 0,
            BaseKind::Trajectory => BASE_COORDINATES.len(),
        }
    }

    /// Checks every field and builds the motion model; `urdf` is the text
    /// of the file `robot.urdf`.
    pub fn build(&self, urdf: &str) -> Result<MotionModel> {
        let (robot, tree) = self.tree(urdf)?;
        self.model(urdf, robot, tree)
    }

    /// As [`Self::build`], for a robot given as [`UrdfRobot`]: the same
    /// model as from the text that writes it, without reading text (errors
    /// name no URDF line). For callers that make many robots in code, such
    /// as a planner certifying its moves.
    pub fn build_robot(&self, robot: UrdfRobot) -> Result<MotionModel> {
        let (robot, tree) = self.tree_of(robot)?;
        self.model("", robot, tree)
    }

    /// The motion model of `tree` (built from `robot`, read from the text
    /// `urdf`, which only names lines in errors).
    fn model(&self, urdf: &str, robot: UrdfRobot, tree: KinematicTree) -> Result<MotionModel> {
        let names = tree.joint_names().to_vec();
        let floating = self.robot.base.kind == BaseKind::Trajectory;
        self.check_posture(urdf, &tree, &names)?;
        for name in self.motion.keys() {
            if !names.contains(name) {
                let what = if BASE_COORDINATES.contains(&name.as_str()) {
                    "is a coordinate of a moving base: set `robot.base.kind = \"trajectory\"`"
                } else if tree
                    .links()
                    .iter()
                    .any(|l| l.joint.as_ref().is_some_and(|j| &j.name == name))
                {
                    "is a fixed joint: it takes no trajectory"
                } else {
                    "is not a joint of the URDF robot"
                };
                return Err(Error::invalid(format!("motion.{name}"), what));
            }
        }
        let held_base = |n: &str| floating && BASE_COORDINATES.contains(&n);
        if let Some(name) = names.iter().find(|n| {
            !self.motion.contains_key(*n) && !self.robot.posture.contains_key(*n) && !held_base(n)
        }) {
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
                // Held over the whole grid: the quintic from q to q (eq.
                // 5.32) is constant, with zero rates; a base coordinate
                // without a trajectory keeps its offset 0.
                None => {
                    let q = self.robot.posture.get(name).copied().unwrap_or(0.0);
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
        if self.stance_tolerance.is_some() && !matches!(self.contacts, UrdfContactsSpec::Links(_)) {
            return Err(Error::invalid(
                "stance_tolerance",
                "applies to a stance, `contacts = { links = [...] }`, only",
            ));
        }
        let (contacts, stance) = match &self.contacts {
            UrdfContactsSpec::List(list) => (list.clone(), None),
            UrdfContactsSpec::Geometry if floating => {
                return Err(Error::invalid(
                    "contacts",
                    "the base moves, so it does not rest on the ground: name the links that \
                     stand on it, `contacts = { links = [...] }`, or list the contacts",
                ))
            }
            UrdfContactsSpec::Geometry => {
                let (rot, origin) = tree.base_pose();
                let points = ground_contacts(
                    robot.base(),
                    robot.base_collisions(),
                    &rot,
                    &origin,
                    self.contact_tolerance,
                )
                .map_err(|e| under("contacts: ", e))?;
                (points.into_iter().map(Contact::ground).collect(), None)
            }
            UrdfContactsSpec::Links(links) => {
                let stance = self.stance(&robot, &tree, &motion, links)?;
                let points = stance.contacts().iter().map(|c| Contact::ground(c.start));
                (points.collect(), Some(stance))
            }
        };
        // Tree link k is URDF link k − offset (a moving base's virtual links
        // come first and have no geometry).
        let offset = self.link_offset();
        let boxes = (0..tree.links().len())
            .map(|k| {
                match k
                    .checked_sub(offset)
                    .and_then(|i| robot.collisions.get(i))
                    .map(Vec::as_slice)
                {
                    Some([c]) => match c.geometry {
                        Shape::Box(dims) => Some((c.rotation, c.translation, dims)),
                        _ => None,
                    },
                    _ => None,
                }
            })
            .collect();
        let set = ContactSet::new(&contacts, self.mu)?;
        let model = MotionModel::with_robot(
            RobotDynamics::Tree(tree),
            names,
            motion,
            grid,
            set,
            self.friction,
        )?
        .with_link_boxes(boxes);
        Ok(match stance {
            Some(s) => model.with_stance(s),
            None => model,
        })
    }

    /// The stance of the named links: where each touches the ground at
    /// t = 0, posed by the forward recursion at t = 0 (eqs. 5.10–5.23).
    fn stance(
        &self,
        robot: &UrdfRobot,
        tree: &KinematicTree,
        motion: &[Trajectory],
        links: &[String],
    ) -> Result<Stance> {
        let mut ws = tree.workspace();
        tree.ground_loads_at(&mut ws, motion, 0.0)?;
        let offset = self.link_offset();
        let mut contacts = Vec::new();
        for (j, name) in links.iter().enumerate() {
            let field = format!("contacts.links[{j}]");
            let Some(i) = robot.links.iter().position(|l| &l.name == name) else {
                return Err(Error::invalid(
                    field,
                    format!("\"{name}\" is not a link of the URDF robot"),
                ));
            };
            if links[..j].contains(name) {
                return Err(Error::invalid(field, format!("\"{name}\" is named twice")));
            }
            let s = ws.link(offset + i).expect("one state per link");
            let features = ground_features(
                name,
                &robot.collisions[i],
                &s.rotation,
                &s.origin,
                self.contact_tolerance,
            )
            .map_err(|e| under(&format!("{field}: "), e))?;
            for (feature, start) in features {
                contacts.push(StanceContact {
                    link: offset + i,
                    link_name: name.clone(),
                    feature,
                    start,
                });
            }
        }
        // Every other link's shapes must stay above the ground.
        let mut clearance = Vec::new();
        for (i, l) in robot.links.iter().enumerate() {
            if !links.contains(&l.name) {
                for f in lowest_features(&robot.collisions[i]) {
                    clearance.push((offset + i, l.name.clone(), f));
                }
            }
        }
        let com = tree.center_of_mass(&ws).unwrap_or([0.0; 3]);
        Ok(Stance::new(
            contacts,
            self.stance_tolerance.unwrap_or(DEFAULT_STANCE_TOLERANCE),
            com,
        )?
        .with_clearance(clearance))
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

//! A URDF robot description (text in, no file I/O) reduced to a
//! [`KinematicTree`](crate::urdf::KinematicTree) and its links' collision geometry.
//!
//! Parsing is by the urdf-rs crate. What it reads and this module does not
//! support is an error naming the joint or link and its line in the text:
//! `floating`, `planar` and `spherical` joints, `<mimic>`, a tree with more
//! than one root or a link with two parents. What does not change the rigid
//! body dynamics is ignored by design: `<visual>`, `<material>`, joint
//! `<limit>` (not checked against the trajectories), `<dynamics>` (damping
//! and friction are not modelled), `<calibration>`, `<safety_controller>`,
//! and elements urdf-rs skips (`<transmission>`, `<gazebo>`).

use std::collections::HashMap;

use nalgebra::{Matrix3, Vector3};

use crate::dynamics::kinematic_tree::{rpy_rotation, JointKind, TreeJoint, TreeLink};
use crate::error::{bounded, bounded3, Error, Result, MAX_INERTIA, MAX_LENGTH, MAX_MASS};
use crate::icubes::body::inertia_tensor;

/// Most links (and so joints) a URDF robot may have, checked before the
/// tree is built.
pub const MAX_LINKS: usize = 10_000;

/// Largest URDF text accepted, bytes, checked before parsing.
pub const MAX_URDF_BYTES: usize = 64 << 20;

/// A collision shape of a link, in the link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionShape {
    /// Rotation of the shape frame in the link frame.
    pub rotation: Matrix3<f64>,
    /// Origin of the shape frame (its centre) in the link frame, m.
    pub translation: Vector3<f64>,
    /// The shape.
    pub geometry: Shape,
}

/// The collision geometries the ground contacts are taken from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A box with edge lengths along its frame axes, m.
    Box([f64; 3]),
    /// A cylinder along its frame's z axis, m.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length, m.
        length: f64,
    },
    /// A sphere, m.
    Sphere(f64),
    /// A shape the contacts cannot be taken from (mesh, capsule): named.
    Other(&'static str),
}

/// A parsed URDF robot: its links in tree order and their collision
/// shapes.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfRobot {
    /// The robot's name.
    pub name: String,
    /// The links, base first, parents before children.
    pub links: Vec<TreeLink>,
    /// Every link's collision shapes, in the order of `links`.
    pub collisions: Vec<Vec<CollisionShape>>,
}

/// The 1-based line of the first `<tag ... name="name"` in `text`, if any.
pub fn line_of(text: &str, tag: &str, name: &str) -> Option<usize> {
    named_tags(text)
        .find(|t| t.tag == tag && t.name == name)
        .map(|t| t.line)
}

/// An opening tag `<tag ... name="…"` of the text, with its 1-based line.
struct NamedTag<'a> {
    tag: &'a str,
    name: &'a str,
    line: usize,
}

/// Every opening tag with a `name` attribute, in text order, in one pass:
/// the line count is carried forward, never recounted from the start (a
/// count per link made a 10 000-link URDF take over a minute).
fn named_tags(text: &str) -> impl Iterator<Item = NamedTag<'_>> {
    let mut from = 0;
    let mut line = 1;
    let mut counted = 0;
    std::iter::from_fn(move || loop {
        let start = from + text[from..].find('<')?;
        let rest = &text[start + 1..];
        let tag_len = rest
            .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
            .unwrap_or(rest.len());
        let tag = &rest[..tag_len];
        let after = &rest[tag_len..];
        // The head ends at the next `>` (an attribute value cannot hold a
        // raw `<`, so the next tag starts after it).
        let head_len = after.find('>').unwrap_or(after.len());
        let head = &after[..head_len];
        from = start + 1 + tag_len + head_len;
        if !after.starts_with(|c: char| c.is_whitespace()) {
            continue;
        }
        let Some(name) = name_attribute(head) else {
            continue;
        };
        line += text.as_bytes()[counted..start]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        counted = start;
        return Some(NamedTag { tag, name, line });
    })
}

/// The value of the `name` attribute in a tag's attribute text.
fn name_attribute(head: &str) -> Option<&str> {
    let mut from = 0;
    while let Some(i) = head[from..].find("name") {
        let at = from + i;
        from = at + 4;
        if !head[..at].ends_with(|c: char| c.is_whitespace()) {
            continue;
        }
        let Some(rest) = head[from..].trim_start().strip_prefix('=') else {
            continue;
        };
        let rest = rest.trim_start();
        let Some(quote) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') else {
            continue;
        };
        let value = &rest[1..];
        return value.find(quote).map(|end| &value[..end]);
    }
    None
}

/// The lines of the `<link>` and `<joint>` tags by name, from one pass over
/// the text; for a name given twice, every line in text order.
struct Lines<'a> {
    links: HashMap<&'a str, Vec<usize>>,
    joints: HashMap<&'a str, Vec<usize>>,
}

impl<'a> Lines<'a> {
    fn new(text: &'a str) -> Self {
        let mut lines = Self {
            links: HashMap::new(),
            joints: HashMap::new(),
        };
        for t in named_tags(text) {
            let map = match t.tag {
                "link" => &mut lines.links,
                "joint" => &mut lines.joints,
                _ => continue,
            };
            map.entry(t.name).or_default().push(t.line);
        }
        lines
    }

    /// `tag "name" (line L)`, the `k`-th tag of that name (0: the first),
    /// without the line when it is not found.
    fn at_nth(&self, tag: &str, name: &str, k: usize) -> String {
        let map = if tag == "link" {
            &self.links
        } else {
            &self.joints
        };
        match map.get(name).and_then(|l| l.get(k).or(l.first())) {
            Some(l) => format!("{tag} \"{name}\" (line {l})"),
            None => format!("{tag} \"{name}\""),
        }
    }

    fn at(&self, tag: &str, name: &str) -> String {
        self.at_nth(tag, name, 0)
    }
}

fn finite_all(field: &str, v: &[f64]) -> Result<()> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::invalid(field, "must be finite"))
    }
}

impl UrdfRobot {
    /// Parses URDF text. Errors are [`Error::Invalid`] with the field
    /// `urdf` (a parse error, as urdf-rs reports it) or naming the joint or
    /// link and its line.
    pub fn parse(text: &str) -> Result<Self> {
        if text.len() > MAX_URDF_BYTES {
            return Err(Error::invalid(
                "urdf",
                format!("larger than {MAX_URDF_BYTES} bytes"),
            ));
        }
        let robot = urdf_rs::read_from_string(text)
            .map_err(|e| Error::invalid("urdf", format!("not a valid URDF robot: {e}")))?;
        if robot.links.len() > MAX_LINKS || robot.joints.len() > MAX_LINKS {
            return Err(Error::invalid(
                "urdf",
                format!("more than {MAX_LINKS} links or joints"),
            ));
        }
        // Without links there is no root either; that is not a loop.
        if robot.links.is_empty() {
            return Err(Error::invalid(
                "urdf",
                "the robot has no links (a URDF robot needs at least one <link>, its base)",
            ));
        }
        let lines = Lines::new(text);
        let mut index: HashMap<&str, usize> = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if index.insert(l.name.as_str(), i).is_some() {
                return Err(Error::invalid(
                    lines.at_nth("link", &l.name, 1),
                    "a second link of this name",
                ));
            }
        }
        // The joint carrying each link, and the children of each link.
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        let mut names = HashMap::new();
        for (ji, j) in robot.joints.iter().enumerate() {
            let here = || lines.at("joint", &j.name);
            if names.insert(j.name.as_str(), ji).is_some() {
                return Err(Error::invalid(
                    lines.at_nth("joint", &j.name, 1),
                    "a second joint of this name",
                ));
            }
            match j.joint_type {
                urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic
                | urdf_rs::JointType::Fixed => {}
                ref other => {
                    return Err(Error::invalid(
                        here(),
                        format!(
                            "joint type `{}` is not supported (revolute, continuous, prismatic or fixed)",
                            format!("{other:?}").to_lowercase()
                        ),
                    ))
                }
            }
            if j.mimic.is_some() {
                return Err(Error::invalid(
                    here(),
                    "<mimic> is not supported: give the joint its own trajectory",
                ));
            }
            let p = *index.get(j.parent.link.as_str()).ok_or_else(|| {
                Error::invalid(
                    here(),
                    format!("parent link \"{}\" does not exist", j.parent.link),
                )
            })?;
            let c = *index.get(j.child.link.as_str()).ok_or_else(|| {
                Error::invalid(
                    here(),
                    format!("child link \"{}\" does not exist", j.child.link),
                )
            })?;
            if let Some(other) = parent_joint[c] {
                return Err(Error::invalid(
                    here(),
                    format!(
                        "link \"{}\" already has the parent joint \"{}\" (a URDF is a tree)",
                        j.child.link, robot.joints[other].name
                    ),
                ));
            }
            parent_joint[c] = Some(ji);
            children[p].push(c);
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&i| parent_joint[i].is_none())
            .collect();
        let base = match roots.as_slice() {
            [b] => *b,
            [] => {
                return Err(Error::invalid(
                    "urdf",
                    "no root link (the joints form a loop)",
                ))
            }
            many => {
                let list: Vec<String> = many
                    .iter()
                    .map(|&i| lines.at("link", &robot.links[i].name))
                    .collect();
                return Err(Error::invalid(
                    "urdf",
                    format!("more than one root link: {}", list.join(", ")),
                ));
            }
        };
        // Tree order: depth first from the base, children in file order.
        let mut order = Vec::with_capacity(robot.links.len());
        let mut stack = vec![base];
        while let Some(i) = stack.pop() {
            order.push(i);
            stack.extend(children[i].iter().rev());
        }
        if order.len() != robot.links.len() {
            let mut reached = vec![false; robot.links.len()];
            order.iter().for_each(|&i| reached[i] = true);
            let lost = (0..robot.links.len())
                .find(|&i| !reached[i])
                .map(|i| lines.at("link", &robot.links[i].name))
                .unwrap_or_default();
            return Err(Error::invalid(
                "urdf",
                format!("{lost} is not connected to the base (a loop of joints)"),
            ));
        }
        let mut position = vec![0; robot.links.len()];
        for (k, &i) in order.iter().enumerate() {
            position[i] = k;
        }
        let mut links = Vec::with_capacity(order.len());
        for &i in &order {
            let l = &robot.links[i];
            let here = lines.at("link", &l.name);
            let inl = &l.inertial;
            bounded3(
                &format!("{here}: inertial.origin.xyz"),
                *inl.origin.xyz,
                MAX_LENGTH,
                " m",
            )?;
            finite_all(&format!("{here}: inertial.origin.rpy"), &*inl.origin.rpy)?;
            let m = bounded(
                &format!("{here}: inertial.mass"),
                inl.mass.value,
                MAX_MASS,
                " kg",
            )?;
            if m < 0.0 {
                return Err(Error::invalid(
                    format!("{here}: inertial.mass"),
                    "must be finite and not negative",
                ));
            }
            let t = &inl.inertia;
            for (attribute, x) in [
                ("ixx", t.ixx),
                ("ixy", t.ixy),
                ("ixz", t.ixz),
                ("iyy", t.iyy),
                ("iyz", t.iyz),
                ("izz", t.izz),
            ] {
                bounded(
                    &format!("{here}: inertial.inertia.{attribute}"),
                    x,
                    MAX_INERTIA,
                    " kg·m²",
                )?;
            }
            let rows = [
                [t.ixx, t.ixy, t.ixz],
                [t.ixy, t.iyy, t.iyz],
                [t.ixz, t.iyz, t.izz],
            ];
            let local = inertia_tensor(&format!("{here}: inertial.inertia"), &rows)?;
            let r = rpy_rotation(*inl.origin.rpy);
            let joint = match parent_joint[i] {
                None => None,
                Some(ji) => {
                    let j = &robot.joints[ji];
                    let jhere = lines.at("joint", &j.name);
                    bounded3(
                        &format!("{jhere}: origin.xyz"),
                        *j.origin.xyz,
                        MAX_LENGTH,
                        " m",
                    )?;
                    finite_all(&format!("{jhere}: origin.rpy"), &*j.origin.rpy)?;
                    finite_all(&format!("{jhere}: axis"), &*j.axis.xyz)?;
                    let kind = match j.joint_type {
                        urdf_rs::JointType::Revolute => JointKind::Revolute,
                        urdf_rs::JointType::Continuous => JointKind::Continuous,
                        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                        _ => JointKind::Fixed,
                    };
                    let axis = Vector3::from(*j.axis.xyz);
                    if kind.is_moving() && axis.norm() <= 1e-12 {
                        return Err(Error::invalid(
                            format!("{jhere}: axis"),
                            "must be a non-zero vector",
                        ));
                    }
                    Some(TreeJoint {
                        name: j.name.clone(),
                        kind,
                        parent: position[index[j.parent.link.as_str()]],
                        rotation: rpy_rotation(*j.origin.rpy),
                        translation: Vector3::from(*j.origin.xyz),
                        axis,
                        coordinate: None,
                    })
                }
            };
            links.push(TreeLink {
                name: l.name.clone(),
                joint,
                mass: m,
                com: Vector3::from(*inl.origin.xyz),
                inertia: r * local * r.transpose(),
            });
        }
        let collisions = order
            .iter()
            .map(|&i| collision_shapes(&robot.links[i], &lines))
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            name: robot.name,
            links,
            collisions,
        })
    }

    /// The base link's name.
    pub fn base(&self) -> &str {
        &self.links[0].name
    }

    /// The base link's collision shapes.
    pub fn base_collisions(&self) -> &[CollisionShape] {
        &self.collisions[0]
    }
}

/// A link's collision shapes, checked (finite origins, positive bounded
/// dimensions); errors name the link's line and the collision's index.
fn collision_shapes(l: &urdf_rs::Link, lines: &Lines) -> Result<Vec<CollisionShape>> {
    let mut shapes = Vec::with_capacity(l.collision.len());
    for (ci, c) in l.collision.iter().enumerate() {
        let field = format!("{}: collision[{ci}]", lines.at("link", &l.name));
        bounded3(
            &format!("{field}.origin.xyz"),
            *c.origin.xyz,
            MAX_LENGTH,
            " m",
        )?;
        finite_all(&format!("{field}.origin.rpy"), &*c.origin.rpy)?;
        let geometry = match &c.geometry {
            urdf_rs::Geometry::Box { size } => Shape::Box(**size),
            urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
                radius: *radius,
                length: *length,
            },
            urdf_rs::Geometry::Sphere { radius } => Shape::Sphere(*radius),
            urdf_rs::Geometry::Capsule { .. } => Shape::Other("capsule"),
            urdf_rs::Geometry::Mesh { .. } => Shape::Other("mesh"),
        };
        let dims: Vec<f64> = match geometry {
            Shape::Box(d) => d.to_vec(),
            Shape::Cylinder { radius, length } => vec![radius, length],
            Shape::Sphere(r) => vec![r],
            Shape::Other(_) => vec![],
        };
        if dims.iter().any(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(Error::invalid(
                format!("{field}.geometry"),
                "dimensions must be positive and finite",
            ));
        }
        for d in &dims {
            bounded(&format!("{field}.geometry"), *d, MAX_LENGTH, " m")?;
        }
        shapes.push(CollisionShape {
            rotation: rpy_rotation(*c.origin.rpy),
            translation: Vector3::from(*c.origin.xyz),
            geometry,
        });
    }
    Ok(shapes)
}

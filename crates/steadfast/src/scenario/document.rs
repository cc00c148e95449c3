//! The scenario document: one text (TOML or JSON), read once, into one of
//! the four kinds every front end matches on — a static scenario (thesis
//! ch. 4), an I-Cubes motion (ch. 5–6, Fig. 6.1), a URDF robot's motion, or
//! a planning problem. The kind comes from the top-level keys: a `robot`
//! table makes a motion (a URDF one when it names `urdf`), `start` or
//! `goal` a planning problem, anything else a static scenario (whose
//! reader then names what is missing).
//!
//! The text is parsed once into a generic document for its kind, and the
//! typed read reuses it; the rules of [`crate::text`] hold for every kind
//! (strict lengths, the size cap, line and column in errors). The library
//! reads no file: CSV samples a motion names are read by the front end
//! through the `files` callback of [`Document::parse_with`]; the URDF file
//! of a URDF motion is only recorded ([`Document::urdf_path`]) and its text
//! handed to the model builder by the front end.

#[cfg(feature = "urdf")]
use std::f64::consts::TAU;

use serde::de::DeserializeOwned;
use serde::Deserialize;

use crate::contact::FrictionModel;
use crate::motion::MotionScenario;
use crate::scenario::csv;
use crate::scenario::statics::Scenario;
use crate::text::{self, Format, Generic, TextError, TomlTable};
#[cfg(feature = "urdf")]
use crate::urdf::UrdfMotionScenario;

/// A scenario text read: its kind and its typed content.
#[derive(Clone, Debug, PartialEq)]
pub enum Document {
    /// Contacts and one load (`loads` or `reaction`; no `robot`).
    Static(Box<Scenario>),
    /// A chain of I-Cubes body systems moving (a `robot` table).
    Motion(Box<MotionScenario>),
    /// A URDF robot moving (a `robot` table naming a `urdf` file).
    #[cfg(feature = "urdf")]
    UrdfMotion(Box<UrdfMotionScenario>),
    /// A reconfiguration planning problem (`start` and `goal`).
    Plan(Box<PlanDocument>),
}

/// The kind of a [`Document`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// [`Document::Static`].
    Static,
    /// [`Document::Motion`].
    Motion,
    /// A URDF motion (`Document::UrdfMotion`, with the `urdf` feature).
    UrdfMotion,
    /// [`Document::Plan`].
    Plan,
}

impl Kind {
    /// What the kind is, for messages: `static scenario`, …
    pub fn label(self) -> &'static str {
        match self {
            Kind::Static => "static scenario",
            Kind::Motion => "motion scenario",
            Kind::UrdfMotion => "motion scenario of a URDF robot",
            Kind::Plan => "planning problem",
        }
    }

    /// How the kind is recognised, for messages.
    pub fn mark(self) -> &'static str {
        match self {
            Kind::Static => "no [robot] table",
            Kind::Motion => "a [robot] table",
            Kind::UrdfMotion => "a [robot] table naming a URDF file",
            Kind::Plan => "`start` and `goal`",
        }
    }
}

/// What every kind of scenario states: its name and description, μ, the
/// friction model and the percentage-stability grid spacing h_s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Header<'a> {
    /// Short title.
    pub name: Option<&'a str>,
    /// Free text.
    pub description: Option<&'a str>,
    /// μ, the common coefficient of static friction.
    pub mu: f64,
    /// The friction model.
    pub friction: FrictionModel,
    /// h_s, the grid spacing of the percentage search (none for a plan).
    pub h_s: Option<f64>,
}

/// The header fields a planning problem shares with the other kinds.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
struct PlanHeader {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    mu: f64,
    #[serde(default)]
    friction: FrictionModel,
}

/// A planning problem: its header, and its text for the planner's own
/// typed read ([`PlanDocument::parse`]), under the same rules.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanDocument {
    header: PlanHeader,
    text: String,
    format: Format,
}

impl PlanDocument {
    /// The planner's problem type `T` from the document, with line and
    /// column in its errors.
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, TextError> {
        text::parse(&self.text, self.format)
    }
}

/// The text of a file a scenario names, as the front end read it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NamedText {
    /// The file as messages show it (the path the front end resolved).
    pub shown: String,
    /// Its text.
    pub text: String,
}

impl Document {
    /// The document of `text`, which may name no CSV file (a URDF file is
    /// only recorded): the entry point where no file can be read.
    pub fn parse(text: &str, format: Format) -> Result<Self, TextError> {
        Self::parse_with(text, format, &mut |_| {
            Err(
                "names a file, and this reader takes the scenario text alone: \
                 give the samples inline"
                    .into(),
            )
        })
    }

    /// The document of `text`; `files(path)` gives the text of a CSV file
    /// the scenario names (`path` as written in it; the front end resolves
    /// it) or why it cannot be read.
    pub fn parse_with(
        text: &str,
        format: Format,
        files: &mut dyn FnMut(&str) -> Result<NamedText, String>,
    ) -> Result<Self, TextError> {
        let doc = Generic::parse(text, format)?;
        let kind = kind_of(&doc);
        // A typed error says which schema the text was read against.
        Self::typed(text, format, doc, kind, files).map_err(|mut e| {
            if e.file.is_none() {
                e.reason = format!(
                    "{} (read as a {}: it has {})",
                    e.reason,
                    kind.label(),
                    kind.mark()
                );
            }
            e
        })
    }

    fn typed(
        text: &str,
        format: Format,
        doc: Generic,
        kind: Kind,
        files: &mut dyn FnMut(&str) -> Result<NamedText, String>,
    ) -> Result<Self, TextError> {
        match kind {
            Kind::Static => Ok(Document::Static(Box::new(text::typed(text, doc)?))),
            Kind::Motion => Ok(Document::Motion(Box::new(match doc {
                Generic::Toml(mut t) => {
                    if icubes_csv(&mut t, files)? {
                        text::from_toml_table(t)?
                    } else {
                        text::typed(text, Generic::Toml(t))?
                    }
                }
                doc => text::typed(text, doc)?,
            }))),
            #[cfg(feature = "urdf")]
            Kind::UrdfMotion => Ok(Document::UrdfMotion(Box::new(match doc {
                Generic::Toml(mut t) => {
                    if urdf_csv(&mut t, files)? {
                        text::from_toml_table(t)?
                    } else {
                        text::typed(text, Generic::Toml(t))?
                    }
                }
                doc => text::typed(text, doc)?,
            }))),
            #[cfg(not(feature = "urdf"))]
            Kind::UrdfMotion => Err(TextError::new(
                None,
                "robot.urdf".into(),
                "a URDF robot: this build of steadfast has no URDF support (the `urdf` feature)",
            )),
            Kind::Plan => {
                // The planner's typed read checks the rest, lengths included.
                let header = text::from_generic(doc)?;
                Ok(Document::Plan(Box::new(PlanDocument {
                    header,
                    text: text.to_string(),
                    format,
                })))
            }
        }
    }

    /// The kind of the document.
    pub fn kind(&self) -> Kind {
        match self {
            Document::Static(_) => Kind::Static,
            Document::Motion(_) => Kind::Motion,
            #[cfg(feature = "urdf")]
            Document::UrdfMotion(_) => Kind::UrdfMotion,
            Document::Plan(_) => Kind::Plan,
        }
    }

    /// The fields every kind shares.
    pub fn header(&self) -> Header<'_> {
        match self {
            Document::Static(s) => Header {
                name: s.name.as_deref(),
                description: s.description.as_deref(),
                mu: s.mu,
                friction: s.friction,
                h_s: s.h_s,
            },
            Document::Motion(s) => Header {
                name: s.name.as_deref(),
                description: s.description.as_deref(),
                mu: s.mu,
                friction: s.friction,
                h_s: s.h_s,
            },
            #[cfg(feature = "urdf")]
            Document::UrdfMotion(s) => Header {
                name: s.name.as_deref(),
                description: s.description.as_deref(),
                mu: s.mu,
                friction: s.friction,
                h_s: s.h_s,
            },
            Document::Plan(p) => Header {
                name: p.header.name.as_deref(),
                description: p.header.description.as_deref(),
                mu: p.header.mu,
                friction: p.header.friction,
                h_s: None,
            },
        }
    }

    /// The URDF file a URDF motion names (`robot.urdf`, as written: the
    /// front end resolves and reads it).
    pub fn urdf_path(&self) -> Option<&str> {
        match self {
            #[cfg(feature = "urdf")]
            Document::UrdfMotion(s) => Some(&s.robot.urdf),
            _ => None,
        }
    }
}

/// The kind of a parsed document, by its top-level keys.
fn kind_of(doc: &Generic) -> Kind {
    if doc.has("robot") {
        if doc.has_in("robot", "urdf") {
            Kind::UrdfMotion
        } else {
            Kind::Motion
        }
    } else if doc.has("start") || doc.has("goal") {
        Kind::Plan
    } else {
        Kind::Static
    }
}

fn samples_value(rows: Vec<[f64; 2]>) -> toml::Value {
    toml::Value::Array(
        rows.into_iter()
            .map(|[t, q]| toml::Value::Array(vec![toml::Value::Float(t), toml::Value::Float(q)]))
            .collect(),
    )
}

fn field_error(field: &str, reason: impl Into<String>) -> TextError {
    TextError::new(None, field.to_string(), reason)
}

/// An I-Cubes `[[motion]]` entry may give its samples in a CSV file instead
/// of inline: `csv = "theta.csv"` (two columns t (s), q (rad); a header
/// line and `#` comments allowed) with `interpolation`. The file's rows
/// become the entry's `samples`, so the typed reader sees one schema.
/// Whether any entry named a file.
fn icubes_csv(
    doc: &mut TomlTable,
    files: &mut dyn FnMut(&str) -> Result<NamedText, String>,
) -> Result<bool, TextError> {
    let mut any = false;
    if let Some(toml::Value::Array(motions)) = doc.get_mut("motion") {
        for (k, m) in motions.iter_mut().enumerate() {
            let Some(table) = m.as_table_mut() else {
                continue;
            };
            let Some(name) = table.remove("csv") else {
                continue;
            };
            let field = format!("motion[{k}].csv");
            let name = name
                .as_str()
                .ok_or_else(|| field_error(&field, "must be a file name"))?;
            let file = files(name).map_err(|m| field_error(&field, m))?;
            let rows = csv::samples(&file.shown, &file.text)?;
            table.insert("kind".into(), toml::Value::String("samples".into()));
            table.insert("samples".into(), samples_value(rows));
            any = true;
        }
    }
    Ok(any)
}

/// A URDF motion may be `motion = { csv = "q.csv", interpolation = … }`: a
/// CSV file whose header is `t` then one column per joint name, one row per
/// sample. Its columns become one sampled motion per joint. Whether the
/// motion named a file.
#[cfg(feature = "urdf")]
fn urdf_csv(
    doc: &mut TomlTable,
    files: &mut dyn FnMut(&str) -> Result<NamedText, String>,
) -> Result<bool, TextError> {
    // Quaternion columns give the orientation itself: read before `motion`
    // is borrowed.
    let base_rpy = doc.get("robot").and_then(|r| r.get("base_rpy")).cloned();
    let Some(toml::Value::Table(m)) = doc.get_mut("motion") else {
        return Ok(false);
    };
    let Some(name) = m.get("csv").and_then(|c| c.as_str()).map(String::from) else {
        return Ok(false);
    };
    m.remove("csv");
    let interpolation = m
        .remove("interpolation")
        .ok_or_else(|| field_error("motion.interpolation", "missing (\"linear\" or \"cubic\")"))?;
    if let Some(k) = m.keys().next() {
        return Err(field_error(
            &format!("motion.{k}"),
            "a CSV motion takes only `csv` and `interpolation`",
        ));
    }
    let file = files(&name).map_err(|e| field_error("motion.csv", e))?;
    let mut columns = csv::joint_columns(&file.shown, &file.text)?;
    quaternion_columns(&mut columns, base_rpy.as_ref())?;
    for (joint, rows) in columns {
        let mut t = toml::Table::new();
        t.insert("kind".into(), toml::Value::String("samples".into()));
        t.insert("samples".into(), samples_value(rows));
        t.insert("interpolation".into(), interpolation.clone());
        m.insert(joint, toml::Value::Table(t));
    }
    Ok(true)
}

/// The base orientation columns of a quaternion, a motion capture's form:
/// the four columns become `base_roll`, `base_pitch`, `base_yaw` samples
/// (the URDF convention, [`crate::urdf::rpy_from_quaternion`]), each angle
/// unwrapped from row to row so that the interpolation between rows is the
/// short turn. The quaternion is the orientation itself, so `base_rpy` must
/// be zero and no angle column may be given beside it.
#[cfg(feature = "urdf")]
fn quaternion_columns(
    columns: &mut Vec<csv::JointColumn>,
    base_rpy: Option<&toml::Value>,
) -> Result<(), TextError> {
    const QUATERNION: [&str; 4] = ["base_qw", "base_qx", "base_qy", "base_qz"];
    let found: Vec<Option<usize>> = QUATERNION
        .iter()
        .map(|q| columns.iter().position(|(n, _)| n == q))
        .collect();
    if found.iter().all(Option::is_none) {
        return Ok(());
    }
    let Some(found) = found.into_iter().collect::<Option<Vec<usize>>>() else {
        return Err(field_error(
            "motion.csv",
            "a base orientation by quaternion needs all four columns base_qw, base_qx, base_qy, base_qz",
        ));
    };
    if let Some(a) = ["base_roll", "base_pitch", "base_yaw"]
        .iter()
        .find(|a| columns.iter().any(|(n, _)| n == *a))
    {
        return Err(field_error(
            "motion.csv",
            format!("column {a} beside the quaternion columns: give the orientation one way"),
        ));
    }
    let zero = |v: &toml::Value| {
        v.as_array().is_some_and(|a| {
            a.iter()
                .all(|x| x.as_float().or(x.as_integer().map(|i| i as f64)) == Some(0.0))
        })
    };
    if base_rpy.is_some_and(|v| !zero(v)) {
        return Err(field_error(
            "robot.base_rpy",
            "must be zero with quaternion columns: they give the base orientation itself",
        ));
    }
    let times: Vec<f64> = columns[found[0]].1.iter().map(|r| r[0]).collect();
    let mut angles: [Vec<[f64; 2]>; 3] = Default::default();
    for (k, &t) in times.iter().enumerate() {
        let q: [f64; 4] = std::array::from_fn(|i| columns[found[i]].1[k][1]);
        let rpy = crate::urdf::rpy_from_quaternion(q).map_err(|reason| {
            field_error("motion.csv", format!("row {} (t = {t}): {reason}", k + 1))
        })?;
        for (i, a) in rpy.into_iter().enumerate() {
            // The branch nearest the previous row's angle.
            let turns = angles[i]
                .last()
                .map_or(0.0, |&[_, prev]| ((prev - a) / TAU).round());
            angles[i].push([t, a + TAU * turns]);
        }
    }
    columns.retain(|(n, _)| !QUATERNION.contains(&n.as_str()));
    for (name, rows) in ["base_roll", "base_pitch", "base_yaw"]
        .into_iter()
        .zip(angles)
    {
        columns.push((name.to_string(), rows));
    }
    Ok(())
}

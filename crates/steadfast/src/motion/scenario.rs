//! The motion scenario file schema (TOML or JSON, read from text by
//! [`crate::scenario::Document`]; the library validates): the inputs I-1…I-5 of thesis Fig. 6.1. Every error
//! names its field (`motion[0].t_f`, `discretisation.h`, `robot.passive.origin[2]`).

use std::fmt;

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

use crate::contact::{Contact, ContactSet, FrictionModel};
use crate::dynamics::{
    BodySystemChain, BodySystemChainSpec, Discretisation, TimeGrid, Trajectory, TrajectorySpec,
};
use crate::error::{finite, Error, Result};
use crate::icubes::{contact_points_turned, BodyInertia};
use crate::motion::model::MotionModel;

/// A motion scenario: the robot, its joint motions, the time grid and the
/// contact problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct MotionScenario {
    /// Short title.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text: where the data come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The passive and active body systems (I-1, I-2, I-4) and g.
    pub robot: BodySystemChainSpec,
    /// θ_k(t), one per active body system in `robot.active`, in order (I-3).
    pub motion: Vec<TrajectorySpec>,
    /// h or N_d, and t_f (§5.5, I-3).
    pub discretisation: DiscretisationSpec,
    /// μ, the common coefficient of static friction (I-2).
    pub mu: f64,
    /// Friction model: `pyramid:N`, `outer:N` or `cone` (default `pyramid:4`,
    /// the four-sided pyramid of eqs. 4.16–4.20).
    #[serde(default)]
    pub friction: FrictionModel,
    /// The contact points r_i (I-5): a list, or `"hull"` (§5.6).
    pub contacts: ContactsSpec,
    /// h_s, m: the grid spacing of the percentage-stability computation (I-5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h_s: Option<f64>,
}

/// The discretisation of §5.5: exactly one of the step h and the number of
/// intervals N_d; t_f defaults to the end of the longest joint motion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct DiscretisationSpec {
    /// h, s (> 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// N_d (≥ 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_d: Option<usize>,
    /// t_f, s (> 0): the motion is checked on [0, t_f].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub t_f: Option<f64>,
}

impl DiscretisationSpec {
    /// The field the grid's instants come from, for errors about their
    /// number: `discretisation.n_d` when given, else `discretisation.h`.
    pub fn grid_field(&self) -> &'static str {
        if self.n_d.is_some() {
            "discretisation.n_d"
        } else {
            "discretisation.h"
        }
    }
}

/// The contact points (I-5): given, or the §5.6 convex hull of the bottom
/// corners of the passive cubes that rest on the ground.
#[derive(Clone, Debug, PartialEq)]
pub enum ContactsSpec {
    /// `contacts = "hull"`.
    Hull,
    /// `[[contacts]]`, as in the static scenario.
    List(Vec<Contact>),
}

impl Serialize for ContactsSpec {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            ContactsSpec::Hull => s.serialize_str("hull"),
            ContactsSpec::List(list) => list.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for ContactsSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        Ok(match keyword_or_contacts(d, "hull")? {
            None => ContactsSpec::Hull,
            Some(list) => ContactsSpec::List(list),
        })
    }
}

/// Its schema: the keyword `hull` or a list of contacts.
#[cfg(feature = "schema")]
impl schemars::JsonSchema for ContactsSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "ContactsSpec".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let list = g.subschema_for::<Vec<Contact>>();
        schemars::json_schema!({
            "description": "The contact points r_i (I-5): the keyword \"hull\" or a list of contacts, as in the static scenario.",
            "anyOf": [
                { "const": "hull", "description": "The convex hull of the bottom corners of the passive cubes that rest on the ground (thesis §5.6)." },
                list
            ]
        })
    }
}

/// The two forms of a motion scenario's `contacts`: a keyword (`None`) or a
/// list of contacts, as in the static scenario.
pub(crate) fn keyword_or_contacts<'de, D: Deserializer<'de>>(
    d: D,
    keyword: &'static str,
) -> std::result::Result<Option<Vec<Contact>>, D::Error> {
    struct V(&'static str);
    impl<'de> Visitor<'de> for V {
        type Value = Option<Vec<Contact>>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            write!(f, r#""{}" or a list of contacts"#, self.0)
        }
        fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<Self::Value, E> {
            if v == self.0 {
                Ok(None)
            } else {
                Err(E::invalid_value(de::Unexpected::Str(v), &self))
            }
        }
        fn visit_seq<A: SeqAccess<'de>>(
            self,
            mut seq: A,
        ) -> std::result::Result<Self::Value, A::Error> {
            // The hint comes from the input: a cap keeps it from sizing memory.
            let mut list = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1024));
            while let Some(c) = seq.next_element::<Contact>()? {
                list.push(c);
            }
            Ok(Some(list))
        }
    }
    d.deserialize_any(V(keyword))
}

/// Renames a library error's field into the scenario's namespace.
fn under(prefix: &str, e: Error) -> Error {
    match e {
        Error::Invalid { field, reason } => Error::invalid(format!("{prefix}{field}"), reason),
    }
}

impl MotionScenario {
    /// Checks every field and builds the motion model.
    pub fn build(&self) -> Result<MotionModel> {
        let chain = BodySystemChain::new(&self.robot).map_err(|e| under("robot.", e))?;
        if self.motion.len() != self.robot.active.len() {
            return Err(Error::invalid(
                "motion",
                format!(
                    "expected one trajectory per active body system ({} in `robot.active`), got {}",
                    self.robot.active.len(),
                    self.motion.len()
                ),
            ));
        }
        let motion = self.trajectories()?;
        let grid = self.grid()?;
        // Before anything per instant: the work and the output grow as
        // joints × instants (crate::limits).
        crate::limits::check_motion_size(
            self.discretisation.grid_field(),
            grid.len(),
            chain.joint_count(),
            chain.links().len() + 1,
        )?;
        if let Some(h_s) = self.h_s {
            if finite("h_s", h_s)? <= 0.0 {
                return Err(Error::invalid("h_s", "must be positive"));
            }
        }
        MotionModel::new(chain, motion, grid, self.contact_set()?, self.friction)
    }

    /// The joint motions, checked.
    pub fn trajectories(&self) -> Result<Vec<Trajectory>> {
        self.motion
            .iter()
            .enumerate()
            .map(|(k, spec)| {
                let field = format!("motion[{k}]");
                if let TrajectorySpec::Quintic { q0, qf, t_f } = *spec {
                    crate::dynamics::Quintic { q0, qf, t_f }.validate(&field)?;
                }
                // The grid of §5.5 starts at t = 0: motion before it would
                // go unchecked, and a motion so cut is not "executable".
                if let TrajectorySpec::Samples { samples, .. } = spec {
                    if let Some(&[t0, _]) = samples.first() {
                        if t0 < 0.0 {
                            return Err(Error::invalid(
                                format!("{field}.samples[0].t"),
                                format!(
                                    "t = {t0} s is before t = 0: the motion is checked on \
                                     [0, t_f] (§5.5), so its start would go unchecked; \
                                     shift the times to start at t ≥ 0"
                                ),
                            ));
                        }
                    }
                }
                spec.build().map_err(|e| under(&format!("{field}."), e))
            })
            .collect()
    }

    /// The end of the longest joint motion, s.
    fn motion_end(&self) -> f64 {
        self.motion
            .iter()
            .map(|m| match m {
                TrajectorySpec::Quintic { t_f, .. } => *t_f,
                TrajectorySpec::Samples { samples, .. } => samples.last().map_or(0.0, |s| s[0]),
            })
            .fold(0.0, f64::max)
    }

    /// The instants of §5.5.
    pub fn grid(&self) -> Result<TimeGrid> {
        let d = &self.discretisation;
        let t_f = match d.t_f {
            Some(t) => t,
            None => self.motion_end(),
        };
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
        TimeGrid::new(t_f, disc).map_err(|e| match e {
            Error::Invalid { field, reason } => {
                let field = if field == "N_d" { "n_d".into() } else { field };
                let reason = if field == "t_f" && d.t_f.is_none() {
                    format!("{reason} (taken from the end of the joint motions)")
                } else {
                    reason
                };
                Error::invalid(format!("discretisation.{field}"), reason)
            }
        })
    }

    /// The contact points r_i as listed, or from the hull of §5.6.
    pub fn contact_points(&self) -> Result<Vec<Contact>> {
        match &self.contacts {
            ContactsSpec::List(list) => Ok(list.clone()),
            ContactsSpec::Hull => Ok(self
                .hull_points()?
                .into_iter()
                .map(Contact::ground)
                .collect()),
        }
    }

    /// §5.6: the vertices of the convex hull of the bottom corners of the
    /// passive cubes (bodies with a cubic box inertia) on the ground z = 0.
    pub fn hull_points(&self) -> Result<Vec<[f64; 3]>> {
        let mut edge: Option<f64> = None;
        let mut centres = Vec::new();
        for (i, b) in self.robot.passive.bodies.iter().enumerate() {
            if let BodyInertia::Box { dims: [a, b2, c] } = b.inertia {
                let cubic = a > 0.0 && (a - b2).abs() <= 1e-12 * a && (a - c).abs() <= 1e-12 * a;
                if !cubic {
                    continue;
                }
                match edge {
                    Some(d) if (d - a).abs() > 1e-12 * d => {
                        return Err(Error::invalid(
                            format!("robot.passive.bodies[{i}].inertia.dims"),
                            "contacts = \"hull\" needs passive cubes of one size",
                        ))
                    }
                    _ => edge = Some(a),
                }
                centres.push(b.center_of_mass);
            }
        }
        let no_cube = || {
            Error::invalid(
                "contacts",
                "\"hull\": no passive cube (box inertia with equal edges) rests on the ground",
            )
        };
        let d = edge.ok_or_else(no_cube)?;
        // θ₁ turns the passive system, and its cubes, about z₀ (§5.1).
        contact_points_turned(&centres, d, self.robot.passive.theta).map_err(|e| match e.field() {
            "cube_centers" => no_cube(),
            _ => Error::invalid("contacts", e.to_string()),
        })
    }

    /// The validated contact set.
    pub fn contact_set(&self) -> Result<ContactSet> {
        ContactSet::new(&self.contact_points()?, self.mu)
    }
}

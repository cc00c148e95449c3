//! The static scenario's schema (TOML or JSON, read from text into a
//! [`crate::scenario::Document`] for every front end; the library validates). A static scenario holds contacts, μ, the friction model and
//! either the loads on the body or the ground reaction directly.

use serde::{Deserialize, Serialize};

use crate::contact::{Contact, ContactProblem, ContactSet, FrictionModel};
use crate::error::{finite, finite3, Error, Result};
use crate::limits::MAX_LOAD_TERMS;
use crate::loads::{GroundReaction, Loads, PointForce, STANDARD_GRAVITY};

/// A static contact-stability scenario (thesis §4, Cases 1 and 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short title.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text: where the data come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// μ, the common coefficient of static friction.
    pub mu: f64,
    /// Friction model: `pyramid:N`, `outer:N` or `cone` (default `pyramid:4`).
    #[serde(default)]
    pub friction: FrictionModel,
    /// O, the point about which M_O is taken (default: the first contact).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_point: Option<[f64; 3]>,
    /// h_s, N: the grid spacing of the thesis' percentage search (used by
    /// `--method grid` when no spacing is given on the command line).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h_s: Option<f64>,
    /// The contact points P_i.
    pub contacts: Vec<Contact>,
    /// Loads on the body (eq. 4.1); exclusive with `reaction`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loads: Option<LoadsSpec>,
    /// The ground reaction given directly; exclusive with `loads`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reaction: Option<ReactionSpec>,
}

/// The loads section: the body's weight (by `mass` or by `weight`) at its
/// centre of mass, external forces at points and free moments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct LoadsSpec {
    /// m_b, kg (exclusive with `weight`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// W = m_b·g, N (exclusive with `mass`), as the thesis gives it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
    /// C_m, m.
    pub center_of_mass: [f64; 3],
    /// g, m/s² (default standard gravity along −z).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<[f64; 3]>,
    /// External forces F_ex at points O_1.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub forces: Vec<PointForce>,
    /// External free moments M_ex, N·m.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub moments: Vec<[f64; 3]>,
    /// a, the centre of mass's acceleration, m/s² (default 0: at rest);
    /// its d'Alembert force −m a acts at the CoM and moves with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com_acceleration: Option<[f64; 3]>,
    /// L̇, the rate of angular momentum about the CoM, N·m (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angular_momentum_rate: Option<[f64; 3]>,
}

/// F_R and M_O given directly.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ReactionSpec {
    /// F_R, N.
    #[serde(rename = "F_R")]
    pub force: [f64; 3],
    /// M_O, N·m, about the reference point.
    #[serde(rename = "M_O")]
    pub moment: [f64; 3],
}

impl LoadsSpec {
    /// Validated [`Loads`].
    pub fn to_loads(&self) -> Result<Loads> {
        let terms = self.forces.len() + self.moments.len();
        if terms > MAX_LOAD_TERMS {
            return Err(Error::invalid(
                "loads",
                format!("at most {MAX_LOAD_TERMS} forces and moments are supported, got {terms}"),
            ));
        }
        let g = match self.gravity {
            Some(g) => finite3("loads.gravity", g)?,
            None => [0.0, 0.0, -STANDARD_GRAVITY],
        };
        let gn = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
        let mass = match (self.mass, self.weight) {
            (Some(_), Some(_)) => {
                return Err(Error::invalid(
                    "loads",
                    "give either `mass` or `weight`, not both",
                ))
            }
            (None, None) => {
                return Err(Error::invalid(
                    "loads",
                    "missing `mass` (kg) or `weight` (N)",
                ))
            }
            (Some(m), None) => finite("loads.mass", m)?,
            (None, Some(w)) => {
                let w = finite("loads.weight", w)?;
                if w < 0.0 {
                    return Err(Error::invalid("loads.weight", "must be non-negative"));
                }
                if gn == 0.0 && w > 0.0 {
                    return Err(Error::invalid(
                        "loads.gravity",
                        "is zero, so a non-zero weight is impossible",
                    ));
                }
                if w == 0.0 {
                    0.0
                } else {
                    w / gn
                }
            }
        };
        if mass < 0.0 {
            return Err(Error::invalid("loads.mass", "must be non-negative"));
        }
        let opt3 = |field: &str, v: Option<[f64; 3]>| match v {
            Some(v) => finite3(field, v),
            None => Ok([0.0; 3]),
        };
        Ok(Loads {
            mass,
            center_of_mass: self.center_of_mass,
            gravity: g,
            forces: self.forces.clone(),
            moments: self.moments.clone(),
            com_acceleration: opt3("loads.com_acceleration", self.com_acceleration)?,
            angular_momentum_rate: opt3("loads.angular_momentum_rate", self.angular_momentum_rate)?,
        })
    }
}

impl Scenario {
    /// The contact problem under the scenario's friction model.
    pub fn problem(&self) -> Result<ContactProblem> {
        self.problem_with(self.friction)
    }

    /// The contact problem under another friction model.
    pub fn problem_with(&self, model: FrictionModel) -> Result<ContactProblem> {
        // Checked whatever the method, so a bad h_s never waits for `--method grid`.
        if let Some(h_s) = self.h_s {
            if finite("h_s", h_s)? <= 0.0 {
                return Err(Error::invalid(
                    "h_s",
                    format!("must be a positive number of newtons, got {h_s}"),
                ));
            }
        }
        let set = ContactSet::new(&self.contacts, self.mu)?;
        let p = ContactProblem::new(set, model);
        match self.reference_point {
            Some(o) => p.with_origin(o),
            None => Ok(p),
        }
    }

    /// The loads, for the questions that move the centre of mass (the
    /// equilibrium, guaranteed and robust regions): a scenario that gives
    /// the ground reaction instead has no centre of mass to move (field
    /// `loads`).
    pub fn movable_loads(&self) -> Result<Loads> {
        match &self.loads {
            Some(spec) => spec.to_loads(),
            None => Err(Error::invalid(
                "loads",
                "the region moves the centre of mass, so the scenario must give `loads` (mass and centre of mass), not `reaction`",
            )),
        }
    }

    /// The ground reaction about the problem's reference point.
    pub fn reaction(&self, problem: &ContactProblem) -> Result<GroundReaction> {
        match (&self.loads, &self.reaction) {
            (Some(_), Some(_)) => Err(Error::invalid(
                "reaction",
                "give either `loads` or `reaction`, not both",
            )),
            (None, None) => Err(Error::invalid(
                "loads",
                "missing: give `loads` (mass, centre of mass, forces) or `reaction` (F_R, M_O)",
            )),
            (Some(l), None) => l.to_loads()?.ground_reaction(problem.origin()),
            (None, Some(r)) => GroundReaction::new(r.force, r.moment),
        }
        .map(|r| problem.denoised(r))
    }
}

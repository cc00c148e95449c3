//! The contact problem: contacts, a friction model and the reference point O
//! about which the ground reaction's moment M_O is taken (thesis §4.1).

use std::sync::OnceLock;

use serde::Serialize;

use crate::contact::friction::FrictionGeometry;
use crate::contact::{ContactSet, FrictionModel, Support};
use crate::numerics::vec3::{norm, sub};

/// L of a point support per unit of the scene's extent (see
/// [`ContactProblem::lever`]).
const POINT_EXTENT: f64 = 1e-6;
use crate::error::{bounded3, Result, MAX_LENGTH};
use crate::loads::GroundReaction;

/// An immutable contact problem; the load comes with each query.
#[derive(Clone, Debug, Serialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ContactProblem {
    contacts: ContactSet,
    model: FrictionModel,
    origin: [f64; 3],
    /// The model's facets and edges, computed at the first use (a one-shot
    /// check from raw arrays never needs them here: its workspace caches
    /// them per model).
    #[serde(skip)]
    geometry: OnceLock<FrictionGeometry>,
}

/// Equal contacts, model and O (the cached geometry follows from them).
impl PartialEq for ContactProblem {
    fn eq(&self, other: &Self) -> bool {
        self.model == other.model && self.origin == other.origin && self.contacts == other.contacts
    }
}

impl ContactProblem {
    /// The problem with O at the first contact (the thesis' choice, Fig. 4.3).
    pub fn new(contacts: ContactSet, model: FrictionModel) -> Self {
        let origin = contacts.frames()[0].position;
        Self {
            contacts,
            model,
            origin,
            geometry: OnceLock::new(),
        }
    }

    /// The same problem with M_O taken about `origin`.
    pub fn with_origin(mut self, origin: [f64; 3]) -> Result<Self> {
        self.origin = bounded3("reference_point", origin, MAX_LENGTH, " m")?;
        Ok(self)
    }

    /// The same problem under another friction model.
    pub fn with_model(&self, model: FrictionModel) -> Self {
        Self {
            contacts: self.contacts.clone(),
            model,
            origin: self.origin,
            geometry: OnceLock::new(),
        }
    }

    /// The contacts.
    pub fn contacts(&self) -> &ContactSet {
        &self.contacts
    }

    /// The friction model.
    pub fn model(&self) -> FrictionModel {
        self.model
    }

    /// The friction model's facet normals, edges and apothem (eqs.
    /// 4.16–4.20), computed once per problem, at the first call.
    pub fn friction_geometry(&self) -> &FrictionGeometry {
        self.geometry
            .get_or_init(|| FrictionGeometry::of(self.model))
    }

    /// r̂_i = (P_i − C)/L, the lever arm of a contact at `position` about
    /// the pivot C in units of the contact radius L: what every wrench
    /// column of the fast paths is built from.
    pub fn lever_arm(&self, position: [f64; 3]) -> [f64; 3] {
        let (c, l) = (self.contacts.centroid(), self.lever());
        [
            (position[0] - c[0]) / l,
            (position[1] - c[1]) / l,
            (position[2] - c[2]) / l,
        ]
    }

    /// O, the reference point of M_O.
    pub fn origin(&self) -> [f64; 3] {
        self.origin
    }

    /// L, the contact radius (the largest distance of a contact from the
    /// contacts' centroid C). Every check takes its moments about C and
    /// divides them by L, so that they compare with forces whatever the
    /// frame: moving O, or the whole scene, far away changes nothing.
    ///
    /// A support on one point has no radius of its own: there L is 1e-6 of
    /// the scene's extent (the larger of ‖C‖ and ‖O − C‖, at least the
    /// set's own noise-sized L). A moment within the band TOLERANCE·L·‖F‖,
    /// a centre of pressure 1e-13 of that extent off the point, is then
    /// held, as rounding demands: M_C is computed from M_O with an error of
    /// ε·‖O − C‖·‖F‖, and no physical load is closer to the point than that.
    pub fn lever(&self) -> f64 {
        let l = self.contacts.length();
        if self.contacts.support() != Support::Point {
            return l;
        }
        let c = self.contacts.centroid();
        let extent = norm(c).max(norm(sub(self.origin, c)));
        l.max(POINT_EXTENT * extent)
    }

    /// C, the contacts' centroid: the point about which every check takes
    /// its moments (see [`ContactProblem::lever`]).
    pub fn pivot(&self) -> [f64; 3] {
        self.contacts.centroid()
    }

    /// `reaction` (about O) with its rounding noise removed, judged about C
    /// per contact radius ([`GroundReaction::denoised_about`]): what every
    /// front end hands the checkers, so that the same load given as loads
    /// or as (F_R, M_O), about any O, is the same load.
    pub fn denoised(&self, reaction: GroundReaction) -> GroundReaction {
        reaction.denoised_about(self.origin, self.contacts.centroid(), self.lever())
    }

    /// The ground reaction about C instead of O: M_C = M_O + (O − C) × F_R.
    pub fn about_pivot(&self, reaction: &GroundReaction) -> GroundReaction {
        reaction.about(self.origin, self.contacts.centroid())
    }
}

//! The contact problem: contacts, a friction model and the reference point O
//! about which the ground reaction's moment M_O is taken (thesis §4.1).

use serde::Serialize;

use crate::contact::{ContactSet, FrictionModel};
use crate::error::{finite3, Result};
use crate::vec3::{norm, sub};

/// An immutable contact problem; the load comes with each query.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactProblem {
    contacts: ContactSet,
    model: FrictionModel,
    origin: [f64; 3],
}

impl ContactProblem {
    /// The problem with O at the first contact (the thesis' choice, Fig. 4.3).
    pub fn new(contacts: ContactSet, model: FrictionModel) -> Self {
        let origin = contacts.frames()[0].position;
        Self {
            contacts,
            model,
            origin,
        }
    }

    /// The same problem with M_O taken about `origin`.
    pub fn with_origin(mut self, origin: [f64; 3]) -> Result<Self> {
        self.origin = finite3("reference_point", origin)?;
        Ok(self)
    }

    /// The same problem under another friction model.
    pub fn with_model(&self, model: FrictionModel) -> Self {
        Self {
            model,
            ..self.clone()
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

    /// O, the reference point of M_O.
    pub fn origin(&self) -> [f64; 3] {
        self.origin
    }

    /// L_O: the larger of the contacts' own size and their farthest distance
    /// from O. Moments are divided by it so that they compare with forces.
    pub fn lever(&self) -> f64 {
        self.contacts
            .frames()
            .iter()
            .map(|f| norm(sub(f.position, self.origin)))
            .fold(self.contacts.length(), f64::max)
    }
}

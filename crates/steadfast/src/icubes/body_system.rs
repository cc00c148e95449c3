//! A body system as one rigid body: combined mass, mass centre (eqs. 5.1,
//! 5.2) and centroidal inertia by the parallel-axis theorem (eqs. 5.5–5.9).

use nalgebra::{Matrix3, Vector3};

use crate::error::{Error, Result};
use crate::icubes::body::Body;
use crate::limits::MAX_BODIES;

/// A rigid body system (PBS or ABS) reduced to one rigid body, expressed in
/// the body system's frame F_k: m_k, Ḡ_k^(k) and Î_k^(k) about G_k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// m_p or m_a = Σ m_i, kg.
    pub mass: f64,
    /// Ḡ_1^(0) (eq. 5.1) or Ḡ_2^(2) (eq. 5.2), m.
    pub center_of_mass: [f64; 3],
    /// Î_k^(k), the centroidal inertia dyadic about G_k, rows (eq. 5.5).
    pub inertia: [[f64; 3]; 3],
}

impl RigidBody {
    /// Combines `bodies` (all expressed in one frame) into one rigid body.
    /// `field` names the list for errors (e.g. `passive.bodies`).
    ///
    /// Eq. (5.5)–(5.7) as physics has it: Î = Σ [Ĵ_i^(k) + m_i (|ḡ_i|² Î −
    /// ḡ_i ḡ_iᵀ)], ḡ_i = Ḡ_ai − Ḡ_k (eq. 5.9). Its off-diagonal entries are
    /// −I_xy = −Σ m_i x_i y_i, etc.; the printed eq. (5.7) sums squares
    /// instead of products (an erratum). Ĵ_i^(k) = Γ̂ Ĵ Γ̂ᵀ (eq. 5.8) need not
    /// be diagonal: any orientation is accepted.
    pub fn combine(field: &str, bodies: &[Body]) -> Result<Self> {
        if bodies.is_empty() {
            return Err(Error::invalid(field, "needs at least one body"));
        }
        if bodies.len() > MAX_BODIES {
            return Err(Error::invalid(
                field,
                format!(
                    "at most {MAX_BODIES} bodies are supported, got {}",
                    bodies.len()
                ),
            ));
        }
        let mut parts = Vec::with_capacity(bodies.len());
        for (i, b) in bodies.iter().enumerate() {
            parts.push(b.resolved(&format!("{field}[{i}]"))?);
        }
        let mass: f64 = parts.iter().map(|p| p.0).sum();
        let g: Vector3<f64> = parts
            .iter()
            .map(|(m, c, _)| Vector3::from(*c) * *m)
            .sum::<Vector3<f64>>()
            / mass;
        let mut inertia = Matrix3::zeros();
        for (m, c, j) in &parts {
            let r = Vector3::from(*c) - g;
            inertia += j + (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * *m;
        }
        Ok(Self {
            mass,
            center_of_mass: g.into(),
            inertia: inertia.transpose().into(),
        })
    }

    /// The products of inertia (I_xy, I_yz, I_zx) of eq. (5.7), defined so
    /// that Î has −I_xy off the diagonal (eq. 5.5).
    pub fn products_of_inertia(&self) -> [f64; 3] {
        let i = &self.inertia;
        [-i[0][1], -i[1][2], -i[2][0]]
    }
}

//! One body of a body system (a cube or a sub-link, or any rigid body): the
//! thesis inputs G_pi / G_ai, Γ^(ai), m_pi / m_ai and Ĵ^(ai) (§5.1.2, I-4).

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::error::{bounded, bounded3, finite3, Error, Result, MAX_INERTIA, MAX_LENGTH, MAX_MASS};
use crate::icubes::cube::{CUBE_EDGE, CUBE_MASS};
use crate::icubes::homogeneous_box::box_centroidal_inertia;
use crate::icubes::link::{SUB_LINK_DIMS, SUB_LINK_MASS};

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

fn identity() -> [[f64; 3]; 3] {
    IDENTITY
}

/// Ĵ^(ai), the centroidal inertia of a body in its own frame F_ai(G_ai).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BodyInertia {
    /// A homogeneous box with edges `dims` along the body axes (eqs. 5.3, 5.4).
    Box {
        /// Edge lengths (d_1, d_2, d_3), m.
        dims: [f64; 3],
    },
    /// A given symmetric centroidal inertia tensor, kg·m², rows.
    Tensor {
        /// The tensor, rows.
        tensor: [[f64; 3]; 3],
    },
    /// A point mass (zero centroidal inertia).
    PointMass,
}

/// A rigid body of a body system: mass m_pi (or m_ai), mass centre G_pi^(0)
/// (or G_ai^(k), in the frame of its body system), orientation Γ^(ai) =
/// Ĉ^(k, ai) of its own frame, and centroidal inertia Ĵ^(ai).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// m_pi or m_ai, kg (> 0).
    pub mass: f64,
    /// Ḡ_pi^(0) or Ḡ_ai^(k), m.
    pub center_of_mass: [f64; 3],
    /// Γ̂^(ai) = Ĉ^(k, ai), rows; identity when omitted.
    #[serde(default = "identity")]
    pub orientation: [[f64; 3]; 3],
    /// Ĵ^(ai) in F_ai(G_ai).
    pub inertia: BodyInertia,
}

impl Body {
    /// An I-Cubes cube (m_c, d) with its centre at `center` (eq. 5.3).
    pub fn cube(center: [f64; 3]) -> Self {
        Self {
            mass: CUBE_MASS,
            center_of_mass: center,
            orientation: IDENTITY,
            inertia: BodyInertia::Box {
                dims: [CUBE_EDGE; 3],
            },
        }
    }

    /// An I-Cubes sub-link (m_l; d_l1 × d_l2 × d_l3) with its centre at
    /// `center` and orientation Γ^(ai) (eq. 5.4).
    pub fn sub_link(center: [f64; 3], orientation: [[f64; 3]; 3]) -> Self {
        Self {
            mass: SUB_LINK_MASS,
            center_of_mass: center,
            orientation,
            inertia: BodyInertia::Box {
                dims: SUB_LINK_DIMS,
            },
        }
    }

    /// Checks the input and returns (m, G, Γ Ĵ Γᵀ): the centroidal inertia
    /// expressed in the body system's frame, Ĵ_i^(k) of eq. (5.8).
    pub fn resolved(&self, field: &str) -> Result<(f64, [f64; 3], Matrix3<f64>)> {
        let m = bounded(&format!("{field}.mass"), self.mass, MAX_MASS, " kg")?;
        if m <= 0.0 {
            return Err(Error::invalid(format!("{field}.mass"), "must be positive"));
        }
        let g = bounded3(
            &format!("{field}.center_of_mass"),
            self.center_of_mass,
            MAX_LENGTH,
            " m",
        )?;
        let gamma = rotation_matrix(&format!("{field}.orientation"), &self.orientation)?;
        let j = match &self.inertia {
            BodyInertia::Box { dims } => {
                Matrix3::from_diagonal(&box_centroidal_inertia(field, m, *dims)?.into())
            }
            BodyInertia::Tensor { tensor } => {
                inertia_tensor(&format!("{field}.inertia.tensor"), tensor)?
            }
            BodyInertia::PointMass => Matrix3::zeros(),
        };
        Ok((m, g, gamma * j * gamma.transpose()))
    }
}

/// Checks that `rows` is a proper rotation (orthonormal, det +1) to 1e-9.
pub(crate) fn rotation_matrix(field: &str, rows: &[[f64; 3]; 3]) -> Result<Matrix3<f64>> {
    for (i, row) in rows.iter().enumerate() {
        finite3(&format!("{field}[{i}]"), *row)?;
    }
    let r = Matrix3::from_fn(|i, j| rows[i][j]);
    let err = (r.transpose() * r - Matrix3::identity()).abs().max();
    if err > 1e-9 || r.determinant() < 0.0 {
        return Err(Error::invalid(
            field,
            "must be a rotation matrix (orthonormal, determinant +1)",
        ));
    }
    Ok(r)
}

/// Checks a centroidal inertia tensor: finite, symmetric, and physically
/// realisable (principal moments ≥ 0 and obeying the triangle inequality).
pub(crate) fn inertia_tensor(field: &str, rows: &[[f64; 3]; 3]) -> Result<Matrix3<f64>> {
    for (i, row) in rows.iter().enumerate() {
        bounded3(&format!("{field}[{i}]"), *row, MAX_INERTIA, " kg·m²")?;
    }
    let j = Matrix3::from_fn(|i, k| rows[i][k]);
    let scale = j.abs().max().max(f64::MIN_POSITIVE);
    if (j - j.transpose()).abs().max() > 1e-12 * scale {
        return Err(Error::invalid(field, "must be symmetric"));
    }
    let e = j.symmetric_eigenvalues();
    let tol = 1e-12 * scale;
    let ok = (0..3).all(|i| e[i] >= -tol && e[(i + 1) % 3] + e[(i + 2) % 3] >= e[i] - tol);
    if !ok {
        return Err(Error::invalid(
            field,
            "principal moments must be non-negative and obey the triangle inequality",
        ));
    }
    Ok(j)
}

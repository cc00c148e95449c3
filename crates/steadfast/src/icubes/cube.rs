//! The I-Cubes cube (thesis §5.1.2, data from its reference \[37\]).

use crate::error::Result;
use crate::icubes::homogeneous_box::box_centroidal_inertia;

/// d, the cube edge, m (6 cm).
pub const CUBE_EDGE: f64 = 0.06;

/// m_c, the mass of a cube, kg (205 g).
pub const CUBE_MASS: f64 = 0.205;

/// J_c of Ĵ_ci^(ai) = J_c·Î, eq. (5.3): J_c = m_c (2 d²) / 12 = m_c d² / 6.
///
/// The OCR prints J_c = ½ m_c (2d²); the homogeneous-cube value (factor 1/12)
/// is the one consistent with Table 6.2's sub-link inertias.
pub fn cube_inertia(mass: f64, edge: f64) -> Result<f64> {
    Ok(box_centroidal_inertia("cube", mass, [edge, edge, edge])?[0])
}

//! The I-Cubes link: two sub-links (thesis Figure 5.2, §5.1.2).

use crate::error::Result;
use crate::icubes::homogeneous_box::box_centroidal_inertia;

/// m_l = m_l1 = m_l2, the mass of one sub-link, kg (97.5 g).
pub const SUB_LINK_MASS: f64 = 0.0975;

/// (d_l1, d_l2, d_l3), the sub-link dimensions, m (8.5 × 3.7 × 1.8 cm),
/// along the axes of its body frame F_ai(G_ai).
pub const SUB_LINK_DIMS: [f64; 3] = [0.085, 0.037, 0.018];

/// Mass of a whole link (two sub-links), kg.
pub const LINK_MASS: f64 = 2.0 * SUB_LINK_MASS;

/// (J_l1, J_l2, J_l3) of Ĵ_li^(ai), eq. (5.4): J_l1 = m_l (d_l2² + d_l3²)/12,
/// and cyclically (the OCR's "1/2" is an erratum; 1/12 reproduces Table 6.2).
pub fn sub_link_inertia(mass: f64, dims: [f64; 3]) -> Result<[f64; 3]> {
    box_centroidal_inertia("sub_link", mass, dims)
}

//! Centroidal inertia of a homogeneous rectangular box, the model the thesis
//! uses for cubes and sub-links ("cubes and sub-links are assumed to be
//! homogeneous", §5.1.2).

use crate::error::{finite, Error, Result};

/// Principal centroidal moments (J_1, J_2, J_3) of a homogeneous box of mass
/// `mass` and edge lengths `dims` = (d_1, d_2, d_3) along its own axes:
/// J_1 = m (d_2² + d_3²) / 12, and cyclically.
///
/// This is the physics behind eqs. (5.3) and (5.4); the OCR text prints the
/// factor as 1/2, but only 1/12 reproduces Table 6.2 (see docs/errata).
pub fn box_centroidal_inertia(field: &str, mass: f64, dims: [f64; 3]) -> Result<[f64; 3]> {
    let m = finite(&format!("{field}.mass"), mass)?;
    if m <= 0.0 {
        return Err(Error::invalid(format!("{field}.mass"), "must be positive"));
    }
    for (k, d) in dims.iter().enumerate() {
        let d = finite(&format!("{field}.dims[{k}]"), *d)?;
        if d <= 0.0 {
            return Err(Error::invalid(
                format!("{field}.dims[{k}]"),
                "must be positive",
            ));
        }
    }
    let [a, b, c] = dims;
    Ok([
        m * (b * b + c * c) / 12.0,
        m * (a * a + c * c) / 12.0,
        m * (a * a + b * b) / 12.0,
    ])
}

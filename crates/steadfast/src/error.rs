//! Typed errors for bad input. Outcomes of an analysis (stable, unstable,
//! unknown) are values, never errors; an [`Error`] always means the input was
//! not something the engine can analyze.

/// Bad input: names the offending field (a dotted path such as
/// `contacts[2].normal`) and says why it was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A field holds a value the engine cannot accept.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the field, e.g. `contacts[3].mu`: array indices
        /// count from 0, as in serde's paths and JSON Pointer (that is
        /// contact P4); contacts shown as contacts are numbered from 1.
        field: String,
        /// Why the value was rejected.
        reason: String,
    },
}

impl Error {
    /// Builds an [`Error::Invalid`].
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// The dotted path of the offending field.
    pub fn field(&self) -> &str {
        match self {
            Error::Invalid { field, .. } => field,
        }
    }
}

/// Result alias for fallible constructors.
pub type Result<T> = std::result::Result<T, Error>;

/// Rejects NaN and infinities in a vector, naming the field.
pub(crate) fn finite3(field: &str, v: [f64; 3]) -> Result<[f64; 3]> {
    for (k, x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(Error::invalid(
                format!("{field}[{k}]"),
                format!("must be a finite number, got {x}"),
            ));
        }
    }
    Ok(v)
}

/// Rejects NaN and infinities in a scalar, naming the field.
pub(crate) fn finite(field: &str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(
            field,
            format!("must be a finite number, got {x}"),
        ))
    }
}

/// The supported magnitude of a coordinate, m. Far frames (map coordinates,
/// UTM ≈ 5e6 m) are well inside; beyond, positions keep too few digits for
/// moments to be re-checked to [`TOLERANCE`](crate::stability::TOLERANCE).
pub const MAX_LENGTH: f64 = 1e8;
/// The supported magnitude of a force (and of a weight), N.
pub const MAX_FORCE: f64 = 1e12;
/// The supported magnitude of a moment, N·m (a largest force at a largest
/// distance).
pub const MAX_MOMENT: f64 = MAX_FORCE * MAX_LENGTH;
/// The supported magnitude of a mass, kg.
pub const MAX_MASS: f64 = 1e12;
/// The supported magnitude of a gravity component, m/s².
pub const MAX_GRAVITY: f64 = 1e4;
/// The supported magnitude of a moment or product of inertia, kg·m²: a
/// largest mass at a largest distance (m·r², [`MAX_MASS`]·[`MAX_LENGTH`]²).
pub const MAX_INERTIA: f64 = MAX_MASS * MAX_LENGTH * MAX_LENGTH;
/// The supported magnitude of a joint value q, rad (or m, prismatic):
/// an angle of 1e6 rad still keeps ~1e-10 rad of its digits, so its sine
/// and cosine mean something; at 1e16 rad and beyond they are noise.
pub const MAX_JOINT_POSITION: f64 = 1e6;
/// The supported magnitude of a joint rate q̇, rad/s (or m/s).
pub const MAX_JOINT_RATE: f64 = 1e6;
/// The supported magnitude of a joint acceleration q̈, rad/s² (or m/s²).
pub const MAX_JOINT_ACCELERATION: f64 = 1e9;
/// The largest friction coefficient accepted: far above any physical μ
/// (and the ceiling of the μ_min search), so μ·f_n stays representable.
pub const MAX_MU: f64 = 1e6;

/// Rejects NaN, infinities and magnitudes above `max` in a vector, naming
/// the field and the supported range (`unit` for the message).
pub(crate) fn bounded3(field: &str, v: [f64; 3], max: f64, unit: &str) -> Result<[f64; 3]> {
    // The common case formats no field names (NaN fails `<=`).
    if v.iter().all(|x| x.abs() <= max) {
        return Ok(v);
    }
    finite3(field, v)?;
    for (k, x) in v.iter().enumerate() {
        bound(&format!("{field}[{k}]"), *x, max, unit)?;
    }
    Ok(v)
}

/// [`bounded3`] for a scalar.
pub(crate) fn bounded(field: &str, x: f64, max: f64, unit: &str) -> Result<f64> {
    finite(field, x)?;
    bound(field, x, max, unit)
}

fn bound(field: &str, x: f64, max: f64, unit: &str) -> Result<f64> {
    if x.abs() > max {
        return Err(Error::invalid(
            field,
            format!("{x:e}{unit} is outside the supported range [-{max:e}, {max:e}]{unit}"),
        ));
    }
    Ok(x)
}

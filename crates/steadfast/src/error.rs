//! Typed errors for bad input. Outcomes of an analysis (stable, unstable,
//! unknown) are values, never errors; an [`Error`] always means the input was
//! not something the engine can analyse.

/// Bad input: names the offending field (a dotted path such as
/// `contacts[2].normal`) and says why it was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A field holds a value the engine cannot accept.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the field, e.g. `contacts[3].mu`.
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

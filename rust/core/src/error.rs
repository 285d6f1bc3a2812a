//! The one error type of the core. Every fallible public function returns [`Result`]; the
//! bindings map [`Error::InvalidInput`] and [`Error::TooLarge`] to Python's `ValueError`.

/// Errors reported by the core. Messages name the offending argument.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An argument is malformed: wrong shape, not finite, out of range.
    #[error("{name}: {reason}")]
    InvalidInput { name: &'static str, reason: String },
    /// The input is valid but too large for the requested method.
    #[error("{0}")]
    TooLarge(String),
    /// A numerical routine failed to reach its tolerance; never expected on valid input.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// The computation was stopped from outside ([`crate::interrupt`]).
    #[error("interrupted")]
    Interrupted,
}

/// Result alias of the core.
pub type Result<T> = std::result::Result<T, Error>;

/// Shorthand for [`Error::InvalidInput`].
pub fn invalid(name: &'static str, reason: impl Into<String>) -> Error {
    Error::InvalidInput {
        name,
        reason: reason.into(),
    }
}

/// A coefficient that must be finite and non-negative (friction, torsion), or the error naming
/// it.
pub fn non_negative(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            name,
            format!("must be finite and >= 0, got {value}"),
        ))
    }
}

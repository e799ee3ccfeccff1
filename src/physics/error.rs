//! The one error type of the physics: a user's value that the model cannot take.

/// A scenario the model cannot take, naming the field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// A number outside its allowed range (NaN and infinities included).
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    OutOfRange {
        /// Dotted field name as in the scenario TOML, e.g. `braces.front.stiffness`.
        field: String,
        /// The offending value.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// Values that are each fine but do not fit together.
    #[error("{field}: {message}")]
    Inconsistent {
        /// Dotted field name.
        field: String,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A scenario file or link that cannot be read.
    #[error("cannot read the scenario: {0}")]
    Parse(String),
    /// The model was built but a numerical step failed (a bug or a degenerate scenario).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

// The checks every parameter goes through, each naming its field.

pub(crate) fn range_error(field: impl Into<String>, value: f64, allowed: &str) -> ScenarioError {
    ScenarioError::OutOfRange {
        field: field.into(),
        value,
        allowed: allowed.to_owned(),
    }
}

pub(crate) fn finite(field: impl Into<String>, value: f64) -> Result<(), ScenarioError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(range_error(field, value, "a finite number"))
    }
}

pub(crate) fn positive(field: impl Into<String>, value: f64) -> Result<(), ScenarioError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(range_error(field, value, "a finite number > 0"))
    }
}

pub(crate) fn non_negative(field: impl Into<String>, value: f64) -> Result<(), ScenarioError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(range_error(field, value, "a finite number ≥ 0"))
    }
}

pub(crate) fn in_range(
    field: impl Into<String>,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &str,
) -> Result<(), ScenarioError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(range_error(field, value, allowed))
    }
}

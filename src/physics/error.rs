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

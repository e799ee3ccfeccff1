//! The one error type of the physics: a user's value that the model cannot take.

/// A scenario the model cannot take, naming the field, the value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// A number outside its allowed range (NaN and infinities included).
    #[error("{field} = {value} is not allowed: expected {allowed}")]
    OutOfRange {
        /// The field's [`crate::physics::FieldPath`], e.g. `braces.front.stiffness`,
        /// `vehicle.axles.1.mass`.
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
    /// A field of a scenario file or link that cannot be read (a text where a number goes, a
    /// name that is none, a field that does not exist), named by the reader's path to it.
    #[error("cannot read {field}: {message}")]
    Unreadable {
        /// The field's [`crate::physics::FieldPath`] (`vehicle.axles.1.mass`), or the section
        /// holding an unknown or missing field (`beam`).
        field: String,
        /// What is wrong, in plain words.
        message: String,
    },
    /// A road profile file that cannot be read, naming the file and, where there is one, the line.
    #[error("{file}{}: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Profile {
        /// The file (or the name the app gave a dropped file).
        file: String,
        /// The line of the file, counting from 1, if the fault is on one.
        line: Option<u64>,
        /// What is wrong and what is expected.
        message: String,
    },
    /// The model was built but a numerical step failed (a bug or a degenerate scenario).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// A message of the TOML reader (serde's words: "invalid type: string \"abc\", expected f64",
/// "unknown variant `c`, expected one of `A`, `B`") in the words of someone who typed the value:
/// `"abc" is not a number`, `"c" is not one of A, B`. Any other text is kept as it is.
pub(crate) fn plain_words(message: &str) -> String {
    let mut out = message.to_owned();
    for (prefix, render) in [
        ("invalid type: ", plain_type as fn(&str, &str) -> String),
        ("invalid value: ", plain_type),
        ("unknown variant ", plain_choice),
        ("unknown field ", plain_field),
    ] {
        let Some(start) = out.find(prefix) else {
            continue;
        };
        let rest = &out[start + prefix.len()..];
        let Some((found, after)) = rest.split_once(", expected ") else {
            continue;
        };
        // The expectation runs to the end of its line.
        let end = after.find('\n').unwrap_or(after.len());
        let (expected, tail) = after.split_at(end);
        let plain = render(found, expected);
        out = format!("{}{plain}{tail}", &out[..start]);
    }
    out
}

/// `string "abc"`, `floating point `2.5``, `integer `-1`` → the value as typed.
fn plain_value(found: &str) -> String {
    let value = found
        .strip_prefix("string ")
        .or_else(|| found.strip_prefix("floating point "))
        .or_else(|| found.strip_prefix("integer "))
        .or_else(|| found.strip_prefix("boolean "))
        .unwrap_or(found);
    let value = value.trim_matches('`');
    if value.starts_with('"') {
        value.to_owned()
    } else {
        format!("\"{value}\"")
    }
}

fn plain_type(found: &str, expected: &str) -> String {
    let wanted = match expected {
        "f64" | "f32" => "a number",
        "usize" | "u64" | "u32" | "u16" | "u8" => "a whole number of 0 or more",
        "i64" | "i32" | "i16" | "i8" | "an integer" => "a whole number",
        "a boolean" | "bool" => "true or false",
        "a string" => "text in quotes",
        other => other,
    };
    format!("{} is not {wanted}", plain_value(found))
}

/// The names of a "one of `A`, `B`" (or "`a` or `b`") list, without the backticks.
fn plain_list(expected: &str) -> String {
    expected.trim_start_matches("one of ").replace('`', "")
}

fn plain_choice(found: &str, expected: &str) -> String {
    let one_of = if expected.starts_with("one of ") {
        "one of "
    } else {
        ""
    };
    format!(
        "{} is not {one_of}{}",
        plain_value(found),
        plain_list(expected)
    )
}

fn plain_field(found: &str, expected: &str) -> String {
    format!(
        "there is no field {} here (the fields are {})",
        plain_value(found),
        plain_list(expected)
    )
}

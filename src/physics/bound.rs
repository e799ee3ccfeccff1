//! The allowed range of a parameter as a value, and the one form of a parameter's name.
//!
//! A [`Bound`] holds the range's ends and its unit, and makes both the check and the words of
//! its error, so a limit is written once (not `1e10` in the code and "0 to 1e10 N·s/m" in the
//! message). A [`FieldPath`] names a field as errors, links and the app all write it:
//! `vehicle.axles.1.mass` (a list's entries by their index from 0, as in a link).

use std::fmt;

use super::error::ScenarioError;

/// One end of a [`Bound`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// The end value itself is allowed.
    Inclusive(f64),
    /// Only values beyond it are.
    Exclusive(f64),
}

impl End {
    /// The end's value.
    pub const fn value(self) -> f64 {
        match self {
            Self::Inclusive(v) | Self::Exclusive(v) => v,
        }
    }
}

/// An allowed range of a number, with its unit and, where it helps, why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// The lower end (`−∞` inclusive: none).
    pub min: End,
    /// The upper end (`+∞` inclusive: none).
    pub max: End,
    /// The unit, as a reader writes it (`m`, `N·s/m`; empty for a ratio).
    pub unit: &'static str,
    /// Why the range is what it is, in a few words (empty: nothing to say).
    pub why: &'static str,
}

impl Bound {
    /// `min ≤ x ≤ max`.
    pub const fn closed(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min: End::Inclusive(min),
            max: End::Inclusive(max),
            unit,
            why: "",
        }
    }

    /// `min < x ≤ max`.
    pub const fn above(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min: End::Exclusive(min),
            max: End::Inclusive(max),
            unit,
            why: "",
        }
    }

    /// `min < x < max`.
    pub const fn between(min: f64, max: f64, unit: &'static str) -> Self {
        Self {
            min: End::Exclusive(min),
            max: End::Exclusive(max),
            unit,
            why: "",
        }
    }

    /// Any finite `x > 0`.
    pub const fn positive(unit: &'static str) -> Self {
        Self::above(0.0, f64::INFINITY, unit)
    }

    /// Any finite `x ≥ 0`.
    pub const fn non_negative(unit: &'static str) -> Self {
        Self::closed(0.0, f64::INFINITY, unit)
    }

    /// Any finite `x`.
    pub const fn finite(unit: &'static str) -> Self {
        Self::closed(f64::NEG_INFINITY, f64::INFINITY, unit)
    }

    /// The same range, with the reason for it.
    pub const fn because(self, why: &'static str) -> Self {
        Self { why, ..self }
    }

    /// The lowest value allowed (or the open end below it).
    pub const fn lo(&self) -> f64 {
        self.min.value()
    }

    /// The highest value allowed (or the open end above it).
    pub const fn hi(&self) -> f64 {
        self.max.value()
    }

    /// Whether `x` is allowed (never a NaN or an infinity).
    pub fn contains(&self, x: f64) -> bool {
        let above = match self.min {
            End::Inclusive(v) => x >= v,
            End::Exclusive(v) => x > v,
        };
        let below = match self.max {
            End::Inclusive(v) => x <= v,
            End::Exclusive(v) => x < v,
        };
        x.is_finite() && above && below
    }

    /// The range in words: `0.1 to 200 m`, `more than 0 and at most 100 m/s`, `a finite
    /// number > 0`, with the reason in parentheses.
    pub fn allowed(&self) -> String {
        let unit = |v: &str| {
            if self.unit.is_empty() {
                v.to_owned()
            } else {
                format!("{v} {}", self.unit)
            }
        };
        let (lo, hi) = (self.lo(), self.hi());
        let range = match (lo.is_finite(), hi.is_finite(), self.min, self.max) {
            (false, false, ..) => "a finite number".to_owned(),
            (true, false, End::Inclusive(_), _) => format!("a finite number ≥ {}", unit(&num(lo))),
            (true, false, End::Exclusive(_), _) => format!("a finite number > {}", unit(&num(lo))),
            (false, true, _, End::Inclusive(_)) => format!("at most {}", unit(&num(hi))),
            (false, true, _, End::Exclusive(_)) => format!("less than {}", unit(&num(hi))),
            (true, true, End::Inclusive(_), End::Inclusive(_)) => {
                unit(&format!("{} to {}", num(lo), num(hi)))
            }
            (true, true, End::Exclusive(_), End::Inclusive(_)) => {
                format!("more than {} and at most {}", num(lo), unit(&num(hi)))
            }
            (true, true, End::Inclusive(_), End::Exclusive(_)) => {
                format!("at least {} and less than {}", num(lo), unit(&num(hi)))
            }
            (true, true, End::Exclusive(_), End::Exclusive(_)) => {
                format!("more than {} and less than {}", num(lo), unit(&num(hi)))
            }
        };
        if self.why.is_empty() {
            range
        } else {
            format!("{range} ({})", self.why)
        }
    }

    /// `Ok` when `value` is allowed, else the error naming `field`, the value and the range.
    pub fn check(&self, field: impl fmt::Display, value: f64) -> Result<(), ScenarioError> {
        if self.contains(value) {
            Ok(())
        } else {
            Err(ScenarioError::OutOfRange {
                field: field.to_string(),
                value,
                allowed: self.allowed(),
            })
        }
    }

    /// The same check for a count (elements, axles, tyres).
    pub fn check_count(&self, field: impl fmt::Display, count: usize) -> Result<(), ScenarioError> {
        self.check(field, count as f64)
    }
}

/// A limit as a reader writes it: `1e10`, `0.0001` as `1e-4`, `8.66`.
fn num(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A field's name: its sections, keys and list indices joined by dots, `braces.front.stiffness`,
/// `vehicle.axles.1.mass`, `straps.0.pretension`: the key a link sets it by, and the name an
/// error gives it.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct FieldPath(String);

impl FieldPath {
    /// A path of one section or key.
    pub fn new(root: &str) -> Self {
        Self(root.to_owned())
    }

    /// The path to `key` under this one.
    #[must_use]
    pub fn key(&self, key: &str) -> Self {
        Self(format!("{}.{key}", self.0))
    }

    /// The path to entry `i` (from 0) of the list this names.
    #[must_use]
    pub fn index(&self, i: usize) -> Self {
        Self(format!("{}.{i}", self.0))
    }

    /// The path as text.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for FieldPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<FieldPath> for String {
    fn from(p: FieldPath) -> Self {
        p.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bound_checks_and_says_the_same_range() {
        let b = Bound::closed(0.1, 200.0, "m");
        assert!(b.contains(0.1) && b.contains(200.0) && !b.contains(200.000_001));
        assert!(!b.contains(f64::NAN) && !b.contains(f64::INFINITY));
        assert_eq!(b.allowed(), "0.1 to 200 m");
        let speed = Bound::above(0.0, 100.0, "m/s");
        assert!(!speed.contains(0.0) && speed.contains(100.0));
        assert_eq!(speed.allowed(), "more than 0 and at most 100 m/s");
        assert_eq!(
            Bound::closed(0.0, 1e10, "N·s/m").allowed(),
            "0 to 1e10 N·s/m"
        );
        assert_eq!(Bound::positive("").allowed(), "a finite number > 0");
        assert_eq!(
            Bound::closed(1e-4, 100.0, "cycles/m")
                .because("a 10 km wavelength")
                .allowed(),
            "1e-4 to 100 cycles/m (a 10 km wavelength)"
        );
        let Err(ScenarioError::OutOfRange { field, allowed, .. }) =
            b.check(FieldPath::new("beam").key("length"), -1.0)
        else {
            panic!("−1 m is refused");
        };
        assert_eq!(field, "beam.length");
        assert_eq!(allowed, b.allowed());
    }

    #[test]
    fn a_path_is_the_key_of_a_link() {
        let p = FieldPath::new("vehicle").key("axles").index(1).key("mass");
        assert_eq!(p.to_string(), "vehicle.axles.1.mass");
    }
}

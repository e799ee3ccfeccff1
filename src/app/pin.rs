//! Pinning: keeping what was shown for one scenario, to set the next one beside it (grade B
//! pinned, grade C shown: every RMS ×2.00).

use crate::physics::Scenario;

/// The settings a teacher changes most, in a few words: what a pinned curve or value was for.
pub fn scenario_summary(s: &Scenario) -> String {
    let braces = if s.braces.front.stiffness == s.braces.rear.stiffness {
        format!("k {:.1e} N/m", s.braces.front.stiffness)
    } else {
        format!(
            "k1 {:.1e}, k2 {:.1e} N/m",
            s.braces.front.stiffness, s.braces.rear.stiffness
        )
    };
    format!(
        "{}, {} m/s, {} contact, {braces}",
        s.road.label(),
        s.run.speed,
        s.contact.model
    )
}

/// A value against its pinned one, `×2.00`; empty when the ratio means nothing (a pinned
/// zero, a channel the pinned scenario did not have).
pub fn ratio_text(now: f64, pinned: Option<f64>) -> String {
    match pinned {
        Some(p) if p != 0.0 && (now / p).is_finite() => format!("×{:.2}", now / p),
        _ => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_and_summaries() {
        assert_eq!(ratio_text(2.0, Some(1.0)), "×2.00");
        assert_eq!(ratio_text(1.0, Some(0.0)), "");
        assert_eq!(ratio_text(1.0, None), "");
        let s = Scenario::default();
        assert_eq!(
            scenario_summary(&s),
            "grade B, 10 m/s, patch contact, k 1.0e8 N/m"
        );
    }
}

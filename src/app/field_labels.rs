//! The labels the controls show for scenario fields, so that a refused edit is told in the
//! words on the screen: "speed [m/s] must be 0.1 to 100 m/s, not 999 (run.speed)", with the
//! field's key only in parentheses (links and TOML files name it so).

use crate::physics::ScenarioError;

/// The control label of each scenario field the panels edit, by its field path.
const LABELS: [(&str, &str); 14] = [
    ("run.speed", "speed [m/s]"),
    ("run.time_step", "time step [s]"),
    ("contact.length", "contact length [m]"),
    ("braces.front.stiffness", "front brace stiffness [N/m]"),
    ("braces.rear.stiffness", "rear brace stiffness [N/m]"),
    ("beam.elements", "elements"),
    ("beam.section.tensile_strength", "tensile strength"),
    ("road.obstacle.height", "obstacle height [m]"),
    ("road.obstacle.length", "obstacle length [m]"),
    ("road.seed", "seed"),
    ("trip.duration", "trip [h]"),
    ("fatigue.slope", "slope m"),
    ("fatigue.reference_range", "reference stress range"),
    ("fatigue.reference_cycles", "reference cycles"),
];

/// The label a control shows for scenario field `field` (`straps.1.pretension` reads as the
/// straps' one control), if a panel edits it.
pub fn label_of(field: &str) -> Option<&'static str> {
    if field.starts_with("straps.") && field.ends_with(".pretension") {
        return Some("strap pretension [kN]");
    }
    LABELS.iter().find(|(f, _)| *f == field).map(|(_, l)| *l)
}

/// `e` for the person who made the edit: the control's label and the allowed range first, the
/// field's key in parentheses; an error of a field no control edits as the physics says it.
pub fn edit_refused(e: &ScenarioError) -> String {
    match e {
        ScenarioError::OutOfRange {
            field,
            value,
            allowed,
        } => match label_of(field) {
            Some(label) => format!("{label} must be {allowed}, not {value} ({field})"),
            None => format!("{field} must be {allowed}, not {value}"),
        },
        ScenarioError::Inconsistent { field, message } => match label_of(field) {
            Some(label) => format!("{label}: {message} ({field})"),
            None => e.to_string(),
        },
        _ => e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Scenario;

    #[test]
    fn a_refused_speed_leads_with_its_label_and_range() {
        let mut s = Scenario::default();
        s.run.speed = 999.0;
        let Err(e) = s.validate() else {
            panic!("999 m/s was taken");
        };
        let text = edit_refused(&e);
        assert!(text.starts_with("speed [m/s] must be "), "{text}");
        assert!(text.ends_with(", not 999 (run.speed)"), "{text}");
    }
}

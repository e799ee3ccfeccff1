//! Numbers typed into a slider's value field, taken as typed or refused with a word.
//!
//! egui clamps a typed value to the slider's range without a word and ignores text that is
//! not a number. Here a scenario field takes the typed value as it is, so the scenario's own
//! check states the one allowed range (a slider's range is only what dragging offers); a
//! playback setting is clamped and says so; unreadable text is named.

use std::cell::RefCell;

use egui::{DragValue, Slider, SliderClamping};

/// What the sliders of one frame could not take as typed, to be shown as the app's message.
#[derive(Debug, Default)]
pub struct Typing(RefCell<Option<String>>);

/// egui's reading of a typed number (spaces ignored, the minus sign `−` read as `-`), finite
/// values only: "NaN" and "inf" are not numbers a user means.
pub fn parse_typed(text: &str) -> Option<f64> {
    let cleaned: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    cleaned.parse::<f64>().ok().filter(|v| v.is_finite())
}

impl Typing {
    /// The message of this frame's typing, if any.
    pub fn take(self) -> Option<String> {
        self.0.into_inner()
    }

    fn note(&self, message: String) {
        *self.0.borrow_mut() = Some(message);
    }

    fn not_a_number(&self, text: &str, name: &str) {
        self.note(format!(
            "'{}' typed for {name} is not a number; the value stays as it was",
            text.trim()
        ));
    }

    /// A slider labelled `name` of a scenario field: a typed value is taken as typed (the
    /// scenario's check refuses it, naming the allowed range, when it is not allowed).
    /// Dragging stays within the slider's range.
    pub fn scenario<'a>(&'a self, slider: Slider<'a>, name: &'a str) -> Slider<'a> {
        slider
            .text(name)
            .clamping(SliderClamping::Never)
            .update_while_editing(false)
            .custom_parser(move |text| {
                let value = parse_typed(text);
                if value.is_none() {
                    self.not_a_number(text, name);
                }
                value
            })
    }

    /// A slider labelled `name` of a playback setting allowed within `lo..=hi` (wider than
    /// what dragging offers): a value from a link is shown as it is; a typed value outside
    /// is clamped to it, and the message says so.
    pub fn clamped<'a>(
        &'a self,
        slider: Slider<'a>,
        name: &'a str,
        lo: f64,
        hi: f64,
    ) -> Slider<'a> {
        slider
            .text(name)
            .clamping(SliderClamping::Never)
            .update_while_editing(false)
            .custom_parser(self.clamping_parser(name, lo, hi))
    }

    /// A number field named `name` whose values stay within `lo..=hi` (egui clamps what is
    /// typed into a `DragValue`): a typed value outside is clamped, and the message says so.
    pub fn clamped_field<'a>(
        &'a self,
        field: DragValue<'a>,
        name: &'a str,
        lo: f64,
        hi: f64,
    ) -> DragValue<'a> {
        field
            .range(lo..=hi)
            .update_while_editing(false)
            .custom_parser(self.clamping_parser(name, lo, hi))
    }

    fn clamping_parser<'a>(
        &'a self,
        name: &'a str,
        lo: f64,
        hi: f64,
    ) -> impl 'a + Fn(&str) -> Option<f64> {
        move |text| {
            let value = parse_typed(text);
            match value {
                None => self.not_a_number(text, name),
                Some(v) if !(lo..=hi).contains(&v) => self.note(format!(
                    "{name}: {v} is outside {lo} to {hi}, so {} is used",
                    v.clamp(lo, hi)
                )),
                Some(_) => {}
            }
            value.map(|v| v.clamp(lo, hi))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_numbers_read_as_egui_reads_them_finite_only() {
        assert_eq!(parse_typed(" 1 000.5 "), Some(1000.5));
        assert_eq!(parse_typed("−5"), Some(-5.0));
        assert_eq!(parse_typed("1e8"), Some(1e8));
        for bad in ["abc", "", "NaN", "inf", "-inf", "1e999", "1,5"] {
            assert_eq!(parse_typed(bad), None, "{bad}");
        }
    }
}

//! The size the plot tabs give their plots: the width of the panel less a margin on the right,
//! so the last tick label, centred on the plot's right edge, is not cut by the panel.

/// Room kept right of a plot, points.
pub const RIGHT_MARGIN: f32 = 16.0;

/// Width of a plot in `ui`, points.
pub fn width(ui: &egui::Ui) -> f32 {
    (ui.available_width() - RIGHT_MARGIN).max(100.0)
}

/// Height of a plot filling what is left of `ui`'s height, points (at least `min`).
pub fn remaining_height(ui: &egui::Ui, min: f32) -> f32 {
    (ui.available_height() - 4.0).max(min)
}

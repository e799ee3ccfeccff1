//! What the headless UI tests share.

use beamride::app::BeamrideApp;
use egui_kittest::Harness;

/// The whole app in a 1600 × 1200 headless window, two frames in (the first builds the layout,
/// the second shows it settled).
pub fn harness(app: BeamrideApp) -> Harness<'static, BeamrideApp> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 1200.0))
        .build_ui_state(|ui, app: &mut BeamrideApp| app.frame(ui, 1.0 / 60.0), app);
    h.run_steps(2);
    h
}

//! Snapshot images of the whole window at 1280 × 720, one per plot tab and one riding with the
//! truck (the bending view), rendered by wgpu on the CPU (Debian's lavapipe Vulkan driver,
//! which check.sh installs) and compared pixel by pixel with the images committed under
//! `tests/snapshots/`. A changed layout, a text drawn over another, a chart gone blank fails
//! here; after an intended change, `UPDATE_SNAPSHOTS=1 cargo test --test app app_snapshots`
//! writes the new images, to be looked at and committed.
//!
//! Frames are of a fixed 1/60 s: the tabs are drawn paused at the start of the road, the
//! bending view after 3 s of driving (its time histories filled, the beam bent), and each
//! sweep is run to its end, so every frame drawn is the same on every run.
#![allow(clippy::unwrap_used)]

use crate::common;
use beamride::app::state::{PlotTab, Viewpoint};
use beamride::app::views::plot_view_keys;
use beamride::app::{BeamrideApp, State};
use egui_kittest::kittest::Queryable;
use egui_kittest::{Harness, SnapshotOptions};

/// The app paused after `frames` frames of driving, showing `tab`, in a 1280 × 720 window
/// rendered by wgpu.
fn paused(tab: &str, viewpoint: Viewpoint, frames: usize) -> Harness<'static, BeamrideApp> {
    let mut state = State::default();
    state.playback.playing = frames > 0;
    state.playback.viewpoint = viewpoint;
    state.tab = PlotTab::of_key(tab).unwrap();
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .wgpu()
        .build_ui_state(
            |ui, app: &mut BeamrideApp| app.frame(ui, 1.0 / 60.0),
            BeamrideApp::new(state),
        );
    h.run_steps(frames);
    h.state_mut().state.playback.playing = false;
    // Until the tab's sweep (if any) is done: rows are computed within a time budget a frame.
    for _ in 0..600 {
        h.run_steps(1);
        if !h.state().animating() {
            break;
        }
    }
    h.run_steps(2);
    h
}

/// Lavapipe renders the same bits on every run; the threshold only forgives the last bit of
/// anti-aliasing, not a moved widget.
fn options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(1.0).max_failed_pixels(40)
}

#[test]
fn every_tab_at_1280_by_720() {
    let mut results = egui_kittest::SnapshotResults::new();
    for key in plot_view_keys() {
        let mut h = paused(key, Viewpoint::Roadside, 0);
        results.add(h.try_snapshot_options(format!("tab_{key}_1280x720"), &options()));
    }
    let mut h = paused("time", Viewpoint::Truck, 180);
    results.add(h.try_snapshot_options("ride_with_the_truck_1280x720", &options()));
    results.unwrap();
}

/// On a phone, the Controls window covers the scene; while its speed slider is dragged, the
/// window's background turns see-through, so the scene behind it shows (its sky is light, the
/// dark window's background let through brightens).
#[test]
fn the_controls_window_lets_the_scene_show_while_a_slider_moves() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .wgpu()
        .build_ui_state(
            |ui, app: &mut BeamrideApp| app.frame(ui, 1.0 / 60.0),
            BeamrideApp::new(State::default()),
        );
    h.run_steps(3);
    common::switch(&h, "Controls").click();
    h.run_steps(3);
    let slider = h.get_by_role_and_label(egui::accesskit::Role::Slider, "speed [m/s]");
    let rail = slider.rect();
    let world = h.state().scene().world_rect().unwrap();
    // The mean brightness of the window over the scene's world band (the widgets on it are
    // the same either way; its background differs).
    let (x0, x1) = (24u32, 360u32);
    let (y0, y1) = (world.top() as u32, world.bottom() as u32);
    let brightness = |h: &mut Harness<'static, BeamrideApp>| {
        let image = h.render().unwrap();
        let mut sum = 0u64;
        for y in y0..y1 {
            for x in x0..x1 {
                let p = image.get_pixel(x, y);
                sum += u64::from(p[0]) + u64::from(p[1]) + u64::from(p[2]);
            }
        }
        sum / u64::from((x1 - x0) * (y1 - y0))
    };
    let still = brightness(&mut h);
    // Press on the slider's rail and move along it, holding.
    let from = rail.left_center() + egui::vec2(10.0, 0.0);
    h.hover_at(from);
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(1);
    h.hover_at(from + egui::vec2(30.0, 0.0));
    h.run_steps(2);
    let dragging = brightness(&mut h);
    assert!(
        dragging > still + 60,
        "the window over the scene: brightness {still} still, {dragging} dragging"
    );
}

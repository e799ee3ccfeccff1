//! Headless UI tests of the app's controls (egui_kittest, no GPU): sliders and buttons change the
//! scenario, and the live physics follows.
#![allow(clippy::unwrap_used)]

use beamride::app::state::Viewpoint;
use beamride::app::{BeamrideApp, State};
use beamride::physics::{ContactModel, RoadProfile, Scenario};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;

mod common;
use common::harness;

#[test]
fn speed_slider_changes_the_scenario_and_the_live_model() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::Slider, "speed [m/s]")
        .set_value_accesskit(25.0);
    h.run_steps(2);
    let app = h.state();
    assert_eq!(app.state.scenario.run.speed, 25.0);
    assert_eq!(app.live.scenario().run.speed, 25.0);
    assert_eq!(app.live.model().input.speed, 25.0);
    assert_eq!(app.live.report().points.len(), 3);
    assert!(app.message.is_none(), "{:?}", app.message);
}

#[test]
fn brace_slider_sets_both_braces_and_can_set_them_apart() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::Slider, "brace stiffness [N/m]")
        .set_value_accesskit(1e7);
    h.run_steps(2);
    let b = &h.state().live.scenario().braces;
    assert!(
        (b.front.stiffness / 1e7 - 1.0).abs() < 1e-9,
        "{}",
        b.front.stiffness
    );
    assert_eq!(b.front.stiffness, b.rear.stiffness);

    h.get_by_label("set the braces apart").click();
    h.run_steps(2);
    h.get_by_role_and_label(Role::Slider, "rear brace k2 [N/m]")
        .set_value_accesskit(3e9);
    h.run_steps(2);
    let b = &h.state().live.scenario().braces;
    assert!((b.front.stiffness / 1e7 - 1.0).abs() < 1e-9);
    assert!(
        (b.rear.stiffness / 3e9 - 1.0).abs() < 1e-9,
        "{}",
        b.rear.stiffness
    );
}

/// The straps switch puts two straps on, at the default pretension; the slider sets every
/// strap's pretension; the braces then carry the pull, and the link holds the straps.
#[test]
fn straps_switch_and_pretension() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_label("tie-down straps").click();
    h.run_steps(2);
    let straps = h.state().live.scenario().straps.clone();
    assert_eq!(straps.len(), 2);
    assert!(straps.iter().all(|s| s.pretension == 5e3));
    h.get_by_role_and_label(Role::Slider, "strap pretension [kN]")
        .set_value_accesskit(12.0);
    h.run_steps(2);
    let app = h.state();
    assert!(
        app.live
            .scenario()
            .straps
            .iter()
            .all(|s| (s.pretension - 12e3).abs() < 1e-6)
    );
    // The braces carry the beam's weight and both pulls.
    let s = app.live.scenario();
    let weight = s.beam.mass_per_length * beamride::physics::GRAVITY * s.beam.length;
    let braces: f64 = app.live.model().statics.brace_loads.iter().sum();
    assert!((braces - weight - 24e3).abs() < 1e-6 * weight, "{braces}");
    let link = beamride::app::fragment::to_fragment(&app.state);
    assert!(link.contains("straps.1.pretension=12000"), "{link}");
    h.get_by_label("tie-down straps").click();
    h.run_steps(2);
    assert!(h.state().live.scenario().straps.is_empty());
}

#[test]
fn contact_elements_and_reset_to_paper() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::RadioButton, "point").click();
    h.run_steps(2);
    assert_eq!(h.state().live.scenario().contact.model, ContactModel::Point);
    assert_eq!(h.state().live.model().contact_length(), 0.0);

    h.get_by_role_and_label(Role::Slider, "elements")
        .set_value_accesskit(8.0);
    h.run_steps(2);
    assert_eq!(h.state().live.scenario().beam.elements, 8);
    assert_eq!(h.state().live.model().structure.dofs.total, 2 * 9 + 4);

    // The road panel shows the digest `beamride road` prints for the same road; a new road
    // has another.
    let digest = |seed: u64| {
        let mut s = Scenario::default();
        s.road.seed = seed;
        RoadProfile::generate(&s.road, 0.0).digest()[..8].to_owned()
    };
    let before = digest(Scenario::default().road.seed);
    h.get_by_label_contains(&format!("digest {before}"));
    h.get_by_label("New road").click();
    h.run_steps(2);
    let seed = h.state().live.scenario().road.seed;
    assert_ne!(seed, Scenario::default().road.seed);
    let after = digest(seed);
    assert_ne!(after, before);
    h.get_by_label_contains(&format!("digest {after}"));

    h.get_by_label("Reset to paper").click();
    h.run_steps(2);
    assert_eq!(*h.state().live.scenario(), Scenario::default());
}

#[test]
fn contact_length_slider_is_capped_by_the_tyre() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::Slider, "contact length [m]")
        .set_value_accesskit(0.5);
    h.run_steps(2);
    let s = h.state().live.scenario();
    assert!(s.contact.length <= s.contact.max_length() + 1e-12);
    assert!(s.contact.length > 0.4, "{}", s.contact.length);
    assert!(h.state().message.is_none());
}

#[test]
fn obstacle_and_playback_controls() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_label("obstacle").click();
    h.run_steps(2);
    assert!(h.state().live.scenario().road.obstacle.is_some());
    h.get_by_role_and_label(Role::RadioButton, "pothole")
        .click();
    h.run_steps(2);
    let o = h.state().live.scenario().road.obstacle.clone().unwrap();
    assert!(o.height < 0.0);

    let t0 = h.state().live.sim().time();
    h.run_steps(5);
    assert!(h.state().live.sim().time() > t0, "the animation advances");
    h.get_by_label("Pause").click();
    h.run_steps(2);
    let t1 = h.state().live.sim().time();
    h.run_steps(5);
    assert_eq!(h.state().live.sim().time(), t1, "paused");
    h.get_by_role_and_label(Role::Slider, "motion exaggeration [×]")
        .set_value_accesskit(100.0);
    h.run_steps(2);
    assert!((h.state().state.playback.exaggeration - 100.0).abs() < 1e-9);
}

#[test]
fn bending_exaggeration_and_viewpoint_controls() {
    let mut h = harness(BeamrideApp::new(State::default()));
    assert_eq!(h.state().state.playback.bending_exaggeration, None);
    h.get_by_role_and_label(Role::Slider, "bending exaggeration [×]")
        .set_value_accesskit(2000.0);
    h.run_steps(2);
    let set = h.state().state.playback.bending_exaggeration.unwrap();
    assert!((set - 2000.0).abs() < 1e-6, "{set}");
    // Back to automatic.
    h.get_by_label("automatic bending exaggeration").click();
    h.run_steps(2);
    assert_eq!(h.state().state.playback.bending_exaggeration, None);
    // Unticking keeps the automatic value, now as a set one.
    h.get_by_label("automatic bending exaggeration").click();
    h.run_steps(2);
    let auto = h.state().live.beam_samples().auto_bending();
    assert_eq!(h.state().state.playback.bending_exaggeration, Some(auto));

    h.get_by_role_and_label(Role::RadioButton, "ride with the truck")
        .click();
    h.run_steps(2);
    assert_eq!(h.state().state.playback.viewpoint, Viewpoint::Truck);
    h.get_by_role_and_label(Role::RadioButton, "from the roadside")
        .click();
    h.run_steps(2);
    assert_eq!(h.state().state.playback.viewpoint, Viewpoint::Roadside);
}

#[test]
fn every_plot_tab_draws() {
    let mut h = harness(BeamrideApp::new(State::default()));
    for tab in [
        "Response PSD",
        "Brace stiffness chart",
        "Speed chart",
        "Mode shapes",
        "Time histories",
    ] {
        h.get_by_label(tab).click();
        h.run_steps(3);
    }
    assert!(h.state().message.is_none());
}

//! Headless UI tests of the app's controls (egui_kittest, no GPU): sliders and buttons change the
//! scenario, and the live physics follows.
#![allow(clippy::unwrap_used)]

use beamride::app::state::Viewpoint;
use beamride::app::{BeamrideApp, State};
use beamride::physics::{ContactModel, RoadProfile, Scenario};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;

use crate::common;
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
    let set = h.state().state.playback.exaggeration;
    assert!(set.is_some_and(|e| (e - 100.0).abs() < 1e-9), "{set:?}");
    // Back to automatic: the factor the scenario's RMS gives (×20 on the paper's road).
    h.get_by_label("automatic motion exaggeration").click();
    h.run_steps(2);
    assert_eq!(h.state().state.playback.exaggeration, None);
    assert_eq!(h.state().live.motion_scale().auto(), 20.0);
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

/// Types `text` into the number field of the slider labelled `label` and presses Enter.
fn type_into(h: &mut egui_kittest::Harness<'static, BeamrideApp>, label: &str, text: &str) {
    h.get_by_role_and_label(Role::SpinButton, label).click();
    h.run_steps(2);
    // The field is now a focused text edit with its text selected: typing replaces it.
    h.get_by(|n| n.is_focused()).type_text(text);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

/// A value typed into a slider's field is taken as typed, or refused with the one range the
/// scenario allows; text that is not a number is named; nothing is clamped without a word.
#[test]
fn typed_values_are_taken_or_refused_with_a_word() {
    let mut h = harness(BeamrideApp::new(State::default()));
    // Beyond the slider's 40 m/s but within what the model allows: taken as typed.
    type_into(&mut h, "speed [m/s]", "80");
    assert_eq!(h.state().live.scenario().run.speed, 80.0);
    assert!(h.state().message.is_none(), "{:?}", h.state().message);

    for (typed, said) in [
        (
            "999",
            "speed [m/s] must be more than 0 and at most 100 m/s, not 999 (run.speed)",
        ),
        (
            "-5",
            "speed [m/s] must be more than 0 and at most 100 m/s, not -5",
        ),
        ("abc", "'abc' typed for speed [m/s] is not a number"),
    ] {
        type_into(&mut h, "speed [m/s]", typed);
        let app = h.state();
        assert_eq!(app.live.scenario().run.speed, 80.0, "{typed}");
        assert_eq!(app.state.scenario.run.speed, 80.0, "{typed}");
        let message = app.message.clone().unwrap_or_default();
        assert!(message.contains(said), "{typed}: {message}");
        h.get_by_label_contains(said);
    }

    // A playback setting takes what a link may set, beyond the slider's 0.1–2; past that it is
    // clamped, and says so.
    type_into(&mut h, "playback rate [×]", "5");
    assert_eq!(h.state().state.playback.rate, 5.0);
    type_into(&mut h, "playback rate [×]", "50");
    assert_eq!(h.state().state.playback.rate, 10.0);
    let message = h.state().message.clone().unwrap_or_default();
    assert!(
        message.contains("50 is outside 0.01 to 10, so 10 is used"),
        "{message}"
    );
    // A rate from a link stays as the link says, though the slider ends at 2.
    let mut h = harness(BeamrideApp::from_fragment("#rate=4&ex=1000"));
    h.run_steps(2);
    let p = &h.state().state.playback;
    assert_eq!((p.rate, p.exaggeration), (4.0, Some(1000.0)));
}

/// The stiffness field reads 1.00e8, not 100000000, and a value typed in that form is read.
#[test]
fn stiffness_field_reads_in_powers_of_ten() {
    let mut h = harness(BeamrideApp::new(State::default()));
    let painted = |h: &mut egui_kittest::Harness<'static, BeamrideApp>| {
        h.run_steps(1);
        common::painted_texts(&h.output().shapes)
            .into_iter()
            .map(|t| t.text)
            .collect::<Vec<_>>()
    };
    let texts = painted(&mut h);
    assert!(texts.iter().any(|t| t == "1.00e8"), "{texts:?}");
    assert!(!texts.iter().any(|t| t.contains("100000000")), "{texts:?}");
    type_into(&mut h, "brace stiffness [N/m]", "3.5e7");
    let b = &h.state().live.scenario().braces;
    assert_eq!((b.front.stiffness, b.rear.stiffness), (3.5e7, 3.5e7));
    assert!(painted(&mut h).iter().any(|t| t == "3.50e7"));
}

/// "Reset to paper" puts the playback back too: a class is not left in slow motion.
#[test]
fn reset_to_paper_resets_the_playback() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::Slider, "playback rate [×]")
        .set_value_accesskit(0.2);
    h.get_by_role_and_label(Role::Slider, "motion exaggeration [×]")
        .set_value_accesskit(100.0);
    h.run_steps(2);
    assert_eq!(h.state().state.playback.rate, 0.2);
    h.get_by_label("Reset to paper").click();
    h.run_steps(2);
    let p = &h.state().state.playback;
    let default = beamride::app::state::Playback::default();
    assert_eq!(
        (p.rate, p.exaggeration),
        (default.rate, default.exaggeration)
    );
    assert!(p.playing);
}

/// Frames of 0.2 s: the simulation takes at most 1/15 s a frame, so it runs at a third of
/// real time, and the status line says so instead of "×1.00".
#[test]
fn slow_frames_show_the_rate_the_animation_really_runs_at() {
    let status = |wall_dt: f64| {
        let mut h = egui_kittest::Harness::builder()
            .with_size(egui::vec2(1600.0, 1000.0))
            .build_ui_state(
                move |ui, app: &mut BeamrideApp| app.frame(ui, wall_dt),
                BeamrideApp::new(State::default()),
            );
        h.run_steps(30);
        common::painted_texts(&h.output().shapes)
            .into_iter()
            .map(|t| t.text)
            .find(|t| t.starts_with("t = "))
            .unwrap_or_default()
    };
    let slow = status(0.2);
    let shown: f64 = slow
        .split("playing ×")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or(f64::NAN);
    // 1/15 s of simulation per 0.2 s frame, to within the time steps' rounding.
    assert!((shown - 1.0 / 3.0).abs() < 0.02, "{slow}");
    assert!(slow.contains(" of ×1.00 (slow frames)"), "{slow}");
    let smooth = status(1.0 / 60.0);
    assert!(
        smooth.contains("playing ×1.00") && !smooth.contains("slow"),
        "{smooth}"
    );
}

/// The vehicle picker sets a preset: the live model follows (five axles, two bodies), the scene
/// draws every wheel inside its band, and the picker then names the vehicle; back to the
/// paper's truck, the paper's scenario.
#[test]
fn the_vehicle_picker_sets_a_preset_and_the_scene_draws_it() {
    use beamride::physics::VehiclePreset;
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by(|n| {
        n.role() == Role::ComboBox && n.value().as_deref() == Some(VehiclePreset::Paper.label())
    })
    .click();
    h.run_steps(2);
    h.get_by_label(VehiclePreset::TractorSemitrailer.label())
        .click();
    h.run_steps(4);
    let app = h.state();
    assert_eq!(app.live.model().structure.dofs.bodies, 2);
    assert_eq!(app.live.scenario().vehicle.axles.len(), 5);
    let drawn = app.scene().drawn();
    assert_eq!(drawn.wheels.len(), 5);
    let band = app.scene().world_rect().unwrap();
    for (centre, radius, _) in &drawn.wheels {
        assert!(
            band.contains(*centre) && centre.y + radius <= band.bottom() + 1.0,
            "a wheel at {centre:?} outside {band:?}"
        );
    }
    // The beam rides over the semitrailer's axles, behind the tractor's.
    let beam_front = drawn.beam.last().unwrap().x;
    let drive_axle = drawn.wheels[1].0.x;
    assert!(beam_front < drive_axle, "{beam_front} vs {drive_axle}");
    h.get_by(|n| {
        n.role() == Role::ComboBox
            && n.value().as_deref() == Some(VehiclePreset::TractorSemitrailer.label())
    })
    .click();
    h.run_steps(2);
    h.get_by_label(VehiclePreset::Paper.label()).click();
    h.run_steps(2);
    assert_eq!(h.state().state.scenario, Scenario::default());
}

//! Headless UI tests: the RMS table shows the spectral solver's numbers, and follows a change.
#![allow(clippy::unwrap_used)]

use beamride::app::readouts::{acc_text, disp_text, vel_text};
use beamride::app::{BeamrideApp, State};
use beamride::physics::report::spectral_report;
use beamride::physics::{Model, Scenario};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

mod common;
use common::harness;

fn assert_table_shows(h: &Harness<'_, BeamrideApp>, scenario: &Scenario) {
    let report = spectral_report(&Model::new(scenario).unwrap(), &[]).unwrap();
    assert_eq!(report.points.len(), 3);
    for p in &report.points {
        for text in [disp_text(p.disp), vel_text(p.vel), acc_text(p.acc)] {
            assert!(
                h.query_by_label(&text).is_some(),
                "the table lacks {text} ({} of the solver)",
                p.name
            );
        }
    }
}

#[test]
fn rms_table_shows_the_solvers_numbers() {
    let h = harness(BeamrideApp::new(State::default()));
    assert_table_shows(&h, &Scenario::default());
}

#[test]
fn rms_table_follows_a_slider() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_role_and_label(Role::Slider, "speed [m/s]")
        .set_value_accesskit(30.0);
    h.run_steps(2);
    let mut s = Scenario::default();
    s.run.speed = 30.0;
    assert_table_shows(&h, &s);
}

#[test]
fn running_rms_is_collected() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.run_steps(30);
    let app = h.state();
    assert!(app.live.running_seconds() > 0.3);
    let run = app.live.running_rms(0);
    assert!(run.iter().all(|v| v.is_finite() && *v > 0.0), "{run:?}");
}

#[test]
fn exported_state_has_the_cli_shape() {
    let h = harness(BeamrideApp::new(State::default()));
    let json: serde_json::Value = serde_json::from_str(&beamride::app::exported_state()).unwrap();
    for key in [
        "scenario",
        "method",
        "points",
        "braces",
        "tyres",
        "contact_length",
        "relative_error",
        "time_step",
        "separation",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["method"], "spectral");
    let toml = beamride::app::exported_toml();
    assert_eq!(Scenario::from_toml(&toml).unwrap(), h.state().live.scenario);
}

//! Headless UI tests: the readouts show the spectral solver's numbers for every channel, and
//! follow a change.
#![allow(clippy::unwrap_used)]

use beamride::app::readouts::{acc_text, disp_text, value_text, vel_text};
use beamride::app::{BeamrideApp, State};
use beamride::physics::{Location, Model, Quantity, Scenario, spectral_report};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use crate::common;
use common::harness;

fn shows(h: &Harness<'_, BeamrideApp>, text: &str) -> bool {
    h.query_all_by_label(text).next().is_some()
}

fn assert_table_shows(h: &Harness<'_, BeamrideApp>, scenario: &Scenario) {
    let report = spectral_report(&Model::new(scenario).unwrap()).unwrap();
    assert_eq!(report.points.len(), 3);
    // The paper's three quantities at each point, as the table writes them.
    for (i, p) in report.points.iter().enumerate() {
        let at = Location::Point(i);
        let rms = |q: Quantity| report.rms(q, at).unwrap();
        for text in [
            disp_text(rms(Quantity::Displacement)),
            vel_text(rms(Quantity::Velocity)),
            acc_text(rms(Quantity::Acceleration)),
        ] {
            assert!(
                shows(h, &text),
                "the table lacks {text} ({} of the solver)",
                p.name
            );
        }
    }
    // And every other channel: moments, relative displacements, brace and tyre forces.
    for c in &report.channels {
        let text = value_text(c.quantity, c.rms);
        assert!(
            shows(h, &text),
            "the readouts lack {text} ({} of the solver)",
            c.id
        );
    }
    // The forces carry their label and static load.
    for c in report.channels.iter().filter(|c| c.quantity.is_force()) {
        assert!(shows(h, &c.label), "no row {}", c.label);
        let load = format!("{:.0}", c.static_value.unwrap());
        assert!(shows(h, &load), "{}: static load {load}", c.id);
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
    let run: Vec<f64> = [
        Quantity::Displacement,
        Quantity::Velocity,
        Quantity::Acceleration,
    ]
    .map(|q| app.live.running_rms(q, Location::Point(0)).unwrap())
    .into();
    assert!(run.iter().all(|v| v.is_finite() && *v > 0.0), "{run:?}");
    // Every channel runs, in channel order; only the free end's moment stays 0.
    let channels = app.live.channels();
    let stats = app.live.running_stats();
    assert_eq!(stats.len(), channels.len());
    assert_eq!(channels.len(), app.live.report().channels.len());
    for (c, s) in channels.iter().zip(stats) {
        assert!(s.count > 0, "{}", c.id);
        let free_end = matches!(
            c.quantity,
            Quantity::BendingMoment | Quantity::BendingStress
        ) && c.location == Location::Point(0);
        if free_end {
            assert_eq!(s.rms(), 0.0);
        } else {
            assert!(
                s.rms().is_finite() && s.rms() > 0.0,
                "{}: {}",
                c.id,
                s.rms()
            );
        }
        assert_eq!(
            app.live.running_rms(c.quantity, c.location),
            Some(s.rms()),
            "{}",
            c.id
        );
    }
}

#[test]
fn exported_state_has_the_cli_shape() {
    let h = harness(BeamrideApp::new(State::default()));
    let json: serde_json::Value = serde_json::from_str(&beamride::app::exports::state()).unwrap();
    for key in [
        "scenario",
        "method",
        "points",
        "braces",
        "tyres",
        "channels",
        "contact_length",
        "relative_error",
        "stage_errors",
        "time_step",
        "separation",
    ] {
        assert!(json.get(key).is_some(), "missing {key}");
    }
    assert_eq!(json["method"], "spectral");
    // The report's own JSON, character for character (compared as text: a JSON number read
    // back may differ from the written one in the last bit).
    let live = &h.state().live;
    assert_eq!(
        beamride::app::exports::state(),
        live.report().to_json(live.scenario()).to_string()
    );
    let toml = beamride::app::exports::toml();
    assert_eq!(Scenario::from_toml(&toml).unwrap(), *live.scenario());
}

/// The running RMS of every point quantity over the exact one, `(channel id, ratio)`.
fn running_over_exact(h: &Harness<'_, BeamrideApp>) -> Vec<(String, f64)> {
    let live = &h.state().live;
    live.report()
        .channels
        .iter()
        .filter(|c| c.quantity.at_point() && c.rms > 0.0)
        .map(|c| {
            let run = live.running_rms(c.quantity, c.location).unwrap();
            (c.id.clone(), run / c.rms)
        })
        .collect()
}

/// Plays `fragment` for 3 s, applies `change` mid-run, plays 8 s more: the run restarts
/// settled on the road where the truck is, the readouts say so, and the time run's RMS stays
/// within a small factor of the exact one (continuing the soft braces' motion on stiff ones
/// read an acceleration of 1828 m/s² against an exact 1.73).
fn change_mid_run(fragment: &str, change: impl FnOnce(&mut Harness<'static, BeamrideApp>)) {
    let mut h = harness(BeamrideApp::from_fragment(fragment));
    h.run_steps(180);
    let before = h.state().live.sim().rear_position();
    assert!(before > 25.0, "{before}");
    change(&mut h);
    h.run_steps(2);
    let restart = h.state().live.last_restart().cloned().unwrap();
    assert!(restart.position >= before, "{restart:?} before {before}");
    assert!(h.state().live.sim().rear_position() >= before);
    h.get_by_label_contains("The run restarted at");
    h.get_by_label_contains(&restart.cause);
    h.run_steps(480);
    let live = &h.state().live;
    assert!(live.running_seconds() > 7.9, "{}", live.running_seconds());
    let ratios = running_over_exact(&h);
    println!(
        "{fragment}: restarted ({}); time run / exact: {ratios:?}",
        restart.cause
    );
    for (id, r) in &ratios {
        assert!((0.4..2.5).contains(r), "{id}: time run / exact = {r}");
    }
    let acc = live
        .running_rms(Quantity::Acceleration, Location::Point(0))
        .unwrap();
    let exact = live
        .report()
        .rms(Quantity::Acceleration, Location::Point(0))
        .unwrap();
    assert!(acc < 2.5 * exact, "{acc} against {exact}");
}

#[test]
fn a_stiffness_change_mid_run_restarts_the_motion() {
    change_mid_run("k=1e5", |h| {
        h.get_by_role_and_label(Role::Slider, "brace stiffness [N/m]")
            .set_value_accesskit(1e8);
    });
}

#[test]
fn reset_to_paper_mid_run_restarts_the_motion() {
    change_mid_run("k=1e5&speed=20", |h| {
        h.get_by_label("Reset to paper").click()
    });
}

/// A change of the road input (speed) keeps the structure: the motion carries on, no restart.
#[test]
fn a_speed_change_carries_the_motion_on() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.run_steps(60);
    h.get_by_role_and_label(Role::Slider, "speed [m/s]")
        .set_value_accesskit(15.0);
    h.run_steps(2);
    assert!(h.state().live.last_restart().is_none());
    assert!(h.state().live.sim().time() > 0.9);
}

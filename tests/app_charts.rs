//! The sweep charts and the pins (issue 11's chart defects): braces set apart are swept at
//! their ratio so the scenario as set lies on the curves; brace forces can be shown; pinned
//! curves and values stay for comparison, and grade B → C reads ×2.00.
#![allow(clippy::unwrap_used)]

use std::time::Duration;

use beamride::app::design_chart::design_chart;
use beamride::app::live::Live;
use beamride::app::sweep::Work;
use beamride::app::view::View;
use beamride::app::{BeamrideApp, State};
use beamride::physics::{Location, Quantity, RoadClass, Scenario};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;

use crate::common;

/// The exact RMS of the scenario as set equals the sweep's row at its front-brace stiffness,
/// for equal braces and for braces set apart (k2 = 5 k1): the dots sit on the curves.
#[test]
fn the_scenario_as_set_lies_on_the_brace_chart() {
    for rear in [1e8, 5e8] {
        let mut s = Scenario::default();
        s.braces.front.stiffness = 1e8;
        s.braces.rear.stiffness = rear;
        let live = Live::new(&s).unwrap();
        let mut chart = design_chart();
        while !chart.sweep().done() {
            chart.advance(&live, Work::in_frame(Duration::from_secs(10)));
        }
        let (_, row) = chart
            .sweep()
            .rows()
            .find(|(k, _)| (k / 1e8 - 1.0).abs() < 1e-9)
            .expect("1e8 N/m is a swept value");
        let row = row.unwrap();
        for q in [Quantity::Displacement, Quantity::BraceForce] {
            let at = if q.at_point() {
                Location::Point(0)
            } else {
                Location::Brace(1)
            };
            let swept = row.rms(q, at).unwrap();
            let exact = live.report().rms(q, at).unwrap();
            assert!(
                (swept / exact - 1.0).abs() < 1e-9,
                "k2 = {rear:e}: {q:?} swept {swept} vs as set {exact}"
            );
        }
    }
}

/// Runs frames until the shown chart's sweep is done.
fn until_swept(h: &mut egui_kittest::Harness<'static, BeamrideApp>) {
    for _ in 0..400 {
        h.run_steps(1);
        if common::texts(h)
            .iter()
            .all(|t| !t.starts_with("computing…"))
        {
            return;
        }
    }
    panic!("the sweep never finished");
}

/// Brace forces on the chart, a pin that keeps the grade-B curves under the grade-C ones, and
/// pinned readouts that read ×2.00 (RMS doubles per grade).
#[test]
fn brace_forces_and_pins() {
    let mut state = State::default();
    state.tab = beamride::app::state::PlotTab::of_key("design").unwrap();
    let mut h = common::harness(BeamrideApp::new(state));
    until_swept(&mut h);
    h.get_by(|n| n.role() == Role::ComboBox && n.value().as_deref() == Some("displacement"))
        .click();
    h.run_steps(2);
    h.get_by_label("brace force").click();
    h.run_steps(2);
    let shown = common::texts(&mut h);
    assert!(
        shown.iter().any(|t| t == "brace 1 force") && shown.iter().any(|t| t == "brace 2 force"),
        "{shown:?}"
    );
    assert!(
        shown.iter().any(|t| t == "RMS brace force [N]"),
        "{shown:?}"
    );

    h.get_by_label("Pin curves").click();
    h.get_by_label("Pin exact values").click();
    h.run_steps(2);
    h.state_mut().state.scenario.road.grade = RoadClass::C;
    h.run_steps(2);
    until_swept(&mut h);
    let shown = common::texts(&mut h);
    let pinned = "brace 1 force, pinned: grade B, 10 m/s, patch contact, k 1.0e8 N/m";
    assert!(shown.iter().any(|t| t == pinned), "{shown:?}");
    h.get_by_label_contains("× pinned: exact value over that of grade B");
    // Every exact RMS of the table doubles from B to C.
    let ratios: Vec<&String> = shown
        .iter()
        .filter(|t| {
            t.strip_prefix('×')
                .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_digit()))
        })
        .collect();
    assert!(ratios.len() >= 12, "{ratios:?}");
    assert!(ratios.iter().all(|t| *t == "×2.00"), "{ratios:?}");

    h.get_by_label("Unpin curves").click();
    h.get_by_label("Unpin values").click();
    h.run_steps(2);
    let shown = common::texts(&mut h);
    assert!(
        !shown.iter().any(|t| t == pinned || t == "×2.00"),
        "{shown:?}"
    );
}

/// The time plots' axis labels are the numbers at their grid lines, paused at the start (one
/// sample: egui_plot's default bounds, ±1 mm on a 0.5 mm grid) and after driving: egui_plot's
/// default label had no decimals on a 0.5 step, so the empty plot read "-0" and "0" at -0.5 and
/// 0.5.
#[test]
fn time_plot_labels_read_their_grid_values() {
    let mut state = State::default();
    state.playback.playing = false;
    let mut h = common::harness_of_size(BeamrideApp::new(state), 1280.0, 720.0);
    let negative_zero = |texts: &[String]| -> Vec<String> {
        texts
            .iter()
            .filter(|t| t.starts_with('-') && t.parse::<f64>().is_ok_and(|v| v == 0.0))
            .cloned()
            .collect()
    };
    let at_start = common::texts(&mut h);
    assert_eq!(negative_zero(&at_start), Vec::<String>::new());
    assert!(
        at_start.iter().any(|t| t == "-0.5"),
        "the empty deflection plot labels its -0.5 mm line: {at_start:?}"
    );
    h.state_mut().state.playback.playing = true;
    for _ in 0..120 {
        h.run_steps(1);
    }
    assert_eq!(negative_zero(&common::texts(&mut h)), Vec::<String>::new());
}

/// The brace chart's log axis labels every decade, or every other one, on a phone as on a
/// laptop: egui_plot's default grid, stepping from one decade to ten, labelled only "1e10"
/// at 390 points.
#[test]
fn the_brace_chart_labels_its_decades_on_a_phone() {
    for w in [390.0, 1280.0] {
        let state = State {
            tab: beamride::app::PlotTab::of_key("design").unwrap(),
            ..State::default()
        };
        let mut h = common::harness_of_size(BeamrideApp::new(state), w, 844.0);
        until_swept(&mut h);
        let decades: Vec<i32> = common::texts(&mut h)
            .iter()
            .filter_map(|t| t.strip_prefix("1e")?.parse().ok())
            .filter(|d| (5..=10).contains(d))
            .collect();
        assert!(decades.len() >= 3, "{w}: decades {decades:?}");
        let steps: Vec<i32> = decades.windows(2).map(|p| p[1] - p[0]).collect();
        assert!(
            steps
                .iter()
                .all(|s| *s == steps[0] && [1, 2, 5].contains(s)),
            "{w}: decades {decades:?}"
        );
    }
}

/// A pointer anywhere over the speed chart, off every curve, reads the nearest curve's value at
/// its x, to three figures with its unit; away from the plot there is none. (egui_plot's label
/// showed only with the pointer exactly on a curve, with four decimals.)
#[test]
fn the_chart_reads_the_nearest_curve_at_the_pointer() {
    let mut state = State::default();
    state.tab = beamride::app::state::PlotTab::of_key("speed").unwrap();
    let mut h = common::harness_of_size(BeamrideApp::new(state), 1280.0, 720.0);
    until_swept(&mut h);
    // The plot: the y-axis label's right, the x-axis label's top.
    let painted = common::painted_texts(&h.output().shapes);
    let y_label = painted
        .iter()
        .find(|t| t.text.starts_with("RMS displacement"))
        .unwrap();
    let x_label = painted
        .iter()
        .find(|t| t.text.starts_with("vehicle speed"))
        .unwrap();
    let at = egui::pos2(x_label.rect.center().x, y_label.rect.top());
    h.hover_at(at);
    h.run_steps(2);
    let shown = common::texts(&mut h);
    let readout = shown
        .iter()
        .find(|t| t.contains(": RMS ") && t.contains(" mm at "))
        .unwrap_or_else(|| panic!("no readout at {at:?} in {shown:?}"));
    // `#1: RMS 18.1 mm at 10.3 m/s`: three significant figures.
    let value = readout
        .split(": RMS ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap();
    let digits = value.chars().filter(char::is_ascii_digit).count();
    assert!(digits <= 4, "{readout}");
    assert!(value.parse::<f64>().unwrap() > 0.0, "{readout}");
    // Away from the plot, no readout.
    h.hover_at(egui::pos2(5.0, 5.0));
    h.run_steps(2);
    assert!(!common::texts(&mut h).iter().any(|t| t.contains(": RMS ")));
}

/// The time axis labels several times all along the run, on a laptop and on a phone: its
/// default decade grid showed only "0" from about 6 to 9 s (its 1 s labels too close, its 10 s
/// ones outside the range).
#[test]
fn the_time_axis_labels_several_times_between_6_and_9_seconds() {
    for (w, height) in [(1280.0, 720.0), (390.0, 844.0)] {
        let mut h = common::harness_of_size(BeamrideApp::new(State::default()), w, height);
        let mut checked = 0;
        for _ in 0..560 {
            h.run_steps(1);
            let t = h.state().live.sim().time();
            if !(6.0..9.0).contains(&t) {
                continue;
            }
            let painted = common::painted_texts(&h.output().shapes);
            let Some(axis) = painted.iter().find(|p| p.text == "t [s]") else {
                continue;
            };
            let ticks: Vec<f64> = painted
                .iter()
                .filter(|p| {
                    p.rect.center().y < axis.rect.top()
                        && p.rect.center().y > axis.rect.top() - 22.0
                })
                .filter_map(|p| p.text.parse().ok())
                .collect();
            assert!(
                ticks.len() >= 3,
                "{w}: at t = {t:.2} s the time axis reads {ticks:?}"
            );
            checked += 1;
        }
        assert!(checked > 60, "{w}: {checked} frames between 6 and 9 s");
    }
}

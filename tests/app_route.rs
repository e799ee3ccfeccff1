//! The app plays a route: a link's legs drive the live run one after another (each leg's road
//! and speed), the strip under the scene and the table play a leg on a click, the readouts
//! show the route's totals beside the leg's own values, and a bad leg is refused by name.
#![allow(clippy::unwrap_used)]

use beamride::app::fragment::{from_fragment, to_fragment};
use beamride::app::route_player::LEG_PLAY_SECONDS;
use beamride::app::{BeamrideApp, State};
use beamride::physics::{RoadClass, route_report};
use egui_kittest::kittest::Queryable;

use crate::common::{click_at, harness, painted_texts};

const ROUTE: &str = "#route.0.name=city&route.0.grade=C&route.0.speed=12&route.0.distance=3000\
     &route.1.name=site&route.1.grade=E&route.1.speed=5&route.1.distance=500";

fn painted(h: &egui_kittest::Harness<'static, BeamrideApp>, part: &str) -> Option<String> {
    painted_texts(&h.output().shapes)
        .into_iter()
        .find(|t| t.text.contains(part) && t.shows())
        .map(|t| t.text)
}

/// Plays `seconds` of simulated time (at ten times real time, frames of 1/15 s).
fn play(h: &mut egui_kittest::Harness<'static, BeamrideApp>, seconds: f64) {
    h.state_mut().state.playback.playing = true;
    h.state_mut().state.playback.rate = 10.0;
    let start = h.state().live.sim().time();
    while h.state().live.sim().time() - start < seconds {
        h.state_mut().advance(1.0 / 15.0);
        h.state_mut().sync();
    }
    h.run_steps(2);
}

#[test]
fn a_route_link_plays_its_legs_in_turn_with_the_routes_totals() {
    let mut h = harness(BeamrideApp::from_fragment(ROUTE));
    assert!(h.state().message.is_none(), "{:?}", h.state().message);
    let app = h.state();
    assert_eq!(app.state.scenario.route.len(), 2);
    // The live run drives the first leg: its road and speed, and the leg's own trip.
    let leg = app.live.scenario();
    assert_eq!((leg.run.speed, leg.road.grade), (12.0, RoadClass::C));
    assert!(leg.route.is_empty());
    assert_eq!(leg.trip.distance, Some(3000.0));
    assert!(painted(&h, "Playing leg 1 of 2, city").is_some());
    // The route's totals are the route report's.
    let report = route_report(&h.state().state.scenario).unwrap();
    let shown = painted(&h, "legs, ").unwrap();
    assert!(
        shown.starts_with(&format!("2 legs, {:.1} km", report.distance / 1e3)),
        "{shown}"
    );
    assert!(painted(&h, "Expected largest dynamic stress over the route").is_some());
    // The speed slider and the grade are the legs' now.
    assert!(painted(&h, "city · C · 12 m/s").is_some());

    // After the leg's play time, the next.
    play(&mut h, LEG_PLAY_SECONDS + 0.5);
    let leg = h.state().live.scenario();
    assert_eq!((leg.run.speed, leg.road.grade), (5.0, RoadClass::E));
    assert!(painted(&h, "Playing leg 2 of 2, site").is_some());
    // The exact values below are the leg's: grade E at 5 m/s, not the link's base road.
    let exact = h.state().live.report().by_id("p2.acc").unwrap().rms;
    let alone = h.state().state.scenario.leg_scenario(1).unwrap();
    let model = beamride::physics::Model::new(&alone).unwrap();
    let expected = beamride::physics::spectral_report(&model)
        .unwrap()
        .by_id("p2.acc")
        .unwrap()
        .rms;
    assert!((exact / expected - 1.0).abs() < 1e-12);
    // The site leg is 100 s long: 20 s of it play, then the city again.
    play(&mut h, LEG_PLAY_SECONDS + 0.5);
    assert_eq!(h.state().live.scenario().run.speed, 12.0);

    // The link keeps the route.
    let link = to_fragment(&h.state().state);
    assert!(link.contains("route.1.grade=E"), "{link}");
    let back = from_fragment(&link).unwrap();
    assert_eq!(back.scenario.route, h.state().state.scenario.route);
}

#[test]
fn a_click_on_the_strip_or_the_table_plays_that_leg() {
    let mut h = harness(BeamrideApp::from_fragment(ROUTE));
    let rects: serde_json::Value =
        serde_json::from_str(&beamride::app::widget_rects::exported()).unwrap();
    let strip = rects["route strip"].as_array().unwrap();
    let (right, y) = (
        strip[2].as_f64().unwrap() as f32,
        0.5 * (strip[1].as_f64().unwrap() + strip[3].as_f64().unwrap()) as f32,
    );
    // The site leg is at the strip's right end.
    let at = egui::pos2(right - 10.0, y);
    h.event(egui::Event::PointerMoved(at));
    h.run_steps(1);
    click_at(&mut h, at);
    h.run_steps(2);
    assert_eq!(h.state().live.scenario().run.speed, 5.0);
    // The table's leg number plays the other.
    h.get_by_label("1.").click();
    h.run_steps(3);
    assert_eq!(h.state().live.scenario().run.speed, 12.0);
}

#[test]
fn the_example_route_starts_from_the_controls_and_a_bad_leg_is_refused() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.get_by_label("Route").click();
    h.run_steps(2);
    h.get_by_label("Example route").click();
    h.run_steps(3);
    let app = h.state();
    assert_eq!(app.state.scenario.route.len(), 3);
    assert_eq!(app.live.scenario().run.speed, 12.0);
    // A leg whose speed is out of range is refused, named, and the route stays as it was.
    h.state_mut().state.scenario.route[2].speed = Some(-5.0);
    h.run_steps(2);
    let message = h.state().message.clone().unwrap_or_default();
    assert!(message.contains("route.2.speed"), "{message}");
    assert_eq!(h.state().state.scenario.route[2].speed, Some(5.0));
    // Removing the leg playing (the first) leaves the other two.
    h.get_by_label("Remove 1.").click();
    h.run_steps(3);
    let names: Vec<String> = (0..2)
        .map(|i| h.state().state.scenario.route[i].label(i))
        .collect();
    assert_eq!(names, ["motorway", "site"]);
    assert_eq!(h.state().live.scenario().run.speed, 25.0);
    // "One road" goes back to the scenario's own road and speed.
    h.get_by_label("One road").click();
    h.run_steps(3);
    assert!(h.state().state.scenario.route.is_empty());
    assert_eq!(h.state().live.scenario().run.speed, 10.0);
}

//! The app on a measured road: a profile opened from its path drives the scene, the road's IRI
//! and fitted class show beside the grade, the sweep worker gets the profile with its job, and
//! a bad file is named and leaves the road as it was.
#![allow(clippy::unwrap_used)]

use beamride::app::road_file::open_text;
use beamride::app::sweep_worker::{SweepJob, SweepTask, WorkerQueue, parse_row};
use beamride::app::{BeamrideApp, State};
use beamride::physics::{RoadClass, Scenario, Study, iri};
use egui_kittest::kittest::Queryable;

use crate::common::{harness, painted_texts};

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The painted text that starts with `start`, if any shows.
fn painted_starting(
    h: &egui_kittest::Harness<'static, BeamrideApp>,
    start: &str,
) -> Option<String> {
    painted_texts(&h.output().shapes)
        .into_iter()
        .find(|t| t.text.starts_with(start) && t.shows())
        .map(|t| t.text)
}

#[test]
fn a_profile_opened_from_its_path_drives_the_scene_and_shows_its_class() {
    let mut h = harness(BeamrideApp::new(State::default()));
    h.run_steps(2);
    // The synthetic road's IRI, linear in √Gd(n0): grade B's, then D's is four times it.
    let b = painted_starting(&h, "IRI ").unwrap();
    let iri_b: f64 = b[4..].split(' ').next().unwrap().parse().unwrap();
    let road = h.state().live.road();
    let heights: Vec<f64> = road.grid_heights().map(|(_, z)| z).collect();
    let expected = iri(&heights, road.period() / heights.len() as f64).overall;
    assert!((iri_b - expected).abs() < 0.006, "{b} against {expected}");
    h.state_mut().state.scenario.road.grade = RoadClass::D;
    h.run_steps(3);
    let d = painted_starting(&h, "IRI ").unwrap();
    let iri_d: f64 = d[4..].split(' ').next().unwrap().parse().unwrap();
    assert!((iri_d / iri_b - 4.0).abs() < 0.01, "{d} against {b}");

    // The default path is the example grade C road; Open drives on it.
    h.get_by_label("Open").click();
    h.run_steps(3);
    let app = h.state();
    assert!(app.message.is_none(), "{:?}", app.message);
    let road = app.live.road();
    assert_eq!(
        road.measured().map(|p| p.source().to_owned()),
        Some("tests/data/synthetic_grade_c.csv".to_owned())
    );
    assert!((road.period() - 909.0909).abs() < 0.01, "{}", road.period());
    let shown = painted_starting(&h, "IRI ").unwrap();
    assert!(shown.contains("fitted class C"), "{shown}");
    assert!(painted_starting(&h, "measured profile synthetic_grade_c.csv").is_some());

    // Back to the synthetic road of the grade and seed.
    h.get_by_label("Synthetic road").click();
    h.run_steps(3);
    assert!(h.state().live.road().measured().is_none());
    assert!(h.state().state.scenario.road.profile.is_none());
}

#[test]
fn a_bad_profile_is_named_and_leaves_the_road() {
    let mut s = Scenario::default();
    let before = s.clone();
    let message = open_text(&mut s, "bad.csv", "distance_m,elevation_mm\n0,1\n1,x\n").unwrap();
    assert!(
        message.contains("bad.csv, line 3") && message.contains("\"x\" is not a number"),
        "{message}"
    );
    assert_eq!(s, before);
    // Too short for the band: named by the field.
    let message = open_text(&mut s, "short.csv", "x_m,z_mm\n0,0\n0.1,1\n0.2,0\n").unwrap();
    assert!(message.contains("road.profile"), "{message}");
    assert_eq!(s, before);
}

#[test]
fn the_sweep_worker_gets_the_profile_with_its_job() {
    let mut s = Scenario::default();
    let text = std::fs::read_to_string(data("synthetic_grade_c.csv")).unwrap();
    assert!(open_text(&mut s, "synthetic_grade_c.csv", &text).is_none());
    let job = SweepJob {
        study: Study::Speed,
        generation: 1,
        base: s.clone(),
        values: vec![5.0, 15.0],
        profile: beamride::app::sweep_worker::ProfilePoints::of(&s),
    };
    // In the page the job goes to the worker as JSON, which names the profile only.
    let mut queue = WorkerQueue::default();
    queue.post(&serde_json::to_string(&job).unwrap()).unwrap();
    let mut direct = SweepTask::new(job);
    for _ in 0..2 {
        let row = parse_row(&queue.step().unwrap()).unwrap();
        let here = direct.step().unwrap();
        let (a, b) = (row.rms.unwrap(), here.rms.unwrap());
        // The same rows as on the page's own thread, on the measured road.
        assert_eq!(a, b);
    }
    // Without the profile's numbers the worker's scenario would not build.
    let mut bare = SweepTask::new(SweepJob {
        study: Study::Speed,
        generation: 1,
        base: serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap(),
        values: vec![5.0],
        profile: None,
    });
    assert!(bare.step().unwrap().rms.is_none());
}

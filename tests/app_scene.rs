//! Headless UI tests of the scene: the beam's bending shows at a few per cent of its length,
//! scaled by its own exaggeration; riding with the truck holds the truck bed still; the beam is
//! coloured by its bending moment and the braces by their force; the settings travel in a link.
#![allow(clippy::unwrap_used)]

use beamride::app::draw::{TENSION, brace_colour, moment_colour};
use beamride::app::fragment::{from_fragment, to_fragment};
use beamride::app::state::Viewpoint;
use beamride::app::{BeamrideApp, State};
use egui::Pos2;
use egui_kittest::Harness;

use crate::common;
use common::{harness_of_size, painted_texts};

/// The app of a link at 1600 × 1000.
fn app(fragment: &str) -> Harness<'static, BeamrideApp> {
    let app = BeamrideApp::from_fragment(fragment);
    assert!(app.message.is_none(), "{:?}", app.message);
    harness_of_size(app, 1600.0, 1000.0)
}

/// The straight line through `a` and `b` at `x`.
fn chord(a: Pos2, b: Pos2, x: f32) -> f32 {
    a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x)
}

/// What a run of `frames` frames drew: the largest distance of the beam's underside from the
/// straight line through its points on the braces, the drawn beam length (both in points), and
/// the spread (largest − smallest) of the height of each brace's point on the beam.
fn run(h: &mut Harness<'static, BeamrideApp>, frames: usize) -> (f32, f32, [f32; 2]) {
    let mut bending: f32 = 0.0;
    let mut length = 0.0;
    let mut lows = [f32::INFINITY; 2];
    let mut highs = [f32::NEG_INFINITY; 2];
    for _ in 0..frames {
        h.run_steps(1);
        let drawn = h.state().scene().drawn();
        assert_eq!(drawn.braces.len(), 2);
        let (a, b) = (drawn.braces[0], drawn.braces[1]);
        for p in &drawn.beam {
            bending = bending.max((p.y - chord(a, b, p.x)).abs());
        }
        let (first, last) = (drawn.beam[0], drawn.beam[drawn.beam.len() - 1]);
        length = (last - first).length();
        for (k, p) in [a, b].iter().enumerate() {
            lows[k] = lows[k].min(p.y);
            highs[k] = highs[k].max(p.y);
        }
    }
    (bending, length, [highs[0] - lows[0], highs[1] - lows[1]])
}

/// By default the bending is drawn at a few per cent of the beam's length; at the motion's
/// ×20 it is ten times smaller, exactly as the factor says (only the elastic part is scaled).
#[test]
fn the_default_scene_shows_the_beam_bend() {
    let mut h = app("");
    let auto = h.state().live.beam_samples().auto_bending();
    assert_eq!(
        auto, 200.0,
        "the paper's scenario bends 1.1 mm RMS at its overhang"
    );
    let (bending, length, _) = run(&mut h, 180);
    let share = bending / length;
    println!("default: bending {bending:.1} pt of a {length:.0} pt beam ({share:.3} of L)");
    assert!((0.04..0.2).contains(&share), "{share}");

    let mut flat = app("bend=20");
    let (small, _, _) = run(&mut flat, 180);
    println!("bend=20: {small:.2} pt");
    let ratio = bending / small;
    assert!((ratio / 10.0 - 1.0).abs() < 0.01, "{ratio}");
}

/// Seen from the roadside the beam's points on the braces move with the truck, tens of
/// points; riding with the truck they move only by the braces' compression, far below a point.
#[test]
fn riding_with_the_truck_holds_the_bed_still() {
    let (_, _, roadside) = run(&mut app(""), 120);
    let (bending, length, truck) = run(&mut app("view=truck"), 120);
    println!("brace points move {roadside:?} pt from the roadside, {truck:?} pt on the truck");
    for k in 0..2 {
        assert!(roadside[k] > 10.0, "{roadside:?}");
        assert!(truck[k] < 0.5, "{truck:?}");
    }
    // The beam still bends on the still truck.
    assert!(bending / length > 0.02);
}

/// The beam is coloured by its moment (zero at its free ends), the braces by their force, red
/// in tension; the braces' labels say their force.
#[test]
fn beam_and_braces_are_coloured_by_their_loads() {
    assert_eq!(brace_colour(-1.0, 1e4), TENSION);
    assert_ne!(brace_colour(1e4, 1e4), TENSION);
    assert_ne!(brace_colour(0.0, 1e4), brace_colour(2e4, 1e4));
    assert_ne!(moment_colour(-1.0), moment_colour(1.0));
    assert_eq!(moment_colour(2.0), moment_colour(1.0));

    let mut h = app("");
    h.run_steps(30);
    let moments = h.state().scene().moments();
    let scale = h.state().live.beam_samples().moment_scale();
    assert_eq!(moments.len(), h.state().live.beam_samples().xs.len());
    let ends = [moments[0], moments[moments.len() - 1]];
    assert!(ends.iter().all(|m| m.abs() < 1e-6 * scale), "{ends:?}");
    let largest = moments.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(largest > 0.01 * scale, "{largest} of {scale}");

    // The grade D scenario at 20 m/s puts a brace into tension: its label (when it has room
    // in the picture) turns negative, never positive.
    let mut h = app("speed=20&grade=D&k=3e7&contact=point");
    let mut seen = 0;
    for _ in 0..600 {
        h.run_steps(1);
        let slack = h.state().live.brace_slack();
        let texts = painted_texts(&h.output().shapes);
        for (i, _) in slack.iter().enumerate().filter(|(_, s)| **s) {
            let label = format!("brace {}: ", i + 1);
            if let Some(t) = texts.iter().find(|t| t.text.starts_with(&label)) {
                assert!(t.text[label.len()..].starts_with('-'), "{}", t.text);
                seen += 1;
            }
        }
    }
    assert!(seen > 0, "no slack brace was labelled in 10 s");
}

#[test]
fn bending_and_viewpoint_travel_in_the_link() {
    let mut state = State::default();
    state.playback.bending_exaggeration = Some(800.0);
    state.playback.viewpoint = Viewpoint::Truck;
    let frag = to_fragment(&state);
    assert_eq!(frag, "bend=800&view=truck");
    assert_eq!(from_fragment(&frag).unwrap(), state);
    // Automatic is the default and reads back; old links with `ex` keep their meaning (the
    // motion's factor) and get the automatic bending.
    assert_eq!(from_fragment("bend=auto").unwrap(), State::default());
    let old = from_fragment("speed=20&ex=42").unwrap();
    assert_eq!(old.playback.exaggeration, Some(42.0));
    assert_eq!(from_fragment("ex=auto").unwrap(), State::default());
    assert_eq!(old.playback.bending_exaggeration, None);
    assert_eq!(old.playback.viewpoint, Viewpoint::Roadside);
    for bad in ["bend=0", "bend=fast", "bend=1e9", "view=sky"] {
        assert!(from_fragment(bad).is_err(), "{bad}");
    }
    // Opening a link in the running app takes its view settings.
    let mut app = BeamrideApp::new(State::default());
    app.open_fragment("#bend=300&view=truck");
    assert_eq!(app.state.playback.bending_exaggeration, Some(300.0));
    assert_eq!(app.state.playback.viewpoint, Viewpoint::Truck);
}

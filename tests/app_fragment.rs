//! The URL fragment: round trips, and a bad fragment shows a message (and the defaults) instead
//! of panicking.
#![allow(clippy::unwrap_used)]

use beamride::app::fragment::{from_fragment, read_fragment, to_fragment};
use beamride::app::{BeamrideApp, State};
use beamride::physics::{ContactModel, Obstacle, RoadClass, Scenario, SectionShape};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;

use crate::common;

#[test]
fn default_state_has_an_empty_fragment() {
    assert_eq!(to_fragment(&State::default()), "");
    assert_eq!(from_fragment("").unwrap(), State::default());
    assert_eq!(from_fragment("#").unwrap(), State::default());
}

#[test]
fn short_keys_set_the_scenario() {
    let s = from_fragment("#speed=20&grade=D&k=3e7&contact=point&nel=6&seed=9")
        .unwrap()
        .scenario;
    assert_eq!(s.run.speed, 20.0);
    assert_eq!(s.road.grade, RoadClass::D);
    assert_eq!(s.braces.front.stiffness, 3e7);
    assert_eq!(s.braces.rear.stiffness, 3e7);
    assert_eq!(s.contact.model, ContactModel::Point);
    assert_eq!(s.beam.elements, 6);
    assert_eq!(s.road.seed, 9);
}

#[test]
fn whole_scenario_round_trips() {
    let mut state = State::default();
    let s = &mut state.scenario;
    s.run.speed = 17.25;
    s.road.grade = RoadClass::F;
    s.braces.front.stiffness = 2.5e6;
    s.braces.rear.stiffness = 7.1e9;
    s.contact.length = 0.123456789;
    s.vehicle.axles[0].tyre_stiffness = 4.1e6;
    s.beam.damping_ratio = 0.035;
    s.road.obstacle = Some(Obstacle {
        height: -0.04,
        length: 0.8,
        position: 123.0,
    });
    s.run.time_step = Some(1e-3);
    state.playback.rate = 0.25;
    state.playback.exaggeration = Some(42.0);
    state.separate_braces = true;
    let frag = to_fragment(&state);
    let back = from_fragment(&frag).unwrap();
    assert_eq!(back.scenario, state.scenario, "{frag}");
    assert_eq!(back.playback.rate, 0.25);
    assert_eq!(back.playback.exaggeration, Some(42.0));
    assert!(back.separate_braces);
}

/// A vehicle of three axles and extra observation points travel in the fragment, list entries
/// by index; a link of the two-axle form reads as the list.
#[test]
fn axle_and_point_lists_round_trip() {
    let mut state = State::default();
    let s = &mut state.scenario;
    let rear = s.vehicle.axles[1].clone();
    s.vehicle.axles[1].position += 0.65;
    s.vehicle.axles[1].mass = rear.mass / 2.0;
    s.vehicle.axles.push(beamride::physics::Axle {
        position: rear.position - 0.65,
        mass: rear.mass / 2.0,
        ..rear
    });
    s.add_points(&[1.25, 6.5]);
    s.validate().unwrap();
    let frag = to_fragment(&state);
    assert!(frag.contains("vehicle.axles.2."), "{frag}");
    let back = from_fragment(&frag).unwrap();
    assert_eq!(back.scenario, state.scenario, "{frag}");
    assert_eq!(back.scenario.vehicle.axles.len(), 3);
    assert_eq!(back.scenario.points.len(), 5);

    let legacy = from_fragment("#vehicle.front.tyre_stiffness=4e6")
        .unwrap()
        .scenario;
    let mut expected = Scenario::default();
    expected.vehicle.axles[0].tyre_stiffness = 4e6;
    assert_eq!(legacy, expected);
}

/// A trip (issue 9) travels in a link by its TOML names: its duration or distance, and its
/// thresholds by list index; it round-trips, and a bad one names the field.
#[test]
fn a_trip_round_trips() {
    let state = from_fragment(
        "#trip.duration=7200&trip.thresholds.0.channel=p3.moment&trip.thresholds.0.level=9000",
    )
    .unwrap();
    let s = &state.scenario;
    assert_eq!(s.trip.duration, Some(7200.0));
    assert_eq!(s.trip_duration(), 7200.0);
    assert_eq!(s.trip.thresholds.len(), 1);
    assert_eq!(s.trip.thresholds[0].channel, "p3.moment");
    assert_eq!(s.trip.thresholds[0].level, 9000.0);
    let frag = to_fragment(&state);
    assert!(frag.contains("trip.duration=7200"), "{frag}");
    assert_eq!(
        from_fragment(&frag).unwrap().scenario,
        state.scenario,
        "{frag}"
    );

    let mut by_distance = State::default();
    by_distance.scenario.trip.distance = Some(300e3);
    let frag = to_fragment(&by_distance);
    assert_eq!(
        from_fragment(&frag).unwrap().scenario,
        by_distance.scenario,
        "{frag}"
    );

    for (bad, culprit) in [
        ("#trip.duration=-5", "trip.duration"),
        ("#trip.duration=60&trip.distance=1000", "trip.distance"),
        (
            "#trip.thresholds.0.channel=p3.moment&trip.thresholds.0.level=0",
            "level",
        ),
    ] {
        let message = from_fragment(bad).unwrap_err().to_string();
        assert!(message.contains(culprit), "{bad}: {message}");
    }
}

/// A section, a tensile strength and an S–N curve travel in a link and a TOML file and come
/// back equal; bad ones name the field.
#[test]
fn a_section_and_an_sn_curve_round_trip() {
    let state = from_fragment(
        "#beam.section.shape=tube&beam.section.diameter=0.4&beam.section.wall=0.02\
         &beam.section.youngs_modulus=7e10&beam.section.density=2700\
         &beam.section.tensile_strength=2.5e8&fatigue.slope=4&fatigue.reference_range=1e8\
         &trip.distance=3e5",
    )
    .unwrap();
    let s = &state.scenario;
    assert_eq!(s.beam.section.shape, SectionShape::Tube);
    assert_eq!(s.beam.section.tensile_strength, Some(2.5e8));
    let curve = s.fatigue.unwrap();
    // A field left out keeps the default curve's.
    assert_eq!(
        (curve.slope, curve.reference_range, curve.reference_cycles),
        (4.0, 1e8, 2e6)
    );
    let frag = to_fragment(&state);
    assert_eq!(from_fragment(&frag).unwrap().scenario, *s, "{frag}");
    assert_eq!(Scenario::from_toml(&s.to_toml()).unwrap(), *s);

    for (bad, culprit) in [
        (
            "#beam.section.shape=tube&beam.section.diameter=0.4",
            "beam.section.wall",
        ),
        (
            "#beam.section.shape=rectangle&beam.section.width=0.3&beam.section.height=0.3",
            "beam.section.youngs_modulus",
        ),
        ("#beam.section.shape=oval", "shape"),
        (
            "#beam.section.tensile_strength=-1",
            "beam.section.tensile_strength",
        ),
        ("#fatigue.slope=0.5", "fatigue.slope"),
        ("#fatigue.reference_range=nan", "fatigue.reference_range"),
    ] {
        let message = from_fragment(bad).unwrap_err().to_string();
        assert!(message.contains(culprit), "{bad}: {message}");
    }
}

#[test]
fn bad_fragments_are_errors_not_panics() {
    for bad in [
        "#speed=fast",
        "#speed=-3",
        "#grade=Z",
        "#nonsense=1",
        "#speed",
        "#nel=0",
        "#nel=2.5",
        "#lc=0.9",
        "#k=NaN",
        "#speed=1e999",
        "#road.grade.x=1",
        "#speed=%zz",
        "#rate=100",
        "#beam.no_such_field=1",
        "#&&&=&",
    ] {
        assert!(from_fragment(bad).is_err(), "{bad} was accepted");
    }
}

#[test]
fn a_bad_entry_is_named_and_the_rest_of_the_link_applied() {
    let app = BeamrideApp::from_fragment("#speed=fast&grade=D");
    let mut expected = Scenario::default();
    expected.road.grade = RoadClass::D;
    assert_eq!(app.state.scenario, expected);
    assert!(app.message.is_some());
    let mut h = common::harness(app);
    // The message names the bad entry, says why in plain words and what is shown instead.
    h.get_by_label_contains("'speed=fast': ");
    h.get_by_label_contains("\"fast\" is not a number");
    h.get_by_label_contains("The rest of the link is shown");
    assert_eq!(*h.state().live.scenario(), expected);
    h.get_by_label("dismiss").click();
    h.run_steps(2);
    assert!(h.state().message.is_none());
}

/// One unknown key or one value out of range leaves the rest of a link standing, also the
/// entries of an added axle that are incomplete one by one.
#[test]
fn a_link_keeps_its_good_entries() {
    let reading = read_fragment("#speed=20&foo=1&grade=c&speed.x=2&k=1e20&nel=6");
    let s = &reading.state.scenario;
    assert_eq!(s.run.speed, 20.0);
    assert_eq!(s.road.grade, RoadClass::C, "grade=c reads as C");
    assert_eq!(s.beam.elements, 6);
    assert_eq!(
        s.braces.front.stiffness,
        Scenario::default().braces.front.stiffness
    );
    let left: Vec<String> = reading.left_out.iter().map(|e| e.why()).collect();
    assert_eq!(left.len(), 3, "{left:?}");
    assert!(left[0].starts_with("'foo=1': no such setting"), "{left:?}");
    assert!(left[1].starts_with("'speed.x=2'"), "{left:?}");
    assert!(left[2].contains("braces.front.stiffness"), "{left:?}");
    let message = reading.message().unwrap();
    assert!(message.contains("these were not applied"), "{message}");
    assert_eq!(reading.applied, 3);
    // A link of which nothing applies says so, and the app says what it shows instead.
    let app = BeamrideApp::from_fragment("#speed=fast&grade=Z");
    assert_eq!(app.state.scenario, Scenario::default());
    let message = app.message.unwrap_or_default();
    assert!(
        message.starts_with("nothing in the link could be applied: 'speed=fast'")
            && message.ends_with("Showing the paper's defaults instead."),
        "{message}"
    );
    let mut app = BeamrideApp::from_fragment("#grade=D");
    app.open_fragment("#speed=500");
    assert_eq!(
        app.state.scenario.road.grade,
        RoadClass::D,
        "the view stays"
    );
    assert!(
        app.message
            .unwrap_or_default()
            .ends_with("The view stays as it was.")
    );

    let mut state = State::default();
    let rear = state.scenario.vehicle.axles[1].clone();
    state.scenario.vehicle.axles.push(beamride::physics::Axle {
        position: rear.position - 1.3,
        ..rear
    });
    let frag = to_fragment(&state);
    let reading = read_fragment(&format!("#{frag}&foo=1"));
    assert_eq!(reading.state.scenario, state.scenario, "{frag}");
    assert_eq!(reading.left_out.len(), 1);
    assert_eq!(read_fragment(&frag).message(), None);
}

/// Link errors say what was typed and what is wanted, not the reader's type names.
#[test]
fn link_errors_speak_plain_words() {
    for (bad, plain) in [
        ("#speed=abc", "\"abc\" is not a number"),
        ("#grade=Q", "\"Q\" is not one of A, B, C, D, E, F, G, H"),
        ("#nel=2.5", "\"2.5\" is not a whole number"),
        ("#nel=-1", "\"-1\" is not a whole number of 0 or more"),
        ("#run.nonlinear=yes", "\"yes\" is not true or false"),
        ("#contact=round", "\"round\" is not point or patch"),
    ] {
        let message = from_fragment(bad).unwrap_err().to_string();
        assert!(message.contains(plain), "{bad}: {message}");
        for rust in ["f64", "usize", "variant", "invalid type", "bool"] {
            assert!(!message.contains(rust), "{bad}: {message}");
        }
    }
    for (ok, grade) in [("#grade=c", RoadClass::C), ("#grade=h", RoadClass::H)] {
        assert_eq!(from_fragment(ok).unwrap().scenario.road.grade, grade);
    }
    assert_eq!(
        from_fragment("#contact=POINT")
            .unwrap()
            .scenario
            .contact
            .model,
        ContactModel::Point
    );
}

#[test]
fn an_invalid_toml_in_the_editor_shows_the_message() {
    let mut app = BeamrideApp::new(State::default());
    app.open_fragment("#speed=500");
    assert!(app.message.as_deref().unwrap_or("").contains("run.speed"));
    assert_eq!(app.state.scenario, Scenario::default());
}

#[test]
fn fragment_messages_name_the_culprit() {
    for (bad, culprit) in [
        ("#speed=fast", "run.speed"),
        ("#grade=Z", "Z"),
        ("#lc=0.9", "contact.length"),
        ("#nonsense=1", "nonsense"),
        ("#nel=0", "beam.elements"),
    ] {
        let message = from_fragment(bad).unwrap_err().to_string();
        assert!(message.contains(culprit), "{bad}: {message}");
        assert!(!message.contains('\n'), "{bad}: {message}");
    }
}

/// A link pasted into the field opens with Enter, as with the button.
#[test]
fn enter_in_the_link_field_opens_the_link() {
    let mut h = common::harness(BeamrideApp::new(State::default()));
    let fields = h.get_all_by_role_and_label(Role::TextInput, "Link to this view:");
    let paste = fields.last().unwrap();
    paste.click();
    h.run_steps(2);
    h.get_by(|n| n.is_focused())
        .type_text("https://example.org/beamride/#speed=20&grade=c");
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    let s = h.state().live.scenario();
    assert_eq!((s.run.speed, s.road.grade), (20.0, RoadClass::C));
    assert!(h.state().message.is_none(), "{:?}", h.state().message);
}

/// A message floats over the window: the panels stay where they were, so a click aimed
/// before it appeared still lands.
#[test]
fn a_message_does_not_move_the_controls() {
    let mut h = common::harness(BeamrideApp::new(State::default()));
    let before = h.get_by_label("Reset to paper").rect();
    h.state_mut().message = Some("a note that is long enough to wrap ".repeat(8));
    h.run_steps(2);
    h.get_by_label_contains("Note: a note");
    assert_eq!(h.get_by_label("Reset to paper").rect(), before);
    h.get_by_label("dismiss").click();
    h.run_steps(2);
    assert!(h.state().message.is_none());
}

/// The straps the "tie-down straps" switch puts on travel in the link as a person would write
/// them: `straps.0.beam_position=0.866`, not `0.8660000000000001` (the product 0.1 × 8.66).
#[test]
fn the_default_straps_write_without_float_noise() {
    let mut state = State::default();
    state.scenario.straps = beamride::physics::studies::default_straps(&state.scenario);
    let frag = to_fragment(&state);
    for entry in frag.split('&') {
        let (key, value) = entry.split_once('=').unwrap();
        let digits = value
            .split(['e', 'E'])
            .next()
            .unwrap()
            .chars()
            .filter(char::is_ascii_digit)
            .count();
        assert!(digits <= 6, "{key}={value}");
    }
    assert!(frag.contains("straps.0.beam_position=0.866"), "{frag}");
    assert!(frag.contains("straps.1.beam_position=7.794"), "{frag}");
    assert_eq!(from_fragment(&frag).unwrap().scenario, state.scenario);
}

/// A scenario file with several mistakes is refused with each of them named, and the message
/// says it was not loaded (the first alone used to show, beside a note "scenario loaded").
#[test]
fn a_toml_with_several_mistakes_names_each_and_is_not_loaded() {
    let text = "[braces.front]\nstiffness = -5.0\n\n[run]\nspeed = 999.0\n\n[[points]]\nx = 99.0\n";
    let problems = Scenario::from_toml_all(text).unwrap_err();
    let fields: Vec<String> = problems.iter().map(ToString::to_string).collect();
    assert_eq!(problems.len(), 3, "{fields:?}");
    for field in ["braces.front.stiffness", "points.0.x", "run.speed"] {
        assert!(
            fields.iter().any(|f| f.contains(field)),
            "{field} in {fields:?}"
        );
    }
    // The first is the one validation alone reports.
    let first = Scenario::from_toml(text).unwrap_err().to_string();
    assert_eq!(first, fields[0]);
    let message = beamride::app::sharing::scenario_from_toml(text).unwrap_err();
    assert!(
        message.starts_with("the scenario was not loaded: 3 problems: (1) "),
        "{message}"
    );
    assert!(message.contains("(3) "), "{message}");
    // A file that does not parse gives its one parse error.
    let broken = Scenario::from_toml_all("[run\nspeed = 1").unwrap_err();
    assert_eq!(broken.len(), 1);
}

/// A link carries the quantity the chart plots: opened with `q=bending_moment` the design chart
/// plots the bending moment, and its link says so again (it came back as displacement).
#[test]
fn a_link_carries_the_charts_quantity() {
    let mut h = common::harness(BeamrideApp::from_fragment("tab=design&q=bending_moment"));
    h.run_steps(3);
    assert_eq!(
        h.state().state.quantity,
        Some(beamride::physics::Quantity::BendingMoment)
    );
    let texts = common::painted_texts(&h.output().shapes);
    let plotted = texts.iter().any(|t| t.text.contains("RMS bending moment"));
    assert!(plotted, "the chart plots it");
    let frag = to_fragment(&h.state().state);
    assert!(frag.contains("q=bending_moment"), "{frag}");
    // Displacement, the charts' first, is left unsaid; a bad name is refused with the choices.
    let mut h = common::harness(BeamrideApp::from_fragment("tab=design"));
    h.run_steps(3);
    assert_eq!(h.state().state.quantity, None);
    let Err(e) = from_fragment("q=weight") else {
        panic!("q=weight read");
    };
    assert!(e.to_string().contains("bending_moment"), "{e}");
}

/// A link carries a vehicle preset and whatever was changed on it.
#[test]
fn a_vehicle_travels_in_the_link() {
    for p in beamride::physics::VehiclePreset::ALL {
        let mut state = State::default();
        state.scenario.set_vehicle(p);
        state.scenario.run.speed = 17.0;
        let frag = to_fragment(&state);
        let back = from_fragment(&frag).unwrap();
        assert_eq!(back.scenario, state.scenario, "{p}: {frag}");
        // By name: the preset and the one change, whatever the order.
        if p != beamride::physics::VehiclePreset::Paper {
            assert_eq!(frag, format!("vehicle={}&speed=17", p.name()));
            let reversed = format!("speed=17&vehicle={}", p.name());
            assert_eq!(from_fragment(&reversed).unwrap().scenario, state.scenario);
        }
        // A change to the preset's own vehicle travels too (in full: it is no longer the
        // preset's).
        state.scenario.vehicle.axles[1].mass *= 1.5;
        let frag = to_fragment(&state);
        assert_eq!(
            from_fragment(&frag).unwrap().scenario,
            state.scenario,
            "{frag}"
        );
    }
    // A change to a preset's beam rides on its name.
    let mut state = State::default();
    state
        .scenario
        .set_vehicle(beamride::physics::VehiclePreset::TractorDolly);
    state.scenario.beam.length = 32.0;
    state.scenario.braces.front.beam_position = 29.0;
    let frag = to_fragment(&state);
    assert!(frag.starts_with("vehicle=tractor-dolly&"), "{frag}");
    assert_eq!(from_fragment(&frag).unwrap().scenario, state.scenario);
    // A name that is none is refused, naming the choices, and the lenient reading keeps the rest.
    let err = from_fragment("vehicle=bus&speed=12")
        .unwrap_err()
        .to_string();
    assert!(err.contains("tractor-semitrailer"), "{err}");
    let reading = read_fragment("vehicle=bus&speed=12");
    assert_eq!(reading.state.scenario.run.speed, 12.0);
    assert_eq!(reading.state.scenario.vehicle, Scenario::default().vehicle);
}

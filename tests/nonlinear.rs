//! Time runs with unilateral contacts (issue 10): tyres and braces that push but never pull.
//! With nothing separating the run is the linear one; on a rough road no contact ever pulls and
//! an open contact carries nothing; the linear twin the report keeps is the plain linear run.
//! (The contact law itself — contact durations, restitution, flight times — is checked in
//! closed form in `src/physics/solve/unilateral.rs`.)
#![allow(clippy::unwrap_used)]

mod common;

use beamride::physics::{
    Model, RoadClass, RoadProfile, Scenario, Simulation, TimeGrid, newmark_report,
};
use common::rough;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// On a smooth road at walking pace nothing opens: the nonlinear run equals the linear one to
/// 1e-12 (bit for bit, in fact: with no contact open the step is the linear step).
#[test]
fn with_nothing_separating_the_run_is_the_linear_one() {
    let mut s = Scenario::default();
    s.road.grade = RoadClass::A;
    s.run.speed = 3.0;
    s.run.duration = 60.0;
    let linear = newmark_report(&Model::new(&s).unwrap()).unwrap();
    s.run.nonlinear = true;
    let nonlinear = newmark_report(&Model::new(&s).unwrap()).unwrap();
    let contacts = nonlinear.contacts.as_ref().unwrap();
    assert_eq!(contacts.len(), 4);
    assert!(
        contacts.iter().all(|c| c.events.lift_offs == 0),
        "{contacts:?}"
    );
    for (a, b) in linear.channels.iter().zip(&nonlinear.channels) {
        assert!(
            close(a.rms, b.rms, 1e-12),
            "{}: {} vs {}",
            a.id,
            a.rms,
            b.rms
        );
        assert!(close(a.peak.unwrap(), b.peak.unwrap(), 1e-12), "{}", a.id);
        assert_eq!(b.linear_rms, Some(a.rms), "{}", a.id);
    }
}

/// On grade D at 20 m/s on soft braces the contacts open often; the report's linear twin is the
/// plain linear run, and the nonlinear run differs from it.
#[test]
fn the_linear_twin_is_the_linear_run() {
    let mut s = rough();
    s.run.duration = 30.0;
    s.run.warm_up = 5.0;
    let linear = newmark_report(&Model::new(&s).unwrap()).unwrap();
    s.run.nonlinear = true;
    let nonlinear = newmark_report(&Model::new(&s).unwrap()).unwrap();
    for (a, b) in linear.channels.iter().zip(&nonlinear.channels) {
        assert!(close(b.linear_rms.unwrap(), a.rms, 1e-12), "{}", a.id);
        assert!(
            close(b.linear_peak.unwrap(), a.peak.unwrap(), 1e-12),
            "{}",
            a.id
        );
    }
    let contacts = nonlinear.contacts.as_ref().unwrap();
    assert!(contacts.iter().any(|c| c.events.lift_offs > 0));
    let p1 = |r: &beamride::physics::Report| r.by_id("p1.acc").unwrap().rms;
    assert!(
        p1(&nonlinear) > 1.5 * p1(&linear),
        "landings shake the beam"
    );
}

/// Step by step on the rough road: no tyre or brace ever pulls (its total compression, static
/// plus dynamic, is never below zero), an open contact carries exactly nothing and has a gap,
/// and a closed one none.
#[test]
fn no_contact_ever_pulls() {
    let mut s = rough();
    s.run.duration = 20.0;
    let model = Model::new(&s).unwrap();
    let road = RoadProfile::for_run(&s);
    let grid = TimeGrid::of(&s);
    let mut sim = Simulation::new(
        &model.structure,
        &model.input,
        grid.dt,
        &road,
        grid.start_position(s.run.speed),
    )
    .unwrap();
    sim.set_unilateral(&model.structure, true);
    let (na, nb) = (sim.tyre_forces().len(), sim.brace_forces().len());
    let (mut opened, mut steps) = (0u64, 0u64);
    for _ in 0..grid.warm_steps + grid.steps {
        sim.step(&road);
        steps += 1;
        let totals: Vec<f64> = (0..na)
            .map(|w| sim.static_tyre_loads()[w] + sim.tyre_forces()[w])
            .chain((0..nb).map(|b| sim.static_brace_loads()[b] + sim.brace_forces()[b]))
            .collect();
        for (i, total) in totals.iter().enumerate() {
            let scale = if i < na {
                sim.static_tyre_loads()[i]
            } else {
                sim.static_brace_loads()[i - na]
            };
            if sim.contact_open(i) {
                opened += 1;
                assert_eq!(*total, 0.0);
                assert!(sim.contact_gap(i) > 0.0);
            } else {
                // A closed contact's spring pushes; a tyre's damper may pull a little as it
                // separates (the Kelvin–Voigt contact opens at its undeformed length), at most
                // its damping times a few m/s; the braces have no dampers.
                assert_eq!(sim.contact_gap(i), 0.0);
                let allowance = if i < na {
                    5.0 * s.vehicle.axles[i].tyre_damping
                } else {
                    1e-9 * scale
                };
                assert!(*total >= -allowance, "contact {i}: {total}");
            }
        }
    }
    assert!(
        opened > steps / 100,
        "the rough road opens contacts: {opened} of {steps}"
    );
}

/// The app at grade D, 20 m/s, point contact, 3e7 N/m braces with separating contacts: over
/// hundreds of frames the scene never draws a wheel below the road under it or a brace's top
/// above the beam it holds (screen y grows downwards), wheels do lift off and braces do open,
/// and the readouts' switch travels in the link.
#[test]
fn the_scene_never_draws_a_wheel_in_the_road_or_a_brace_in_the_beam() {
    let frag = "#speed=20&grade=D&k=3e7&contact=point&run.nonlinear=true";
    let app = beamride::app::BeamrideApp::from_fragment(frag);
    assert!(app.message.is_none(), "{:?}", app.message);
    assert!(app.state.scenario.run.nonlinear);
    let back = beamride::app::fragment::to_fragment(&app.state);
    assert!(back.contains("run.nonlinear=true"), "{back}");
    assert_eq!(
        beamride::app::fragment::from_fragment(&back)
            .unwrap()
            .scenario,
        app.state.scenario
    );
    let mut h = common::harness_of_size(app, 1600.0, 1000.0);
    let (mut lifted, mut opened) = (0, 0);
    for _ in 0..400 {
        h.run_steps(1);
        let drawn = h.state().scene().drawn().clone();
        assert_eq!(drawn.wheels.len(), 2);
        for (centre, radius, road) in &drawn.wheels {
            let bottom = centre.y + radius;
            assert!(
                bottom <= road.y + 0.5,
                "wheel bottom {bottom} below the road {}",
                road.y
            );
            if bottom < road.y - 0.5 {
                lifted += 1;
            }
        }
        for (top, beam) in drawn.brace_tops.iter().zip(&drawn.braces) {
            assert!(
                top.y >= beam.y - 0.5,
                "brace top {} above the beam {}",
                top.y,
                beam.y
            );
            if top.y > beam.y + 0.5 {
                opened += 1;
            }
        }
    }
    assert!(lifted > 0 && opened > 0, "lifted {lifted}, opened {opened}");
    // The readouts list the separations with the simulation's counts.
    use egui_kittest::kittest::Queryable;
    // Paused, so the frame draws the counts the simulation holds.
    h.state_mut().state.playback.playing = false;
    h.run_steps(2);
    assert!(h.query_by_label("Separations").is_some());
    let events = h.state().live.sim().contact_events().unwrap().to_vec();
    let brace1 = events[2].lift_offs;
    assert!(brace1 > 0);
    assert!(h.query_all_by_label(&format!("{brace1}")).next().is_some());
}

/// Two straps tightened to 10 kN each: at rest each pulls exactly its pretension, and the
/// braces carry the beam's weight plus both pretensions with the moments balanced.
#[test]
fn a_strap_pulls_its_pretension_at_rest() {
    let s = Scenario {
        straps: vec![strap(1.0, 10e3), strap(7.66, 10e3)],
        ..Scenario::default()
    };
    let model = Model::new(&s).unwrap();
    let st = &model.statics;
    assert_eq!(st.strap_loads, vec![10e3, 10e3]);
    let weight = s.beam.mass_per_length * beamride::physics::GRAVITY * s.beam.length;
    let braces: f64 = st.brace_loads.iter().sum();
    assert!(
        close(braces, weight + 20e3, 1e-9),
        "{braces} vs {}",
        weight + 20e3
    );
    // Moments about the beam's left end: braces up, weight and straps down.
    let l = s.beam.length;
    let up = st.brace_loads[0] * s.braces.front.beam_position
        + st.brace_loads[1] * s.braces.rear.beam_position;
    let down = weight * l / 2.0 + 10e3 * (1.0 + 7.66);
    assert!(close(up, down, 1e-9), "{up} vs {down}");
    // The static moment is zero at both free ends.
    let m = |x: f64| st.bending_moment(&model.structure, x);
    assert!(m(0.0).abs() < 1e-6 * weight * l && m(l).abs() < 1e-6 * weight * l);
}

fn strap(x: f64, pretension: f64) -> beamride::physics::Strap {
    beamride::physics::Strap {
        beam_position: x,
        stiffness: 5e5,
        damping: 0.0,
        pretension,
    }
}

/// On grade D the unstrapped beam is thrown off its braces; two pretensioned straps hold it
/// down: the braces' largest gap and landing impact fall many times over, and the straps
/// themselves stay taut.
#[test]
fn straps_hold_the_beam_down() {
    let mut s = Scenario::default();
    s.road.grade = RoadClass::D;
    s.run.nonlinear = true;
    s.run.duration = 60.0;
    let free = newmark_report(&Model::new(&s).unwrap()).unwrap();
    s.straps = vec![strap(1.0, 10e3), strap(7.66, 10e3)];
    let strapped = newmark_report(&Model::new(&s).unwrap()).unwrap();
    let (f, t) = (free.contacts.unwrap(), strapped.contacts.unwrap());
    assert_eq!((f.len(), t.len()), (4, 6));
    assert_eq!(t[4].name, "strap 1");
    for b in 2..4 {
        assert!(
            t[b].events.largest_gap < 0.1 * f[b].events.largest_gap,
            "{}: {} vs {}",
            f[b].name,
            t[b].events.largest_gap,
            f[b].events.largest_gap
        );
        assert!(t[b].events.peak_impact < 0.5 * f[b].events.peak_impact);
    }
    assert!(t[4..].iter().all(|c| c.open_fraction < 0.01), "{t:?}");
}

/// Bad strap input names the field: a negative pretension, a strap off the beam.
#[test]
fn bad_straps_are_named() {
    for (toml, field) in [
        (
            "[[straps]]\nbeam_position = 2.0\nstiffness = 5e5\npretension = -10\n",
            "straps[0].pretension",
        ),
        (
            "[[straps]]\nbeam_position = 9.5\nstiffness = 5e5\npretension = 10\n",
            "straps[0].beam_position",
        ),
        (
            "[[straps]]\nbeam_position = 2.0\nstiffness = -1\npretension = 10\n",
            "straps[0].stiffness",
        ),
    ] {
        let e = Scenario::from_toml(toml).unwrap_err().to_string();
        assert!(e.contains(field), "{toml}: {e}");
    }
}

/// The strap-pretension study on grade D: it puts two straps on a beam that has none, runs
/// nonlinear time runs, and tighter straps mean fewer lift-offs of the braces.
#[test]
fn the_strap_pretension_study_shows_tighter_straps_hold_better() {
    use beamride::physics::Method;
    use beamride::physics::studies::{Shared, Study, study_row};
    let mut base = Scenario::default();
    base.road.grade = RoadClass::D;
    base.run.duration = 60.0;
    let shared = Shared::new(&base, Method::Newmark).unwrap();
    let lift_offs = |p: f64| -> Vec<f64> {
        let row = study_row(Study::StrapPretension, &shared, p, Method::Newmark).unwrap();
        let contacts = row.report.contacts.unwrap();
        assert_eq!(contacts.len(), 6, "two tyres, two braces, two straps");
        contacts.iter().map(|c| c.lift_offs_per_hour).collect()
    };
    let (slack, tight) = (lift_offs(0.0), lift_offs(25e3));
    for b in [2, 3] {
        assert!(
            tight[b] < 0.2 * slack[b],
            "brace {}: {} vs {}",
            b - 1,
            tight[b],
            slack[b]
        );
    }
    // Tight straps never go slack here.
    assert_eq!((tight[4], tight[5]), (0.0, 0.0));
}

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
}

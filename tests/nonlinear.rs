//! Time runs with unilateral contacts (issue 10): tyres and braces that push but never pull.
//! With nothing separating the run is the linear one; on a rough road no contact ever pulls and
//! an open contact carries nothing; the linear twin the report keeps is the plain linear run.
//! (The contact law itself — contact durations, restitution, flight times — is checked in
//! closed form in `src/physics/solve/unilateral.rs`.)
#![allow(clippy::unwrap_used)]

use crate::common;

use beamride::physics::{
    Contact, Model, RoadClass, RoadProfile, Scenario, Simulation, TimeGrid, newmark_report,
    run_time_step,
};
use common::rough;

/// The model, road, time grid and a simulation of `s` at the start of its run (linear
/// contacts).
fn at_the_start(s: &Scenario) -> (Model, RoadProfile, TimeGrid, Simulation) {
    let model = Model::new(s).unwrap();
    let road = RoadProfile::for_run(s);
    let grid = TimeGrid::of(s, &model.structure);
    let sim = Simulation::new(
        &model.structure,
        &model.input,
        grid.dt,
        &road,
        grid.start_position(s.run.speed),
    )
    .unwrap();
    (model, road, grid, sim)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

/// Fixes the time step at the one a nonlinear run of `s` picks (finer than a linear run's), so
/// that the linear and nonlinear runs compared step on the same grid.
fn same_step_either_way(s: &mut Scenario) {
    let nonlinear = s.run.nonlinear;
    s.run.nonlinear = true;
    let model = Model::new(s).unwrap();
    s.run.time_step = Some(run_time_step(s, &model.structure));
    s.run.nonlinear = nonlinear;
}

/// On a smooth road at walking pace nothing opens: the nonlinear run equals the linear one to
/// 1e-12 (bit for bit, in fact: with no contact open the step is the linear step).
#[test]
fn with_nothing_separating_the_run_is_the_linear_one() {
    let mut s = Scenario::default();
    s.road.grade = RoadClass::A;
    s.run.speed = 3.0;
    s.run.duration = 60.0;
    same_step_either_way(&mut s);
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
    same_step_either_way(&mut s);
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
    let (model, road, grid, mut sim) = at_the_start(&s);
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

/// With contacts that may open, a tyre is off the road and a brace slack in exactly the steps
/// it is open: the run's separation counts equal the contact log's open steps, so a fraction
/// of the steps never passes 1. (An open contact whose linear force was tensile too used to be
/// counted twice a step: `brace_tension_fraction` read 1.886 on grade D.)
#[test]
fn a_separation_counts_once_a_step() {
    let mut s = rough();
    s.run.duration = 20.0;
    let (model, road, grid, mut sim) = at_the_start(&s);
    sim.set_unilateral(&model.structure, true);
    sim.reset_separation();
    let steps = grid.warm_steps + grid.steps;
    for _ in 0..steps {
        sim.step(&road);
    }
    let layout = sim.contacts();
    let (sep, events) = (sim.separation(), sim.contact_events().unwrap());
    for w in 0..layout.tyres {
        let open = events[layout.index(Contact::Tyre(w))].open_steps;
        assert_eq!(sep.tyre_loss_steps[w], open, "tyre {w}");
        assert!(open <= steps);
    }
    for b in 0..layout.braces {
        let open = events[layout.index(Contact::Brace(b))].open_steps;
        assert_eq!(sep.brace_tension_steps[b], open, "brace {b}");
        assert!(open <= steps);
        // Each time it went slack is a lift-off of the beam from it.
        let lift_offs = events[layout.index(Contact::Brace(b))].lift_offs;
        assert_eq!(sep.brace_slack_episodes[b], lift_offs, "brace {b}");
    }
    assert!(
        sep.brace_tension_steps.iter().any(|&n| n > steps / 100),
        "grade D opens the braces: {:?} of {steps}",
        sep.brace_tension_steps
    );
    // The report's fractions follow: each at most 1, and the brace's equal to its open share.
    s.run.nonlinear = true;
    let report = newmark_report(&Model::new(&s).unwrap()).unwrap();
    let separation = report.separation.as_ref().unwrap();
    let contacts = report.contacts.as_ref().unwrap();
    for (b, f) in separation.brace_tension_fraction.iter().enumerate() {
        assert!((0.0..=1.0).contains(f), "brace {b}: {f}");
        let open = contacts[layout.index(Contact::Brace(b))].open_fraction;
        assert!((f - open).abs() < 1e-12, "brace {b}: {f} vs open {open}");
    }
    for f in &separation.tyre_loss_fraction {
        assert!((0.0..=1.0).contains(f), "{f}");
    }
}

/// In the linear model a brace goes slack once each time its total force turns tensile, however
/// many steps it stays so: the run's count equals the number of runs of tensile steps recounted
/// from its forces, and is far below the count of steps.
#[test]
fn a_brace_goes_slack_once_each_time_its_force_turns_tensile() {
    let mut s = rough();
    s.run.duration = 10.0;
    let (_, road, grid, mut sim) = at_the_start(&s);
    sim.reset_separation();
    let braces = sim.contacts().braces;
    let (mut runs, mut was) = (vec![0u64; braces], vec![false; braces]);
    for _ in 0..grid.warm_steps + grid.steps {
        sim.step(&road);
        let totals = sim.static_brace_loads().iter().zip(sim.brace_forces());
        for (b, (load, force)) in totals.enumerate() {
            let slack = load + force < 0.0;
            runs[b] += u64::from(slack && !was[b]);
            was[b] = slack;
        }
    }
    let sep = sim.separation();
    assert_eq!(sep.brace_slack_episodes, runs);
    assert!(
        runs.iter().any(|&n| n > 3),
        "grade D slackens a brace: {runs:?}"
    );
    for (&times, &steps) in runs.iter().zip(&sep.brace_tension_steps) {
        assert!(
            times <= steps && (times == 0 || times < steps),
            "{times} of {steps}"
        );
    }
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
            "straps.0.pretension",
        ),
        (
            "[[straps]]\nbeam_position = 9.5\nstiffness = 5e5\npretension = 10\n",
            "straps.0.beam_position",
        ),
        (
            "[[straps]]\nbeam_position = 2.0\nstiffness = -1\npretension = 10\n",
            "straps.0.stiffness",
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

/// The whole truck, undamped (no Rayleigh damping on the beam, no dampers), on grade D at 20 m/s
/// with two straps: tyres leave the road, the beam lifts off its braces and the straps slacken,
/// hundreds of times each. About static equilibrium its energy is
/// `E = ½vᵀMv + ½uᵀK₀u + Σ F_s,i·a_iᵀu + Σ ½k_i·max(0, δ_i)² − Σ ½F_s,i²/k_i`, with `K₀` the
/// springs that never open (beam, suspensions), and for each contact `i` (tyre, brace, strap)
/// its form `a_i`, stiffness `k_i`, static force `F_s,i` and compression (tension for a strap)
/// `δ_i = F_s,i/k_i − (a_iᵀu − ρ_i)` over the road `ρ_i` under a tyre; `dE/dt` is the road's
/// work rate on the tyres. Average acceleration keeps this balance exactly while no contact
/// switches, and a contact that switches within a step applies the discrete gradient of its
/// spring energy, so the balance holds then too: over a minute of switching (measured 1.5e-11)
/// the energy stays within 1e-9 of the largest the motion reaches of its start plus the road's
/// work. (Switching at step ends as the linear force would, the drift was 3 % at 1 ms.)
#[test]
fn undamped_the_truck_keeps_the_energy_the_road_gives_it() {
    use beamride::physics::Strap;
    let mut s = rough();
    let strap = |x| Strap {
        beam_position: x,
        stiffness: 5e5,
        damping: 0.0,
        pretension: 2e3,
    };
    s.straps = vec![strap(1.0), strap(7.66)];
    let (drift, largest, opened) = undamped_energy_balance(s);
    assert_eq!(opened.len(), 6);
    assert!(opened.iter().all(|&k| k > 50), "contacts open: {opened:?}");
    assert!(
        drift < 1e-9 * largest,
        "energy drift {drift:e} J against {largest:e} J"
    );
}

/// Runs `s` for 60 s at 1 ms with every damper off and its contacts free to open, and returns
/// the largest departure of the energy from the road's work on the tyres (J), the largest energy
/// (J), and each contact's lift-off count. The energy: kinetic, the strain energy of every
/// spring that is not a contact, and each contact's, whose spring stores energy only while
/// closed (its static force taken as the load it carries at equilibrium).
pub fn undamped_energy_balance(mut s: Scenario) -> (f64, f64, Vec<u64>) {
    use beamride::physics::ConnectionKind;
    s.run.duration = 60.0;
    s.run.warm_up = 0.0;
    s.run.time_step = Some(1e-3);
    for axle in &mut s.vehicle.axles {
        axle.suspension_damping = 0.0;
        axle.tyre_damping = 0.0;
    }
    for t in &mut s.vehicle.trailers {
        if let Some(h) = &mut t.hitch {
            h.damping = 0.0;
        }
    }
    s.braces.front.damping = 0.0;
    s.braces.rear.damping = 0.0;
    let mut model = Model::new(&s).unwrap();
    // The beam's Rayleigh damping off: the scenario insists on a positive ratio, so zero the
    // assembled matrix (every other damper is zero already).
    model.structure.damping.fill(0.0);
    let st = &model.structure;
    let road = RoadProfile::for_run(&s);
    let grid = TimeGrid::of(&s, &model.structure);
    let mut sim = Simulation::new(st, &model.input, grid.dt, &road, 0.0).unwrap();
    sim.set_unilateral(st, true);
    // The contacts as the simulation sees them: (form, k, static force, axle).
    let statics = &model.statics;
    let mut contacts: Vec<(beamride::physics::LinearForm, f64, f64, Option<usize>)> = Vec::new();
    let mut k0 = st.stiffness.clone();
    for c in &st.connections {
        let (form, f_s, axle) = match c.kind {
            ConnectionKind::Suspension(_)
            | ConnectionKind::GroupSuspension(_)
            | ConnectionKind::Hitch(_) => continue,
            ConnectionKind::Tyre(w) => (c.elongation.clone(), statics.tyre_loads[w], Some(w)),
            ConnectionKind::Brace(b) => (c.elongation.clone(), statics.brace_loads[b], None),
            ConnectionKind::Strap(j) => (
                c.elongation.iter().map(|&(d, a)| (d, -a)).collect(),
                statics.strap_loads[j],
                None,
            ),
        };
        for &(i, ai) in &form {
            for &(j, aj) in &form {
                k0[(i, j)] -= c.stiffness * ai * aj;
            }
        }
        contacts.push((form, c.stiffness, f_s, axle));
    }
    let dot = |form: &[(usize, f64)], x: &[f64]| form.iter().map(|&(i, a)| a * x[i]).sum::<f64>();
    let quad = |m: &nalgebra::DMatrix<f64>, x: &[f64]| {
        let x = nalgebra::DVector::from_column_slice(x);
        (x.transpose() * m * &x)[(0, 0)]
    };
    let energy = |sim: &Simulation| {
        let (u, v) = (sim.displacement(), sim.velocity());
        let mut e = 0.5 * quad(&st.mass, v) + 0.5 * quad(&k0, u);
        for (form, k, f_s, axle) in &contacts {
            let rho = axle.map_or(0.0, |w| sim.road_under_tyres()[w].height);
            let delta = (f_s / k - (dot(form, u) - rho)).max(0.0);
            e += f_s * dot(form, u) + 0.5 * k * delta * delta - 0.5 * f_s * f_s / k;
        }
        e
    };
    let (e0, w0) = (energy(&sim), sim.road_work());
    let (mut largest, mut drift) = (0.0f64, 0.0f64);
    for _ in 0..grid.steps {
        sim.step(&road);
        let e = energy(&sim);
        largest = largest.max(e);
        drift = drift.max((e - e0 - (sim.road_work() - w0)).abs());
    }
    let opened: Vec<u64> = sim
        .contact_events()
        .unwrap()
        .iter()
        .map(|e| e.lift_offs)
        .collect();
    (drift, largest, opened)
}

/// Where separations are rare the nonlinear run keeps them rare. On the paper's scenario (grade
/// B, 10 m/s, 1 ms steps, half an hour) the linear model has brace 1 go slack at Rice's rate
/// (about 590 an hour) and brace 2 a few times an hour. In the nonlinear run each slack event
/// becomes a short rattle, the beam landing on the stiff brace and bouncing off it again within
/// some 50 ms, so single lift-offs outnumber Rice's crossings threefold; counted as *episodes*
/// (a lift-off more than `EPISODE` after the last landing starts a new one; the linear run's
/// slack intervals grouped the same way), the nonlinear run has as many as the linear one on
/// the same road, within sampling error. (Measured: 285 crossings against Rice's 297; 222 slack
/// episodes, 235 lift-off episodes from 1011 lift-offs.)
#[test]
fn rare_lift_offs_come_as_often_as_the_linear_model_predicts() {
    /// Longer than a rattle, shorter than the body modes' periods (0.46 and 0.65 s), so that
    /// two excursions of the body's motion stay two.
    const EPISODE: f64 = 0.25;
    /// About a period of the body's pitch mode.
    const AFTERSHOCK: f64 = 0.5;
    let mut s = Scenario::default();
    s.run.duration = 1800.0;
    s.run.time_step = Some(1e-3);
    let model = Model::new(&s).unwrap();
    let trip = beamride::physics::spectral_report(&model)
        .unwrap()
        .trip
        .unwrap();
    let rice = trip
        .by_id("brace1.force")
        .unwrap()
        .critical
        .as_ref()
        .unwrap()
        .per_hour()
        * s.run.duration
        / 3600.0;
    let channels = model.channels();
    let forms: Vec<_> = ["brace1.force", "brace2.force"]
        .iter()
        .map(|id| &channels.iter().find(|c| c.id == *id).unwrap().functional)
        .collect();
    let road = RoadProfile::for_run(&s);
    let grid = TimeGrid::of(&s, &model.structure);
    // (crossings or lift-offs, episodes) of each brace, and brace 2's episodes that start within
    // `AFTERSHOCK` of brace 1 landing (or, linear, coming back from slack).
    let count = |nonlinear: bool| {
        let start = grid.start_position(s.run.speed);
        let mut sim =
            Simulation::new(&model.structure, &model.input, grid.dt, &road, start).unwrap();
        sim.set_unilateral(&model.structure, nonlinear);
        for _ in 0..grid.warm_steps {
            sim.step(&road);
        }
        let mut was = [false; 2];
        let mut landed = [f64::NEG_INFINITY; 2];
        let mut counts = [(0u64, 0u64); 2];
        let mut after = 0u64;
        for _ in 0..grid.steps {
            sim.step(&road);
            for b in 0..2 {
                let open = if nonlinear {
                    sim.contact_open(2 + b)
                } else {
                    model.statics.brace_loads[b] + sim.observe(forms[b]) < 0.0
                };
                if open && !was[b] {
                    counts[b].0 += 1;
                    if sim.time() - landed[b] > EPISODE {
                        counts[b].1 += 1;
                        if b == 1 && sim.time() - landed[0] < AFTERSHOCK {
                            after += 1;
                        }
                    }
                }
                if was[b] && !open {
                    landed[b] = sim.time();
                }
                was[b] = open;
            }
        }
        (counts, after)
    };
    let ((linear, _), (nonlinear, aftershocks)) = (count(false), count(true));
    let (crossings, n_lin, n_nl) = (
        linear[0].0 as f64,
        linear[0].1 as f64,
        nonlinear[0].1 as f64,
    );
    // The linear run crosses at Rice's rate; its episodes are fewer (high-level crossings come in
    // clumps), and the nonlinear run's lift-offs many more.
    assert!(
        (crossings - rice).abs() <= 4.0 * rice.sqrt(),
        "{crossings} crossings against Rice's {rice:.0}"
    );
    assert!(nonlinear[0].0 as f64 > 2.0 * crossings, "{nonlinear:?}");
    // Episodes on the same road: the same slack excursions of the body's motion, so their counts
    // differ by much less than two independent Poisson counts would (4√N).
    assert!(n_lin > 100.0, "{linear:?}");
    assert!(
        (n_nl - n_lin).abs() <= 4.0 * n_lin.sqrt(),
        "brace 1: {n_nl} lift-off episodes against {n_lin} slack episodes of the linear run"
    );
    // Brace 2 goes slack a few times an hour in the linear run; in the nonlinear run it lifts off
    // more often, but only in the wake of brace 1: every one of its episodes starts within half a
    // second of the beam landing on brace 1, whose impact throws the beam's far end up.
    assert!(
        nonlinear[1].1 > 0 && aftershocks == nonlinear[1].1,
        "{nonlinear:?}: {aftershocks}"
    );
}

/// Two straps on grade D with separating contacts, in the app: each strap is drawn from the bed
/// over the beam's top at its point, and landings flash exactly where a
/// wheel meets the road, a brace the beam or a strap the beam's top, and fade.
#[test]
fn the_scene_draws_the_straps_and_flashes_the_landings() {
    use beamride::app::{BeamrideApp, state::State};
    let mut scenario = rough();
    scenario.run.nonlinear = true;
    scenario.straps = vec![strap(1.0, 2e3), strap(7.66, 2e3)];
    let state = State {
        scenario,
        ..State::default()
    };
    let mut h = common::harness_of_size(BeamrideApp::new(state), 1600.0, 1000.0);
    let (mut flashes, mut bright) = (0usize, 0.0f32);
    for _ in 0..400 {
        h.run_steps(1);
        let drawn = h.state().scene().drawn().clone();
        assert_eq!(drawn.straps.len(), 2);
        // The beam's underside at screen x, by linear interpolation of the drawn polyline.
        let underside = |x: f32| {
            let b = &drawn.beam;
            let k = b
                .windows(2)
                .position(|p| p[0].x <= x && x <= p[1].x)
                .unwrap();
            let (p, q) = (b[k], b[k + 1]);
            p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x)
        };
        // (Its foot on the bed is not tested against the beam: with the rigid motion
        // exaggerated, a beam pitching on its rear brace swings its overhang through the drawn
        // bed.)
        for &(_, over) in &drawn.straps {
            assert!(
                over.y < underside(over.x) - 1.0,
                "a strap crosses the beam's top: {over:?}"
            );
        }
        let anchors: Vec<egui::Pos2> = drawn
            .wheels
            .iter()
            .map(|w| w.2)
            .chain(drawn.brace_tops.iter().copied())
            .chain(drawn.straps.iter().map(|s| s.1))
            .collect();
        for &(at, strength) in &drawn.flashes {
            assert!(strength > 0.0 && strength <= 1.0);
            assert!(
                anchors.iter().any(|a| a.distance(at) < 1e-3),
                "a flash at {at:?} is at no contact"
            );
            bright = bright.max(strength);
        }
        flashes += drawn.flashes.len();
    }
    assert!(
        flashes > 0 && bright > 0.5,
        "landings flash: {flashes}, {bright}"
    );
}

/// The impact frequency of each contact is `ω² = k·aᵀM⁻¹a`: for a tyre, whose elongation is its
/// axle's height alone, exactly `√(kt/m_axle)`; for a brace or strap, the largest
/// `k·(aᵀv)²/vᵀMv` over every motion `v` (the stiffest its spring can act on the masses it
/// touches), reached at `v = M⁻¹a`.
#[test]
fn each_contact_rings_at_its_spring_on_the_masses_it_touches() {
    let mut s = Scenario::default();
    s.straps.push(strap(1.0, 5e3));
    for preset in [
        beamride::physics::VehiclePreset::Paper,
        beamride::physics::VehiclePreset::TractorSemitrailer,
    ] {
        s.set_vehicle(preset);
        let model = Model::new(&s).unwrap();
        let st = &model.structure;
        let omegas = st.impact_frequencies();
        assert_eq!(omegas.len(), st.contacts.len());
        let m = &st.mass;
        let chol = m.clone().cholesky().unwrap();
        for (i, contact) in st.contacts.iter().enumerate() {
            let c = st.contact_connection(contact).unwrap();
            if let Contact::Tyre(w) = contact {
                let axle = &s.vehicle.axles[w];
                let exact = (s.vehicle.axles[w].tyre_stiffness / axle.mass).sqrt();
                assert!(
                    close(omegas[i], exact, 1e-12),
                    "{contact}: {} against {exact}",
                    omegas[i]
                );
            }
            let n = st.dofs.total;
            let mut a = nalgebra::DVector::zeros(n);
            for &(j, aj) in &c.elongation {
                a[j] += aj;
            }
            let quotient =
                |v: &nalgebra::DVector<f64>| c.stiffness * a.dot(v).powi(2) / v.dot(&(m * v));
            let best = chol.solve(&a);
            assert!(
                close(quotient(&best).sqrt(), omegas[i], 1e-10),
                "{contact} at M⁻¹a"
            );
            for trial in 0..40 {
                let v = nalgebra::DVector::from_fn(n, |j, _| {
                    ((j * 7 + trial * 13) as f64 * 0.61).sin()
                });
                assert!(
                    quotient(&v).sqrt() <= omegas[i] * (1.0 + 1e-12),
                    "{contact}, trial {trial}"
                );
            }
        }
    }
}

/// A run whose contacts may separate steps 40 times per period of its fastest contact's
/// impact, within the road's step and the floor; a linear run and a user's step are left alone.
#[test]
fn a_separating_run_resolves_its_stiffest_contact() {
    let mut s = Scenario::default();
    s.run.nonlinear = true;
    let model = Model::new(&s).unwrap();
    let fastest = model
        .structure
        .impact_frequencies()
        .into_iter()
        .fold(0.0, f64::max);
    let dt = run_time_step(&s, &model.structure);
    let period = 2.0 * std::f64::consts::PI / fastest;
    assert!(
        close(
            dt,
            period / beamride::physics::IMPACT_STEPS_PER_PERIOD,
            1e-12
        ),
        "{dt}"
    );
    assert!(dt < s.time_step(), "finer than the road's step");
    assert!(close(TimeGrid::of(&s, &model.structure).dt, dt, 1e-3));
    // Stiffer braces ring faster: the step shrinks as 1/√k down to the floor.
    s.set_brace_stiffness(4e8);
    let stiffer = run_time_step(&s, &Model::new(&s).unwrap().structure);
    assert!(
        stiffer < dt && stiffer > 0.45 * dt,
        "{stiffer} against {dt}"
    );
    s.set_brace_stiffness(1e10);
    let floor = run_time_step(&s, &Model::new(&s).unwrap().structure);
    assert_eq!(floor, beamride::physics::MIN_AUTO_TIME_STEP);
    // Soft contacts: the road's step stands.
    s.set_brace_stiffness(1e5);
    s.straps.clear();
    let soft = Model::new(&s).unwrap();
    assert_eq!(run_time_step(&s, &soft.structure), s.time_step());
    s.run.time_step = Some(2e-3);
    assert_eq!(run_time_step(&s, &soft.structure), 2e-3, "the user's step");
    let mut linear = Scenario::default();
    linear.set_brace_stiffness(1e10);
    assert_eq!(
        run_time_step(&linear, &Model::new(&linear).unwrap().structure),
        linear.time_step()
    );
}

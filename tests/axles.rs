//! A vehicle of more than two axles: a tandem rear axle (the paper's rear axle split in two)
//! through both methods, its statics, and the scenario forms of the axle list.
#![allow(clippy::unwrap_used)]

use beamride::physics::{
    Axle, GRAVITY, Location, Model, Quantity, RoadProfile, Scenario, ScenarioError, SpectralSolver,
    Statics, TyreData, Weighting, newmark_report_on, spectral_report, structure_footprint,
};

/// The paper's rear axle position, m ahead of the body's centre of mass.
fn paper_rear_position() -> f64 {
    -(0.481 * 4.27)
}

/// Half the tandem's spread, m.
const TANDEM_HALF_SPREAD: f64 = 0.65;

/// One `[[vehicle.axles]]` table. `{:?}` prints the shortest text that reads back the same
/// `f64`, so the scenario gets exactly these values.
fn axle_table(a: &Axle) -> String {
    format!(
        "[[vehicle.axles]]\nposition = {:?}\nmass = {:?}\nsuspension_stiffness = {:?}\n\
         suspension_damping = {:?}\ntyre_stiffness = {:?}\ntyre_damping = {:?}\n",
        a.position,
        a.mass,
        a.suspension_stiffness,
        a.suspension_damping,
        a.tyre_stiffness,
        a.tyre_damping
    )
}

/// The paper's truck with its rear axle split into a tandem: two axles 0.65 m either side of
/// the old one, each with half its mass, suspension and tyre.
fn tandem_toml() -> String {
    let paper = Scenario::default();
    let (front, rear) = (&paper.vehicle.axles[0], &paper.vehicle.axles[1]);
    let half = |offset: f64| Axle {
        body: String::new(),
        group: String::new(),
        position: paper_rear_position() + offset,
        mass: rear.mass / 2.0,
        suspension_stiffness: rear.suspension_stiffness / 2.0,
        suspension_damping: rear.suspension_damping / 2.0,
        tyre_stiffness: rear.tyre_stiffness / 2.0,
        tyre_damping: rear.tyre_damping / 2.0,
    };
    [
        front.clone(),
        half(TANDEM_HALF_SPREAD),
        half(-TANDEM_HALF_SPREAD),
    ]
    .iter()
    .map(axle_table)
    .collect()
}

fn tandem() -> Scenario {
    let s = Scenario::from_toml(&tandem_toml()).unwrap();
    assert_eq!(s.vehicle.axles.len(), 3);
    s
}

#[test]
fn the_tandem_toml_reads_as_written() {
    let s = tandem();
    let paper = Scenario::default();
    assert_eq!(s.vehicle.axles[0], paper.vehicle.axles[0]);
    let rear = &paper.vehicle.axles[1];
    for (a, sign) in s.vehicle.axles[1..].iter().zip([1.0, -1.0]) {
        assert_eq!(
            a.position,
            paper_rear_position() + sign * TANDEM_HALF_SPREAD
        );
        assert_eq!(a.mass, rear.mass / 2.0);
        assert_eq!(a.suspension_stiffness, rear.suspension_stiffness / 2.0);
        assert_eq!(a.tyre_damping, rear.tyre_damping / 2.0);
    }
    // Everything but the axles is the paper's; the wheelbase is front to last axle.
    assert_eq!(s.beam, paper.beam);
    assert_eq!(s.braces, paper.braces);
    let wheelbase = paper.vehicle.wheelbase() + TANDEM_HALF_SPREAD;
    assert!((s.vehicle.wheelbase() - wheelbase).abs() < 1e-12);
    // The list round-trips through TOML.
    assert_eq!(Scenario::from_toml(&s.to_toml()).unwrap(), s);
    // One more DOF, and a tyre channel per axle.
    let model = Model::new(&s).unwrap();
    let d = model.structure.dofs;
    assert_eq!((d.axles, d.total), (3, 2 * 5 + 2 + 3));
    let tyres: Vec<_> = model
        .channels()
        .into_iter()
        .filter(|c| c.quantity == Quantity::TyreForce)
        .map(|c| c.id)
        .collect();
    assert_eq!(tyres, ["tyre1.force", "tyre2.force", "tyre3.force"]);
}

/// The spectral RMS and a long Newmark run agree on the three-axle truck.
///
/// The Newmark road is periodic with the measured run (1000 s at 10 m/s) as its period, so the
/// run's mean square is the exact time average over that realisation; the spectral solver on
/// that realisation's harmonics (`discrete_variances`) gives the same average without time
/// stepping. The two sources of difference then show separately (the test prints them): the
/// finite frequency grid of one realisation (the discrete sum against the spectral integral,
/// [`GRID_TOLERANCE`]) and the time step (Newmark against the discrete sum).
///
/// The time step: 1 ms. Average acceleration is second order, its relative frequency error
/// `(ω·Δt)²/12`; the road puts in nothing above `v·nmax = 28.3 Hz`, where that is 2.6e-3. So
/// every channel gets [`OTHER_TOLERANCE`] = 5e-3, twice that; the displacements the 1 % asked
/// of them. A second run at the default step (5 ms) checks that the difference is the step's:
/// it grows 25-fold, `(5 ms / 1 ms)²`.
#[test]
fn spectral_and_newmark_agree_on_a_tandem_rear_axle() {
    let mut s = tandem();
    s.run.duration = 1000.0;
    s.run.warm_up = 20.0;
    assert_eq!(s.time_step(), 0.005, "the default step");
    let model = Model::new(&s).unwrap();
    let spectral = spectral_report(&model).unwrap();
    let road = RoadProfile::generate(&s.road, s.run.speed * s.run.duration);
    assert!((road.period() - s.run.speed * s.run.duration).abs() < 1e-9);
    let channels = model.channels();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    let functionals: Vec<_> = channels.iter().map(|c| &c.functional).collect();
    let discrete = solver.discrete_variances(&model.input, &functionals, road.harmonics());
    assert_eq!(spectral.channels.len(), channels.len());
    assert_eq!(discrete.len(), channels.len());
    let newmark_at = |dt: f64| {
        let mut s = s.clone();
        s.run.time_step = Some(dt);
        let model = Model::new(&s).unwrap();
        let r = newmark_report_on(&model, &road).unwrap();
        assert_eq!(r.time_step, Some(dt));
        // (The front brace goes briefly into tension on this road, some 5e-5 of the time at
        // 1 ms; the model stays linear, and the report only counts it.)
        eprintln!("dt = {dt} s: {:?}", r.separation.as_ref().unwrap());
        r
    };
    let (fine, coarse) = (newmark_at(0.001), newmark_at(0.005));
    assert_eq!(fine.channels.len(), channels.len());

    let mut worst = [0.0f64; 3];
    let mut checked = 0;
    eprintln!(
        "{:<13} {:>13} {:>13} {:>13} {:>9} {:>9} {:>9} {:>6}",
        "channel",
        "spectral",
        "discrete",
        "newmark 1ms",
        "dis/sp-1",
        "1ms/sp-1",
        "5ms/sp-1",
        "ratio"
    );
    for (k, c) in channels.iter().enumerate() {
        let (a, b, b5) = (
            &spectral.channels[k],
            &fine.channels[k],
            &coarse.channels[k],
        );
        assert_eq!((&a.id, &b.id, &b5.id), (&c.id, &c.id, &c.id));
        let d = discrete[k].sqrt();
        if a.rms == 0.0 {
            // The free end's bending moment and stress: nothing is beyond the section.
            assert!(matches!(
                c.quantity,
                Quantity::BendingMoment | Quantity::BendingStress
            ));
            assert_eq!((b.rms, b5.rms, d), (0.0, 0.0, 0.0));
            continue;
        }
        let grid = (d - a.rms).abs() / a.rms;
        let rel = (b.rms - a.rms).abs() / a.rms;
        let rel5 = (b5.rms - a.rms).abs() / a.rms;
        eprintln!(
            "{:<13} {:>13.6e} {:>13.6e} {:>13.6e} {:>9.2e} {:>9.2e} {:>9.2e} {:>6.1}",
            c.id,
            a.rms,
            d,
            b.rms,
            grid,
            rel,
            rel5,
            rel5 / rel
        );
        worst[0] = worst[0].max(grid);
        assert!(grid < GRID_TOLERANCE, "{}: grid {grid:e}", c.id);
        if c.quantity == Quantity::Displacement {
            worst[1] = worst[1].max(rel);
            // At the default 5 ms step too.
            assert!(rel5 <= 0.01, "{}: at 5 ms {rel5:e}", c.id);
            assert!(
                rel <= 0.01,
                "{}: spectral {} vs Newmark {}: {rel:e}",
                c.id,
                a.rms,
                b.rms
            );
        } else {
            worst[2] = worst[2].max(rel);
        }
        assert!(
            rel < OTHER_TOLERANCE,
            "{}: {} vs {}: {rel:e}",
            c.id,
            b.rms,
            a.rms
        );
        // Where the step's error stands clear of the grid's, it is second order: 25-fold, a
        // little more as the higher-order terms grow at 5 ms.
        if rel > 100.0 * grid {
            checked += 1;
            assert!(
                (20.0..35.0).contains(&(rel5 / rel)),
                "{}: 5 ms {rel5:e}, 1 ms {rel:e}",
                c.id
            );
        }
    }
    assert!(
        checked > channels.len() / 2,
        "{checked} channels checked for second order"
    );
    // The displacement at the paper's three points, by location.
    for i in 0..3 {
        let at = Location::Point(i);
        let (x, y) = (
            spectral.rms(Quantity::Displacement, at).unwrap(),
            fine.rms(Quantity::Displacement, at).unwrap(),
        );
        assert!(
            (x - y).abs() <= 0.01 * x,
            "#{}: spectral {x} vs Newmark {y}",
            i + 1
        );
    }
    eprintln!(
        "worst: grid {:.2e}, displacement {:.2e}, other channels {:.2e}",
        worst[0], worst[1], worst[2]
    );
}

/// The discrete sum over one 10 km realisation against the spectral integral, relative on the
/// RMS: the realisation's harmonics are 1e-3 Hz apart at 10 m/s, far finer than any
/// resonance's bandwidth, and their amplitudes are exact band integrals; what is left is the
/// spectral quadrature's own tolerance (1e-4 on the variance).
const GRID_TOLERANCE: f64 = 1e-4;

/// Newmark at 1 ms against the spectral RMS, every channel (see the test above).
const OTHER_TOLERANCE: f64 = 5e-3;

/// The spectral solver's transfer functions see each tyre's delay: a tandem of zero spread is
/// the paper's truck (the two halves add up to the old axle exactly), and the tandem's RMS
/// differs from it.
#[test]
fn a_tandem_of_zero_spread_is_the_paper_truck() {
    let paper = Model::new(&Scenario::default()).unwrap();
    let split = Model::new(&tandem()).unwrap();
    let rms = |m: &Model| -> Vec<f64> {
        let solver = SpectralSolver::new(&m.structure).unwrap();
        let f: Vec<_> = m
            .points
            .iter()
            .flat_map(|p| {
                let w = m.structure.beam_deflection(p.x);
                [Weighting::None, Weighting::Derivative(2)].map(|k| w.clone().weighted(k))
            })
            .collect();
        solver.variances(&m.input, &f, 1e-7).rms()
    };
    let (a, b) = (rms(&paper), rms(&split));
    let differs = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(
        differs > 0.01,
        "the tandem changes the response: {differs:e}"
    );
    eprintln!("tandem vs paper truck: largest RMS change {differs:.3}");
    // The spread is validated (1 mm at least), so 'zero' is 1 mm: the delay is then 1e-4 s.
    let mut s = tandem();
    s.vehicle.axles[1].position = paper_rear_position() + 0.0005;
    s.vehicle.axles[2].position = paper_rear_position() - 0.0005;
    let near = rms(&Model::new(&s).unwrap());
    for (x, y) in a.iter().zip(&near) {
        assert!((x / y - 1.0).abs() < 1e-4, "{x} vs {y}");
    }
}

#[test]
fn statics_of_the_three_axle_truck_balance() {
    let s = tandem();
    let model = Model::new(&s).unwrap();
    let structure = &model.structure;
    let st = Statics::solve(structure).unwrap();
    assert_eq!(st.tyre_loads.len(), 3);
    assert_eq!(st.suspension_loads.len(), 3);
    let total = structure.total_weight(GRAVITY);
    let body: f64 = s.vehicle.body_mass + s.beam.mass_per_length * s.beam.length;
    let unsprung: f64 = s.vehicle.axles.iter().map(|a| a.mass).sum();
    assert!(((body + unsprung) * GRAVITY / total - 1.0).abs() < 1e-12);
    let tyres: f64 = st.tyre_loads.iter().sum();
    assert!((tyres / total - 1.0).abs() < 1e-9, "{tyres} vs {total}");
    assert!(st.tyre_loads.iter().all(|&q| q > 0.0));
    // Each axle: its tyre carries its suspension and its own weight.
    for (i, a) in s.vehicle.axles.iter().enumerate() {
        let balance = st.tyre_loads[i] - st.suspension_loads[i] - a.mass * GRAVITY;
        assert!(balance.abs() < 1e-9 * total, "axle {i}: {balance}");
    }
    // The body: vertical balance and moment balance about its centre of mass (the body's weight
    // acts there; the suspensions push up at the axles, the braces down at their attachments).
    let arm = s.vehicle.wheelbase();
    let suspensions: f64 = st.suspension_loads.iter().sum();
    let braces: f64 = st.brace_loads.iter().sum();
    let vertical = suspensions - braces - s.vehicle.body_mass * GRAVITY;
    assert!(vertical.abs() < 1e-9 * total, "vertical {vertical}");
    let moment = st
        .suspension_loads
        .iter()
        .zip(&s.vehicle.axles)
        .map(|(f, a)| f * a.position)
        .sum::<f64>()
        - st.brace_loads
            .iter()
            .zip(&structure.braces)
            .map(|(f, b)| f * b.body_offset)
            .sum::<f64>();
    assert!(moment.abs() < 1e-9 * total * arm, "moment {moment} N·m");
    // The whole truck about the centre of mass: the tyres against every weight's moment (the
    // beam's weight reaches the body through the braces).
    let whole = st
        .tyre_loads
        .iter()
        .zip(&s.vehicle.axles)
        .map(|(q, a)| (q - a.mass * GRAVITY) * a.position)
        .sum::<f64>()
        - st.brace_loads
            .iter()
            .zip(&structure.braces)
            .map(|(f, b)| f * b.body_offset)
            .sum::<f64>();
    assert!(
        whole.abs() < 1e-9 * total * arm,
        "whole-truck moment {whole} N·m"
    );
    // The tandem carries what the paper's single rear axle carried, give or take the small
    // change of pitch stiffness; and the front axle's load barely moves.
    let paper = Statics::solve(&Model::new(&Scenario::default()).unwrap().structure).unwrap();
    let rear = st.tyre_loads[1] + st.tyre_loads[2];
    assert!(
        (rear / paper.tyre_loads[1] - 1.0).abs() < 0.05,
        "{rear} vs {}",
        paper.tyre_loads[1]
    );
    eprintln!(
        "tyre loads {:?} N (paper truck {:?} N), total {total} N",
        st.tyre_loads, paper.tyre_loads
    );

    // Eqs. 11–15 per axle: the footprint depends on the loads only through Eq. 11 (the total
    // weight, which the split leaves as it was), so all three axles get the paper truck's.
    let tyre = TyreData::default();
    let f = structure_footprint(structure, &s.contact, &tyre).unwrap();
    let paper_model = Model::new(&Scenario::default()).unwrap();
    let g = structure_footprint(&paper_model.structure, &s.contact, &tyre).unwrap();
    assert_eq!(f.lengths.len(), 3);
    assert_eq!(f.tyre_loads.len(), 3);
    for l in &f.lengths {
        assert!(
            (l / g.lengths[0] - 1.0).abs() < 1e-12,
            "{l} vs {}",
            g.lengths[0]
        );
    }
}

#[test]
fn the_two_axle_form_reads_as_the_default_scenario() {
    let legacy = "[vehicle]\nwheelbase = 4.27\n\
                  [vehicle.front]\nwheelbase_ratio = 0.519\n\
                  [vehicle.rear]\nwheelbase_ratio = 0.481\n";
    assert_eq!(Scenario::from_toml(legacy).unwrap(), Scenario::default());
    // Every field spelled out, as an old file has them.
    let full = "[vehicle]\nbody_mass = 1.7735e4\nbody_pitch_inertia = 1.47e5\nwheelbase = 4.27\n\
                [vehicle.front]\nwheelbase_ratio = 0.519\nmass = 1500.0\n\
                suspension_stiffness = 2.47e6\nsuspension_damping = 3.0e4\n\
                tyre_stiffness = 3.74e6\ntyre_damping = 3.9e3\n\
                [vehicle.rear]\nwheelbase_ratio = 0.481\nmass = 1000.0\n\
                suspension_stiffness = 4.23e6\nsuspension_damping = 4.0e4\n\
                tyre_stiffness = 4.6e6\ntyre_damping = 4.3e3\n";
    assert_eq!(Scenario::from_toml(full).unwrap(), Scenario::default());
    // A changed value lands on its axle and nothing else moves.
    let changed = Scenario::from_toml("[vehicle.rear]\ntyre_stiffness = 5e6\n").unwrap();
    let mut expected = Scenario::default();
    expected.vehicle.axles[1].tyre_stiffness = 5e6;
    assert_eq!(changed, expected);
    // Another wheelbase moves both axles.
    let longer = Scenario::from_toml("[vehicle]\nwheelbase = 5.0\n").unwrap();
    assert_eq!(longer.vehicle.axles[0].position, 0.519 * 5.0);
    assert_eq!(longer.vehicle.axles[1].position, -(0.481 * 5.0));
    assert_eq!(longer.vehicle.wheelbase(), 0.519 * 5.0 + 0.481 * 5.0);
    // Both forms at once is ambiguous.
    let both = format!("[vehicle.front]\nwheelbase_ratio = 0.5\n{}", tandem_toml());
    assert_eq!(
        field_of(&Scenario::from_toml(&both).unwrap_err()),
        "vehicle.axles"
    );
}

/// The field an error names (and checks its message names it too).
fn field_of(e: &ScenarioError) -> String {
    match e {
        ScenarioError::OutOfRange { field, .. } | ScenarioError::Inconsistent { field, .. } => {
            assert!(e.to_string().contains(field.as_str()), "{e}");
            field.clone()
        }
        other => panic!("expected an error naming a field, got {other}"),
    }
}

#[test]
fn a_malformed_axle_list_is_an_error_naming_the_field() {
    let paper = Scenario::default();
    let (front, rear) = (&paper.vehicle.axles[0], &paper.vehicle.axles[1]);
    // One axle leaves the body free to pitch.
    let one = axle_table(front);
    assert_eq!(
        field_of(&Scenario::from_toml(&one).unwrap_err()),
        "vehicle.axles"
    );
    // Out of order: the rear axle listed first.
    let swapped = axle_table(rear) + &axle_table(front);
    assert_eq!(
        field_of(&Scenario::from_toml(&swapped).unwrap_err()),
        "vehicle.axles.1.position"
    );
    // Two axles at the same place are out of order too.
    let same = axle_table(front) + &axle_table(front);
    assert_eq!(
        field_of(&Scenario::from_toml(&same).unwrap_err()),
        "vehicle.axles.1.position"
    );
    // A negative mass on the third axle of the tandem.
    let mut s = tandem();
    s.vehicle.axles[2].mass = -500.0;
    let text = s.vehicle.axles.iter().map(axle_table).collect::<String>();
    assert_eq!(
        field_of(&Scenario::from_toml(&text).unwrap_err()),
        "vehicle.axles.2.mass"
    );
    // The same checks when the list is built in code.
    assert_eq!(
        field_of(&Model::new(&s).unwrap_err()),
        "vehicle.axles.2.mass"
    );
    let mut s = tandem();
    s.vehicle.axles[1].tyre_stiffness = 0.0;
    assert_eq!(
        field_of(&s.validate().unwrap_err()),
        "vehicle.axles.1.tyre_stiffness"
    );
    let mut s = tandem();
    s.vehicle.axles.truncate(1);
    assert_eq!(field_of(&s.validate().unwrap_err()), "vehicle.axles");
}

//! Newmark-β against the spectral solution, its time-step convergence, and limits.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use beamride::physics::integrator::{RunningStats, Simulation};
use beamride::physics::observables::paper_points;
use beamride::physics::report::{newmark_report_on, spectral_report};
use beamride::physics::road::RoadProfile;
use beamride::physics::spectral::{RoadInput, SpectralSolver};
use beamride::physics::{Model, Scenario};

/// A scenario whose measured run covers exactly one period of the road.
fn one_period(dt: f64, duration: f64) -> (Scenario, RoadProfile) {
    let mut s = Scenario::default();
    s.run.time_step = Some(dt);
    s.run.duration = duration;
    s.run.warm_up = 15.0;
    let road = RoadProfile::generate(&s.road, s.run.speed * s.run.duration);
    assert!((road.period() - s.run.speed * s.run.duration).abs() < 1e-9);
    (s, road)
}

#[test]
fn newmark_over_one_road_period_equals_the_exact_average_over_that_road() {
    // Over a whole period of a periodic road the time average of the squared steady response is
    // Σ|H(v·n_k)|²·A_k²/2 exactly, so the only difference left is the time discretisation.
    let (s, road) = one_period(1.0 / 2000.0, 100.0);
    let model = Model::new(&s).unwrap();
    let solver = SpectralSolver::new(&model).unwrap();
    let points = paper_points(s.beam.length);
    let obs: Vec<_> = points
        .iter()
        .map(|(n, x)| model.beam_deflection(n, *x))
        .collect();
    let discrete = solver.discrete_variances(&RoadInput::of(&model), &obs, road.harmonics());
    let report = newmark_report_on(&model, &road, &[]).unwrap();
    // The bending moment comes from equilibrium, with a term in Z̈: the time run must agree too.
    let moments: Vec<_> = points
        .iter()
        .map(|(n, x)| model.bending_moment_at(n, *x))
        .collect();
    let exact_moments =
        solver.discrete_variances(&RoadInput::of(&model), &moments, road.harmonics());
    for (p, d) in report.points.iter().zip(&exact_moments) {
        let exact = d.rms()[0];
        if p.name == "#1" {
            assert_eq!(
                (p.moment, exact),
                (0.0, 0.0),
                "the free end carries no moment"
            );
            continue;
        }
        let rel = (p.moment - exact).abs() / exact;
        assert!(
            rel < 2e-3,
            "{} moment: {} vs {exact}: {rel:e}",
            p.name,
            p.moment
        );
    }
    for (p, d) in report.points.iter().zip(&discrete) {
        let exact = d.rms();
        for (q, ours) in [p.disp, p.vel, p.acc].into_iter().enumerate() {
            let rel = (ours - exact[q]).abs() / exact[q];
            assert!(
                rel < 2e-3,
                "{} order {q}: {ours} vs {}: {rel:e}",
                p.name,
                exact[q]
            );
        }
    }
}

#[test]
fn a_long_newmark_run_converges_to_the_stationary_rms() {
    let mut s = Scenario::default();
    s.run.duration = 1000.0;
    s.run.time_step = Some(1.0 / 1000.0);
    let model = Model::new(&s).unwrap();
    let spectral = spectral_report(&model, &[]).unwrap();
    let road = RoadProfile::generate(&s.road, s.run.speed * s.run.duration);
    let newmark = newmark_report_on(&model, &road, &[]).unwrap();
    for (a, b) in spectral.points.iter().zip(&newmark.points) {
        for (x, y) in [(a.disp, b.disp), (a.vel, b.vel), (a.acc, b.acc)] {
            let rel = (x - y).abs() / x;
            assert!(
                rel < 0.01,
                "{}: spectral {x} vs Newmark {y}: {rel:e}",
                a.name
            );
        }
    }
}

#[test]
fn halving_the_step_changes_little_and_converges_at_second_order() {
    let acc_at = |dt: f64| {
        let (s, road) = one_period(dt, 100.0);
        let model = Model::new(&s).unwrap();
        newmark_report_on(&model, &road, &[]).unwrap().points[1].acc
    };
    let a1 = acc_at(1.0 / 400.0);
    let a2 = acc_at(1.0 / 800.0);
    let a3 = acc_at(1.0 / 1600.0);
    let (d12, d23) = ((a1 - a2).abs(), (a2 - a3).abs());
    assert!(
        d12 / a2 < 0.02,
        "halving dt from 1/400 changed acc by {:e}",
        d12 / a2
    );
    // Average acceleration is second-order accurate: each halving cuts the change about 4×.
    let ratio = d12 / d23;
    assert!(ratio > 3.0 && ratio < 5.5, "convergence ratio {ratio}");
}

#[test]
fn a_locked_vehicle_follows_the_road() {
    // Very stiff tyres, suspension and braces: everything rides on the (footprint) road.
    let mut s = Scenario::default();
    for axle in [&mut s.vehicle.front, &mut s.vehicle.rear] {
        axle.tyre_stiffness = 1e12;
        axle.suspension_stiffness = 1e12;
    }
    s.set_brace_stiffness(1e12);
    s.beam.flexural_rigidity = 1e13;
    s.road.band_max = 0.5;
    s.run.speed = 2.0;
    let model = Model::new(&s).unwrap();
    let road = RoadProfile::generate(&s.road, 2000.0);
    let mut sim = Simulation::new(&model, 0.01, &road, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    let mut stats = RunningStats::default();
    for _ in 0..3000 {
        sim.step(&road);
        let [front, rear] = sim.road_under_tyres();
        let z = sim.displacement();
        let d = model.dofs;
        worst = worst.max((z[d.front_axle] - front.height).abs());
        worst = worst.max((z[d.rear_axle] - rear.height).abs());
        // The body's bounce is the road between the axles, interpolated linearly.
        let a1 = s.vehicle.front.wheelbase_ratio;
        let between = a1 * rear.height + (1.0 - a1) * front.height;
        worst = worst.max((z[d.body_bounce] - between).abs());
        stats.push(front.height);
    }
    assert!(
        worst < 1e-3 * stats.rms(),
        "largest gap {worst} vs road RMS {}",
        stats.rms()
    );
}

#[test]
fn the_step_loop_reports_contact_loss_on_a_very_rough_road() {
    let mut s = Scenario::default();
    s.road.grade = beamride::physics::RoadClass::H;
    s.run.speed = 25.0;
    s.run.duration = 30.0;
    let model = Model::new(&s).unwrap();
    let report = beamride::physics::report::newmark_report(&model, &[]).unwrap();
    let sep = report.separation.unwrap();
    assert!(sep.any(), "grade H at 25 m/s must lift a tyre or a brace");
    // The spectral chance of separation agrees in kind: far from negligible.
    let spectral = spectral_report(&model, &[]).unwrap();
    assert!(
        spectral
            .tyres
            .iter()
            .any(|t| t.separation_probability > 1e-3)
    );
}

//! A time run over a route: the legs joined into one road, continuous across the transition
//! zones (the slope is the height's derivative there too), the speed changing at a constant
//! acceleration, each leg's RMS that of its own road, the route's variance the legs' combined
//! by the law of total variance, and a route of one leg today's Newmark run bit for bit.
#![allow(clippy::unwrap_used)]

use beamride::physics::{
    Leg, Model, Quantity, Road, RoadClass, RouteRoad, Scenario, SnCurve, TRANSITION_ACCELERATION,
    newmark_report, route_run, spectral_report,
};

fn leg(grade: RoadClass, speed: f64, distance: f64, seed: u64) -> Leg {
    Leg {
        grade: Some(grade),
        speed: Some(speed),
        distance: Some(distance),
        seed: Some(seed),
        ..Leg::default()
    }
}

fn with_fatigue() -> Scenario {
    Scenario {
        fatigue: Some(SnCurve {
            slope: 3.0,
            reference_range: 71e6,
            reference_cycles: 2e6,
        }),
        ..Scenario::default()
    }
}

#[test]
fn a_time_run_of_one_leg_is_the_newmark_run_of_that_leg_bit_for_bit() {
    let mut s = with_fatigue();
    s.run.duration = 100.0;
    s.route = vec![leg(RoadClass::C, 10.0, 1000.0, 7)];
    let run = route_run(&s, |_, _| {}).unwrap();
    let alone = s.leg_scenario(0).unwrap();
    let newmark = newmark_report(&Model::new(&alone).unwrap()).unwrap();
    assert_eq!(run.time_step, newmark.time_step.unwrap());
    assert_eq!(run.parts.len(), 1);
    assert!((run.parts[0].time - 100.0).abs() < 1e-9);
    for (i, c) in newmark.channels.iter().enumerate() {
        assert_eq!(run.channels[i], c.id);
        assert_eq!(run.parts[0].rms[i], c.rms, "{}", c.id);
        assert_eq!(run.rms[i], c.rms, "{}", c.id);
        assert_eq!(Some(run.parts[0].peak[i]), c.peak, "{}", c.id);
        if let (Some(ours), Some(per_hour)) =
            (run.parts[0].rainflow_damage[i], c.rainflow_damage_per_hour)
        {
            let theirs = per_hour * 100.0 / 3600.0;
            assert!((ours - theirs).abs() <= 1e-12 * theirs, "{}", c.id);
            assert_eq!(run.rainflow_damage[i], Some(ours));
        }
    }
    assert!(run.rainflow_damage.iter().any(Option::is_some));
}

#[test]
fn the_joined_road_is_each_legs_own_away_from_the_boundary_and_smooth_across_it() {
    let s = Scenario {
        route: vec![
            leg(RoadClass::B, 10.0, 2000.0, 1),
            leg(RoadClass::D, 20.0, 3000.0, 2),
        ],
        ..Scenario::default()
    };
    let road = RouteRoad::new(&s).unwrap();
    assert_eq!(road.legs(), 2);
    assert_eq!(road.length(), 5000.0);
    let zone = road.transitions()[0];
    // The blend is the longest wavelength (1/0.011 m); speeding up from 10 to 20 m/s starts
    // where it ends and takes what the acceleration needs.
    assert!((zone.length - 1.0 / 0.011).abs() < 1e-9);
    let needed = (20.0f64.powi(2) - 10.0f64.powi(2)) / (2.0 * TRANSITION_ACCELERATION);
    assert_eq!(zone.speed_change, (2000.0 + 0.5 * zone.length, needed));
    assert!((zone.acceleration() - TRANSITION_ACCELERATION).abs() < 1e-12);
    let (lo, hi) = (2000.0 - 0.5 * zone.length, 2000.0 + 0.5 * zone.length);
    assert_eq!(zone.span(), (lo, hi + needed));

    // Away from the blend each leg is its own road, at its own coordinate.
    for x in [0.0, 500.0, lo - 1.0] {
        assert_eq!(road.under_tyre(x, 0.0), road.leg_road(0).point(x));
        assert_eq!(road.speed_at(x), 10.0);
    }
    for x in [hi + 1.0, 3000.0, 4999.0] {
        assert_eq!(road.under_tyre(x, 0.0), road.leg_road(1).point(x - 2000.0));
    }
    // The change of road is driven at the lower speed; then the truck speeds up.
    for x in [lo + 1.0, 2000.0, hi - 1.0, hi] {
        assert_eq!(road.speed_at(x), 10.0);
    }
    assert_eq!(road.speed_at(hi + needed + 1.0), 20.0);

    // Across it, the slope is the derivative of the height, the weights' change included:
    // what is left is each leg's own (its height and slope are interpolated separately),
    // blended with the same weights.
    let h = 1e-4;
    let fd = |f: &dyn Fn(f64) -> f64, x: f64| (f(x + h) - f(x - h)) / (2.0 * h);
    let mut worst: f64 = 0.0;
    let mut largest: f64 = 0.0;
    for k in 1..400 {
        let x = lo + (hi - lo) * k as f64 / 400.0;
        let f = (x - lo) / zone.length;
        let theta = std::f64::consts::FRAC_PI_2 * f * f * (3.0 - 2.0 * f);
        let own = |i: usize, start: f64| {
            let r = road.leg_road(i);
            r.point(x - start).slope - fd(&|y| r.point(y - start).height, x)
        };
        let expected = theta.cos() * own(0, 0.0) + theta.sin() * own(1, 2000.0);
        let slope = road.under_tyre(x, 0.0).slope;
        let derivative = fd(&|y| road.under_tyre(y, 0.0).height, x);
        worst = worst.max((slope - derivative - expected).abs());
        largest = largest.max(slope.abs());
    }
    assert!(
        worst < 1e-8 * largest,
        "slope off by {worst:e} of {largest:e}"
    );
    for edge in [lo, hi] {
        let (a, b) = (
            road.under_tyre(edge - 1e-9, 0.0),
            road.under_tyre(edge + 1e-9, 0.0),
        );
        assert!((a.height - b.height).abs() < 1e-10);
        assert!((a.slope - b.slope).abs() < 1e-7);
    }

    // The speed: v² linear in distance (a constant acceleration) across its change.
    for k in 0..=10 {
        let x = hi + needed * k as f64 / 10.0;
        let v = road.speed_at(x);
        let expected = 100.0 + 2.0 * TRANSITION_ACCELERATION * (x - hi);
        assert!((v * v - expected).abs() < 1e-9 * expected, "at {x}: {v}");
    }
    // Each leg at its speed but the zone: the blend's second half at 10 m/s, not 20, and the
    // speed change at the mean of the two, 15 m/s.
    let expected = 2000.0 / 10.0
        + 3000.0 / 20.0
        + 0.5 * zone.length * (1.0 / 10.0 - 1.0 / 20.0)
        + needed * (1.0 / 15.0 - 1.0 / 20.0);
    assert!((road.duration() - expected).abs() < 1e-9);
}

#[test]
fn a_short_leg_shortens_the_zone_to_half_of_it() {
    let s = Scenario {
        route: vec![
            leg(RoadClass::B, 5.0, 2000.0, 1),
            leg(RoadClass::B, 25.0, 120.0, 1),
        ],
        ..Scenario::default()
    };
    let road = RouteRoad::new(&s).unwrap();
    let zone = road.transitions()[0];
    // A quarter of the short leg for the blend, the rest of its half to speed up in: a harder
    // acceleration than the usual.
    assert_eq!(zone.length, 30.0);
    assert_eq!(zone.speed_change, (2015.0, 45.0));
    assert!((zone.acceleration() - (625.0 - 25.0) / 90.0).abs() < 1e-12);
    assert!((road.speed_at(2060.0) - 25.0).abs() < 1e-12);
    assert!(road.speed_at(2059.0) < 25.0);
}

#[test]
fn a_time_run_over_two_legs_measures_each_legs_road() {
    let mut s = Scenario::default();
    s.run.time_step = Some(2e-3);
    // The same speed: the zone is only the blend, the longest wavelength (91 m of 4 km).
    s.route = vec![
        leg(RoadClass::B, 10.0, 4000.0, 3),
        leg(RoadClass::D, 10.0, 4000.0, 4),
    ];
    let mut seen = [0u64; 2];
    let run = route_run(&s, |_, leg| seen[leg] += 1).unwrap();
    // The legs, and the zone between them.
    assert_eq!(run.parts.len(), 3);
    assert_eq!(run.parts[1].name, "leg 1 → leg 2");
    let steps: u64 = run.parts.iter().map(|p| p.steps).sum();
    assert_eq!(seen[0] + seen[1], steps);
    let total: f64 = run.parts.iter().map(|l| l.time).sum();
    assert!((total - 800.0).abs() < 1e-9);
    // Each part's time is the time its last axle spent on it.
    let zone = run.transitions[0].length;
    assert!((zone - 1.0 / 0.011).abs() < 1e-9);
    for p in &run.parts {
        assert!(
            (p.time - p.length / 10.0).abs() < 2.0 * run.time_step,
            "{}",
            p.name
        );
    }
    assert!((seen[0] as f64 * run.time_step - 400.0).abs() < 2.0 * run.time_step);

    for (i, l) in s.route.iter().enumerate() {
        let alone = s.leg_scenario(i).unwrap();
        assert_eq!(alone.road.grade, l.grade.unwrap());
        let exact = spectral_report(&Model::new(&alone).unwrap()).unwrap();
        for c in exact.of(Quantity::Acceleration) {
            let k = run.channel(&c.id).unwrap();
            let rel = run.leg(i).unwrap().rms[k] / c.rms - 1.0;
            assert!(rel.abs() < 0.05, "leg {i} {}: {rel:+.3}", c.id);
        }
    }
    // Grade D has 16 times grade B's roughness: 4 times its RMS.
    let k = run.channel("p2.disp").unwrap();
    let ratio = run.leg(1).unwrap().rms[k] / run.leg(0).unwrap().rms[k];
    assert!((ratio - 4.0).abs() < 0.4, "{ratio}");

    // The route's variance is the parts' combined: their variances and the spread of their
    // means, weighted by their steps (the law of total variance). With means near zero, that
    // is the step-weighted mean of the squares, to a part in a thousand.
    let n = steps;
    for k in 0..run.channels.len() {
        let mean_square: f64 = run
            .parts
            .iter()
            .map(|l| l.rms[k].powi(2) * l.steps as f64)
            .sum::<f64>()
            / n as f64;
        let route = run.rms[k].powi(2);
        assert!(
            route >= mean_square * (1.0 - 1e-12),
            "{}: {route:e} < {mean_square:e}",
            run.channels[k]
        );
        assert!(
            (route - mean_square).abs() <= 1e-3 * route + 1e-30,
            "{}",
            run.channels[k]
        );
        let peak = run.parts.iter().map(|l| l.peak[k]).fold(0.0, f64::max);
        assert_eq!(run.peak[k], peak);
    }
}

#[test]
fn a_route_without_legs_is_an_error() {
    let s = Scenario::default();
    let e = route_run(&s, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("route"), "{e}");
}

//! A route of legs: its answers are the legs' summed exactly — crossings and damage add, the
//! chance of any crossing is `1 − Π(1 − Pᵢ)`, the largest value has the product of the legs'
//! distributions — and a route of one leg is today's trip.
#![allow(clippy::unwrap_used)]

use beamride::physics::{
    Leg, Model, RoadClass, Scenario, ScenarioError, SnCurve, Threshold, davenport_peak_factor,
    route_peak, route_report, spectral_report,
};

fn leg(grade: RoadClass, speed: f64, distance: f64) -> Leg {
    Leg {
        grade: Some(grade),
        speed: Some(speed),
        distance: Some(distance),
        ..Leg::default()
    }
}

/// A scenario with a fatigue curve, a tensile strength and a threshold, so every kind of
/// answer is there to add.
fn scenario() -> Scenario {
    let mut s = Scenario {
        fatigue: Some(SnCurve {
            slope: 3.0,
            reference_range: 71e6,
            reference_cycles: 2e6,
        }),
        ..Scenario::default()
    };
    s.beam.section.tensile_strength = Some(2.9e6);
    s.trip.thresholds.push(Threshold {
        channel: "p3.moment".into(),
        level: 15_000.0,
    });
    s
}

#[test]
fn a_route_of_one_leg_is_the_trip_of_that_leg() {
    let mut s = scenario();
    s.route = vec![leg(RoadClass::C, 15.0, 40e3)];
    let route = route_report(&s).unwrap();
    let alone = s.leg_scenario(0).unwrap();
    assert_eq!(alone.run.speed, 15.0);
    assert_eq!(alone.road.grade, RoadClass::C);
    let trip = spectral_report(&Model::new(&alone).unwrap())
        .unwrap()
        .trip
        .unwrap();
    assert_eq!(route.legs[0].trip, trip);
    assert!((route.duration - 40e3 / 15.0).abs() < 1e-9);
    for (r, t) in route.channels.iter().zip(&trip.channels) {
        assert_eq!(r.expected_peak, t.expected_peak, "{}", r.id);
        assert_eq!(r.peak_spread, t.peak_spread, "{}", r.id);
        if let (Some(a), Some(b)) = (&r.critical, &t.critical) {
            assert_eq!(a.expected, b.expected_in_trip);
            assert_eq!(a.probability, b.probability_in_trip);
        }
        if let (Some(a), Some(b)) = (&r.damage, &t.damage) {
            assert_eq!(a.dirlik, b.dirlik_trip);
            assert_eq!(a.narrow_band, b.narrow_band_trip);
        }
    }
}

#[test]
fn two_legs_add_their_crossings_and_damage_and_multiply_their_chances_of_none() {
    let mut s = scenario();
    s.route = vec![leg(RoadClass::B, 10.0, 20e3), leg(RoadClass::D, 5.0, 3e3)];
    let route = route_report(&s).unwrap();
    let trips: Vec<_> = (0..2)
        .map(|i| {
            let s = s.leg_scenario(i).unwrap();
            spectral_report(&Model::new(&s).unwrap())
                .unwrap()
                .trip
                .unwrap()
        })
        .collect();
    let mut checked = (0, 0, 0);
    for c in &route.channels {
        let legs: Vec<_> = trips.iter().map(|t| t.by_id(&c.id).unwrap()).collect();
        if let Some(x) = &c.critical {
            let a = legs[0].critical.as_ref().unwrap();
            let b = legs[1].critical.as_ref().unwrap();
            let sum = a.expected_in_trip + b.expected_in_trip;
            assert!(
                (x.expected - sum).abs() <= 1e-12 * sum.max(1e-300),
                "{}",
                c.id
            );
            let p = 1.0 - (1.0 - a.probability_in_trip) * (1.0 - b.probability_in_trip);
            assert!((x.probability - p).abs() < 1e-15, "{}", c.id);
            assert!((x.shares.iter().sum::<f64>() - 1.0).abs() < 1e-12 || sum == 0.0);
            checked.0 += 1;
        }
        for (k, t) in c.thresholds.iter().enumerate() {
            let (a, b) = (&legs[0].thresholds[k], &legs[1].thresholds[k]);
            assert!((t.expected - (a.expected_in_trip + b.expected_in_trip)).abs() < 1e-9);
            let p = 1.0 - (1.0 - a.probability_in_trip) * (1.0 - b.probability_in_trip);
            assert!((t.probability - p).abs() < 1e-15);
            checked.1 += 1;
        }
        if let Some(d) = &c.damage {
            let (a, b) = (
                legs[0].damage.as_ref().unwrap(),
                legs[1].damage.as_ref().unwrap(),
            );
            assert!((d.dirlik - (a.dirlik_trip + b.dirlik_trip)).abs() <= 1e-15 * d.dirlik);
            checked.2 += 1;
        }
        // The route's largest value is at least each leg's: it has more chances.
        if let (Some(route_peak), Some(a), Some(b)) = (
            c.expected_peak,
            legs[0].expected_peak,
            legs[1].expected_peak,
        ) {
            assert!(route_peak >= a.max(b) * (1.0 - 1e-12), "{}", c.id);
        }
    }
    assert!(
        checked.0 >= 4 && checked.1 == 1 && checked.2 >= 3,
        "{checked:?}"
    );
    assert!((route.distance - 23e3).abs() < 1e-9);
}

#[test]
fn the_route_peak_is_davenports_for_one_leg_and_the_product_distributions_for_several() {
    // One leg, and two equal legs (the same as one of twice the crossings): Davenport's.
    for (legs, n) in [
        (vec![(5000.0, 2.0)], 5000.0),
        (vec![(3000.0, 2.0), (3000.0, 2.0)], 6000.0),
    ] {
        let (mean, spread) = route_peak(&legs).unwrap();
        let (m, s) = davenport_peak_factor(n).unwrap();
        assert!(
            (mean / (2.0 * m) - 1.0).abs() < 1e-12,
            "{mean} against {}",
            2.0 * m
        );
        assert!((spread / (2.0 * s) - 1.0).abs() < 1e-12);
    }
    // Unequal legs: against the mean of F(x) = exp(−Σ nᵢ·exp(−x²/2σᵢ²)), integrated.
    let legs = [(20_000.0, 1.0), (800.0, 1.6), (50.0, 2.5)];
    let (mean, _) = route_peak(&legs).unwrap();
    let cdf = |x: f64| -> f64 {
        (-legs
            .iter()
            .map(|&(n, s)| n * (-x * x / (2.0 * s * s)).exp())
            .sum::<f64>())
        .exp()
    };
    let dx = 1e-4;
    let integral: f64 = (0..200_000)
        .map(|i| (1.0 - cdf((i as f64 + 0.5) * dx)) * dx)
        .sum();
    assert!(
        (mean / integral - 1.0).abs() < 0.01,
        "{mean} against {integral}"
    );
}

#[test]
fn a_bad_leg_is_named() {
    let mut s = Scenario {
        route: vec![leg(RoadClass::B, 10.0, 0.0)],
        ..Scenario::default()
    };
    let e = s.validate().unwrap_err();
    assert!(e.to_string().starts_with("route.0.distance"), "{e}");
    s.route = vec![leg(RoadClass::B, 10.0, 1e3), leg(RoadClass::B, -3.0, 1e3)];
    let e = s.validate().unwrap_err();
    assert!(e.to_string().starts_with("route.1.speed"), "{e}");
    s.route = vec![Leg {
        grade: Some(RoadClass::C),
        ..Leg::default()
    }];
    let ScenarioError::Inconsistent { field, message } = s.validate().unwrap_err() else {
        panic!("a leg without a length validated");
    };
    assert_eq!(field, "route.0.distance");
    assert!(message.contains("distance") && message.contains("duration"));
    s.route.clear();
    assert!(
        route_report(&s)
            .unwrap_err()
            .to_string()
            .contains("at least one leg")
    );
    // The --leg form.
    let l = Leg::parse_pairs("grade=c, speed=15, distance=40e3, name=city").unwrap();
    assert_eq!(
        l,
        Leg {
            name: Some("city".into()),
            ..leg(RoadClass::C, 15.0, 40e3)
        }
    );
    let e = Leg::parse_pairs("grade=C,sped=15").unwrap_err();
    assert!(e.contains("sped"), "{e}");
    let e = Leg::parse_pairs("grade=C,speed=fast").unwrap_err();
    assert!(e.contains("\"fast\" is not a number"), "{e}");
}

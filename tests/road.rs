//! The ISO 8608 road: variance, harmonics, interpolation, the footprint filter, determinism.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use std::f64::consts::PI;

use beamride::physics::{RoadClass, RoadParams, RoadProfile, footprint_filter};

fn road(seed: u64) -> RoadProfile {
    RoadProfile::generate(
        &RoadParams {
            seed,
            ..RoadParams::default()
        },
        2000.0,
    )
}

/// The road as the plain sum of its harmonics, filtered by `filter(n)`.
fn direct(r: &RoadProfile, s: f64, filter: impl Fn(f64) -> f64, derivative: bool) -> f64 {
    r.harmonics()
        .iter()
        .map(|h| {
            let phase = 2.0 * PI * h.frequency * s + h.phase;
            let a = r.scale() * h.amplitude * filter(h.frequency);
            if derivative {
                -a * 2.0 * PI * h.frequency * phase.sin()
            } else {
                a * phase.cos()
            }
        })
        .sum()
}

#[test]
fn variance_over_a_period_is_the_band_integral() {
    let r = road(7);
    let (n_min, n_max) = r.band();
    let expected = RoadClass::B.band_variance(n_min, n_max);
    // Grade B on the default band: σ = 7.61 mm (docs/model.md).
    assert!(
        (expected.sqrt() - 7.61e-3).abs() < 0.01e-3,
        "{}",
        expected.sqrt()
    );
    // The grid covers exactly one period and the harmonics are orthogonal on it.
    let (count, sum, sum_sq) = r.grid_heights().fold((0.0, 0.0, 0.0), |(c, s, q), (_, h)| {
        (c + 1.0, s + h, q + h * h)
    });
    let mean = sum / count;
    let variance = sum_sq / count - mean * mean;
    assert!(mean.abs() < 1e-12, "mean {mean}");
    assert!(
        (variance - expected).abs() < 1e-10 * expected,
        "{variance} vs {expected}"
    );
    let from_harmonics: f64 = r
        .harmonics()
        .iter()
        .map(|h| 0.5 * (r.scale() * h.amplitude).powi(2))
        .sum();
    assert!((from_harmonics - expected).abs() < 1e-12 * expected);
}

#[test]
fn grades_scale_the_same_realisation_by_two_per_class() {
    for (a, b) in RoadClass::ALL.iter().zip(RoadClass::ALL.iter().skip(1)) {
        assert!((b.roughness() / a.roughness() - 4.0).abs() < 1e-12);
    }
    let mut r = road(3);
    let h_b = r.point(123.4).height;
    r.set_grade_and_obstacle(RoadClass::D, None);
    let h_d = r.point(123.4).height;
    assert!((h_d / h_b - 4.0).abs() < 1e-12);
}

#[test]
fn interpolated_road_and_slope_match_the_harmonic_sum() {
    let r = road(11);
    let sigma = RoadClass::B.band_variance(0.011, 2.83).sqrt();
    for i in 0..50 {
        let s = 17.3 + 37.1 * i as f64;
        let p = r.point(s);
        let h = direct(&r, s, |_| 1.0, false);
        let dh = direct(&r, s, |_| 1.0, true);
        assert!(
            (p.height - h).abs() < 1e-4 * sigma,
            "s = {s}: {} vs {h}",
            p.height
        );
        assert!(
            (p.slope - dh).abs() < 1e-3 * sigma,
            "s = {s}: {} vs {dh}",
            p.slope
        );
    }
}

#[test]
fn footprint_average_is_the_sinc_filter_on_every_harmonic() {
    let r = road(5);
    let sigma = RoadClass::B.band_variance(0.011, 2.83).sqrt();
    for lc in [0.05, 0.16, 0.4, 0.5] {
        for i in 0..30 {
            let s = 3.0 + 61.7 * i as f64;
            let f = r.footprint(s, lc);
            let h = direct(&r, s, |n| footprint_filter(n, lc), false);
            let dh = direct(&r, s, |n| footprint_filter(n, lc), true);
            assert!((f.height - h).abs() < 1e-4 * sigma, "lc {lc} s {s}");
            assert!((f.slope - dh).abs() < 1e-3 * sigma, "lc {lc} s {s}");
        }
    }
    // A short footprint tends to the point road.
    let s = 250.0;
    let point = r.point(s);
    let tiny = r.footprint(s, 1e-4);
    assert!((point.height - tiny.height).abs() < 1e-6 * sigma);
}

#[test]
fn the_filter_is_sinc() {
    assert!((footprint_filter(0.0, 0.16) - 1.0).abs() < 1e-15);
    assert!((footprint_filter(2.0, 0.25) - (PI / 2.0).sin() / (PI / 2.0)).abs() < 1e-15);
    assert!(footprint_filter(1.0 / 0.16, 0.16).abs() < 1e-15);
}

#[test]
fn the_same_seed_gives_the_same_road_and_another_seed_another() {
    let a = road(42);
    let b = road(42);
    let c = road(43);
    let bits =
        |r: &RoadProfile| -> Vec<u64> { r.grid_heights().map(|(_, h)| h.to_bits()).collect() };
    assert_eq!(bits(&a), bits(&b));
    let (ha, hc): (Vec<f64>, Vec<f64>) = (
        a.grid_heights().map(|p| p.1).collect(),
        c.grid_heights().map(|p| p.1).collect(),
    );
    let corr: f64 = ha.iter().zip(&hc).map(|(x, y)| x * y).sum::<f64>()
        / (ha.iter().map(|x| x * x).sum::<f64>() * hc.iter().map(|x| x * x).sum::<f64>()).sqrt();
    assert!(
        corr.abs() < 0.5,
        "different seeds should give different roads: corr {corr}"
    );
}

#[test]
fn the_road_is_periodic() {
    let r = road(9);
    let p = r.period();
    for s in [0.0, 12.5, 999.0] {
        let a = r.footprint(s, 0.16);
        let b = r.footprint(s + p, 0.16);
        assert!((a.height - b.height).abs() < 1e-12);
    }
}

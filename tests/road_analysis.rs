//! What describes a road: measured profiles read from CSV, Welch's PSD, the ISO 8608 fit and
//! class, and the IRI against the golden car's closed-form transfer function.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use beamride::physics::{
    MeasuredProfile, RoadClass, RoadParams, RoadProfile, ScenarioError, analyse_measured,
    analyse_synthetic, golden_car_stroke_gain, iri, moving_average_gain,
};

/// A sinusoid of `amplitude` m and `wavelength` m, `length` m long at `spacing` m.
fn sinusoid(amplitude: f64, wavelength: f64, length: f64, spacing: f64) -> Vec<f64> {
    let n = (length / spacing).round() as usize + 1;
    (0..n)
        .map(|i| amplitude * (2.0 * PI * i as f64 * spacing / wavelength).sin())
        .collect()
}

#[test]
fn the_iri_of_a_sinusoid_is_the_golden_cars_closed_form() {
    // Three wavelengths: above the body resonance (1.2 m ≈ 18 Hz, near the wheel hop), at it
    // (about 2 Hz at 80 km/h: 11 m) and below it (40 m).
    let (amplitude, spacing) = (0.005, 0.025);
    for wavelength in [1.2, 11.0, 40.0] {
        let h = sinusoid(amplitude, wavelength, 3000.0, spacing);
        let result = iri(&h, spacing);
        let expected = 1000.0
            * (2.0 / PI)
            * golden_car_stroke_gain(wavelength)
            * amplitude
            * moving_average_gain(wavelength, spacing);
        // After the start-up transient (the car's slowest decay is under 1 s, 22 m).
        // After the start-up transient (the car's slowest decay is under 1 s, 22 m), over
        // whole sections: 2600 m, so the part-wave at a section's end averages out.
        let settled: Vec<f64> = result
            .sections
            .iter()
            .filter(|s| s.start >= 400.0 && s.end - s.start > 99.0)
            .map(|s| s.iri)
            .collect();
        let mean = settled.iter().sum::<f64>() / settled.len() as f64;
        assert!(
            (mean / expected - 1.0).abs() < 1e-3,
            "λ = {wavelength} m: IRI {mean} against {expected} m/km"
        );
    }
}

#[test]
fn the_golden_car_gain_peaks_at_its_body_and_wheel_resonances() {
    // Body bounce near √63.3/(2π) ≈ 1.27 Hz (less with the tyre in series), wheel hop near
    // √((653 + 63.3)/0.15)/(2π) ≈ 11 Hz: the stroke rate per unit road slope peaks at both.
    let slope_gain = |f: f64| {
        let wavelength = beamride::physics::IRI_SPEED / f;
        golden_car_stroke_gain(wavelength) * wavelength / (2.0 * PI)
    };
    let body = (1..300)
        .map(|i| 0.5 + 0.01 * i as f64)
        .max_by(|a, b| slope_gain(*a).total_cmp(&slope_gain(*b)));
    let body = body.unwrap();
    assert!((1.0..1.6).contains(&body), "body resonance at {body} Hz");
    let wheel = (1..1000)
        .map(|i| 5.0 + 0.02 * i as f64)
        .max_by(|a, b| slope_gain(*a).total_cmp(&slope_gain(*b)));
    let wheel = wheel.unwrap();
    assert!((9.0..13.0).contains(&wheel), "wheel hop at {wheel} Hz");
}

#[test]
fn a_flat_road_has_no_iri_and_the_iri_scales_with_the_amplitude() {
    let flat = vec![0.0; 40_000];
    let result = iri(&flat, 0.025);
    assert_eq!(result.overall, 0.0);
    assert!(result.sections.iter().all(|s| s.iri == 0.0));

    let road = RoadProfile::generate(&RoadParams::default(), 2000.0);
    let heights: Vec<f64> = road.grid_heights().map(|(_, h)| h).collect();
    let spacing = road.period() / heights.len() as f64;
    let once = iri(&heights, spacing).overall;
    let thrice: Vec<f64> = heights.iter().map(|h| 3.0 * h).collect();
    let three = iri(&thrice, spacing).overall;
    assert!(once > 0.5, "a grade B road's IRI is {once} m/km");
    assert!((three / once - 3.0).abs() < 1e-12, "{three} / {once}");
}

#[test]
fn the_fit_recovers_each_grades_roughness_and_waviness() {
    for grade in RoadClass::ALL {
        let road = RoadProfile::generate(
            &RoadParams {
                grade,
                seed: 3,
                ..RoadParams::default()
            },
            5000.0,
        );
        let analysis = analyse_synthetic(&road);
        let fit = analysis.fit.unwrap();
        let relative = fit.roughness / grade.roughness() - 1.0;
        assert!(
            relative.abs() < 0.1,
            "grade {grade}: Gd(n0) = {} against {}",
            fit.roughness,
            grade.roughness()
        );
        assert!(
            (fit.waviness - 2.0).abs() < 0.1,
            "grade {grade}: w = {}",
            fit.waviness
        );
        assert_eq!(fit.class, grade);
        // The fit spans the band, less the part-bands at its edges.
        assert!(fit.band.0 < 0.015 && fit.band.1 > 2.0, "{:?}", fit.band);
    }
}

#[test]
fn the_classes_limits_lie_a_factor_two_either_side_of_their_means() {
    for c in RoadClass::ALL {
        assert_eq!(RoadClass::of_roughness(c.roughness()), c);
        let (lo, hi) = c.roughness_limits();
        if c != RoadClass::A {
            assert_eq!(RoadClass::of_roughness(lo), c);
            assert_ne!(RoadClass::of_roughness(0.999 * lo), c);
        }
        if c != RoadClass::H {
            assert_ne!(RoadClass::of_roughness(hi), c);
            assert_eq!(RoadClass::of_roughness(0.999 * hi), c);
        }
    }
}

#[test]
fn welchs_psd_keeps_the_variance_of_a_sum_of_sinusoids() {
    // Five waves between lines, 0.02 to 2 cycles/m: Σ G·Δn = Σ a²/2 (Parseval, through the
    // Hann window).
    let waves = [
        (0.004, 0.0213),
        (0.002, 0.0871),
        (0.001, 0.3337),
        (5e-4, 0.917),
        (2e-4, 1.98),
    ];
    let spacing = 0.02;
    let heights: Vec<f64> = (0..500_000)
        .map(|i| {
            let s = i as f64 * spacing;
            waves
                .iter()
                .map(|(a, n)| a * (2.0 * PI * n * s + 7.0 * n).sin())
                .sum()
        })
        .collect();
    let psd = beamride::physics::welch(&heights, spacing);
    let dn = psd.frequencies[0];
    let variance: f64 = psd.density.iter().sum::<f64>() * dn;
    let expected: f64 = waves.iter().map(|(a, _)| 0.5 * a * a).sum();
    assert!(
        (variance / expected - 1.0).abs() < 5e-3,
        "{variance} against {expected}"
    );
    // Each wave's power is in the lines within three of its frequency.
    for (a, n) in waves {
        let near: f64 = psd
            .frequencies
            .iter()
            .zip(&psd.density)
            .filter(|(f, _)| (*f - n).abs() <= 3.0 * dn)
            .map(|(_, d)| d * dn)
            .sum();
        assert!(
            (near / (0.5 * a * a) - 1.0).abs() < 0.01,
            "{n} cycles/m: {near}"
        );
    }
}

#[test]
fn a_profile_reads_in_metres_or_millimetres_with_its_mean_and_slope_removed() {
    let metres = "# a comment\ndistance_m,elevation_m\n0,1.0\n1,1.5\n2,1.0\n3,1.5\n";
    let millimetres = "x [m], z [mm]\n0, 1000\n1, 1500\n2, 1000\n3, 1500\n";
    let a = MeasuredProfile::parse("a.csv", metres).unwrap();
    let b = MeasuredProfile::parse("b.csv", millimetres).unwrap();
    assert_eq!(a.heights().len(), 4);
    for (x, y) in a.heights().iter().zip(b.heights()) {
        assert!((x - y).abs() < 1e-12);
    }
    assert!(a.heights().iter().sum::<f64>().abs() < 1e-12);
    assert!((a.removed_slope() - 0.1).abs() < 1e-12);
    assert!(!a.resampled());
    assert_eq!(a.spacing(), 1.0);
}

#[test]
fn an_unevenly_spaced_profile_is_resampled_onto_its_mean_spacing() {
    // A straight line sampled unevenly is a straight line on any grid: nothing is left once
    // its slope is removed.
    let text = "distance_m,elevation_mm\n0,0\n0.5,5\n2.0,20\n2.2,22\n4.0,40\n";
    let p = MeasuredProfile::parse("line.csv", text).unwrap();
    assert!(p.resampled());
    assert_eq!(p.spacing(), 1.0);
    assert!(p.heights().iter().all(|h| h.abs() < 1e-12));
    assert!((p.removed_slope() - 0.01).abs() < 1e-12);
}

#[test]
fn a_bad_profile_names_its_file_and_line() {
    let cases = [
        ("distance_m,elevation_m\n0,1\n", None, "at least 2"),
        (
            "distance_m,elevation_m\n0,1\n1,abc\n2,1\n",
            Some(3),
            "\"abc\" is not a number",
        ),
        (
            "distance_m,elevation_m\n0,1\n2,1\n1,1\n",
            Some(4),
            "does not increase",
        ),
        ("distance_m,elevation_m\n0,1\n1,NaN\n", Some(3), "finite"),
        ("distance,elevation\n0,1\n1,2\n", Some(1), "gives no unit"),
        ("distance_m\n0\n1\n", Some(1), "column"),
        (
            "distance_m,elevation_m\n0,1\n1\n",
            Some(3),
            "a distance and an elevation",
        ),
    ];
    for (text, line, words) in cases {
        let err = MeasuredProfile::parse("road.csv", text).unwrap_err();
        let ScenarioError::Profile {
            ref file,
            line: l,
            ref message,
        } = err
        else {
            panic!("{err:?}");
        };
        assert_eq!(file, "road.csv");
        assert_eq!(l, line, "{text:?}: {message}");
        assert!(message.contains(words), "{text:?}: {message}");
        let shown = err.to_string();
        assert!(shown.starts_with("road.csv"), "{shown}");
    }
}

#[test]
fn a_synthetic_road_written_out_analyses_as_the_road_itself() {
    let road = RoadProfile::generate(&RoadParams::default(), 0.0);
    let mut text = String::from("x_m,height_m,slope\n");
    for (x, h) in road.grid_heights() {
        text.push_str(&format!("{x},{h:e},0\n"));
    }
    let profile = MeasuredProfile::parse("written.csv", &text).unwrap();
    let measured = analyse_measured(&profile, road.band());
    let synthetic = analyse_synthetic(&road);
    let (m, s) = (measured.fit.unwrap(), synthetic.fit.unwrap());
    assert!((m.roughness / s.roughness - 1.0).abs() < 1e-6);
    assert!((measured.iri.overall / synthetic.iri.overall - 1.0).abs() < 1e-6);
}

#[test]
fn the_iri_of_a_synthetic_road_is_its_spectral_value() {
    // The stroke rate is a sum of many harmonics of random phase, near Gaussian: its mean
    // rectified value is √(2/π) times its RMS, and its RMS is the harmonics' through the car.
    let road = RoadProfile::generate(&RoadParams::default(), 20_000.0);
    let analysis = analyse_synthetic(&road);
    let spacing = analysis.spacing_m;
    let variance: f64 = road
        .harmonics()
        .iter()
        .map(|h| {
            let wavelength = 1.0 / h.frequency;
            let gain =
                golden_car_stroke_gain(wavelength) * moving_average_gain(wavelength, spacing);
            0.5 * (road.scale() * h.amplitude * gain).powi(2)
        })
        .sum();
    let expected = 1000.0 * (2.0 / PI).sqrt() * variance.sqrt();
    eprintln!("IRI {} against {expected}", analysis.iri.overall);
    assert!(
        (analysis.iri.overall / expected - 1.0).abs() < 0.02,
        "IRI {} against {expected} m/km",
        analysis.iri.overall
    );
}

//! Driving on a measured profile: the road it makes, time runs on it, the spectral answers from
//! its Welch PSD, and the scenario's `road.profile` checks.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use beamride::physics::{
    MeasuredProfile, Method, Model, ProfileSource, RoadParams, RoadProfile, Scenario,
    ScenarioError, newmark_report, spectral_report,
};

/// A synthetic road's grid written out as text and read back, as `beamride road --out` and a
/// user's file would be.
fn written_out(road: &RoadProfile) -> MeasuredProfile {
    let mut text = String::from("x_m,height_m,slope\n");
    for (x, h) in road.grid_heights() {
        text.push_str(&format!("{x},{h:e},0\n"));
    }
    MeasuredProfile::parse("written.csv", &text).unwrap()
}

fn on_profile(mut s: Scenario, profile: MeasuredProfile) -> Scenario {
    s.road.profile = Some(ProfileSource::read(profile));
    s
}

#[test]
fn a_measured_road_is_its_profile_within_the_band() {
    // A sinusoid of 8 m on a 1000 m profile is one harmonic of the period, inside the band: the
    // road drives on it exactly, and repeats it.
    let spacing = 0.1;
    let (distance, elevation): (Vec<f64>, Vec<f64>) = (0..10_000)
        .map(|i| {
            let s = i as f64 * spacing;
            (s, 0.005 * (2.0 * PI * s / 8.0).sin())
        })
        .unzip();
    let profile = MeasuredProfile::from_points("sine", &distance, &elevation).unwrap();
    let road = RoadProfile::of_measured(&RoadParams::default(), profile.into());
    assert!((road.period() - 1000.0).abs() < 1e-9);
    for s in [0.0, 3.3, 517.25, 999.9, 1234.5] {
        let exact = 0.005 * (2.0 * PI * s / 8.0).sin();
        let slope = 0.005 * 2.0 * PI / 8.0 * (2.0 * PI * s / 8.0).cos();
        let r = road.point(s);
        assert!(
            (r.height - exact).abs() < 1e-9,
            "at {s} m: {} against {exact}",
            r.height
        );
        assert!((r.slope - slope).abs() < 1e-8, "at {s} m");
    }
    // The band limits it: a band above the sinusoid's 0.125 cycles/m leaves nothing but the
    // in-band part of the ramp its slope fit takes out (the sinusoid's tilt over the profile).
    let above = RoadParams {
        band_min: 0.5,
        ..RoadParams::default()
    };
    let profile = MeasuredProfile::from_points("sine", &distance, &elevation).unwrap();
    let road = RoadProfile::of_measured(&above, profile.into());
    let left = (0..1000)
        .map(|i| road.point(i as f64 * 0.37).height.abs())
        .fold(0.0, f64::max);
    assert!(left < 1e-2 * 0.005, "{left}");
}

#[test]
fn a_synthetic_road_read_back_drives_as_the_synthetic_road() {
    let s = Scenario::default();
    let synthetic = RoadProfile::for_run(&s);
    let measured_scenario = on_profile(s.clone(), written_out(&synthetic));
    let measured = RoadProfile::for_run(&measured_scenario);
    assert_eq!(measured.period(), synthetic.period());
    let sigma = synthetic.summary().rms_height_m;
    let worst = (0..20_000)
        .map(|i| {
            let x = i as f64 * 0.1;
            (measured.point(x).height - synthetic.point(x).height).abs()
        })
        .fold(0.0, f64::max);
    // The same road to rounding: the slope fit finds none in a road that is its band's
    // harmonics.
    assert!(worst < 1e-12 * sigma, "{worst} against σ = {sigma}");
    let a = newmark_report(&Model::new(&s).unwrap()).unwrap();
    let b = newmark_report(&Model::new(&measured_scenario).unwrap()).unwrap();
    assert_eq!(b.method, Method::Newmark);
    for (x, y) in a.channels.iter().zip(&b.channels) {
        let scale = x.rms.abs().max(1e-12);
        assert!(
            (x.rms - y.rms).abs() <= 1e-10 * scale,
            "{}: {} against {}",
            x.id,
            y.rms,
            x.rms
        );
    }
}

#[test]
fn the_spectral_answers_of_a_road_read_back_are_within_the_welch_bias() {
    let s = Scenario::default();
    let synthetic = RoadProfile::for_run(&s);
    let measured = on_profile(s.clone(), written_out(&synthetic));
    let a = spectral_report(&Model::new(&s).unwrap()).unwrap();
    let b = spectral_report(&Model::new(&measured).unwrap()).unwrap();
    for (x, y) in a.channels.iter().zip(&b.channels) {
        if x.rms == 0.0 {
            continue;
        }
        let relative = y.rms / x.rms - 1.0;
        assert!(
            relative.abs() < 0.02,
            "{}: {} against {}",
            x.id,
            y.rms,
            x.rms
        );
    }
    assert!(
        b.warnings
            .iter()
            .any(|w| w.message.contains("Welch PSD") && w.message.contains("written.csv"))
    );
}

#[test]
fn a_profile_named_but_not_read_or_too_short_is_refused() {
    let mut s = Scenario::default();
    s.road.profile = Some(ProfileSource::named("somewhere.csv"));
    let err = s.validate().unwrap_err();
    let text = err.to_string();
    assert!(
        text.starts_with("road.profile") && text.contains("somewhere.csv"),
        "{text}"
    );
    // 0.3 m of profile: its longest wave is shorter than the band's shortest (0.35 m).
    let short =
        MeasuredProfile::from_points("short.csv", &[0.0, 0.1, 0.2], &[0.0, 1e-3, 0.0]).unwrap();
    let s = on_profile(Scenario::default(), short);
    let Err(ScenarioError::Inconsistent { field, message }) = s.validate() else {
        panic!("a 0.3 m profile validated");
    };
    assert_eq!(field, "road.profile");
    assert!(message.contains("short.csv"), "{message}");
}

//! The trip (issue 9): the spectral moments against the variances they must reproduce and a
//! dense quadrature, the trip's length and thresholds in TOML, flags and their errors, the
//! warnings, one road per scenario, the `trip` command and the app's trip readout. The time-run
//! validation of the Rice rates and Davenport peaks is in `tests/trip_statistics.rs`.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use beamride::app::BeamrideApp;
use beamride::physics::{
    ContactModel, DEFAULT_TOLERANCE, Model, RoadClass, RoadProfile, Scenario, ScenarioError,
    SpectralSolver, Threshold, WarningKind, newmark_report, spectral_report,
};
use egui_kittest::kittest::Queryable;

use crate::common;

use common::{beamride, json, rough};

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

/// m0 is the reported variance bit for bit; m2 of a displacement is its velocity's variance and
/// m4 its acceleration's, m2 of a velocity the acceleration's, to the integral's tolerance (each
/// side is error-controlled to 1e-4, so they may differ by twice that); and the moments are
/// unchanged by being integrated after the variances.
#[test]
fn moments_reproduce_the_variances() {
    for s in [Scenario::default(), rough()] {
        let model = Model::new(&s).unwrap();
        let report = spectral_report(&model).unwrap();
        let trip = report.trip.as_ref().unwrap();
        for c in &report.channels {
            let t = trip.by_id(&c.id).unwrap();
            assert_eq!(t.moments.m0.sqrt(), c.rms, "{}", c.id);
            assert_eq!(t.rms, c.rms, "{}", c.id);
        }
        let mut worst: f64 = 0.0;
        for i in 1..=model.points.len() {
            let m = |q: &str| trip.by_id(&format!("p{i}.{q}")).unwrap();
            let (d, v, a) = (m("disp"), m("vel"), m("acc"));
            for (moment, variance, what) in [
                (d.moments.m2, v.rms * v.rms, "m2(disp) = var(vel)"),
                (d.moments.m4, a.rms * a.rms, "m4(disp) = var(acc)"),
                (v.moments.m2, a.rms * a.rms, "m2(vel) = var(acc)"),
            ] {
                let e = relative(moment, variance);
                assert!(e <= 2.0 * DEFAULT_TOLERANCE, "p{i} {what}: off by {e:e}");
                worst = worst.max(e);
            }
        }
        println!("moments vs variances: worst relative difference {worst:.1e}");
        assert!(trip.moments_relative_error <= DEFAULT_TOLERANCE);

        // The staged variances are those of `variances_in_stages`, bit for bit.
        let solver = SpectralSolver::new(&model.structure).unwrap();
        let channels = model.channels();
        let stage = |k: usize| -> Vec<_> {
            channels
                .iter()
                .filter(|c| c.stage == k)
                .map(|c| &c.functional)
                .collect()
        };
        let (first, second) = (stage(0), stage(1));
        let plain =
            solver.variances_in_stages(&model.input, &[&first[..], &second[..]], DEFAULT_TOLERANCE);
        let staged =
            solver.moments_in_stages(&model.input, &[&first[..], &second[..]], DEFAULT_TOLERANCE);
        for (p, m) in plain.iter().zip(&staged.variances) {
            assert_eq!(p.variances, m.variances);
        }
    }
}

/// Every moment (m1 included, which no other channel checks) against a dense trapezoidal sum of
/// the response PSD on 40 000 log-spaced frequencies.
#[test]
fn moments_match_a_dense_quadrature() {
    let s = rough();
    let model = Model::new(&s).unwrap();
    let report = spectral_report(&model).unwrap();
    let trip = report.trip.as_ref().unwrap();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    let (lo, hi) = model.input.frequency_band();
    let n = 40_000;
    let fs: Vec<f64> = (0..=n)
        .map(|k| (lo.ln() + (hi.ln() - lo.ln()) * k as f64 / n as f64).exp())
        .collect();
    let mut worst: f64 = 0.0;
    for c in model.channels() {
        let t = trip.by_id(&c.id).unwrap();
        if t.moments.m0 == 0.0 {
            continue;
        }
        let psd = solver.response_psd(&model.input, &c.functional, &fs);
        let dense = |power: i32| -> f64 {
            let g = |k: usize| psd[k] * fs[k] * (2.0 * PI * fs[k]).powi(power);
            (0..n)
                .map(|k| 0.5 * (g(k) + g(k + 1)) * (fs[k + 1].ln() - fs[k].ln()))
                .sum()
        };
        for (ours, power) in [
            (t.moments.m0, 0),
            (t.moments.m1, 1),
            (t.moments.m2, 2),
            (t.moments.m4, 4),
        ] {
            let e = relative(ours, dense(power));
            assert!(e < 1e-4, "{} m{power}: off by {e:e}", c.id);
            worst = worst.max(e);
        }
        // The irregularity factors of any process lie in [0, 1].
        assert!((0.0..=1.0).contains(&t.alpha1) && (0.0..=1.0).contains(&t.alpha2));
    }
    println!("moments vs a dense sum: worst relative difference {worst:.1e}");
}

#[test]
fn the_trip_is_a_duration_or_a_distance_and_one_hour_by_default() {
    let s = Scenario::default();
    assert_eq!(s.trip_duration(), 3600.0);
    assert_eq!(s.trip_distance(), 36_000.0);
    let by_distance =
        Scenario::from_toml("[run]\nspeed = 20.0\n[trip]\ndistance = 300e3\n").unwrap();
    assert_eq!(by_distance.trip_duration(), 15_000.0);
    let by_time = Scenario::from_toml("[trip]\nduration = 7200\n").unwrap();
    assert_eq!(by_time.trip_duration(), 7200.0);
    // Round trip through TOML, thresholds included.
    let mut t = by_time.clone();
    t.trip.thresholds.push(Threshold {
        channel: "p2.moment".into(),
        level: 5000.0,
    });
    assert_eq!(Scenario::from_toml(&t.to_toml()).unwrap(), t);
    // The report carries the trip's length.
    let report = spectral_report(&Model::new(&by_distance).unwrap()).unwrap();
    let trip = report.trip.unwrap();
    assert_eq!((trip.duration, trip.distance), (15_000.0, 300e3));
}

fn field_of(e: &ScenarioError) -> &str {
    match e {
        ScenarioError::OutOfRange { field, .. } | ScenarioError::Inconsistent { field, .. } => {
            field
        }
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn bad_trips_are_errors_naming_the_field_and_the_range() {
    for (toml, field, range) in [
        (
            "[trip]\nduration = 7200\ndistance = 1e5\n",
            "trip.distance",
            "not both",
        ),
        ("[trip]\nduration = -1\n", "trip.duration", "1e7"),
        ("[trip]\nduration = 0.5\n", "trip.duration", "1 to 1e7 s"),
        ("[trip]\nduration = nan\n", "trip.duration", "1 to 1e7 s"),
        ("[trip]\ndistance = 1e12\n", "trip.distance", "1e8"),
        (
            "[[trip.thresholds]]\nchannel = \"p2.moment\"\nlevel = -5\n",
            "trip.thresholds.0.level",
            "> 0",
        ),
        (
            "[[trip.thresholds]]\nchannel = \"\"\nlevel = 5\n",
            "trip.thresholds.0.channel",
            "p2.moment",
        ),
        (
            "[braces.rear]\nstiffness = 1e-308\n",
            "braces.rear.stiffness",
            "1 to 1e14 N/m",
        ),
        (
            "[braces.front]\nstiffness = 1e20\n",
            "braces.front.stiffness",
            "1 to 1e14 N/m",
        ),
    ] {
        let err = Scenario::from_toml(toml).unwrap_err();
        assert_eq!(field_of(&err), field, "{toml}: {err}");
        assert!(err.to_string().contains(range), "{toml}: {err}");
    }
    // A threshold on a channel the model does not have names the channels it has.
    let s =
        Scenario::from_toml("[[trip.thresholds]]\nchannel = \"p9.moment\"\nlevel = 5\n").unwrap();
    let err = Model::new(&s).unwrap_err();
    assert_eq!(field_of(&err), "trip.thresholds.0.channel");
    assert!(err.to_string().contains("p3.moment"), "{err}");
    // And on the command line.
    let out = beamride(&["rms", "--trip-duration", "0"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("trip.duration"));
    let out = beamride(&["rms", "--threshold", "p2.moment"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("CHANNEL=LEVEL"));
    let out = beamride(&["rms", "--trip-duration", "10", "--trip-distance", "100"]);
    assert!(!out.status.success());
}

/// Rice's and Davenport's formulas as the report applies them, against the closed forms.
#[test]
fn the_trip_statistics_follow_rice_and_davenport() {
    let mut s = rough();
    s.trip.duration = Some(7200.0);
    s.trip.thresholds.push(Threshold {
        channel: "p3.moment".into(),
        level: 40_000.0,
    });
    let report = spectral_report(&Model::new(&s).unwrap()).unwrap();
    let trip = report.trip.as_ref().unwrap();
    for c in &trip.channels {
        let m = c.moments;
        if m.m0 == 0.0 {
            continue;
        }
        let nu0 = (m.m2 / m.m0).sqrt() / (2.0 * PI);
        assert!(relative(c.zero_upcrossing_rate, nu0) < 1e-14);
        let r = (2.0 * (nu0 * 7200.0).ln()).sqrt();
        let sigma = m.m0.sqrt();
        let mean = sigma * (r + 0.5772156649 / r);
        assert!(relative(c.expected_peak.unwrap(), mean) < 1e-9, "{}", c.id);
        let sd = sigma * PI / 6f64.sqrt() / r;
        assert!(relative(c.peak_spread.unwrap(), sd) < 1e-12, "{}", c.id);
        assert!(relative(c.alpha2, m.m2 / (m.m0 * m.m4).sqrt()) < 1e-14);
        assert!(relative(c.alpha1, m.m1 / (m.m0 * m.m2).sqrt()) < 1e-14);
        let v = report.by_id(&c.id).unwrap();
        if let (Some(st), Some(_)) = (v.static_value, c.critical_event) {
            let x = c.critical.as_ref().unwrap();
            let rate = nu0 * (-st * st / (2.0 * m.m0)).exp();
            assert!(relative(x.rate, rate) < 1e-12, "{}", c.id);
            assert!(relative(x.probability_in_trip, 1.0 - (-rate * 7200.0).exp()) < 1e-12);
        }
    }
    let t = trip.by_id("p3.moment").unwrap();
    let x = &t.thresholds[0];
    let rate = t.zero_upcrossing_rate * (-(40e3f64).powi(2) / (2.0 * t.moments.m0)).exp();
    assert!(relative(x.rate, rate) < 1e-12);
    assert!(relative(x.probability_in_trip, -(-rate * 7200.0f64).exp_m1()) < 1e-12);
}

#[test]
fn warnings_name_slack_braces_and_short_or_unsettled_runs() {
    // Grade D at 20 m/s: every brace and tyre changes sign many times an hour, and its RMS is
    // above a third of its static load.
    let report = spectral_report(&Model::new(&rough()).unwrap()).unwrap();
    for id in ["brace1.force", "brace2.force", "tyre1.force", "tyre2.force"] {
        for kind in [WarningKind::SignChanges, WarningKind::LargeDynamicLoad] {
            assert!(
                report
                    .warnings
                    .iter()
                    .any(|w| w.kind == kind && w.channel.as_deref() == Some(id)),
                "{id}: no {kind:?} warning in {:?}",
                report.warnings
            );
        }
    }
    // Grade A: nothing to warn about.
    let mut calm = Scenario::default();
    calm.road.grade = RoadClass::A;
    let report = spectral_report(&Model::new(&calm).unwrap()).unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);

    // A Newmark run at 0.5 m/s for 200 s covers 100 m of a 909 m road; 2 s measured after
    // 1 s of warm-up is below the settling time of the body modes.
    let mut slow = calm.clone();
    slow.run.speed = 0.5;
    slow.run.duration = 2.0;
    slow.run.warm_up = 1.0;
    let report = newmark_report(&Model::new(&slow).unwrap()).unwrap();
    let kinds: Vec<WarningKind> = report.warnings.iter().map(|w| w.kind).collect();
    for kind in [
        WarningKind::ShortRecord,
        WarningKind::UnsettledRecord,
        WarningKind::UnsettledWarmUp,
    ] {
        assert!(kinds.contains(&kind), "no {kind:?} in {kinds:?}");
    }
    assert!(report.trip.is_some());
    // The default run covers one period (2000 m) after a 20 s warm-up: no run warning.
    let report = newmark_report(&Model::new(&calm).unwrap()).unwrap();
    assert!(report.warnings.is_empty(), "{:?}", report.warnings);
}

/// `road` without `--length` is the road `simulate` drives: the profile under the rear tyre in
/// `simulate`'s CSV is `RoadProfile::for_run` of the same flags, whose digest `road` prints.
#[test]
fn road_exports_the_road_the_time_runs_drive_on() {
    let flags = [
        "--speed",
        "5",
        "--duration",
        "40",
        "--warm-up",
        "1",
        "--contact",
        "point",
    ];
    let mut road_args = vec!["road", "--json"];
    road_args.extend(flags);
    let summary = json(&road_args);
    let mut s = Scenario::default();
    s.run.speed = 5.0;
    s.run.duration = 40.0;
    s.run.warm_up = 1.0;
    s.contact.model = ContactModel::Point;
    let road = RoadProfile::for_run(&s);
    assert_eq!(summary["digest"].as_str().unwrap(), road.digest());

    let dir = std::env::temp_dir().join(format!("beamride-trip-road-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.csv");
    let mut sim_args = vec!["simulate", "--out", path.to_str().unwrap()];
    sim_args.extend(flags);
    let out = beamride(&sim_args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The trip section's key lines are on stderr.
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("trip 3600 s") && err.contains("largest moment"),
        "{err}"
    );
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (t, rear) = (
        header.iter().position(|h| *h == "t_s").unwrap(),
        header.iter().position(|h| *h == "road_rear_m").unwrap(),
    );
    let mut rows = 0;
    for line in lines.step_by(97) {
        let cells: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let expected = road.under_tyre(5.0 * cells[t], 0.0).height;
        assert!(
            (cells[rear] - expected).abs() <= 1e-9 * road.summary().band_rms_m,
            "t = {}: {} vs {expected}",
            cells[t],
            cells[rear]
        );
        rows += 1;
    }
    assert!(rows > 50);
}

#[test]
fn rms_and_trip_commands_carry_the_trip_section() {
    let r = json(&[
        "rms",
        "--json",
        "--trip-distance",
        "300000",
        "--speed",
        "20",
        "--threshold",
        "p3.moment=20000",
    ]);
    assert_eq!(r["trip"]["duration"].as_f64().unwrap(), 15_000.0);
    assert_eq!(r["scenario"]["trip"]["distance"].as_f64().unwrap(), 300e3);
    let channels = r["trip"]["channels"].as_array().unwrap();
    assert_eq!(channels.len(), r["channels"].as_array().unwrap().len());
    let moment = channels.iter().find(|c| c["id"] == "p3.moment").unwrap();
    for key in [
        "zero_upcrossing_rate",
        "expected_peak",
        "peak_spread",
        "alpha2",
        "alpha1",
    ] {
        assert!(moment[key].as_f64().unwrap() > 0.0, "{key}");
    }
    let p = moment["thresholds"][0]["probability_in_trip"]
        .as_f64()
        .unwrap();
    assert!((0.0..=1.0).contains(&p));
    let brace = channels.iter().find(|c| c["id"] == "brace1.force").unwrap();
    assert_eq!(brace["critical_event"], "slack");
    assert!(brace["critical"]["rate"].as_f64().unwrap() > 0.0);
    assert!(r["warnings"].as_array().is_some());

    let table = beamride(&["rms", "--threshold", "p3.moment=20000"]);
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(
        text.contains("trip 3600 s") && text.contains("expected peak ± spread"),
        "{text}"
    );
    assert!(text.contains("P(trip peak exceeds)"), "{text}");

    let dir = std::env::temp_dir().join(format!("beamride-trip-md-{}", std::process::id()));
    let out = beamride(&["trip", "--grade", "D", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page = std::fs::read_to_string(dir.join("trip.md")).unwrap();
    assert!(page.starts_with("# beamride trip report"));
    assert!(page.contains("## Braces and tyres") && page.contains("## Warnings"));
    assert!(page.contains("goes slack"), "{page}");
    // The file is the printed page with the figures appended, each written beside it.
    let printed = String::from_utf8_lossy(&out.stdout);
    assert!(page.starts_with(printed.as_ref()));
    for name in [
        "stress_psd.svg",
        "peak_distribution.svg",
        "damage_by_frequency.svg",
    ] {
        assert!(page.contains(&format!("]({name})")), "{name}");
        let svg = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{name}");
    }
    std::fs::remove_dir_all(&dir).ok();
    let j = json(&["trip", "--json", "--trip-duration", "600"]);
    assert_eq!(j["trip"]["duration"].as_f64().unwrap(), 600.0);
}

/// The study CSV gains ν0 and the expected trip peak per channel, and the sign changes per hour
/// per brace and tyre.
#[test]
fn study_csv_has_the_trip_columns() {
    let dir = std::env::temp_dir().join(format!("beamride-trip-study-{}", std::process::id()));
    let out = beamride(&[
        "study",
        "speed",
        "--from",
        "10",
        "--to",
        "20",
        "--steps",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.join("speed.csv")).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for column in [
        "p1_disp_nu0_hz",
        "p3_moment_trip_peak_n_m",
        "p2_acc_trip_peak_m_s2",
        "brace1_nu0_hz",
        "brace2_trip_peak_n",
        "brace1_slack_per_h",
        "tyre2_lift_off_per_h",
    ] {
        assert!(header.contains(&column), "no {column} in {header:?}");
    }
    let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    let i = header
        .iter()
        .position(|h| *h == "p3_moment_trip_peak_n_m")
        .unwrap();
    assert!(row[i].parse::<f64>().unwrap() > 0.0);
}

/// The app's trip readout: length, expected peak moment, slack events per hour, warnings.
#[test]
fn the_app_shows_the_trip() {
    let app =
        BeamrideApp::from_fragment("#speed=20&grade=D&k=3e7&contact=point&trip.duration=7200");
    let h = common::harness(app);
    let shows = |text: &str| h.query_all_by_label_contains(text).next().is_some();
    assert!(shows("length 2.00 h"));
    assert!(shows("expected peak moment"));
    assert!(shows("slack events per hour"));
    assert!(shows("goes slack"));
    // The warning gives the rate once, to three figures with its thousands grouped, and the
    // count in the two-hour trip beside it.
    let report = h.state().live.report();
    let warning = report
        .warnings
        .iter()
        .find(|w| w.message.contains("goes slack about"))
        .unwrap();
    assert!(
        warning.message.contains("in the 2 h trip"),
        "{}",
        warning.message
    );
    assert!(shows(&warning.message));
    let rate = warning.message.split("about ").nth(1).unwrap();
    let rate = rate.split(' ').next().unwrap();
    assert!(rate.contains(','), "{rate} an hour, grouped");
    let per_hour: f64 = rate.replace(',', "").parse().unwrap();
    let channel = warning.channel.as_deref().unwrap();
    let exact = report.trip.as_ref().unwrap().by_id(channel).unwrap();
    let exact = exact.critical.as_ref().unwrap().per_hour();
    assert!(
        (per_hour / exact - 1.0).abs() < 5e-3,
        "{per_hour} against {exact}"
    );
}

/// An hour's trip does not repeat its hourly rate as the trip's count.
#[test]
fn an_hours_trip_gives_the_slack_rate_once() {
    let app = BeamrideApp::from_fragment("#speed=20&grade=D&k=3e7&contact=point");
    let report = app.live.report();
    let slack: Vec<&str> = report
        .warnings
        .iter()
        .map(|w| w.message.as_str())
        .filter(|m| m.contains("goes slack"))
        .collect();
    assert!(!slack.is_empty());
    for m in slack {
        assert!(!m.contains("in the") || !m.contains("trip"), "{m}");
    }
}

/// With a tensile strength and an S–N curve, the app's trip readout shows the expected peak
/// tensile stress (in red past the strength, the value the report gives) and the trip's damage.
#[test]
fn the_app_shows_stress_and_fatigue() {
    let frag = "#beam.section.tensile_strength=2.9e6&fatigue.slope=3&trip.duration=7200";
    let app = BeamrideApp::from_fragment(frag);
    let report = app.live.report().clone();
    let h = common::harness(app);
    let shows = |text: &str| h.query_all_by_label_contains(text).next().is_some();
    let trip = report.trip.as_ref().unwrap();
    let crit = trip.by_id("crit.stress").unwrap();
    let total = crit.expected_peak_total.unwrap();
    assert!(
        shows(&format!(
            "expected peak tensile stress: {:.3} MPa",
            total * 1e-6
        )),
        "{total}"
    );
    assert!(shows("(limit 2.90 MPa)"));
    // Where: the section of largest static moment, by its position.
    assert!(shows(&format!(
        "at {:.2} m, the section of largest static moment",
        report.critical_section
    )));
    assert!(shows("P(passes the limit in the trip)"));
    let damage = crit.damage.unwrap();
    assert!(shows(&format!("{:.2e} (Dirlik", damage.dirlik_trip)));
    // Two hours of one hour's damage rate.
    assert!((damage.dirlik_trip - 2.0 * damage.dirlik_per_hour).abs() < 1e-12 * damage.dirlik_trip);
}

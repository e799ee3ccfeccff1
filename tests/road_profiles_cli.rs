//! Road profiles through the command line: `beamride road analyse` of the example profiles of
//! `tests/data` and of synthetic roads, against closed forms and the roads' own parameters;
//! and driving on a profile (`--profile`, `[road] profile` in a scenario file).
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use beamride::physics::{golden_car_stroke_gain, moving_average_gain};

use crate::common::{beamride, json};

fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_sinusoids_iri_is_the_golden_cars_closed_form() {
    let r = json(&["road", "analyse", &data("sinusoid_8m.csv"), "--json"]);
    assert_eq!(r["points"], 10001);
    assert!((r["spacing_m"].as_f64().unwrap() - 0.1).abs() < 1e-12);
    // 5 mm at 8 m: the rectified stroke rate of the steady state, through the 3-point average.
    let expected =
        1000.0 * (2.0 / PI) * golden_car_stroke_gain(8.0) * 0.005 * moving_average_gain(8.0, 0.1);
    let sections = r["iri"]["sections"].as_array().unwrap();
    let settled: Vec<f64> = sections[2..]
        .iter()
        .map(|s| s["iri"].as_f64().unwrap())
        .collect();
    let mean = settled.iter().sum::<f64>() / settled.len() as f64;
    assert!(
        (mean / expected - 1.0).abs() < 2e-3,
        "{mean} against {expected}"
    );
    // The RMS of a sinusoid is its amplitude over √2.
    let rms = r["rms_height_m"].as_f64().unwrap();
    assert!((rms / (0.005 / 2f64.sqrt()) - 1.0).abs() < 1e-3, "{rms}");
}

#[test]
fn the_synthetic_example_is_fitted_to_its_grade() {
    let r = json(&["road", "analyse", &data("synthetic_grade_c.csv"), "--json"]);
    let fit = &r["fit"];
    assert_eq!(fit["class"], "C");
    let gd = fit["roughness"].as_f64().unwrap();
    assert!((gd / 256e-6 - 1.0).abs() < 0.1, "{gd}");
    assert!((fit["waviness"].as_f64().unwrap() - 2.0).abs() < 0.1);
    // The scenario's band bounds the fit.
    let narrow = json(&[
        "road",
        "analyse",
        &data("synthetic_grade_c.csv"),
        "--band-min",
        "0.1",
        "--json",
    ]);
    assert!(narrow["fit"]["band"][0].as_f64().unwrap() >= 0.1);
}

#[test]
fn a_road_written_out_analyses_as_the_synthetic_road() {
    let dir = std::env::temp_dir().join(format!("beamride-analyse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("road.csv");
    let out = beamride(&[
        "road",
        "--grade",
        "D",
        "--length",
        "0",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let written = json(&["road", "analyse", file.to_str().unwrap(), "--json"]);
    let synthetic = json(&["road", "analyse", "--grade", "D", "--length", "0", "--json"]);
    assert_eq!(written["points"], synthetic["points"]);
    // The same numbers up to the last bits of the distances as written.
    for key in [
        "/rms_height_m",
        "/iri/overall",
        "/fit/roughness",
        "/fit/waviness",
    ] {
        let (a, b) = (
            written.pointer(key).unwrap().as_f64().unwrap(),
            synthetic.pointer(key).unwrap().as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-9, "{key}: {a} against {b}");
    }
    assert_eq!(synthetic["fit"]["class"], "D");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn out_writes_the_psd_the_bands_and_the_iri_that_the_json_gives() {
    let dir = std::env::temp_dir().join(format!("beamride-analyse-out-{}", std::process::id()));
    let r = json(&[
        "road",
        "analyse",
        &data("joint_and_pothole.csv"),
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    let bands = std::fs::read_to_string(dir.join("road_bands.csv")).unwrap();
    let rows: Vec<&str> = bands.lines().skip(1).collect();
    assert_eq!(rows.len(), r["bands"].as_array().unwrap().len());
    for (row, band) in rows.iter().zip(r["bands"].as_array().unwrap()) {
        let density: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
        assert_eq!(density, band["density"].as_f64().unwrap());
    }
    let iri = std::fs::read_to_string(dir.join("road_iri.csv")).unwrap();
    assert_eq!(
        iri.lines().count() - 1,
        r["iri"]["sections"].as_array().unwrap().len()
    );
    // The PSD's lines integrate to the profile's variance (the window's leakage aside).
    let psd = std::fs::read_to_string(dir.join("road_psd.csv")).unwrap();
    let lines: Vec<(f64, f64)> = psd
        .lines()
        .skip(1)
        .map(|l| {
            let (f, d) = l.split_once(',').unwrap();
            (f.parse().unwrap(), d.parse().unwrap())
        })
        .collect();
    let variance: f64 = lines.iter().map(|(_, d)| d).sum::<f64>() * lines[0].0;
    let rms = r["rms_height_m"].as_f64().unwrap();
    assert!(
        (variance.sqrt() / rms - 1.0).abs() < 0.05,
        "{} against {rms}",
        variance.sqrt()
    );
    for (svg, words) in [("road_psd.svg", "Gd(n)"), ("road_iri.svg", "IRI (m/km)")] {
        let text = std::fs::read_to_string(dir.join(svg)).unwrap();
        assert!(text.contains("<svg") && text.contains(words), "{svg}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_profile_fails_with_its_file_and_line() {
    let dir = std::env::temp_dir().join(format!("beamride-analyse-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.csv");
    std::fs::write(&file, "distance_m,elevation_mm\n0,1\n1,2\n1,3\n").unwrap();
    let out = beamride(&["road", "analyse", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.csv, line 4") && err.contains("does not increase"),
        "{err}"
    );
    // A synthetic road's length has a range.
    let out = beamride(&["road", "analyse", "--length", "-5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--length"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_scenario_file_names_its_profile_beside_it_and_the_flag_from_here() {
    let dir = std::env::temp_dir().join(format!("beamride-profile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(data("synthetic_grade_c.csv"), dir.join("road.csv")).unwrap();
    let scenario = dir.join("scenario.toml");
    std::fs::write(&scenario, "[road]\nprofile = \"road.csv\"\n").unwrap();
    let from_file = json(&["rms", "--scenario", scenario.to_str().unwrap(), "--json"]);
    let from_flag = json(&["rms", "--profile", &data("synthetic_grade_c.csv"), "--json"]);
    let synthetic = json(&["rms", "--grade", "C", "--seed", "2", "--json"]);
    let rms = |r: &serde_json::Value, id: &str| {
        r["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == id)
            .unwrap()["rms"]
            .as_f64()
            .unwrap()
    };
    for id in ["p1.disp", "p3.acc", "tyre2.force", "crit.stress"] {
        assert_eq!(rms(&from_file, id), rms(&from_flag, id), "{id}");
        // The example is the grade C road of seed 2 at every fourth grid point, in µm: its
        // Welch PSD, of seven 227 m segments, gives the synthetic road's RMS within the
        // estimate's scatter of a few per cent.
        let relative = rms(&from_flag, id) / rms(&synthetic, id) - 1.0;
        assert!(relative.abs() < 0.05, "{id}: {relative:+.4}");
    }
    // The report says which PSD it used, and a time run that the profile repeats.
    let kinds: Vec<&str> = from_flag["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap())
        .collect();
    assert!(kinds.contains(&"measured_road"), "{kinds:?}");
    let timed = json(&[
        "rms",
        "--profile",
        &data("synthetic_grade_c.csv"),
        "--method",
        "newmark",
        "--duration",
        "150",
        "--json",
    ]);
    let repeats = timed["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["kind"] == "profile_repeats")
        .unwrap();
    assert!(
        repeats["message"].as_str().unwrap().contains("1.9 times"),
        "{repeats}"
    );
    // A file that is not there is named.
    std::fs::write(&scenario, "[road]\nprofile = \"missing.csv\"\n").unwrap();
    let out = beamride(&["rms", "--scenario", scenario.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("missing.csv"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_route_from_flags_or_a_file_sums_its_legs() {
    let flags = json(&[
        "trip",
        "--leg",
        "name=city,grade=C,speed=10,distance=40e3",
        "--leg",
        "name=site,grade=E,speed=5,duration=1800",
        "--sn-curve",
        "3,71e6,2e6",
        "--json",
    ]);
    let route = &flags["route"];
    assert_eq!(route["legs"].as_array().unwrap().len(), 2);
    assert!((route["distance"].as_f64().unwrap() - (40e3 + 5.0 * 1800.0)).abs() < 1e-6);
    // Each leg alone is `beamride trip` of that road, speed and length.
    let city = json(&[
        "trip",
        "--grade",
        "C",
        "--speed",
        "10",
        "--trip-distance",
        "40e3",
        "--sn-curve",
        "3,71e6,2e6",
        "--json",
    ]);
    let site = json(&[
        "trip",
        "--grade",
        "E",
        "--speed",
        "5",
        "--trip-duration",
        "1800",
        "--sn-curve",
        "3,71e6,2e6",
        "--json",
    ]);
    let damage = |r: &serde_json::Value| {
        r["trip"]["channels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == "crit.stress")
            .unwrap()["damage"]["dirlik_trip"]
            .as_f64()
            .unwrap()
    };
    let total = route["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == "crit.stress")
        .unwrap()["damage"]["dirlik"]
        .as_f64()
        .unwrap();
    let sum = damage(&city) + damage(&site);
    assert!((total / sum - 1.0).abs() < 1e-12, "{total} against {sum}");

    // The same route from a file, with the page and its figure.
    let dir = std::env::temp_dir().join(format!("beamride-route-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("route.toml");
    std::fs::write(
        &file,
        "[[route]]\nname = \"city\"\ngrade = \"C\"\nspeed = 10.0\ndistance = 40e3\n\n\
         [[route]]\nname = \"site\"\ngrade = \"E\"\nspeed = 5.0\nduration = 1800.0\n",
    )
    .unwrap();
    let out = dir.join("out");
    let from_file = json(&[
        "trip",
        "--route",
        file.to_str().unwrap(),
        "--sn-curve",
        "3,71e6,2e6",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(from_file["route"], flags["route"]);
    let page = std::fs::read_to_string(out.join("trip.md")).unwrap();
    assert!(page.contains("| city | grade C | 10 |") && page.contains("share of damage"));
    let svg = std::fs::read_to_string(out.join("route.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("site"));
    // A leg of no length, and a file without legs, are named.
    let bad = beamride(&["trip", "--leg", "grade=C,speed=10,distance=0"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("route.0.distance"));
    std::fs::write(&file, "[road]\ngrade = \"C\"\n").unwrap();
    let none = beamride(&["trip", "--route", file.to_str().unwrap()]);
    assert_eq!(none.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&none.stderr).contains("no [[route]] legs"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_route_is_driven_in_order_on_one_road_in_the_time_domain() {
    let dir = std::env::temp_dir().join(format!("beamride-route-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("route.csv");
    let legs = [
        "--leg",
        "name=yard,grade=B,speed=5,distance=400",
        "--leg",
        "name=road,grade=C,speed=15,distance=800",
    ];
    let mut args = vec!["simulate", "--dt", "0.004", "--out"];
    args.push(csv.to_str().unwrap());
    args.extend(legs);
    let out = beamride(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut rows = text.lines();
    let header: Vec<&str> = rows.next().unwrap().split(',').collect();
    assert_eq!(
        header[..5],
        ["t_s", "leg", "position_m", "speed_m_s", "road_front_m"]
    );
    let rows: Vec<Vec<&str>> = rows.map(|r| r.split(',').collect()).collect();
    let number = |r: &[&str], i: usize| r[i].parse::<f64>().unwrap();
    // The legs in order; the truck moves on at the speed it says; from 5 to 15 m/s.
    let first_road = rows.iter().position(|r| r[1] == "road").unwrap();
    assert!(rows[..first_road].iter().all(|r| r[1] == "yard"));
    assert!(rows[first_road..].iter().all(|r| r[1] == "road"));
    assert_eq!(number(&rows[0], 3), 5.0);
    assert_eq!(number(rows.last().unwrap(), 3), 15.0);
    for pair in rows.windows(2) {
        let (dt, dx) = (
            number(&pair[1], 0) - number(&pair[0], 0),
            number(&pair[1], 2) - number(&pair[0], 2),
        );
        let (v0, v1) = (number(&pair[0], 3), number(&pair[1], 3));
        assert!(dx > 0.0 && v1 >= v0 - 1e-9);
        assert!(
            (dx - dt * v0).abs() <= 1e-3 + dt * (v1 - v0),
            "{dx} in {dt} s at {v0}"
        );
    }
    // It arrives at the route's end, 1.2 km, within a step.
    let end = number(rows.last().unwrap(), 2);
    assert!((end - 1200.0).abs() < 15.0 * 0.004 + 1e-3, "{end}");

    // `trip --time-run`: the legs and the zone between them, each leg's RMS beside the exact.
    let mut args = vec!["trip", "--dt", "0.004", "--time-run", "--json"];
    args.extend(legs);
    let r = json(&args);
    let parts = r["time_run"]["parts"].as_array().unwrap();
    let names: Vec<&str> = parts.iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["yard", "yard → road", "road"]);
    let rows_time = number(rows.last().unwrap(), 0);
    let time: f64 = parts.iter().map(|p| p["time"].as_f64().unwrap()).sum();
    assert!(
        (time - rows_time).abs() < 1e-5,
        "{time} against {rows_time}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

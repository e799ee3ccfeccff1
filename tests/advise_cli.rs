//! `beamride advise` through the command line: its recommended design re-judged by the ordinary
//! `trip` command, the grid it writes, a two-variable map found at the known symmetric answer,
//! and a question with no feasible answer failing with its nearest miss.
#![allow(clippy::unwrap_used)]

use serde_json::Value;

use crate::common::{beamride, json};

/// The channel `id` of a trip report's JSON.
fn channel<'a>(trip: &'a Value, id: &str) -> &'a Value {
    trip["trip"]["channels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap()
}

const CLEARANCE: [&str; 7] = [
    "advise",
    "--vary",
    "brace-stiffness=1.8e5..5.6e5:9",
    "--minimise",
    "total:brace2.force",
    "--limit",
    "peak:p1.rel_disp<=0.1",
];

#[test]
fn the_advised_braces_keep_the_clearance_by_the_trip_command() {
    let dir = std::env::temp_dir().join(format!("beamride-advise-{}", std::process::id()));
    let mut args = CLEARANCE.to_vec();
    let out = dir.to_str().unwrap();
    args.extend(["--json", "--sensitivity", "--out", out]);
    let answer = json(&args);
    let advice = &answer["advice"];
    let k = advice["best"]["values"][0].as_f64().unwrap();
    let force = advice["best"]["objective"].as_f64().unwrap();
    // Softer braces carry less force until the beam moves 0.1 m against the bed: the optimum is
    // on the limit, between grid designs (no grid design is there).
    let trip = json(&["trip", "--brace-stiffness", &format!("{k:e}"), "--json"]);
    // The design it writes out is that design.
    let advised = dir.join("advised.toml");
    let again = json(&["trip", "--scenario", advised.to_str().unwrap(), "--json"]);
    assert_eq!(
        channel(&again, "p1.rel_disp"),
        channel(&trip, "p1.rel_disp")
    );
    let rel = channel(&trip, "p1.rel_disp")["expected_peak"]
        .as_f64()
        .unwrap();
    let total = channel(&trip, "brace2.force")["expected_peak_total"]
        .as_f64()
        .unwrap();
    // To the spectral integral's tolerance on an RMS (5e-5): the advisor integrates only the
    // channels its criteria read, the trip report all of them, on panels refined for those.
    assert!(rel <= 0.1 * (1.0 + 5e-5) && rel > 0.0999, "{rel}");
    assert!(
        (total / force - 1.0).abs() < 5e-5,
        "{total} against {force}"
    );
    // Every grid design beats it only by breaking the limit.
    for p in advice["grid"].as_array().unwrap() {
        if p["objective"].as_f64().unwrap() < force {
            assert_eq!(p["feasible"], false, "{p}");
        }
    }
    let csv = std::fs::read_to_string(dir.join("advise.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 1 + 9);
    assert!(
        rows[0].starts_with("brace_stiffness_n_per_m,objective_total:brace2.force"),
        "{}",
        rows[0]
    );
    let svg = std::fs::read_to_string(dir.join("advise.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("</svg>"));
    // The sensitivity: nine inputs at two ends, as CSV (and a tornado) too.
    let rows = answer["sensitivity"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9);
    let table = std::fs::read_to_string(dir.join("sensitivity.csv")).unwrap();
    assert_eq!(table.lines().count(), 1 + 1 + 18);
    let tornado = std::fs::read_to_string(dir.join("tornado.svg")).unwrap();
    assert!(tornado.contains("suspension stiffness"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn two_free_supports_find_the_symmetric_least_moment() {
    // Each support free on its own half: the least largest moment is symmetric, (√2 − 1)/2·L
    // from each end, found on the 2-D map.
    let r = json(&[
        "advise",
        "--vary",
        "rear-position=0.5..3.5:7",
        "--vary",
        "front-position=5..8:7",
        "--minimise",
        "static-moment",
        "--json",
    ]);
    let l = r["scenario"]["beam"]["length"].as_f64().unwrap();
    let best = &r["advice"]["best"]["values"];
    let (rear, front) = (best[0].as_f64().unwrap() / l, best[1].as_f64().unwrap() / l);
    let known = (2f64.sqrt() - 1.0) / 2.0;
    assert!((rear - known).abs() < 1e-3, "{rear}");
    assert!((1.0 - front - known).abs() < 1e-3, "{front}");
    assert_eq!(r["advice"]["grid"].as_array().unwrap().len(), 49);
}

#[test]
fn no_feasible_design_fails_with_its_nearest_miss() {
    let mut args = CLEARANCE.to_vec();
    args[6] = "peak:p1.rel_disp<=1e-3";
    let out = beamride(&args);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no feasible design") && err.contains("brace-stiffness = 560,000 N/m"),
        "{err}"
    );
    let out = beamride(&[
        "advise",
        "--vary",
        "brace-stiffness=-1..5",
        "--minimise",
        "stress",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("brace-stiffness"), "{err}");
}

#[test]
fn modes_names_the_modal_damping_of_each_free_beam_mode() {
    let r = json(&[
        "modes",
        "--damping-model",
        "modal",
        "--elements",
        "16",
        "--json",
    ]);
    let d = &r["beam_damping"];
    assert_eq!(d["model"], "modal");
    let modes = d["modes"].as_array().unwrap();
    // 2·17 DOFs less the two rigid-body modes.
    assert_eq!(modes.len(), 32);
    assert!(modes.iter().all(|m| m["damping_ratio"] == 0.02));
    // The free-free beam's first bending mode, (4.7300 / L)²·√(EI/ρA)/2π.
    let (l, ei, rho_a) = (8.66f64, 3.0e7f64, 230.95f64);
    let exact =
        4.730_040_745f64.powi(2) / (2.0 * std::f64::consts::PI * l * l) * (ei / rho_a).sqrt();
    let f1 = modes[0]["frequency_hz"].as_f64().unwrap();
    assert!((f1 / exact - 1.0).abs() < 1e-4, "{f1} against {exact}");
    // The paper's model keeps its output as it was: no such key.
    assert!(json(&["modes", "--json"]).get("beam_damping").is_none());
    let bad = beamride(&["modes", "--damping-model", "viscous"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("relative-rayleigh"));
}

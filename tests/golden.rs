//! Golden outputs: what the CLI and the app printed before the structural step that named the
//! result channels and made the axles and points lists (`tests/golden/expected/`, written by the
//! commit before that step). Every value that was there must still be there, equal to 1e-12
//! relative; new keys and columns may be added.
//!
//! One exception, measured rather than assumed: the spectral solver's complex modes come from
//! faer, which picks SIMD kernels at run time (AVX2, AVX-512, …), so on a machine whose SIMD
//! level differs from the one that wrote the fixtures the spectral values agree only to the
//! rounding those kernels amplify (1e-10 to 5e-8 relative, the size the browser test sees
//! between native and wasm). `meta.json` records the writer's SIMD level; the looser tolerance
//! applies only when it differs from this machine's.
//!
//! The scenario each output echoes changed shape on purpose in that step (the two axles became
//! the list `vehicle.axles`): the old echo is read back through the scenario reader, which still
//! takes the two-axle form, and must then equal the new echo field for field.
//!
//! `BEAMRIDE_BLESS=1 cargo test --test cli golden` rewrites the fixtures (only ever on the commit
//! before a step whose outputs must not change).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

/// Same machine: every value to this relative tolerance.
const TOLERANCE: f64 = 1e-12;
/// Values downstream of faer's eigen-decomposition on a machine with other SIMD kernels.
const CROSS_MACHINE_TOLERANCE: f64 = 1e-6;
/// `Φ(−static/σ)` far in the tail multiplies a relative change of σ by `(static/σ)²`.
const TAIL_FACTOR: f64 = 1e4;

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn blessing() -> bool {
    std::env::var_os("BEAMRIDE_BLESS").is_some()
}

/// The SIMD level faer's run-time dispatch sees on this machine.
fn simd_level() -> String {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return "x86_64-avx512".into();
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            return "x86_64-avx2-fma".into();
        }
        "x86_64-baseline".into()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        std::env::consts::ARCH.into()
    }
}

fn tolerance() -> f64 {
    let meta = golden_dir().join("expected/meta.json");
    let text = std::fs::read_to_string(&meta).expect("tests/golden/expected/meta.json");
    let meta: Value = serde_json::from_str(&text).unwrap();
    if meta["simd_level"].as_str() == Some(simd_level().as_str()) {
        TOLERANCE
    } else {
        CROSS_MACHINE_TOLERANCE
    }
}

fn beamride(args: &[String]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_beamride"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "beamride {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn scenario(name: &str) -> String {
    golden_dir()
        .join("scenarios")
        .join(format!("{name}.toml"))
        .to_string_lossy()
        .into_owned()
}

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| (*s).to_owned()).collect()
}

/// Whether two numbers agree to `tol` relative (of the larger magnitude).
fn close(a: f64, b: f64, tol: f64) -> bool {
    if a == b {
        return true;
    }
    let scale = a.abs().max(b.abs());
    (a - b).abs() <= tol * scale
}

fn tol_for(path: &str, tol: f64) -> f64 {
    let tail = ["separation_probability", "p_tension", "p_contact_loss"];
    if tail.iter().any(|t| path.ends_with(t)) {
        tol * TAIL_FACTOR
    } else {
        tol
    }
}

/// `value` without its `null`s (TOML has none: an absent field is `None`).
fn without_nulls(value: &Value) -> Value {
    match value {
        Value::Object(m) => Value::Object(
            m.iter()
                .filter(|(_, v)| !v.is_null())
                .map(|(k, v)| (k.clone(), without_nulls(v)))
                .collect(),
        ),
        Value::Array(a) => Value::Array(a.iter().map(without_nulls).collect()),
        other => other.clone(),
    }
}

/// An echoed scenario of the fixtures as today's reader reads it, with the points `--point`
/// added (they are part of the scenario now, and were not echoed before), echoed again.
fn upgrade_scenario(old: &Value, points: &[f64]) -> Value {
    let table: toml::Table = toml::Table::try_from(without_nulls(old)).unwrap();
    let text = toml::to_string(&table).unwrap();
    let mut scenario = beamride::physics::Scenario::parse_toml(&text).unwrap();
    scenario.add_points(points);
    serde_json::to_value(&scenario).unwrap()
}

/// The fixture with every echoed scenario upgraded (see the module comment).
fn upgraded(mut old: Value, points: &[f64]) -> Value {
    let upgrade = |v: &mut Value| {
        if let Some(s) = v.get_mut("scenario")
            && s.get("vehicle").is_some()
        {
            *s = upgrade_scenario(s, points);
        }
    };
    upgrade(&mut old);
    if let Some(state) = old.get_mut("state") {
        upgrade(state);
    }
    old
}

/// Every value of `old` is in `new` and agrees; `new` may hold more keys.
fn compare_json(old: &Value, new: &Value, path: &str, tol: f64, errors: &mut Vec<String>) {
    match (old, new) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if !close(a, b, tol_for(path, tol)) {
                errors.push(format!("{path}: was {a:e}, now {b:e}"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                errors.push(format!("{path}: {} entries, now {}", a.len(), b.len()));
                return;
            }
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare_json(x, y, &format!("{path}[{i}]"), tol, errors);
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            for (k, x) in a {
                match b.get(k) {
                    Some(y) => compare_json(x, y, &format!("{path}.{k}"), tol, errors),
                    None => errors.push(format!("{path}.{k}: missing now")),
                }
            }
        }
        (a, b) if a == b => {}
        (a, b) => errors.push(format!("{path}: was {a}, now {b}")),
    }
}

/// Every column of `old` is in `new` (by header name), row by row; numbers agree, text equals.
fn compare_csv(old: &str, new: &str, what: &str, tol: f64, errors: &mut Vec<String>) {
    let table = |t: &str| -> (Vec<String>, Vec<Vec<String>>) {
        let mut r = csv::Reader::from_reader(t.as_bytes());
        let header = r.headers().unwrap().iter().map(String::from).collect();
        let rows = r
            .records()
            .map(|rec| rec.unwrap().iter().map(String::from).collect())
            .collect();
        (header, rows)
    };
    let (oh, orows) = table(old);
    let (nh, nrows) = table(new);
    if orows.len() != nrows.len() {
        errors.push(format!("{what}: {} rows, now {}", orows.len(), nrows.len()));
        return;
    }
    for (c, name) in oh.iter().enumerate() {
        let Some(nc) = nh.iter().position(|h| h == name) else {
            errors.push(format!("{what}: column {name} missing now"));
            continue;
        };
        for (r, (orow, nrow)) in orows.iter().zip(&nrows).enumerate() {
            let (a, b) = (&orow[c], &nrow[nc]);
            let same = match (a.parse::<f64>(), b.parse::<f64>()) {
                (Ok(x), Ok(y)) => close(x, y, tol_for(name, tol)),
                _ => a == b,
            };
            if !same {
                errors.push(format!("{what} row {r} {name}: was {a}, now {b}"));
            }
        }
    }
}

/// A command whose stdout is one JSON object.
struct JsonCase {
    name: &'static str,
    args: Vec<String>,
}

fn json_cases() -> Vec<JsonCase> {
    let mut cases = vec![
        JsonCase {
            name: "rms_default",
            args: args(&["rms", "--json"]),
        },
        JsonCase {
            name: "rms_extra_points",
            args: args(&["rms", "--json", "--point", "1.5", "--point", "6"]),
        },
        JsonCase {
            name: "rms_newmark_default",
            args: args(&["rms", "--json", "--method", "newmark"]),
        },
        JsonCase {
            name: "modes_default",
            args: args(&["modes", "--json"]),
        },
        JsonCase {
            name: "modes_seven_elements",
            args: args(&[
                "modes",
                "--json",
                "--elements",
                "7",
                "--brace-stiffness",
                "3e6",
            ]),
        },
        // The fixture is the shortest road (period 10/nmin), which `road` printed by default
        // then; its default is now the time runs' road (one road per scenario, issue 9), and
        // the shortest is asked for with `--length 0`. Same road, same values.
        JsonCase {
            name: "road_default",
            args: args(&["road", "--json", "--length", "0"]),
        },
        JsonCase {
            name: "road_seed7_grade_d",
            args: args(&[
                "road", "--json", "--seed", "7", "--grade", "D", "--length", "2000",
            ]),
        },
        JsonCase {
            name: "contact_length_default",
            args: args(&["contact-length", "--json"]),
        },
    ];
    for s in ["grade_d_point", "braces_apart", "tyre_data"] {
        cases.push(JsonCase {
            name: s,
            args: vec![
                "rms".into(),
                "--json".into(),
                "--scenario".into(),
                scenario(s),
            ],
        });
    }
    for s in ["fine_beam_newmark", "bump_newmark"] {
        cases.push(JsonCase {
            name: s,
            args: vec![
                "rms".into(),
                "--json".into(),
                "--method".into(),
                "newmark".into(),
                "--scenario".into(),
                scenario(s),
            ],
        });
    }
    cases
}

/// A command that writes CSV files into `--out DIR` (or `--out FILE`).
struct FileCase {
    name: &'static str,
    args: Vec<String>,
    /// Whether `--out` names a file (simulate) rather than a folder.
    file: bool,
}

fn file_cases() -> Vec<FileCase> {
    let mut cases: Vec<FileCase> = ["brace-stiffness", "speed", "grade", "contact-length"]
        .into_iter()
        .map(|s| FileCase {
            name: s,
            args: args(&["study", s]),
            file: false,
        })
        .collect();
    cases.push(FileCase {
        name: "speed-newmark",
        args: args(&[
            "study",
            "speed",
            "--method",
            "newmark",
            "--from",
            "5",
            "--to",
            "15",
            "--steps",
            "3",
            "--duration",
            "20",
            "--warm-up",
            "5",
        ]),
        file: false,
    });
    cases.push(FileCase {
        name: "paper",
        args: args(&["paper"]),
        file: false,
    });
    cases.push(FileCase {
        name: "simulate",
        args: vec![
            "simulate".into(),
            "--scenario".into(),
            scenario("bump_newmark"),
        ],
        file: true,
    });
    cases
}

fn expected(name: &str) -> PathBuf {
    golden_dir().join("expected").join(name)
}

#[test]
fn json_outputs_are_unchanged() {
    let tol = if blessing() { 0.0 } else { tolerance() };
    let mut errors = Vec::new();
    for case in json_cases() {
        let out = beamride(&case.args);
        let new: Value = serde_json::from_slice(&out).unwrap();
        let path = expected(&format!("{}.json", case.name));
        if blessing() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, serde_json::to_string_pretty(&new).unwrap()).unwrap();
            continue;
        }
        let old: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let points: Vec<f64> = case
            .args
            .windows(2)
            .filter(|w| w[0] == "--point")
            .map(|w| w[1].parse().unwrap())
            .collect();
        compare_json(&upgraded(old, &points), &new, case.name, tol, &mut errors);
    }
    if blessing() {
        let meta = serde_json::json!({ "simd_level": simd_level() });
        std::fs::write(expected("meta.json"), meta.to_string()).unwrap();
    }
    assert!(
        errors.is_empty(),
        "{} differences:\n{}",
        errors.len(),
        errors.join("\n")
    );
}

#[test]
fn csv_outputs_are_unchanged() {
    let tol = if blessing() { 0.0 } else { tolerance() };
    let mut errors = Vec::new();
    for case in file_cases() {
        let dir = std::env::temp_dir().join(format!(
            "beamride-golden-{}-{}",
            case.name,
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let out = if case.file {
            dir.join(format!("{}.csv", case.name))
        } else {
            dir.clone()
        };
        let mut a = case.args.clone();
        a.extend(["--out".into(), out.to_string_lossy().into_owned()]);
        beamride(&a);
        let mut written: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "csv"))
            .collect();
        written.sort();
        let target = expected(case.name);
        if blessing() {
            std::fs::create_dir_all(&target).unwrap();
            for p in &written {
                std::fs::copy(p, target.join(p.file_name().unwrap())).unwrap();
            }
        } else {
            let mut old: Vec<PathBuf> = std::fs::read_dir(&target)
                .unwrap()
                .map(|e| e.unwrap().path())
                .collect();
            old.sort();
            for o in old {
                let file = o.file_name().unwrap();
                let n = dir.join(file);
                let what = format!("{}/{}", case.name, file.to_string_lossy());
                match std::fs::read_to_string(&n) {
                    Ok(new) => compare_csv(
                        &std::fs::read_to_string(&o).unwrap(),
                        &new,
                        &what,
                        tol,
                        &mut errors,
                    ),
                    Err(_) => errors.push(format!("{what}: not written now")),
                }
            }
        }
        std::fs::remove_dir_all(&dir).ok();
    }
    assert!(
        errors.is_empty(),
        "{} differences:\n{}",
        errors.len(),
        errors.join("\n")
    );
}

/// The state the web page exports (`beamride_state()`), for the browser test's links.
#[test]
fn app_exported_state_is_unchanged() {
    let tol = if blessing() { 0.0 } else { tolerance() };
    let cases = [
        ("app_defaults", ""),
        ("app_grade_d", "speed=20&grade=D&k=3e7&contact=point&nel=6"),
        (
            "app_braces_apart",
            "k1=2e6&k2=5e8&lc=0.3&vehicle.front.tyre_stiffness=4e6&seed=7",
        ),
    ];
    let mut errors = Vec::new();
    for (name, fragment) in cases {
        let _app = beamride::app::BeamrideApp::from_fragment(fragment);
        let new: Value = serde_json::from_str(&beamride::app::exports::state()).unwrap();
        let road: Value = serde_json::from_str(&beamride::app::exports::road()).unwrap();
        let new = serde_json::json!({ "state": new, "road": road });
        let path = expected(&format!("{name}.json"));
        if blessing() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, serde_json::to_string_pretty(&new).unwrap()).unwrap();
            continue;
        }
        let old: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        compare_json(&upgraded(old, &[]), &new, name, tol, &mut errors);
    }
    assert!(
        errors.is_empty(),
        "{} differences:\n{}",
        errors.len(),
        errors.join("\n")
    );
}

//! Property tests: any valid scenario gives finite, non-negative results; invalid ones errors.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use beamride::physics::{ContactModel, Model, RoadClass, Scenario, ScenarioError, spectral_report};
use proptest::prelude::*;

fn scenario() -> impl Strategy<Value = Scenario> {
    (
        (0.5f64..40.0, 0usize..8, prop::bool::ANY, 0.0f64..0.5),
        (5.0f64..10.0, 1usize..9),
        (0.05f64..0.45, 0.55f64..0.95),
        (
            1e5f64.ln()..1e10f64.ln(),
            1e5f64.ln()..1e10f64.ln(),
            0.0f64..1e4,
        ),
        (1e6f64..1e8, 1e4f64..1e5),
    )
        .prop_map(|(road, beam, braces, stiff, beam_props)| {
            let mut s = Scenario::default();
            s.run.speed = road.0;
            s.road.grade = RoadClass::ALL[road.1];
            s.contact.model = if road.2 {
                ContactModel::Patch
            } else {
                ContactModel::Point
            };
            s.contact.length = road.3.min(s.contact.max_length());
            s.beam.length = beam.0;
            s.beam.elements = beam.1;
            s.braces.rear.beam_position = braces.0 * beam.0;
            s.braces.front.beam_position = braces.1 * beam.0;
            s.braces.front.stiffness = stiff.0.exp();
            s.braces.rear.stiffness = stiff.1.exp();
            s.braces.front.damping = stiff.2;
            s.beam.flexural_rigidity = beam_props.0;
            s.beam.mass_per_length = beam_props.1 / 100.0;
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn valid_scenarios_give_finite_results(s in scenario()) {
        prop_assert!(s.validate().is_ok(), "{:?}", s.validate());
        let model = Model::new(&s).unwrap();
        let report = spectral_report(&model).unwrap();
        prop_assert_eq!(report.points.len(), 3);
        prop_assert_eq!(report.channels.len(), model.channels().len());
        for c in &report.channels {
            prop_assert!(c.rms.is_finite() && c.rms >= 0.0, "{}: {}", c.id, c.rms);
        }
        prop_assert!(report.relative_error().unwrap() <= 1e-3);
        let freqs = model.structure.modes().unwrap().frequencies_hz();
        prop_assert!(freqs.iter().all(|f| f.is_finite() && *f > 0.0));
    }

    #[test]
    fn any_bad_number_is_an_error_naming_its_field(
        which in 0usize..8,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(-1.0), Just(0.0)],
    ) {
        let mut s = Scenario::default();
        let field = match which {
            0 => { s.beam.length = bad; "beam.length" }
            1 => { s.beam.flexural_rigidity = bad; "beam.flexural_rigidity" }
            2 => { s.braces.front.stiffness = bad; "braces.front.stiffness" }
            3 => { s.vehicle.body_mass = bad; "vehicle.body_mass" }
            4 => { s.vehicle.axles[1].tyre_stiffness = bad; "vehicle.axles.1.tyre_stiffness" }
            5 => { s.run.speed = bad; "run.speed" }
            6 => { s.road.band_max = bad; "road.band_max" }
            _ => { s.contact.tyre_radius = bad; "contact.tyre_radius" }
        };
        let err = Model::new(&s).unwrap_err();
        let named = match &err {
            ScenarioError::OutOfRange { field: f, .. } | ScenarioError::Inconsistent { field: f, .. } => f.as_str(),
            other => panic!("unexpected {other}"),
        };
        // A bad beam length also moves the brace range; either field names the problem.
        prop_assert!(named == field || (which == 0 && named.starts_with("braces.")) || (which == 6 && named == "road.band_min"),
            "{field}: got {err}");
        prop_assert!(err.to_string().contains(named));
    }

    #[test]
    fn toml_round_trips(s in scenario()) {
        let text = s.to_toml();
        let back = Scenario::from_toml(&text).unwrap();
        prop_assert_eq!(back, s);
    }
}

/// Masses and stiffnesses far outside any truck's (1e20 kg/m, 1e-308 kg) are errors naming the
/// field; at the edges of the accepted ranges, one at a time, the model builds and solves, or
/// names the field: it never ends in an unnamed numerical failure.
#[test]
fn extreme_masses_and_stiffnesses_are_named() {
    type Set = fn(&mut Scenario, f64);
    let fields: [(&str, Set, f64, f64); 9] = [
        (
            "beam.mass_per_length",
            |s, x| s.beam.mass_per_length = x,
            0.01,
            1e6,
        ),
        (
            "beam.flexural_rigidity",
            |s, x| s.beam.flexural_rigidity = x,
            1.0,
            1e13,
        ),
        (
            "vehicle.body_mass",
            |s, x| s.vehicle.body_mass = x,
            1.0,
            1e7,
        ),
        (
            "vehicle.body_pitch_inertia",
            |s, x| s.vehicle.body_pitch_inertia = x,
            1.0,
            1e10,
        ),
        (
            "vehicle.axles.0.mass",
            |s, x| s.vehicle.axles[0].mass = x,
            0.1,
            1e6,
        ),
        (
            "vehicle.axles.1.suspension_stiffness",
            |s, x| s.vehicle.axles[1].suspension_stiffness = x,
            1.0,
            1e14,
        ),
        (
            "vehicle.axles.0.tyre_stiffness",
            |s, x| s.vehicle.axles[0].tyre_stiffness = x,
            1.0,
            1e14,
        ),
        (
            "braces.rear.stiffness",
            |s, x| s.braces.rear.stiffness = x,
            1.0,
            1e14,
        ),
        ("beam.length", |s, x| s.beam.length = x, 0.1, 200.0),
    ];
    for (field, set, lo, hi) in fields {
        for bad in [1e-308, 1e20, lo * 0.5, hi * 2.0] {
            let mut s = Scenario::default();
            set(&mut s, bad);
            let err = Model::new(&s).unwrap_err();
            let named = match &err {
                ScenarioError::OutOfRange { field: f, .. }
                | ScenarioError::Inconsistent { field: f, .. } => f.as_str(),
                other => panic!("{field} = {bad:e}: unnamed {other}"),
            };
            // A short beam moves the braces off it: that names the braces.
            assert!(
                named == field || (field == "beam.length" && named.starts_with("braces.")),
                "{field} = {bad:e}: {err}"
            );
        }
        for edge in [lo, hi] {
            let mut s = Scenario::default();
            set(&mut s, edge);
            match Model::new(&s).and_then(|m| spectral_report(&m)) {
                Ok(r) => assert!(
                    r.channels.iter().all(|c| c.rms.is_finite()),
                    "{field} = {edge:e}"
                ),
                Err(ScenarioError::Numerical(e)) => panic!("{field} = {edge:e}: unnamed {e}"),
                Err(_) => {}
            }
        }
    }
}

/// Every TOML example of the README is a valid scenario (so the README stays true).
#[test]
fn the_readmes_scenario_examples_are_valid() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let blocks: Vec<&str> = readme
        .split("```toml\n")
        .skip(1)
        .filter_map(|b| b.split("```").next())
        .collect();
    assert!(blocks.len() >= 4, "{} TOML blocks", blocks.len());
    for b in blocks {
        let s = Scenario::from_toml(b).unwrap_or_else(|e| panic!("{e}\n{b}"));
        Model::new(&s).unwrap_or_else(|e| panic!("{e}\n{b}"));
    }
}

/// Keys a link may hold (short ones, dotted fields, list entries, playback and presentation),
/// some misspelt, for the fragment parser's property test.
const LINK_KEYS: [&str; 25] = [
    "speed",
    "grade",
    "contact",
    "lc",
    "k",
    "k1",
    "k2",
    "nel",
    "seed",
    "rate",
    "ex",
    "bend",
    "view",
    "tab",
    "theme",
    "scale",
    "full",
    "run.nonlinear",
    "straps.0.pretension",
    "vehicle.axles.2.mass",
    "points.1.x",
    "beam.sectionx",
    "vehicle",
    "vehicle.trailers.0.mass",
    "braces.rear.body",
];

fn link_value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| format!("{x}")),
        (-1e3f64..1e12).prop_map(|x| format!("{x:e}")),
        "[A-Za-z]{1,6}",
        "[%&=#.0-9a-z]{0,8}",
        "\\PC{0,12}",
        prop::sample::select(vec![
            "tractor-semitrailer",
            "tractor-dolly",
            "rigid-tandem",
            "dolly"
        ])
        .prop_map(str::to_owned),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// Any link, well formed or not: a valid scenario or an error, never a panic; a link that
    /// reads gives a scenario that validates and writes back to a link that reads the same.
    #[test]
    fn any_link_is_a_scenario_or_an_error(
        pairs in prop::collection::vec((prop::sample::select(LINK_KEYS.to_vec()), link_value()), 0..6),
        noise in "\\PC{0,16}",
        with_noise in any::<bool>(),
    ) {
        let mut link: String = pairs
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect::<Vec<_>>()
            .join("&");
        if with_noise {
            link.push_str(&noise);
        }
        // Both readings get the fragment as the browser hands it over, '#' and all; a link
        // that itself begins with '#' then has that '#' as part of its first entry.
        let fragment = format!("#{link}");
        let strict = beamride::app::fragment::from_fragment(&fragment);
        if let Ok(state) = &strict {
            prop_assert!(state.scenario.validate().is_ok());
            let again = beamride::app::fragment::to_fragment(state);
            let back = beamride::app::fragment::from_fragment(&again).unwrap();
            prop_assert_eq!(&back.scenario, &state.scenario);
        }
        // Read leniently, the same link is always a valid scenario: the strict reading's
        // when that succeeds, else with at least one entry left out and named; what it
        // applied writes back to a link that reads strictly.
        let reading = beamride::app::fragment::read_fragment(&fragment);
        prop_assert!(reading.state.scenario.validate().is_ok());
        // Every entry is applied or left out, once.
        let entries = link.split('&').filter(|e| !e.is_empty());
        prop_assert_eq!(reading.applied + reading.left_out.len(), entries.count());
        match &strict {
            Ok(state) => {
                prop_assert_eq!(&reading.state, state);
                prop_assert!(reading.left_out.is_empty());
            }
            Err(_) => prop_assert!(reading.message().is_some()),
        }
        let again = beamride::app::fragment::to_fragment(&reading.state);
        let back = beamride::app::fragment::from_fragment(&again).unwrap();
        prop_assert_eq!(back.scenario, reading.state.scenario);
    }

    /// Any TOML text, arbitrary or a valid scenario with one line replaced by arbitrary text: a
    /// scenario that validates, or an error; never a panic.
    #[test]
    fn any_toml_is_a_scenario_or_an_error(
        text in "\\PC{0,200}",
        line in 0usize..80,
        replacement in "\\PC{0,40}",
    ) {
        if let Ok(s) = Scenario::from_toml(&text) {
            prop_assert!(s.validate().is_ok());
        }
        let valid = Scenario::default().to_toml();
        let mut lines: Vec<&str> = valid.lines().collect();
        let at = line % lines.len().max(1);
        lines[at] = &replacement;
        if let Ok(s) = Scenario::from_toml(&lines.join("\n")) {
            prop_assert!(s.validate().is_ok());
        }
    }
}

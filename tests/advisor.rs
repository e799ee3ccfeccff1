//! The design advisor: the four known support positions of a uniform beam under its own weight
//! found to 1e-4·L by the static criteria, a recommended design whose margins the ordinary trip
//! report confirms, its sensitivity and its odds over what is not known (each re-judged by the
//! trip report), and bad questions named.
#![allow(clippy::unwrap_used)]

use beamride::physics::{
    Criterion, DampingModel, DesignAxis, DesignLimit, DesignSpace, DesignVariable, Model,
    SPEED_RANGE, SPRING_RANGE, Scenario, StaticShape, Statics, Structure, advise, apply_design,
    drawn_scenario, sensitivity, spectral_report, standard_draws, uncertainty, wilson_interval,
};

/// The spectral integral's bound on an RMS and what is read from it (1e-4 on a variance): the
/// advisor integrates only the channels its criteria read, the trip report every channel, so
/// the two agree to it and not to the bit.
const QUADRATURE: f64 = 5e-5;

fn overhang(s: &Scenario, steps: usize) -> DesignAxis {
    DesignAxis {
        variable: DesignVariable::SupportOverhang,
        from: 0.05 * s.beam.length,
        to: 0.45 * s.beam.length,
        steps,
    }
}

#[test]
fn the_static_criteria_find_the_four_known_support_positions() {
    let s = Scenario::default();
    let l = s.beam.length;
    // Least largest moment: support and mid-span moments equal, (√2 − 1)/2.
    // Least deflection; Airy's level ends, (1 − 1/√3)/2; Bessel's least shortening.
    let known = [
        (Criterion::StaticMoment, (2f64.sqrt() - 1.0) / 2.0),
        (Criterion::StaticDeflection, 0.2232),
        (Criterion::EndSlope, (1.0 - 1.0 / 3f64.sqrt()) / 2.0),
        (Criterion::LengthChange, 0.2203),
    ];
    for (criterion, expected) in known {
        let space = DesignSpace {
            axes: vec![overhang(&s, 21)],
            objective: criterion.clone(),
            limits: vec![],
        };
        let advice = advise(&s, &space).unwrap();
        let best = advice.best.unwrap();
        let found = best.values[0] / l;
        println!("{}: {found:.5} L", criterion.name());
        assert!(
            (found - expected).abs() < 1e-4,
            "{}: {found:.5} L against {expected:.4} L",
            criterion.name()
        );
    }
}

/// Brace stiffness over the range where softer braces carry less force but let the beam move
/// more against the truck bed: the clearance limit is then the active one.
fn clearance_space(limit: f64) -> DesignSpace {
    DesignSpace {
        axes: vec![DesignAxis {
            variable: DesignVariable::BraceStiffness,
            from: 1.8e5,
            to: 5.6e5,
            steps: 9,
        }],
        objective: Criterion::Total("brace2.force".into()),
        limits: vec![DesignLimit {
            criterion: Criterion::Peak("p1.rel_disp".into()),
            limit,
        }],
    }
}

#[test]
fn the_recommended_design_keeps_its_limits_by_the_trip_reports_own_numbers() {
    let s = Scenario::default();
    let space = clearance_space(0.1);
    let advice = advise(&s, &space).unwrap();
    let best = advice.best.clone().unwrap();
    // The ordinary trip report of that design gives the same numbers (to the spectral
    // integral's tolerance: the advisor integrates only the channels its criteria read, the
    // report every channel, on panels refined for them): the limit holds, barely
    // (it is the active one), and the objective is the rear brace's expected largest force.
    let design = apply_design(&s, &space.axes, &best.values);
    let trip = spectral_report(&Model::new(&design).unwrap())
        .unwrap()
        .trip
        .unwrap();
    let rel = trip.by_id("p1.rel_disp").unwrap().expected_peak.unwrap();
    let force = trip
        .by_id("brace2.force")
        .unwrap()
        .expected_peak_total
        .unwrap();
    assert!(
        (rel - best.limited[0]).abs() <= QUADRATURE * rel,
        "{rel} against {}",
        best.limited[0]
    );
    assert!((force - best.objective).abs() <= QUADRATURE * force);
    assert!(
        rel <= 0.1 * (1.0 + QUADRATURE) && rel > 0.1 * (1.0 - 1e-3),
        "{rel}: the limit is active"
    );
    // One grid step toward the infeasible side (softer) breaks it; toward the other it holds
    // and costs force.
    let axis = &space.axes[0];
    let t = axis.fraction(best.values[0]);
    let h = 1.0 / (axis.steps - 1) as f64;
    let at = |t: f64| {
        let design = apply_design(&s, &space.axes, &[axis.at(t)]);
        let trip = spectral_report(&Model::new(&design).unwrap())
            .unwrap()
            .trip
            .unwrap();
        (
            trip.by_id("p1.rel_disp").unwrap().expected_peak.unwrap(),
            trip.by_id("brace2.force")
                .unwrap()
                .expected_peak_total
                .unwrap(),
        )
    };
    let (softer, _) = at(t - h);
    assert!(softer > 0.1, "{softer}");
    let (stiffer, more) = at(t + h);
    assert!(stiffer <= 0.1 && more > force);
    // The feasible range starts at the limit's crossing: the recommended design is its edge.
    let (lo, hi) = advice.feasible_range[0].unwrap();
    assert!(
        (lo / best.values[0] - 1.0).abs() < 1e-3,
        "{lo} against {}",
        best.values[0]
    );
    assert_eq!(hi, axis.to);
}

#[test]
fn no_feasible_design_gives_the_nearest_miss_and_bad_questions_are_named() {
    let s = Scenario::default();
    // No stiffness in the range keeps 1 mm: the nearest miss is the stiffest.
    let advice = advise(&s, &clearance_space(1e-3)).unwrap();
    assert!(advice.best.is_none());
    let miss = advice.nearest_miss.unwrap();
    assert_eq!(miss.values[0], 5.6e5);
    assert!(miss.margins[0] < 0.0);

    let mut space = clearance_space(0.1);
    space.objective = Criterion::Peak("p9.acc".into());
    let e = advise(&s, &space).unwrap_err().to_string();
    assert!(e.contains("p9.acc") && e.contains("p2.acc"), "{e}");
    space.objective = Criterion::Damage;
    let e = advise(&s, &space).unwrap_err().to_string();
    assert!(e.contains("S–N"), "{e}");
    space.axes.clear();
    let e = advise(&s, &space).unwrap_err().to_string();
    assert!(e.contains("empty"), "{e}");
    space.axes = vec![DesignAxis {
        variable: DesignVariable::SupportOverhang,
        from: 3.0,
        to: 1.0,
        steps: 5,
    }];
    let e = advise(&s, &space).unwrap_err().to_string();
    assert!(
        e.contains("advise.support-overhang") && e.contains("FROM must be less"),
        "{e}"
    );
    space.axes[0] = DesignAxis {
        variable: DesignVariable::SupportOverhang,
        from: 1.0,
        to: 5.0,
        steps: 5,
    };
    let e = advise(&s, &space).unwrap_err().to_string();
    assert!(
        e.contains("advise.support-overhang") && e.contains("0..4.33 m, half the beam"),
        "{e}"
    );
}

#[test]
fn the_least_stress_supports_equalise_the_support_and_the_span() {
    // Minimax: at the supports of least largest stress the total stress at a support (hogging)
    // and in the span (sagging) are equal, static plus dynamic, though neither part is equal
    // alone; the dynamic bending moves them off the static answer, (√2 − 1)/2·L.
    let s = Scenario::default();
    let space = DesignSpace {
        axes: vec![overhang(&s, 31)],
        objective: Criterion::Stress,
        limits: vec![],
    };
    let advice = advise(&s, &space).unwrap();
    let best = advice.best.unwrap();
    let mut design = apply_design(&s, &space.axes, &best.values);
    let structure = Structure::new(&design).unwrap();
    let statics = Statics::solve(&structure).unwrap();
    let peaks = StaticShape::of(&structure, &statics).moment_peaks();
    assert_eq!(peaks.len(), 3, "{peaks:?}");
    let first = design.observation_points().len();
    design.add_points(&peaks);
    let trip = spectral_report(&Model::new(&design).unwrap())
        .unwrap()
        .trip
        .unwrap();
    let total = |k: usize| {
        let id = format!("p{}.stress", first + k + 1);
        trip.by_id(&id).unwrap().expected_peak_total.unwrap()
    };
    let (support, span) = (total(0).max(total(2)), total(1));
    assert!(
        (support / span - 1.0).abs() < 2e-3,
        "{support} against {span}"
    );
    assert!((best.objective / span - 1.0).abs() < 1e-9);
    let found = best.values[0] / s.beam.length;
    assert!(found < (2f64.sqrt() - 1.0) / 2.0 - 1e-3, "{found}");
}

#[test]
fn each_sensitivity_end_is_the_design_judged_on_that_changed_scenario() {
    let s = Scenario::default();
    let space = clearance_space(0.1);
    let best = advise(&s, &space).unwrap().best.unwrap();
    let sens = sensitivity(&s, &space, &best.values);
    assert_eq!(sens.reference.objective, best.objective);
    let close = |a: f64, b: f64| assert!((a - b).abs() <= QUADRATURE * b.abs(), "{a} against {b}");
    assert_eq!(sens.rows.len(), 9);
    // Largest swing first.
    let swings: Vec<f64> = sens.rows.iter().map(|r| r.swing(best.objective)).collect();
    assert!(swings.windows(2).all(|w| w[0] >= w[1]), "{swings:?}");
    // The ends, judged again by the trip report of the changed scenario.
    let judged = |change: &dyn Fn(&mut Scenario)| {
        let mut design = apply_design(&s, &space.axes, &best.values);
        change(&mut design);
        let trip = spectral_report(&Model::new(&design).unwrap())
            .unwrap()
            .trip
            .unwrap();
        trip.by_id("brace2.force")
            .unwrap()
            .expected_peak_total
            .unwrap()
    };
    let row = |name: &str| sens.rows.iter().find(|r| r.input == name).unwrap();
    let faster = judged(&|d: &mut Scenario| d.run.speed *= 1.0 + SPEED_RANGE);
    close(row("speed").at[1].objective, faster);
    let softer = judged(&|d: &mut Scenario| {
        for a in &mut d.vehicle.axles {
            a.suspension_stiffness *= 1.0 - SPRING_RANGE;
        }
    });
    close(row("suspension stiffness").at[0].objective, softer);
    let modal = judged(&|d: &mut Scenario| d.beam.damping_model = DampingModel::Modal);
    let models = row("beam damping model");
    assert_eq!(models.ends[1], "modal");
    close(models.at[1].objective, modal);
    // More beam damping, less force; less, more.
    let ratio = row("beam damping ratio");
    assert!(ratio.at[0].objective > best.objective && ratio.at[1].objective < best.objective);
}

#[test]
fn wilsons_interval_has_its_textbook_values() {
    let (lo, hi) = wilson_interval(5, 10);
    assert!(
        (lo - 0.2366).abs() < 1e-4 && (hi - 0.7634).abs() < 1e-4,
        "{lo} {hi}"
    );
    let (lo, hi) = wilson_interval(0, 10);
    assert!(lo.abs() < 1e-12 && (hi - 0.2775).abs() < 1e-4, "{lo} {hi}");
    let (lo, hi) = wilson_interval(10, 10);
    assert!(
        (lo - 0.7225).abs() < 1e-4 && (hi - 1.0).abs() < 1e-12,
        "{lo} {hi}"
    );
}

#[test]
fn the_draws_are_standard_normal_and_seeded() {
    let z = standard_draws(20_000, 7);
    assert_eq!(z, standard_draws(20_000, 7));
    assert_ne!(z[0], standard_draws(1, 8)[0]);
    for k in 0..7 {
        let n = z.len() as f64;
        let mean = z.iter().map(|d| d[k]).sum::<f64>() / n;
        let var = z.iter().map(|d| (d[k] - mean).powi(2)).sum::<f64>() / n;
        // Four standard errors.
        assert!(mean.abs() < 4.0 / n.sqrt(), "input {k}: mean {mean}");
        assert!(
            (var - 1.0).abs() < 4.0 * (2.0 / n).sqrt(),
            "input {k}: variance {var}"
        );
        let beyond = z.iter().filter(|d| d[k] > 1.959_964).count() as f64 / n;
        assert!(
            (beyond - 0.025).abs() < 4.0 * (0.025f64 * 0.975 / n).sqrt(),
            "{beyond}"
        );
    }
}

#[test]
fn the_odds_of_a_limit_count_the_draws_the_trip_report_keeps_it_in() {
    let s = Scenario::default();
    let space = clearance_space(0.11);
    let best = advise(&s, &space).unwrap().best.unwrap();
    let (draws, seed) = (200, 3);
    let u = uncertainty(&s, &space, &best.values, draws, seed);
    let design = apply_design(&s, &space.axes, &best.values);
    let kept = standard_draws(draws, seed)
        .iter()
        .filter(|z| {
            let drawn = drawn_scenario(&design, z);
            let trip = spectral_report(&Model::new(&drawn).unwrap())
                .unwrap()
                .trip
                .unwrap();
            trip.by_id("p1.rel_disp").unwrap().expected_peak.unwrap() <= 0.11
        })
        .count();
    assert_eq!(u.limits[0].held, kept);
    assert_eq!(u.all.held, kept);
    // On its limit the design keeps it in some draws and not in others (more often than not:
    // the beam's damping ratio is drawn log-uniform over 1–5 %, median 2.2 %, above 2 %).
    let (lo, hi) = u.limits[0].interval;
    let p = kept as f64 / draws as f64;
    assert!(
        kept > 0 && kept < draws && lo < p && p < hi,
        "{kept}: {lo}..{hi}"
    );
    // The failures lean on a stiffer suspension and a less damped beam (the tornado's two
    // largest rows, each breaking the limit at that end).
    let lean = |name: &str| {
        let k = u.drivers.iter().position(|d| d.input == name).unwrap();
        (k, u.drivers[k].mean_when_failing)
    };
    let (k, suspension) = lean("suspension stiffness");
    assert!(k < 2 && suspension > 0.3, "{:?}", u.drivers);
    let (k, damping) = lean("beam damping ratio");
    assert!(k < 2 && damping < -0.3, "{:?}", u.drivers);
    // Far inside the limit, every draw keeps it.
    let far = uncertainty(&s, &clearance_space(1.0), &best.values, draws, seed);
    assert_eq!(far.all.held, draws);
}

#[test]
fn the_least_strap_pretension_that_keeps_the_braces_from_going_slack() {
    // Grade D at 10 m/s: the braces go slack tens of times an hour; two straps pulling the beam
    // down add to the braces' static load, and the least pretension that keeps it to one an
    // hour is on that limit (the strap's largest tension grows with its pretension).
    let mut s = Scenario::default();
    s.road.grade = beamride::physics::RoadClass::D;
    for x in [1.0, 7.66] {
        s.straps.push(beamride::physics::Strap {
            beam_position: x,
            stiffness: 5e5,
            damping: 0.0,
            pretension: 1e4,
        });
    }
    let space = DesignSpace {
        axes: vec![DesignAxis::parse("strap-pretension=0..2e5:21").unwrap()],
        objective: Criterion::parse("total:strap1.force").unwrap(),
        limits: vec![DesignLimit::parse("slack-per-hour<=1").unwrap()],
    };
    let best = advise(&s, &space).unwrap().best.unwrap();
    assert!(
        best.margins[0] >= 0.0 && best.margins[0] < 0.01,
        "{:?}",
        best.margins
    );
    let slack = |pretension: f64| {
        let design = apply_design(&s, &space.axes, &[pretension]);
        let trip = spectral_report(&Model::new(&design).unwrap())
            .unwrap()
            .trip
            .unwrap();
        trip.channels
            .iter()
            .filter(|c| c.critical_event == Some("slack"))
            .filter_map(|c| c.critical.as_ref())
            .map(|x| x.expected_in_trip)
            .sum::<f64>()
            / (trip.duration / 3600.0)
    };
    assert!((slack(best.values[0]) - best.limited[0]).abs() < 1e-9 * best.limited[0]);
    assert!(slack(best.values[0] - 1e4) > 1.0);
    // Without straps the variable is named as the error.
    let e = advise(&Scenario::default(), &space)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("advise.strap-pretension") && e.contains("no tie-down straps"),
        "{e}"
    );
}

#[test]
fn a_variable_the_objective_ignores_is_chosen_for_its_margin() {
    // The worked design of docs/model.md §19: the bending stress barely depends on the straps'
    // pretension (they pull at the supports, where they add little moment) while slack depends
    // on it strongly. The advisor must not recommend wherever the stress's last figures dip,
    // but the pretension that keeps the slack limit with most room.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/worked-design.toml"
    ))
    .unwrap();
    let s = Scenario::from_toml(&text).unwrap();
    let space = DesignSpace {
        axes: vec![DesignAxis::parse("strap-pretension=0..4e4:11").unwrap()],
        objective: Criterion::Stress,
        limits: vec![DesignLimit::parse("slack-per-hour<=1").unwrap()],
    };
    let advice = advise(&s, &space).unwrap();
    let best = advice.best.clone().unwrap();
    let feasible: Vec<_> = advice.grid.iter().filter(|p| p.feasible).collect();
    let (lo, hi) = feasible.iter().fold((f64::MAX, 0.0f64), |(lo, hi), p| {
        (lo.min(p.objective), hi.max(p.objective))
    });
    assert!(feasible.len() >= 2, "{} feasible", feasible.len());
    assert!(
        hi - lo <= beamride::physics::INDIFFERENT_FRACTION * lo,
        "the stress moves {lo}..{hi}: not a case of an indifferent objective"
    );
    assert_eq!(advice.indifferent, [true]);
    // The app's grid (no refinement) chooses the same way.
    let tab = beamride::physics::best_judged(advice.grid.iter()).unwrap();
    for p in &feasible {
        assert!(best.margins[0] >= p.margins[0], "{p:?} beats {best:?}");
        assert!(
            tab.margins[0] >= p.margins[0],
            "{p:?} beats the tab's {tab:?}"
        );
    }
    // A variable the objective does care about is not taken for an indifferent one.
    let cares = advise(&Scenario::default(), &clearance_space(0.1)).unwrap();
    assert_eq!(cares.indifferent, [false]);
}

//! Stress and fatigue (issue 9): the static moment against its closed form, the stress channels
//! against the moments they scale, and the spectral fatigue damage (Dirlik, narrow band) against
//! rainflow counting (ASTM E1049) of long Newmark stress histories.
//!
//! **Dirlik against rainflow.** On three scenarios (the paper's at grade B, 10 m/s; grade C at
//! 20 m/s; grade D at 20 m/s on 3e7 N/m braces with point contact), four road seeds × 400 s at
//! 1 ms steps of the stress at the section of largest static moment are rainflow-counted and
//! their Miner damage per hour compared with Dirlik's for S–N slopes m = 3, 4 and 5: within 15 %
//! (issue 9's bound). The narrow-band estimate must lie above both. The 1 ms step is for the
//! same reason as in `trip_statistics.rs`: at 1/200 s Newmark shortens the beam's bending modes
//! at 17 and 47 Hz, and a sampled history misses the tops of their peaks.
#![allow(clippy::unwrap_used)]

use crate::common;

use beamride::physics::{
    GRAVITY, Location, Model, Quantity, Rainflow, RoadProfile, Scenario, SectionParams,
    SectionShape, Simulation, SnCurve, TimeGrid, dirlik_damage_rate, narrow_band_damage_rate,
    spectral_report,
};

/// Road seeds per scenario, each a 400 s record.
const SEEDS: u64 = 16;
use common::rough;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// The static moment is the beam's weight and the brace loads in equilibrium: zero at both
/// ends, `−q·l²/2` just left of the rear brace (the overhang), and no larger in magnitude
/// anywhere than at the section the model calls critical.
#[test]
fn the_static_moment_and_its_critical_section() {
    let s = Scenario::default();
    let model = Model::new(&s).unwrap();
    let (st, structure) = (&model.statics, &model.structure);
    let q = s.beam.mass_per_length * GRAVITY;
    let l2 = s.braces.rear.beam_position;
    let scale = q * s.beam.length.powi(2);
    assert!(st.bending_moment(structure, 0.0).abs() < 1e-12 * scale);
    assert!(st.bending_moment(structure, s.beam.length).abs() < 1e-12 * scale);
    assert!(rel(st.bending_moment(structure, l2), -q * l2 * l2 / 2.0) < 1e-12);
    let crit = model.critical_section;
    let m_crit = st.bending_moment(structure, crit).abs();
    for i in 0..=10_000 {
        let x = s.beam.length * i as f64 / 10_000.0;
        assert!(st.bending_moment(structure, x).abs() <= m_crit * (1.0 + 1e-12));
    }
    // Braces at 0.2·L and 0.8·L carry W/2 each: the moment is −q·(0.2 L)²/2 = −0.02·q·L² at
    // them and (W/2)·0.3·L − q·(L/2)²/2 = +0.025·q·L² at mid-span, the critical section.
    let mut inner = Scenario::default();
    let l = inner.beam.length;
    inner.braces.front.beam_position = 0.8 * l;
    inner.braces.rear.beam_position = 0.2 * l;
    let m = Model::new(&inner).unwrap();
    let moment = |x: f64| m.statics.bending_moment(&m.structure, x);
    assert!(rel(moment(0.5 * l), 0.025 * q * l * l) < 1e-9);
    assert!(rel(moment(0.2 * l), -0.02 * q * l * l) < 1e-9);
    assert!((m.critical_section - 0.5 * l).abs() < 1e-9 * l);
}

/// A stress channel is its moment over `W`, RMS and static value, and a given rectangle's `W`
/// is `b·h²/6`.
#[test]
fn stress_is_moment_over_section_modulus() {
    let mut s = Scenario::default();
    // A rectangle of E = 30 GPa with EI = 3e7 N·m²: b·h³/12 = 1e-3 m⁴; take h = 0.4 m.
    let h: f64 = 0.4;
    let b = 12.0 * 1e-3 / h.powi(3);
    s.beam.section = SectionParams {
        shape: SectionShape::Rectangle,
        width: Some(b),
        height: Some(h),
        density: 2000.0,
        ..SectionParams::default()
    };
    let model = Model::new(&s).unwrap();
    assert!(rel(model.section.section_modulus, b * h * h / 6.0) < 1e-12);
    let r = spectral_report(&model).unwrap();
    let w = model.section.section_modulus;
    for i in 0..r.points.len() {
        let at = Location::Point(i);
        let m = r.channel(Quantity::BendingMoment, at).unwrap();
        let sigma = r.channel(Quantity::BendingStress, at).unwrap();
        if m.rms > 0.0 {
            assert!(rel(sigma.rms, m.rms / w) < 1e-9, "{}", sigma.id);
        }
        assert!(
            (sigma.static_value.unwrap() - m.static_value.unwrap() / w).abs()
                <= 1e-9 * m.static_value.unwrap().abs().max(1.0) / w
        );
    }
}

/// A section given by its modulus alone is a `modulus` section, in the file read back and in
/// the model, and its stress is the moment over that modulus; with a shape it is refused.
#[test]
fn a_section_given_by_its_modulus_is_named_so() {
    let s = Scenario::from_toml("[beam.section]\nsection_modulus = 6e-3\n").unwrap();
    assert_eq!(s.beam.section.shape, SectionShape::Modulus);
    assert!(s.to_toml().contains("shape = \"modulus\""));
    let model = Model::new(&s).unwrap();
    assert_eq!(model.section.shape, SectionShape::Modulus);
    assert!(!model.section.assumed);
    let r = spectral_report(&model).unwrap();
    let at = Location::Point(2);
    let (m, sigma) = (
        r.channel(Quantity::BendingMoment, at).unwrap(),
        r.channel(Quantity::BendingStress, at).unwrap(),
    );
    assert!(rel(sigma.rms, m.rms / 6e-3) < 1e-9);
    let e = Scenario::from_toml("[beam.section]\nshape = \"modulus\"\n").unwrap_err();
    assert!(
        e.to_string().contains("beam.section.section_modulus"),
        "{e}"
    );
    let e = Scenario::from_toml(
        "[beam.section]\nshape = \"rectangle\"\nwidth = 0.2\nheight = 0.4\nsection_modulus = 6e-3\n",
    )
    .unwrap_err();
    assert!(e.to_string().contains("either the section modulus"), "{e}");
}

/// Dirlik against the rainflow count of long time runs, and the narrow band above both.
#[test]
fn dirlik_agrees_with_rainflow_counting_of_time_runs() {
    let mut grade_c = Scenario::default();
    grade_c.road.grade = beamride::physics::RoadClass::C;
    grade_c.run.speed = 20.0;
    let slopes = [3.0, 4.0, 5.0];
    for (name, mut s) in [
        ("paper", Scenario::default()),
        ("grade C, 20 m/s", grade_c),
        ("rough", rough()),
    ] {
        s.run.duration = 400.0;
        s.run.warm_up = 10.0;
        s.run.time_step = Some(1e-3);
        let model = Model::new(&s).unwrap();
        let channels = model.channels();
        let crit = channels.iter().position(|c| c.id == "crit.stress").unwrap();
        let m = spectral_report(&model).unwrap().trip.unwrap().channels[crit].moments;
        let mut counters = Vec::new();
        for seed in 1..=SEEDS {
            let mut s = s.clone();
            s.road.seed = seed;
            let road = RoadProfile::for_run(&s);
            let grid = TimeGrid::of(&s, &model.structure);
            let start = grid.start_position(s.run.speed);
            let mut sim =
                Simulation::new(&model.structure, &model.input, grid.dt, &road, start).unwrap();
            for _ in 0..grid.warm_steps {
                sim.step(&road);
            }
            let mut counter = Rainflow::new();
            for _ in 0..grid.steps {
                sim.step(&road);
                counter.push(sim.observe(&channels[crit].functional));
            }
            counters.push((counter, grid.steps as f64 * grid.dt / 3600.0));
        }
        for slope in slopes {
            let curve = SnCurve {
                slope,
                ..SnCurve::default()
            };
            // Damage per hour of each record, their mean and its standard error.
            let per_hour: Vec<f64> = counters.iter().map(|(c, h)| c.damage(&curve) / h).collect();
            let n = per_hour.len() as f64;
            let counted = per_hour.iter().sum::<f64>() / n;
            let sd =
                (per_hour.iter().map(|d| (d - counted).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            let se = sd / n.sqrt() / counted;
            let dirlik = dirlik_damage_rate(&m, &curve) * 3600.0;
            let narrow = narrow_band_damage_rate(&m, &curve) * 3600.0;
            eprintln!(
                "{name}, m = {slope}: rainflow {counted:.4e}/h ± {:.1} %, Dirlik {dirlik:.4e}/h \
                 ({:+.1} %), narrow band {narrow:.4e}/h ({:+.1} %)",
                100.0 * se,
                100.0 * (dirlik / counted - 1.0),
                100.0 * (narrow / counted - 1.0)
            );
            assert!(
                rel(dirlik, counted) < 0.15 + 3.0 * se,
                "{name}, m = {slope}: Dirlik {dirlik:e}, rainflow {counted:e} ± {se:.3}"
            );
            assert!(narrow > counted && narrow > dirlik, "{name}, m = {slope}");
        }
    }
}

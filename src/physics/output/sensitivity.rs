//! How far a design's answers move when what the model assumes is wrong (`docs/model.md` §21):
//! the objective and every limit's margin of one design, with each uncertain input moved to
//! either end of a stated range in turn, the others held — a tornado, largest swing first.

use serde::Serialize;

use crate::physics::output::advisor::{DesignPoint, evaluate_all};
use crate::physics::scenario::design::DesignSpace;
use crate::physics::scenario::{DampingModel, Scenario};

/// Fractional range of the suspensions' and tyres' stiffness and damping.
pub const SPRING_RANGE: f64 = 0.2;
/// Fractional range of the bodies' masses (and pitch inertias with them).
pub const MASS_RANGE: f64 = 0.1;
/// Fractional range of the speed (every leg's).
pub const SPEED_RANGE: f64 = 0.1;
/// The beam's damping ratio from, to.
pub const BEAM_DAMPING_RATIOS: (f64, f64) = (0.01, 0.05);
/// The road band's upper edge moves half an octave each way.
pub const BAND_MAX_FACTOR: f64 = std::f64::consts::SQRT_2;

/// One uncertain input moved to both ends.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SensitivityRow {
    /// What moved, `suspension stiffness`.
    pub input: String,
    /// Its two ends, `−20 %`, `+20 %`.
    pub ends: [String; 2],
    /// The design at each end.
    pub at: [DesignPoint; 2],
}

impl SensitivityRow {
    /// The objective's largest move from `reference`, either way.
    pub fn swing(&self, reference: f64) -> f64 {
        self.at
            .iter()
            .map(|p| (p.objective - reference).abs())
            .fold(
                0.0,
                |m, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
            )
    }
}

/// The design's answers as assumed, and with each input moved.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sensitivity {
    /// The design as the scenario has it.
    pub reference: DesignPoint,
    /// One row per input, the largest swing of the objective first.
    pub rows: Vec<SensitivityRow>,
}

/// A change to the scenario at one end of an input's range.
type Change = Box<dyn Fn(&mut Scenario)>;

/// The vehicle's spring-dampers an input scales.
#[derive(Clone, Copy)]
pub(crate) enum Spring {
    SuspensionStiffness,
    SuspensionDamping,
    TyreStiffness,
    TyreDamping,
}

/// Scales every axle's (and axle group's) `spring` by `f`.
pub(crate) fn scale_springs(s: &mut Scenario, spring: Spring, f: f64) {
    let v = &mut s.vehicle;
    for a in &mut v.axles {
        match spring {
            Spring::SuspensionStiffness => a.suspension_stiffness *= f,
            Spring::SuspensionDamping => a.suspension_damping *= f,
            Spring::TyreStiffness => a.tyre_stiffness *= f,
            Spring::TyreDamping => a.tyre_damping *= f,
        }
    }
    for g in &mut v.groups {
        match spring {
            Spring::SuspensionStiffness => g.suspension_stiffness *= f,
            Spring::SuspensionDamping => g.suspension_damping *= f,
            Spring::TyreStiffness | Spring::TyreDamping => {}
        }
    }
}

/// Scales the sprung masses (bodies, trailers, axle groups) and their pitch inertias by `f`.
pub(crate) fn scale_sprung_mass(s: &mut Scenario, f: f64) {
    let v = &mut s.vehicle;
    v.body_mass *= f;
    v.body_pitch_inertia *= f;
    for t in &mut v.trailers {
        t.mass *= f;
        t.pitch_inertia *= f;
    }
    for g in &mut v.groups {
        g.mass *= f;
        g.pitch_inertia *= f;
    }
}

/// Sets the beam's damping ratio (the modal model's listed ratios replaced by it).
pub(crate) fn set_beam_damping_ratio(s: &mut Scenario, ratio: f64) {
    s.beam.damping_ratio = ratio;
    if !s.beam.modal_damping_ratios.is_empty() {
        s.beam.modal_damping_ratios = vec![ratio];
    }
}

/// Scales the speed, and every leg's that sets one, by `f`.
pub(crate) fn scale_speed(s: &mut Scenario, f: f64) {
    s.run.speed *= f;
    for leg in &mut s.route {
        if let Some(v) = &mut leg.speed {
            *v *= f;
        }
    }
}

/// The inputs and their two ends.
fn inputs(base: &Scenario) -> Vec<(String, [String; 2], [Change; 2])> {
    let pct = |f: f64| format!("{:+.0} %", 100.0 * f);
    let scaled = |spring: Spring, f: f64| -> Change {
        Box::new(move |s: &mut Scenario| scale_springs(s, spring, f))
    };
    let spring = |name: &str, spring: Spring| {
        (
            name.to_owned(),
            [pct(-SPRING_RANGE), pct(SPRING_RANGE)],
            [
                scaled(spring, 1.0 - SPRING_RANGE),
                scaled(spring, 1.0 + SPRING_RANGE),
            ],
        )
    };
    let mass = |f: f64| -> Change { Box::new(move |s: &mut Scenario| scale_sprung_mass(s, f)) };
    let ratio =
        |r: f64| -> Change { Box::new(move |s: &mut Scenario| set_beam_damping_ratio(s, r)) };
    let band = |f: f64| -> Change {
        Box::new(move |s: &mut Scenario| {
            s.road.band_max *= f;
            for leg in &mut s.route {
                if let Some(b) = &mut leg.band_max {
                    *b *= f;
                }
            }
        })
    };
    let speed = |f: f64| -> Change { Box::new(move |s: &mut Scenario| scale_speed(s, f)) };
    let model =
        |m: DampingModel| -> Change { Box::new(move |s: &mut Scenario| s.beam.damping_model = m) };
    let others: Vec<DampingModel> = DampingModel::ALL
        .into_iter()
        .filter(|&m| m != base.beam.damping_model)
        .collect();
    let (lo, hi) = BEAM_DAMPING_RATIOS;
    vec![
        spring("suspension stiffness", Spring::SuspensionStiffness),
        spring("suspension damping", Spring::SuspensionDamping),
        spring("tyre stiffness", Spring::TyreStiffness),
        spring("tyre damping", Spring::TyreDamping),
        (
            "vehicle mass".into(),
            [pct(-MASS_RANGE), pct(MASS_RANGE)],
            [mass(1.0 - MASS_RANGE), mass(1.0 + MASS_RANGE)],
        ),
        (
            "beam damping ratio".into(),
            [
                format!("{:.0} %", 100.0 * lo),
                format!("{:.0} %", 100.0 * hi),
            ],
            [ratio(lo), ratio(hi)],
        ),
        (
            "road band's upper edge".into(),
            [
                "half an octave lower".into(),
                "half an octave higher".into(),
            ],
            [band(1.0 / BAND_MAX_FACTOR), band(BAND_MAX_FACTOR)],
        ),
        (
            "speed".into(),
            [pct(-SPEED_RANGE), pct(SPEED_RANGE)],
            [speed(1.0 - SPEED_RANGE), speed(1.0 + SPEED_RANGE)],
        ),
        (
            "beam damping model".into(),
            [others[0].key().into(), others[1].key().into()],
            [model(others[0]), model(others[1])],
        ),
    ]
}

/// The answers of the design `values` of `space` on `base`, and with each uncertain input moved.
/// A moved scenario that cannot be built (a band beyond what the road grid allows) is a design
/// that could not be evaluated, its reason kept.
pub fn sensitivity(base: &Scenario, space: &DesignSpace, values: &[f64]) -> Sensitivity {
    let inputs = inputs(base);
    let mut scenarios = vec![base.clone()];
    for (_, _, changes) in &inputs {
        for change in changes {
            let mut s = base.clone();
            change(&mut s);
            scenarios.push(s);
        }
    }
    let points = evaluate_scenarios(&scenarios, space, values);
    let reference = points[0].clone();
    let mut rows: Vec<SensitivityRow> = inputs
        .into_iter()
        .enumerate()
        .map(|(i, (input, ends, _))| SensitivityRow {
            input,
            ends,
            at: [points[1 + 2 * i].clone(), points[2 + 2 * i].clone()],
        })
        .collect();
    let r = reference.objective;
    rows.sort_by(|a, b| b.swing(r).total_cmp(&a.swing(r)));
    Sensitivity { reference, rows }
}

/// One design on several scenarios, side by side natively.
pub(crate) fn evaluate_scenarios(
    scenarios: &[Scenario],
    space: &DesignSpace,
    values: &[f64],
) -> Vec<DesignPoint> {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        scenarios
            .par_iter()
            .flat_map(|s| evaluate_all(s, space, &[values.to_vec()]))
            .collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        scenarios
            .iter()
            .flat_map(|s| evaluate_all(s, space, &[values.to_vec()]))
            .collect()
    }
}

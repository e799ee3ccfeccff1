//! The paper's parameter studies (Section 3): the RMS response of the beam as the contact length
//! (Fig. 2), the vehicle speed (Fig. 3), the road grade (Table 2) or the brace stiffness (Fig. 4)
//! changes, everything else held at the scenario's values.
//!
//! Plain functions returning rows, no I/O and no threads: the CLI runs the rows in parallel and
//! writes them out; the same code runs in the browser. A row is one [`Report`] (RMS at the
//! observation points, bending moments, brace and tyre forces and their margins, and for time
//! runs the peaks), by either [`Method`].

use super::model::Model;
use super::report::{self, Method, Report};
use crate::physics::error::ScenarioError;
use crate::physics::road_class::RoadClass;
use crate::physics::scenario::{ContactModel, Scenario, Strap};
use crate::physics::solve::spectral::SpectralSolver;

/// One of the paper's studies: which scenario value is swept. (Serialised by its
/// [`Study::name`].)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Study {
    /// Footprint (patch contact) length `lc`, m (Fig. 2; `lc = 0` is point contact).
    ContactLength,
    /// Vehicle speed `v`, m/s (Fig. 3).
    Speed,
    /// ISO 8608 road grade, by class index (A = 0 … H = 7) (Table 2).
    Grade,
    /// Stiffness of both braces `k1 = k2`, N/m (Fig. 4). The value is the front brace's; a
    /// rear brace set apart keeps its ratio to the front one.
    BraceStiffness,
    /// Pretension of every tie-down strap, N, in nonlinear time runs (the question a
    /// load-securing plan answers: how tight, for how few lift-offs and impacts).
    StrapPretension,
}

/// How the swept values are spaced between `from` and `to`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// Equal steps.
    Linear,
    /// Equal ratios (for a log axis).
    Geometric,
    /// Every road class from `from` to `to` (class indices).
    Classes,
}

/// The swept range of a study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweep {
    /// First value (m, m/s, class index or N/m).
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values, `from` and `to` included (ignored for [`Spacing::Classes`]).
    pub steps: usize,
    /// Spacing of the values.
    pub spacing: Spacing,
}

impl Sweep {
    /// The swept values, `from` first.
    pub fn values(&self) -> Vec<f64> {
        match self.spacing {
            Spacing::Classes => {
                let (a, b) = (self.from.round() as i64, self.to.round() as i64);
                let (lo, hi) = (a.min(b), a.max(b));
                let mut v: Vec<f64> = (lo..=hi).map(|i| i as f64).collect();
                if a > b {
                    v.reverse();
                }
                v
            }
            _ if self.steps <= 1 => vec![self.from],
            Spacing::Linear => (0..self.steps)
                .map(|i| {
                    let t = i as f64 / (self.steps - 1) as f64;
                    self.from + t * (self.to - self.from)
                })
                .collect(),
            Spacing::Geometric => {
                let (a, b) = (self.from.ln(), self.to.ln());
                (0..self.steps)
                    .map(|i| {
                        let t = i as f64 / (self.steps - 1) as f64;
                        (a + t * (b - a)).exp()
                    })
                    .collect()
            }
        }
    }
}

/// Most values a sweep may have (a desk-size limit).
pub const MAX_STEPS: usize = 2000;

impl Study {
    /// Every study, in the paper's order.
    pub const ALL: [Self; 5] = [
        Self::ContactLength,
        Self::Speed,
        Self::Grade,
        Self::BraceStiffness,
        Self::StrapPretension,
    ];

    /// Name on the command line and of the output files.
    pub fn name(self) -> &'static str {
        match self {
            Self::ContactLength => "contact-length",
            Self::Speed => "speed",
            Self::Grade => "grade",
            Self::BraceStiffness => "brace-stiffness",
            Self::StrapPretension => "strap-pretension",
        }
    }

    /// CSV column of the swept value, with its unit.
    pub fn column(self) -> &'static str {
        match self {
            Self::ContactLength => "contact_length_m",
            Self::Speed => "speed_m_s",
            Self::Grade => "grade",
            Self::BraceStiffness => "brace_stiffness_n_m",
            Self::StrapPretension => "strap_pretension_n",
        }
    }

    /// Axis label of the swept value, with its unit.
    pub fn axis_label(self) -> &'static str {
        match self {
            Self::ContactLength => "contact length lc [m]",
            Self::Speed => "vehicle speed v [m/s]",
            Self::Grade => "ISO 8608 road grade",
            Self::BraceStiffness => "brace stiffness k1 = k2 [N/m]",
            Self::StrapPretension => "strap pretension P [N]",
        }
    }

    /// Whether the swept value is best shown on a log axis.
    pub fn log_axis(self) -> bool {
        matches!(self, Self::BraceStiffness)
    }

    /// The paper's range, or our choice where the paper does not print one (see
    /// `docs/paper-comparison.md`):
    ///
    /// - contact length: 0 (point contact) to 0.30 m in 1 cm steps: the paper's figure is not
    ///   reproduced in its text; the range holds the paper's 0.16 m and stays below
    ///   `1/nmax = 0.353 m`, where the footprint filter of the top of the default band reaches its
    ///   first zero;
    /// - speed: 2 to 30 m/s (7 to 108 km/h) in 0.5 m/s steps, fine enough for the resonance ripples;
    /// - grade: A to D, the paper's Table 2;
    /// - brace stiffness: 1e5 to 1e10 N/m, five values a decade, the paper's 1e8 N/m in the
    ///   middle of its log axis.
    pub fn default_sweep(self) -> Sweep {
        match self {
            Self::ContactLength => Sweep {
                from: 0.0,
                to: 0.30,
                steps: 31,
                spacing: Spacing::Linear,
            },
            Self::Speed => Sweep {
                from: 2.0,
                to: 30.0,
                steps: 57,
                spacing: Spacing::Linear,
            },
            Self::Grade => Sweep {
                from: 0.0,
                to: 3.0,
                steps: 4,
                spacing: Spacing::Classes,
            },
            Self::BraceStiffness => Sweep {
                from: 1e5,
                to: 1e10,
                steps: 26,
                spacing: Spacing::Geometric,
            },
            Self::StrapPretension => Sweep {
                from: 0.0,
                to: 20e3,
                steps: 11,
                spacing: Spacing::Linear,
            },
        }
    }

    /// A sweep of this study from `from` to `to` in `steps` values, checked.
    pub fn sweep(self, from: f64, to: f64, steps: usize) -> Result<Sweep, ScenarioError> {
        let spacing = self.default_sweep().spacing;
        if !from.is_finite() || !to.is_finite() {
            return Err(ScenarioError::OutOfRange {
                field: "study.from".into(),
                value: if from.is_finite() { to } else { from },
                allowed: "finite numbers".into(),
            });
        }
        if steps == 0 || steps > MAX_STEPS {
            return Err(ScenarioError::OutOfRange {
                field: "study.steps".into(),
                value: steps as f64,
                allowed: format!("1 to {MAX_STEPS}"),
            });
        }
        if spacing == Spacing::Geometric && (from <= 0.0 || to <= 0.0) {
            return Err(ScenarioError::OutOfRange {
                field: "study.from".into(),
                value: from.min(to),
                allowed: "values > 0 (the sweep is spaced geometrically)".into(),
            });
        }
        if spacing == Spacing::Classes {
            let last = (RoadClass::ALL.len() - 1) as f64;
            for v in [from, to] {
                if v.fract() != 0.0 || !(0.0..=last).contains(&v) {
                    return Err(ScenarioError::OutOfRange {
                        field: "study.from".into(),
                        value: v,
                        allowed: "a road class A to H".into(),
                    });
                }
            }
        }
        Ok(Sweep {
            from,
            to,
            steps,
            spacing,
        })
    }

    /// The scenario with this study's value set to `value` (validated).
    ///
    /// The contact-length study sets patch contact with the swept length (0 is point contact)
    /// and drops any tyre data, so the swept length is the one used.
    pub fn apply(self, base: &Scenario, value: f64) -> Result<Scenario, ScenarioError> {
        let mut s = base.clone();
        match self {
            Self::ContactLength => {
                s.contact.model = ContactModel::Patch;
                s.contact.length = value;
                s.contact.tyre = None;
            }
            Self::Speed => s.run.speed = value,
            Self::Grade => s.road.grade = road_class(value)?,
            // Braces set apart keep their ratio: the sweep passes through the scenario as set.
            Self::BraceStiffness => s.scale_brace_stiffness(value),
            Self::StrapPretension => {
                if s.straps.is_empty() {
                    s.straps = default_straps(&s);
                }
                for strap in &mut s.straps {
                    strap.pretension = value;
                }
                s.run.nonlinear = true;
            }
        }
        s.validate()?;
        Ok(s)
    }

    /// The swept value as printed in a CSV cell or a table: the class letter for grades, else
    /// the number.
    pub fn format_value(self, value: f64) -> String {
        match self {
            Self::Grade => road_class(value).map_or_else(|_| format!("{value}"), |c| c.to_string()),
            _ => format!("{value}"),
        }
    }
}

impl std::str::FromStr for Study {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                format!(
                    "unknown study {s:?}: expected one of {}",
                    Self::ALL.map(Self::name).join(", ")
                )
            })
    }
}

/// The straps the strap-pretension study puts on a scenario that has none: one 1 m in from
/// each end of the beam (a tenth of it on a beam under 10 m), 5e5 N/m each (webbing of a few
/// metres), no damping. Their positions are rounded to the millimetre, so that a link or a
/// TOML file writes them as a person would (`0.866`, not `0.8660000000000001`).
pub fn default_straps(s: &Scenario) -> Vec<Strap> {
    let l = s.beam.length;
    let inset = 1.0f64.min(l / 10.0);
    let mm = |x: f64| (x * 1e3).round() / 1e3;
    [mm(inset), mm(l - inset)]
        .into_iter()
        .map(|x| Strap {
            beam_position: x,
            stiffness: 5e5,
            damping: 0.0,
            pretension: 0.0,
        })
        .collect()
}

/// The road class of index `value` (A = 0 … H = 7).
pub fn road_class(value: f64) -> Result<RoadClass, ScenarioError> {
    let i = value.round();
    if (value - i).abs() > 1e-9 || i < 0.0 || i as usize >= RoadClass::ALL.len() {
        return Err(ScenarioError::OutOfRange {
            field: "road.grade".into(),
            value,
            allowed: "a class index 0 (A) to 7 (H)".into(),
        });
    }
    Ok(RoadClass::ALL[i as usize])
}

/// One row of a study: the swept value and the full report at it.
#[derive(Clone, Debug)]
pub struct StudyRow {
    /// The swept value (m, m/s, class index or N/m).
    pub value: f64,
    /// Everything reported at that value.
    pub report: Report,
}

/// What the rows of a sweep share: the base scenario's structure and, for the spectral method,
/// its solver. A row whose scenario has the same structure
/// ([`Scenario::same_structure`]: speed, grade and contact-length rows) reuses both.
#[derive(Clone, Debug)]
pub struct Shared {
    base: Scenario,
    model: Model,
    solver: Option<SpectralSolver>,
}

impl Shared {
    /// Builds what the rows of a sweep over `base` by `method` share.
    pub fn new(base: &Scenario, method: Method) -> Result<Self, ScenarioError> {
        let model = Model::new(base)?;
        let solver = match method {
            Method::Spectral => Some(SpectralSolver::new(&model.structure)?),
            Method::Newmark => None,
        };
        Ok(Self {
            base: base.clone(),
            model,
            solver,
        })
    }
}

/// One row: the scenario `base` with the study's value set to `value`, reported by `method`.
pub fn study_row(
    study: Study,
    shared: &Shared,
    value: f64,
    method: Method,
) -> Result<StudyRow, ScenarioError> {
    let scenario = study.apply(&shared.base, value)?;
    let report = if scenario.same_structure(&shared.base) {
        let model = Model::with_structure(&scenario, shared.model.structure.clone())?;
        match (method, &shared.solver) {
            (Method::Spectral, Some(solver)) => report::spectral_report_with(&model, solver)?,
            _ => report::report(&model, method)?,
        }
    } else {
        report::report(&Model::new(&scenario)?, method)?
    };
    Ok(StudyRow { value, report })
}

/// One row's stationary RMS values only, as a chart draws them: the spectral row of
/// [`study_row`] with the same RMS values, bit for bit, but without the trip statistics
/// ([`report::spectral_rms_report_with`]), which would cost more than the RMS values.
pub fn study_rms_row(study: Study, shared: &Shared, value: f64) -> Result<StudyRow, ScenarioError> {
    let scenario = study.apply(&shared.base, value)?;
    let report = match (&shared.solver, scenario.same_structure(&shared.base)) {
        (Some(solver), true) => {
            let model = Model::with_structure(&scenario, shared.model.structure.clone())?;
            report::spectral_rms_report_with(&model, solver)?
        }
        _ => {
            let model = Model::new(&scenario)?;
            let solver = SpectralSolver::new(&model.structure)?;
            report::spectral_rms_report_with(&model, &solver)?
        }
    };
    Ok(StudyRow { value, report })
}

/// A whole study, row after row (the CLI runs [`study_row`] in parallel instead).
pub fn run_study(
    study: Study,
    base: &Scenario,
    sweep: &Sweep,
    method: Method,
) -> Result<Vec<StudyRow>, ScenarioError> {
    let shared = Shared::new(base, method)?;
    sweep
        .values()
        .into_iter()
        .map(|v| study_row(study, &shared, v, method))
        .collect()
}

/// The paper's printed numbers, for setting ours beside them.
pub mod paper {
    /// Table 2: RMS at #1, #2, #3 (rows) for grades A, B, C, D (columns), patch contact, 10 m/s:
    /// displacement (mm), velocity (m/s), acceleration (m/s²).
    pub const TABLE2: [[[f64; 4]; 3]; 3] = [
        // #1
        [
            [0.21, 0.41, 0.83, 1.70],
            [0.0036, 0.0070, 0.0141, 0.0283],
            [0.3573, 0.7135, 1.4263, 2.8550],
        ],
        // #2
        [
            [0.12, 0.23, 0.47, 0.93],
            [0.0018, 0.0035, 0.0071, 0.0143],
            [0.0881, 0.1760, 0.3543, 0.7087],
        ],
        // #3
        [
            [0.09, 0.17, 0.35, 0.70],
            [0.0019, 0.0038, 0.0075, 0.0150],
            [0.1324, 0.2657, 0.5306, 1.0593],
        ],
    ];

    /// Section 3.1: acceleration RMS at #2 with a 0.16 m footprint, grade B, 10 m/s, m/s².
    pub const FIG2_ACC2_AT_16CM: f64 = 0.172;

    /// Section 3.1: that is "only 1/16" of the point-contact value.
    pub const FIG2_POINT_OVER_PATCH_AT_2: f64 = 16.0;

    /// Section 3.4: the brace stiffness at which the acceleration RMS is least, N/m.
    pub const FIG4_OPTIMAL_STIFFNESS: f64 = 1e8;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweeps_hit_their_ends() {
        for s in Study::ALL {
            let sw = s.default_sweep();
            let v = sw.values();
            assert!((v[0] - sw.from).abs() < 1e-12 * sw.from.abs().max(1.0));
            let last = v[v.len() - 1];
            assert!((last - sw.to).abs() < 1e-9 * sw.to.abs().max(1.0), "{s:?}");
        }
        assert_eq!(
            Study::Grade.default_sweep().values(),
            vec![0.0, 1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn names_round_trip() {
        for s in Study::ALL {
            assert_eq!(s.name().parse::<Study>(), Ok(s));
        }
        assert!("nope".parse::<Study>().is_err());
    }

    #[test]
    fn bad_sweeps_are_refused() {
        assert!(Study::BraceStiffness.sweep(0.0, 1e9, 5).is_err());
        assert!(Study::Grade.sweep(0.0, 8.0, 1).is_err());
        assert!(Study::Speed.sweep(1.0, f64::NAN, 5).is_err());
        assert!(Study::Speed.sweep(1.0, 2.0, 0).is_err());
        assert!(Study::Speed.apply(&Scenario::default(), -1.0).is_err());
    }
}

//! Parameter sweeps computed a few rows per frame, so a chart that needs dozens of solver runs
//! never stalls a frame: [`StudySweep::advance`] works until its time budget is spent and picks
//! up where it stopped on the next frame. Old values stay on the chart until new ones replace
//! them.
//!
//! A sweep is one of the paper's studies ([`Study`]) from `physics::studies`: its values come
//! from [`Study::sweep`], each row from [`study_row`] (the full report at that value), and the
//! rows share one [`Shared`] (the base structure and its spectral solver), built once per sweep
//! key: a speed sweep reuses the solver for every row, a stiffness sweep builds one per row.

use web_time::{Duration, Instant};

use crate::physics::studies::{Shared, Study, StudyRow, study_row};
use crate::physics::{Method, Report, Scenario};

use super::live::Live;

/// Lowest and highest brace stiffness of the design chart (and its slider), N/m.
pub const STIFFNESS_RANGE: (f64, f64) = (1e5, 1e10);
/// Values of the design chart's sweep (spaced geometrically).
pub const STIFFNESS_STEPS: usize = 51;
/// Lowest and highest speed of the speed chart (and the speed slider), m/s.
pub const SPEED_RANGE: (f64, f64) = (0.5, 40.0);
/// Values of the speed chart's sweep (spaced linearly).
pub const SPEED_STEPS: usize = 80;

/// One study swept over a range for the live scenario.
#[derive(Clone, Debug)]
pub struct StudySweep {
    study: Study,
    /// The swept values.
    xs: Vec<f64>,
    /// The row at each value, once computed (`None` also when that value has no valid model).
    rows: Vec<Option<StudyRow>>,
    /// Which rows are up to date for the current key.
    fresh: Vec<bool>,
    /// The scenario (with the swept value set to the first one) the fresh rows are for.
    key: Option<Scenario>,
    /// What the rows of the current key share (`None` when the scenario cannot be built).
    shared: Option<Shared>,
    next: usize,
}

impl StudySweep {
    /// A sweep of `study` over `steps` values from `from` to `to`, spaced as the study is
    /// ([`Study::sweep`]); no values if the range is not one the study accepts.
    pub fn new(study: Study, from: f64, to: f64, steps: usize) -> Self {
        let xs = study
            .sweep(from, to, steps)
            .map(|s| s.values())
            .unwrap_or_default();
        let n = xs.len();
        Self {
            study,
            xs,
            rows: vec![None; n],
            fresh: vec![false; n],
            key: None,
            shared: None,
            next: 0,
        }
    }

    /// The design chart's sweep: both braces from 1e5 to 1e10 N/m.
    pub fn brace_stiffness() -> Self {
        Self::new(
            Study::BraceStiffness,
            STIFFNESS_RANGE.0,
            STIFFNESS_RANGE.1,
            STIFFNESS_STEPS,
        )
    }

    /// The speed chart's sweep: 0.5 to 40 m/s.
    pub fn speed() -> Self {
        Self::new(Study::Speed, SPEED_RANGE.0, SPEED_RANGE.1, SPEED_STEPS)
    }

    /// The study swept.
    pub fn study(&self) -> Study {
        self.study
    }

    /// The swept values.
    pub fn values(&self) -> &[f64] {
        &self.xs
    }

    /// Each swept value with its report, once computed (possibly for an earlier key).
    pub fn rows(&self) -> impl Iterator<Item = (f64, Option<&Report>)> + '_ {
        self.xs
            .iter()
            .zip(&self.rows)
            .map(|(&x, r)| (x, r.as_ref().map(|r| &r.report)))
    }

    /// Fraction of rows up to date.
    pub fn progress(&self) -> f64 {
        self.fresh.iter().filter(|&&f| f).count() as f64 / self.xs.len().max(1) as f64
    }

    /// Whether every row is up to date.
    pub fn done(&self) -> bool {
        self.fresh.iter().all(|&f| f)
    }

    /// The key of `scenario`: it with the swept value set to the first one, so that moving the
    /// swept value itself (the speed slider under the speed chart) keeps the rows.
    fn key_of(&self, scenario: &Scenario) -> Scenario {
        self.xs
            .first()
            .and_then(|&x| self.study.apply(scenario, x).ok())
            .unwrap_or_else(|| scenario.clone())
    }

    /// Restarts when the live scenario's key differs from the one computed for; then computes
    /// rows until `budget` is spent (at least one row per call).
    pub fn advance(&mut self, live: &Live, budget: Duration) {
        let start = Instant::now();
        let key = self.key_of(live.scenario());
        if self.key.as_ref() != Some(&key) {
            self.key = Some(key);
            self.fresh.fill(false);
            self.next = 0;
            self.shared = Shared::new(live.scenario(), Method::Spectral).ok();
        }
        while self.next < self.xs.len() {
            let i = self.next;
            self.rows[i] = self.shared.as_ref().and_then(|shared| {
                study_row(self.study, shared, self.xs[i], Method::Spectral).ok()
            });
            self.fresh[i] = true;
            self.next += 1;
            if start.elapsed() >= budget {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Location, Quantity, Spacing, spectral_report};

    #[test]
    fn ranges_and_counts_are_the_apps() {
        let s = StudySweep::brace_stiffness();
        assert_eq!(s.values().len(), 51);
        assert!((s.values()[0] / 1e5 - 1.0).abs() < 1e-12);
        assert!((s.values()[50] / 1e10 - 1.0).abs() < 1e-12);
        assert!(
            (s.values()[10] / 1e6 - 1.0).abs() < 1e-12,
            "geometric: {}",
            s.values()[10]
        );
        let v = StudySweep::speed();
        assert_eq!(v.values().len(), 80);
        assert_eq!((v.values()[0], v.values()[79]), (0.5, 40.0));
        assert_eq!(Study::Speed.default_sweep().spacing, Spacing::Linear);
    }

    #[test]
    fn a_speed_row_is_the_report_at_that_speed() {
        let Ok(live) = Live::new(&Scenario::default()) else {
            panic!("the default scenario builds");
        };
        let mut sweep = StudySweep::new(Study::Speed, 5.0, 25.0, 3);
        while !sweep.done() {
            sweep.advance(&live, Duration::from_secs(10));
        }
        let mut s = Scenario::default();
        s.run.speed = 15.0;
        let Ok(model) = crate::physics::Model::new(&s) else {
            panic!("builds");
        };
        let Ok(expected) = spectral_report(&model) else {
            panic!("reports");
        };
        let rows: Vec<_> = sweep.rows().collect();
        let Some(row) = rows[1].1 else {
            panic!("row computed");
        };
        let at = |r: &Report| r.rms(Quantity::Acceleration, Location::Point(1));
        assert_eq!(at(row), at(&expected));
        // Moving the swept value itself keeps the rows; another edit restarts them.
        let mut live_s = Scenario::default();
        live_s.run.speed = 30.0;
        assert_eq!(sweep.key_of(&live_s), sweep.key_of(&Scenario::default()));
        live_s.road.grade = crate::physics::RoadClass::D;
        assert_ne!(sweep.key_of(&live_s), sweep.key_of(&Scenario::default()));
    }
}

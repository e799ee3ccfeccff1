//! Parameter sweeps for the charts. A sweep is one of the paper's studies ([`Study`]) from
//! `physics::studies` over the live scenario: its values come from [`Study::sweep`], each row
//! from `physics::studies::study_rms_row` (the RMS values of the report at that value,
//! [`RowRms`]).
//!
//! The rows are computed by a [`SweepTask`] (in `sweep_worker`), one at a time, either
//! - in a Web Worker with its own instance of the wasm module (the page: [`SweepWorker`]), so
//!   the page's thread only receives finished rows, or
//! - within the frame, a few rows per frame until a time budget is spent (natively, in tests,
//!   and in a browser where the worker could not start).
//!
//! Each change of the live scenario's key restarts the sweep with a new generation; rows of an
//! older generation are dropped when they arrive, and old values stay on the chart until new
//! ones replace them.

use web_time::{Duration, Instant};

use crate::physics::{Scenario, Study};

use super::live::Live;
use super::sweep_worker::{RowRms, SweepJob, SweepRow, SweepTask, SweepWorker};

/// Lowest and highest brace stiffness of the design chart (and its slider), N/m.
pub const STIFFNESS_RANGE: (f64, f64) = (1e5, 1e10);
/// Values of the design chart's sweep (spaced geometrically).
pub const STIFFNESS_STEPS: usize = 51;
/// Lowest and highest speed of the speed chart (and the speed slider), m/s.
pub const SPEED_RANGE: (f64, f64) = (0.5, 40.0);
/// Values of the speed chart's sweep (spaced linearly).
pub const SPEED_STEPS: usize = 80;

/// What a frame gives the shown view for its background work.
#[derive(Clone, Copy)]
pub struct Work<'a> {
    /// Time the view may use within the frame (for rows computed in the frame).
    pub budget: Duration,
    /// The page's sweep worker, when it runs.
    pub worker: Option<&'a SweepWorker>,
}

impl Work<'_> {
    /// Work within the frame only, within `budget`.
    pub fn in_frame(budget: Duration) -> Self {
        Self {
            budget,
            worker: None,
        }
    }
}

/// One study swept over a range for the live scenario.
#[derive(Clone, Debug)]
pub struct StudySweep {
    study: Study,
    /// The swept values.
    xs: Vec<f64>,
    /// The row at each value, once computed (`None` also when that value has no valid model).
    rows: Vec<Option<RowRms>>,
    /// Which rows are up to date for the current key.
    fresh: Vec<bool>,
    /// The scenario (with the swept value set to the first one) the fresh rows are for.
    key: Option<Scenario>,
    /// Restarts so far (the generation of the rows wanted).
    generation: u64,
    /// The rows of the current generation computed in the frame, when not by a worker.
    local: Option<SweepTask>,
    /// Compute time of the rows received, ms (the last [`TOOK_WINDOW`]).
    took_ms: Vec<f64>,
}

/// Rows whose compute times [`StudySweep::row_ms`] summarises.
const TOOK_WINDOW: usize = 64;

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
            generation: 0,
            local: None,
            took_ms: Vec::new(),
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

    /// Each swept value with its RMS values, once computed (possibly for an earlier key).
    pub fn rows(&self) -> impl Iterator<Item = (f64, Option<&RowRms>)> + '_ {
        self.xs
            .iter()
            .zip(&self.rows)
            .map(|(&x, r)| (x, r.as_ref()))
    }

    /// Fraction of rows up to date.
    pub fn progress(&self) -> f64 {
        self.fresh.iter().filter(|&&f| f).count() as f64 / self.xs.len().max(1) as f64
    }

    /// Whether every row is up to date.
    pub fn done(&self) -> bool {
        self.fresh.iter().all(|&f| f)
    }

    /// Restarts so far.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Median compute time of the last rows received, ms (`None` before the first).
    pub fn row_ms(&self) -> Option<f64> {
        super::frame_timer::median(&self.took_ms)
    }

    /// The key of `scenario`: it with the swept value set to the first one, so that moving the
    /// swept value itself (the speed slider under the speed chart) keeps the rows.
    fn key_of(&self, scenario: &Scenario) -> Scenario {
        self.xs
            .first()
            .and_then(|&x| self.study.apply(scenario, x).ok())
            .unwrap_or_else(|| scenario.clone())
    }

    /// Restarts when the live scenario's key differs from the one computed for (posting the
    /// new job to the worker, if there is one); then takes the rows the worker has sent, or
    /// computes rows in the frame until `work.budget` is spent (at least one row per call).
    pub fn advance(&mut self, live: &Live, work: Work<'_>) {
        let worker = work.worker.filter(|w| w.running());
        let key = self.key_of(live.scenario());
        // A job the worker was given but cannot finish (it stopped) is computed here instead.
        let stranded = worker.is_none() && self.local.is_none() && !self.done();
        if self.key.as_ref() != Some(&key) || stranded {
            let job = self.job_for(live);
            match worker {
                Some(w) => {
                    w.post(&job);
                    self.local = None;
                }
                None => self.local = Some(SweepTask::new(job)),
            }
        }
        if let Some(w) = worker {
            for row in w.take(self.study) {
                self.receive(row);
            }
            return;
        }
        let start = Instant::now();
        while let Some(row) = self.local.as_mut().and_then(SweepTask::step) {
            self.receive(row);
            if start.elapsed() >= work.budget {
                break;
            }
        }
    }

    /// Restarts the sweep for the live scenario (a new generation, no row fresh) and returns
    /// the job of its rows.
    pub fn job_for(&mut self, live: &Live) -> SweepJob {
        self.key = Some(self.key_of(live.scenario()));
        self.fresh.fill(false);
        self.generation += 1;
        SweepJob {
            study: self.study,
            generation: self.generation,
            base: live.scenario().clone(),
            values: self.xs.clone(),
            profile: super::sweep_worker::ProfilePoints::of(live.scenario()),
        }
    }

    /// Stores a computed row, unless it is of another study or an older generation.
    pub fn receive(&mut self, row: SweepRow) {
        if row.study != self.study || row.generation != self.generation {
            return;
        }
        let Some(fresh) = self.fresh.get_mut(row.index) else {
            return;
        };
        *fresh = true;
        self.rows[row.index] = row.rms;
        if self.took_ms.len() == TOOK_WINDOW {
            self.took_ms.remove(0);
        }
        self.took_ms.push(row.took_ms);
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::app::sweep_worker::{WorkerQueue, parse_row};
    use crate::physics::{Location, Quantity, RoadClass, Spacing, spectral_report};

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
            sweep.advance(&live, Work::in_frame(Duration::from_secs(10)));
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
        let at = Location::Point(1);
        assert_eq!(
            row.rms(Quantity::Acceleration, at),
            expected.rms(Quantity::Acceleration, at)
        );
        // Moving the swept value itself keeps the rows; another edit restarts them.
        let mut live_s = Scenario::default();
        live_s.run.speed = 30.0;
        assert_eq!(sweep.key_of(&live_s), sweep.key_of(&Scenario::default()));
        live_s.road.grade = crate::physics::RoadClass::D;
        assert_ne!(sweep.key_of(&live_s), sweep.key_of(&Scenario::default()));
    }

    /// Drives a sweep through a queue as the page and its worker would: the sweep posts the
    /// job, the queue runs it, and the rows come back as text.
    fn through_queue(sweep: &mut StudySweep, live: &Live, queue: &mut WorkerQueue) {
        let job = sweep.job_for(live);
        queue.post(&serde_json::to_string(&job).unwrap()).unwrap();
        while let Some(text) = queue.step() {
            sweep.receive(parse_row(&text).unwrap());
        }
    }

    #[test]
    fn rows_from_the_worker_equal_rows_computed_in_the_frame() {
        let mut s = Scenario::default();
        s.road.grade = RoadClass::C;
        let live = Live::new(&s).unwrap();
        let mut in_frame = StudySweep::new(Study::BraceStiffness, 1e6, 1e9, 4);
        while !in_frame.done() {
            in_frame.advance(&live, Work::in_frame(Duration::from_secs(10)));
        }
        let mut remote = StudySweep::new(Study::BraceStiffness, 1e6, 1e9, 4);
        let mut queue = WorkerQueue::default();
        through_queue(&mut remote, &live, &mut queue);
        assert!(remote.done());
        let at = |sw: &StudySweep, i: usize| {
            sw.rows()
                .nth(i)
                .unwrap()
                .1
                .unwrap()
                .rms(Quantity::Acceleration, Location::Point(1))
        };
        for i in 0..4 {
            // Bit for bit: the numbers survive the JSON both ways.
            assert_eq!(at(&remote, i), at(&in_frame, i), "row {i}");
            assert!(at(&remote, i).unwrap() > 0.0);
        }
    }

    #[test]
    fn a_new_job_replaces_the_old_one_and_stale_rows_are_dropped() {
        let live = Live::new(&Scenario::default()).unwrap();
        let mut sweep = StudySweep::new(Study::Speed, 5.0, 25.0, 5);
        let mut queue = WorkerQueue::default();
        let old = sweep.job_for(&live);
        queue.post(&serde_json::to_string(&old).unwrap()).unwrap();
        let first = parse_row(&queue.step().unwrap()).unwrap();
        assert_eq!((first.index, first.generation), (0, old.generation));
        // The user changes the grade: a new generation, whose job replaces the old one.
        let mut s = Scenario::default();
        s.road.grade = RoadClass::D;
        let live = Live::new(&s).unwrap();
        let new = sweep.job_for(&live);
        assert!(new.generation > old.generation);
        queue.post(&serde_json::to_string(&new).unwrap()).unwrap();
        // A row of the old job that was already on its way is ignored.
        sweep.receive(first);
        assert_eq!(sweep.progress(), 0.0);
        let mut rows = Vec::new();
        while let Some(text) = queue.step() {
            rows.push(parse_row(&text).unwrap());
        }
        assert_eq!(rows.len(), 5, "only the new job's rows");
        assert!(rows.iter().all(|r| r.generation == new.generation));
        for r in rows {
            sweep.receive(r);
        }
        assert!(sweep.done());
    }

    #[test]
    fn studies_take_turns_and_bad_messages_are_errors() {
        let live = Live::new(&Scenario::default()).unwrap();
        let mut queue = WorkerQueue::default();
        let mut a = StudySweep::new(Study::Speed, 5.0, 25.0, 3);
        let mut b = StudySweep::new(Study::BraceStiffness, 1e6, 1e8, 3);
        for job in [a.job_for(&live), b.job_for(&live)] {
            queue.post(&serde_json::to_string(&job).unwrap()).unwrap();
        }
        let order: Vec<Study> = std::iter::from_fn(|| queue.step())
            .map(|t| parse_row(&t).unwrap().study)
            .collect();
        assert_eq!(
            order,
            [Study::Speed, Study::BraceStiffness].repeat(3),
            "one row of each in turn"
        );
        assert!(queue.post("{\"study\": \"speed\"}").is_err());
        assert!(queue.post("not json").is_err());
        assert!(queue.step().is_none());
    }
}

//! The sweeps' Web Worker: both of its ends.
//!
//! - [`WorkerQueue`] is the worker's side, run by `assets/sweep_worker.js` in the worker's own
//!   instance of this wasm module (through `beamride_worker_post` / `beamride_worker_step` in
//!   `web.rs`): it holds the latest [`SweepJob`] of each study and computes one row per step,
//!   taking the studies in turn. Plain Rust, tested natively.
//! - [`SweepWorker`] is the page's side (wasm only): it starts the worker, hands it the
//!   already compiled module (so the worker compiles nothing), posts jobs, and collects the
//!   rows the worker posts back until the sweep asks for them. Natively there is no worker:
//!   the type has no values and sweeps run within the frame.
//!
//! Messages are JSON text both ways; numbers survive the trip bit for bit (`serde_json`'s
//! `float_roundtrip`), so a row from the worker equals the row computed on the page.

use serde::{Deserialize, Serialize};
use web_time::Instant;

use crate::physics::studies::{Shared, Study, study_rms_row};
use crate::physics::{
    DesignPoint, DesignSpace, Location, MeasuredProfile, Method, ProfileSource, Quantity, Report,
    Scenario, evaluate_design,
};

/// The RMS values of one row: every channel of its report, by quantity and location (what a
/// chart draws, and all a worker sends back).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RowRms {
    channels: Vec<(Quantity, Location, f64)>,
}

impl RowRms {
    /// The RMS values of `report`.
    pub fn of(report: &Report) -> Self {
        Self {
            channels: report
                .channels
                .iter()
                .map(|c| (c.quantity, c.location, c.rms))
                .collect(),
        }
    }

    /// The RMS of `quantity` at `location`, in SI units, if the row has that channel.
    pub fn rms(&self, quantity: Quantity, location: Location) -> Option<f64> {
        self.channels
            .iter()
            .find(|&&(q, l, _)| q == quantity && l == location)
            .map(|c| c.2)
    }
}

/// The rows to compute: `study` over `values` for `base`. What the page posts to its worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepJob {
    /// Which sweep (one per study), and so which chart the rows are for.
    pub study: Study,
    /// Counts the sweep's restarts; rows of an older generation are stale.
    pub generation: u64,
    /// The scenario swept.
    pub base: Scenario,
    /// The swept values, in row order.
    pub values: Vec<f64>,
    /// The measured road profile of `base`, as numbers: a scenario's JSON names its profile
    /// but does not carry it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfilePoints>,
}

/// A measured profile as numbers ([`MeasuredProfile::from_even`] reads them back bit for bit).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfilePoints {
    /// Its file.
    pub source: String,
    /// Grid spacing, m.
    pub spacing: f64,
    /// Heights, line removed, m.
    pub heights: Vec<f64>,
}

impl ProfilePoints {
    /// The profile of a scenario, if it has one that has been read.
    pub fn of(s: &Scenario) -> Option<Self> {
        let p = s.road.profile.as_ref()?.profile()?;
        Some(Self {
            source: p.source().to_owned(),
            spacing: p.spacing(),
            heights: p.heights().to_vec(),
        })
    }
}

/// One computed row of a [`SweepJob`]. What a worker posts back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// The job's study.
    pub study: Study,
    /// The job's generation.
    pub generation: u64,
    /// Index of the value in the job's `values`.
    pub index: usize,
    /// Its RMS values (`None` when that value has no valid model).
    pub rms: Option<RowRms>,
    /// Time the row took to compute, ms.
    pub took_ms: f64,
}

/// Computes a job's rows in order, one per [`SweepTask::step`]. The rows share one [`Shared`]
/// (the base structure and its spectral solver): a speed sweep reuses the solver for every row,
/// a stiffness sweep builds one per row.
#[derive(Clone, Debug)]
pub struct SweepTask {
    job: SweepJob,
    /// Built on the first step (`None` inside when the scenario cannot be built).
    shared: Option<Option<Shared>>,
    next: usize,
}

/// Puts the profile a job's JSON carried as numbers back on its scenario: it is driven on it
/// again.
fn restore_profile(base: &mut Scenario, profile: Option<ProfilePoints>) {
    if let Some(p) = profile
        && let Ok(profile) = MeasuredProfile::from_even(&p.source, p.spacing, p.heights)
    {
        let mut source = ProfileSource::read(profile);
        if let Some(named) = &base.road.profile {
            source = source.renamed(named.name());
        }
        base.road.profile = Some(source);
    }
}

impl SweepTask {
    /// The task of `job`, nothing computed yet.
    pub fn new(mut job: SweepJob) -> Self {
        restore_profile(&mut job.base, job.profile.take());
        Self {
            job,
            shared: None,
            next: 0,
        }
    }

    /// The job's study.
    pub fn study(&self) -> Study {
        self.job.study
    }

    /// Whether every row has been computed.
    pub fn done(&self) -> bool {
        self.next >= self.job.values.len()
    }

    /// Computes the next row, if any is left.
    pub fn step(&mut self) -> Option<SweepRow> {
        let index = self.next;
        let &value = self.job.values.get(index)?;
        let start = Instant::now();
        let job = &self.job;
        let shared = self
            .shared
            .get_or_insert_with(|| Shared::new(&job.base, Method::Spectral).ok());
        let rms = shared.as_ref().and_then(|shared| {
            study_rms_row(job.study, shared, value)
                .ok()
                .map(|row| RowRms::of(&row.report))
        });
        self.next += 1;
        Some(SweepRow {
            study: job.study,
            generation: job.generation,
            index,
            rms,
            took_ms: 1e3 * start.elapsed().as_secs_f64(),
        })
    }
}

/// The advisor tab's designs to judge: `designs` of `space` for `base`. What the page posts to
/// its worker for the design grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignJob {
    /// Counts the grid's restarts; designs of an older generation are stale.
    pub generation: u64,
    /// The scenario judged.
    pub base: Scenario,
    /// The question.
    pub space: DesignSpace,
    /// The designs' values, in grid order.
    pub designs: Vec<Vec<f64>>,
    /// The measured road profile of `base`, as numbers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfilePoints>,
}

/// One judged design of a [`DesignJob`]. What a worker posts back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignRow {
    /// The job's generation.
    pub generation: u64,
    /// Index of the design in the job's `designs`.
    pub index: usize,
    /// Its verdict.
    pub point: DesignPoint,
    /// Time it took to judge, ms.
    pub took_ms: f64,
}

/// Judges a design job's designs in order, one per [`DesignTask::step`].
#[derive(Clone, Debug)]
pub struct DesignTask {
    job: DesignJob,
    next: usize,
}

impl DesignTask {
    /// The task of `job`, nothing judged yet.
    pub fn new(mut job: DesignJob) -> Self {
        restore_profile(&mut job.base, job.profile.take());
        Self { job, next: 0 }
    }

    /// Judges the next design, if any is left.
    pub fn step(&mut self) -> Option<DesignRow> {
        let index = self.next;
        let values = self.job.designs.get(index)?;
        let start = Instant::now();
        let point = evaluate_design(&self.job.base, &self.job.space, values);
        self.next += 1;
        Some(DesignRow {
            generation: self.job.generation,
            index,
            point,
            took_ms: 1e3 * start.elapsed().as_secs_f64(),
        })
    }
}

/// A message the page posts: a sweep's rows or the design grid's designs (told apart by their
/// fields).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Job {
    /// The advisor's grid.
    Design(DesignJob),
    /// A chart's sweep.
    Sweep(SweepJob),
}

/// A message the worker posts back.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Row {
    /// A judged design.
    Design(DesignRow),
    /// A sweep's row.
    Sweep(SweepRow),
}

/// The worker's side: the latest job of each study and the latest design job, computed a row
/// at a time, taking them in turn.
#[derive(Debug, Default)]
pub struct WorkerQueue {
    tasks: Vec<SweepTask>,
    design: Option<DesignTask>,
    /// The task whose row comes next: an index in `tasks`, or `tasks.len()` for the design.
    turn: usize,
}

impl WorkerQueue {
    /// Takes a job (JSON of a [`SweepJob`] or a [`DesignJob`]); it replaces any earlier job of
    /// its study (or the earlier design job), whose remaining rows are no longer wanted.
    pub fn post(&mut self, message: &str) -> Result<(), serde_json::Error> {
        match serde_json::from_str(message)? {
            Job::Sweep(job) => {
                let task = SweepTask::new(job);
                match self.tasks.iter_mut().find(|t| t.study() == task.study()) {
                    Some(old) => *old = task,
                    None => self.tasks.push(task),
                }
            }
            Job::Design(job) => self.design = Some(DesignTask::new(job)),
        }
        Ok(())
    }

    /// Computes the next row of the next job with rows left, as JSON of a [`SweepRow`] or a
    /// [`DesignRow`]; `None` when every job is done.
    pub fn step(&mut self) -> Option<String> {
        let n = self.tasks.len() + 1;
        for k in 0..n {
            let i = (self.turn + k) % n;
            let row = match self.tasks.get_mut(i) {
                Some(task) => task.step().map(Row::Sweep),
                None => self
                    .design
                    .as_mut()
                    .and_then(DesignTask::step)
                    .map(Row::Design),
            };
            if let Some(row) = row {
                self.turn = (i + 1) % n;
                return serde_json::to_string(&row).ok();
            }
        }
        None
    }
}

/// Reads a sweep's row the worker posted.
pub fn parse_row(message: &str) -> Result<SweepRow, serde_json::Error> {
    serde_json::from_str(message)
}

/// Reads anything the worker posted: a sweep's row or a judged design.
pub fn parse_message(message: &str) -> Result<Row, serde_json::Error> {
    serde_json::from_str(message)
}

#[cfg(not(target_arch = "wasm32"))]
pub use native::SweepWorker;
#[cfg(target_arch = "wasm32")]
pub use page::SweepWorker;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use crate::physics::Study;

    use crate::app::sweep_worker::{DesignJob, DesignRow, SweepJob, SweepRow};

    /// No worker natively: this type has no values, so `Option<&SweepWorker>` is always `None`
    /// and every sweep runs within the frame.
    #[derive(Debug)]
    pub enum SweepWorker {}

    impl SweepWorker {
        /// There is no worker natively.
        pub fn spawn() -> Result<Self, String> {
            Err("natively, sweeps run within the frame".to_owned())
        }

        /// Whether the worker still runs.
        pub fn running(&self) -> bool {
            match *self {}
        }

        /// Posts a job.
        pub fn post(&self, _job: &SweepJob) {
            match *self {}
        }

        /// The rows of `study` received since the last call.
        pub fn take(&self, _study: Study) -> Vec<SweepRow> {
            match *self {}
        }

        /// Posts a design job.
        pub fn post_design(&self, _job: &DesignJob) {
            match *self {}
        }

        /// The judged designs received since the last call.
        pub fn take_designs(&self) -> Vec<DesignRow> {
            match *self {}
        }
    }
}

#[cfg(target_arch = "wasm32")]
mod page {
    use std::cell::RefCell;
    use std::rc::Rc;

    use wasm_bindgen::prelude::*;

    use crate::physics::Study;

    use crate::app::sweep_worker::{DesignJob, DesignRow, Row, SweepJob, SweepRow, parse_message};

    /// Where the worker's script is, relative to the page (the built folder's `assets/`).
    const SCRIPT: &str = "./assets/sweep_worker.js";

    /// What the worker has sent and the page has not yet taken.
    #[derive(Debug, Default)]
    struct Inbox {
        rows: Vec<SweepRow>,
        designs: Vec<DesignRow>,
        /// Why the worker stopped (a script that failed to load, an error inside it).
        stopped: Option<String>,
    }

    /// The page's handle on its sweep worker.
    pub struct SweepWorker {
        worker: web_sys::Worker,
        inbox: Rc<RefCell<Inbox>>,
        _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
        _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
    }

    impl std::fmt::Debug for SweepWorker {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.debug_struct("SweepWorker")
                .field("inbox", &self.inbox)
                .finish_non_exhaustive()
        }
    }

    impl SweepWorker {
        /// Starts the worker and hands it this page's compiled module. A failure is also
        /// logged to the console (sweeps then run on the page's thread).
        pub fn spawn() -> Result<Self, String> {
            let started = Self::start();
            if let Err(e) = &started {
                web_sys::console::warn_1(&format!("{e}; sweeps run on the page's thread").into());
            }
            started
        }

        fn start() -> Result<Self, String> {
            let options = web_sys::WorkerOptions::new();
            options.set_type(web_sys::WorkerType::Module);
            let worker = web_sys::Worker::new_with_options(SCRIPT, &options)
                .map_err(|e| format!("the sweep worker did not start: {e:?}"))?;
            let inbox = Rc::new(RefCell::new(Inbox::default()));
            let on_message = {
                let inbox = Rc::clone(&inbox);
                Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
                    move |event: web_sys::MessageEvent| {
                        let text = event.data().as_string().unwrap_or_default();
                        let mut inbox = inbox.borrow_mut();
                        match parse_message(&text) {
                            Ok(Row::Sweep(row)) => inbox.rows.push(row),
                            Ok(Row::Design(row)) => inbox.designs.push(row),
                            Err(_) => inbox.stopped = Some(text),
                        }
                    },
                )
            };
            let on_error = {
                let inbox = Rc::clone(&inbox);
                Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |event: web_sys::ErrorEvent| {
                    inbox.borrow_mut().stopped = Some(event.message());
                })
            };
            worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
            worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
            worker
                .post_message(&wasm_bindgen::module())
                .map_err(|e| format!("the sweep worker was not given the module: {e:?}"))?;
            Ok(Self {
                worker,
                inbox,
                _on_message: on_message,
                _on_error: on_error,
            })
        }

        /// Whether the worker still runs (once stopped, sweeps run within the frame).
        pub fn running(&self) -> bool {
            self.inbox.borrow().stopped.is_none()
        }

        /// Why the worker stopped, if it did.
        pub fn stopped(&self) -> Option<String> {
            self.inbox.borrow().stopped.clone()
        }

        /// Posts a job; it replaces the worker's earlier job of the same study.
        pub fn post(&self, job: &SweepJob) {
            self.send(job);
        }

        /// Posts a design job; it replaces the worker's earlier one.
        pub fn post_design(&self, job: &DesignJob) {
            self.send(job);
        }

        /// The judged designs received since the last call.
        pub fn take_designs(&self) -> Vec<DesignRow> {
            std::mem::take(&mut self.inbox.borrow_mut().designs)
        }

        fn send(&self, job: &impl serde::Serialize) {
            let sent = serde_json::to_string(job)
                .map_err(|e| format!("{e}"))
                .and_then(|text| {
                    self.worker
                        .post_message(&JsValue::from_str(&text))
                        .map_err(|e| format!("{e:?}"))
                });
            if let Err(e) = sent {
                self.inbox.borrow_mut().stopped = Some(format!("posting a sweep failed: {e}"));
            }
        }

        /// The rows of `study` received since the last call.
        pub fn take(&self, study: Study) -> Vec<SweepRow> {
            let mut inbox = self.inbox.borrow_mut();
            let (mine, others) = std::mem::take(&mut inbox.rows)
                .into_iter()
                .partition(|r| r.study == study);
            inbox.rows = others;
            mine
        }
    }

    impl Drop for SweepWorker {
        fn drop(&mut self) {
            self.worker.terminate();
        }
    }
}

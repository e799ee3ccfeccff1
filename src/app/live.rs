//! The live physics behind the app: the model, the spectral solver, the road and a running
//! Newmark simulation of one scenario, kept up to date as the user edits it.
//!
//! [`Live::apply`] rebuilds only what an edit needs: the road is regenerated only when its seed
//! or band change (grade and obstacle are cheap), the spectral solver only when `M`, `K` or `C`
//! change (a speed, grade or footprint edit reuses it), and the simulation carries its motion over
//! a model change ([`Simulation::continue_from`]) unless the number of DOFs changed. Stepping
//! ([`Live::advance`]) allocates nothing: the history is a preallocated ring buffer.

use crate::physics::beam::ShapeFunctions;
use crate::physics::integrator::{RunningStats, Simulation};
use crate::physics::modal::Modes;
use crate::physics::observables::paper_points;
use crate::physics::report::{Report, spectral_report_with};
use crate::physics::{Model, RoadInput, RoadProfile, Scenario, ScenarioError, SpectralSolver};

/// The paper's observation points #1, #2, #3.
pub const POINTS: usize = 3;

/// Channels of the time history: road under the front and rear tyre, then the deflection of
/// #1, #2, #3 (all m, dynamic, absolute).
pub const CHANNELS: usize = 2 + POINTS;

/// Samples kept in the time history.
const HISTORY_CAPACITY: usize = 2048;

/// Spacing of the history samples, s (the plots need no more).
const HISTORY_INTERVAL: f64 = 1.0 / 200.0;

/// Frequencies of the response PSD curve.
const PSD_SAMPLES: usize = 400;

/// A fixed-size ring buffer of time samples.
#[derive(Clone, Debug)]
pub struct History {
    time: Vec<f64>,
    values: Vec<[f64; CHANNELS]>,
    /// Index of the oldest sample.
    head: usize,
    len: usize,
}

impl Default for History {
    fn default() -> Self {
        Self {
            time: vec![0.0; HISTORY_CAPACITY],
            values: vec![[0.0; CHANNELS]; HISTORY_CAPACITY],
            head: 0,
            len: 0,
        }
    }
}

impl History {
    fn push(&mut self, t: f64, v: [f64; CHANNELS]) {
        let cap = self.time.len();
        let slot = (self.head + self.len) % cap;
        self.time[slot] = t;
        self.values[slot] = v;
        if self.len < cap {
            self.len += 1;
        } else {
            self.head = (self.head + 1) % cap;
        }
    }

    /// Forgets every sample.
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The samples oldest first: `(t, values)`.
    pub fn iter(&self) -> impl Iterator<Item = (f64, &[f64; CHANNELS])> + '_ {
        let cap = self.time.len();
        (0..self.len).map(move |i| {
            let j = (self.head + i) % cap;
            (self.time[j], &self.values[j])
        })
    }

    /// The newest time, s.
    pub fn last_time(&self) -> Option<f64> {
        (self.len > 0).then(|| self.time[(self.head + self.len - 1) % self.time.len()])
    }
}

/// The response PSD of the deflection at #1, #2, #3, m²/Hz, on a log-spaced frequency grid.
#[derive(Clone, Debug, Default)]
pub struct PsdCurves {
    /// Frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// One curve per point.
    pub deflection: [Vec<f64>; POINTS],
}

/// Everything computed from the current scenario.
pub struct Live {
    /// The scenario all of this is for.
    pub scenario: Scenario,
    /// Its model.
    pub model: Model,
    /// Its spectral solver.
    pub solver: SpectralSolver,
    /// Its stationary report (the exact RMS).
    pub report: Report,
    /// Undamped modes of the whole system.
    pub modes: Modes,
    /// Damped natural frequency (Hz) and damping ratio of each oscillating mode.
    pub damped: Vec<(f64, f64)>,
    /// Response PSD at the three points.
    pub psd: PsdCurves,
    /// The road realisation.
    pub road: RoadProfile,
    /// The running simulation.
    pub sim: Simulation,
    /// Time step of the simulation, s.
    pub dt: f64,
    /// Shape functions of #1, #2, #3.
    pub shapes: [ShapeFunctions; POINTS],
    /// Positions of #1, #2, #3 on the beam, m.
    pub point_x: [f64; POINTS],
    /// Running statistics since the last change: per point displacement, velocity,
    /// acceleration.
    pub stats: [RunningStats; 3 * POINTS],
    /// Simulated time at the last change, s.
    pub stats_since: f64,
    /// Road and beam time history.
    pub history: History,
    /// Increments on every applied change.
    pub revision: u64,
    /// Increments whenever `M`, `K` or `C` changed (the solver was rebuilt).
    pub model_revision: u64,
    /// Simulation steps taken in the last [`Live::advance`].
    pub last_steps: usize,
    accumulator: f64,
    history_every: u64,
    steps_since_sample: u64,
}

fn point_data(model: &Model) -> ([ShapeFunctions; POINTS], [f64; POINTS]) {
    let pts = paper_points(model.beam.length);
    let x = [pts[0].1, pts[1].1, pts[2].1];
    (x.map(|x| model.beam.shape_functions(x)), x)
}

fn psd_curves(model: &Model, solver: &SpectralSolver, x: &[f64; POINTS]) -> PsdCurves {
    let input = RoadInput::of(model);
    let (f0, f1) = input.frequency_band();
    let ratio = (f1 / f0).ln();
    let frequencies: Vec<f64> = (0..PSD_SAMPLES)
        .map(|i| f0 * (ratio * i as f64 / (PSD_SAMPLES - 1) as f64).exp())
        .collect();
    let names = ["#1", "#2", "#3"];
    let deflection = [0, 1, 2].map(|i| {
        let o = model.beam_deflection(names[i], x[i]);
        solver.response_psd(&input, &o, &frequencies)
    });
    PsdCurves {
        frequencies,
        deflection,
    }
}

impl Live {
    /// Builds everything for `scenario`, the truck's rear wheel at road coordinate 0.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        let model = Model::new(scenario)?;
        let solver = SpectralSolver::new(&model)?;
        let report = spectral_report_with(&model, &solver, &[])?;
        let modes = model.modes()?;
        let damped = solver.modes().damped_frequencies();
        let road = RoadProfile::generate(&scenario.road, 0.0);
        let dt = scenario.time_step();
        let sim = Simulation::new(&model, dt, &road, 0.0)?;
        let (shapes, point_x) = point_data(&model);
        let psd = psd_curves(&model, &solver, &point_x);
        Ok(Self {
            scenario: scenario.clone(),
            model,
            solver,
            report,
            modes,
            damped,
            psd,
            road,
            sim,
            dt,
            shapes,
            point_x,
            stats: [RunningStats::default(); 3 * POINTS],
            stats_since: 0.0,
            history: History::default(),
            revision: 0,
            model_revision: 0,
            last_steps: 0,
            accumulator: 0.0,
            history_every: history_every(dt),
            steps_since_sample: 0,
        })
    }

    /// Switches to `scenario`, rebuilding only what changed. On an error nothing changes.
    pub fn apply(&mut self, scenario: &Scenario) -> Result<(), ScenarioError> {
        if *scenario == self.scenario {
            return Ok(());
        }
        let model = Model::new(scenario)?;
        let same_matrices = model.mass == self.model.mass
            && model.stiffness == self.model.stiffness
            && model.damping == self.model.damping;
        let new_solver = if same_matrices {
            None
        } else {
            Some(SpectralSolver::new(&model)?)
        };
        let solver = new_solver.as_ref().unwrap_or(&self.solver);
        let report = spectral_report_with(&model, solver, &[])?;
        let modes = if same_matrices {
            None
        } else {
            Some(model.modes()?)
        };
        let new_road = (!self.road.matches(&scenario.road, 0.0))
            .then(|| RoadProfile::generate(&scenario.road, 0.0));
        let dt = scenario.time_step();
        let road = new_road.as_ref().unwrap_or(&self.road);
        let new_sim = if same_matrices && dt == self.dt {
            None
        } else {
            let rear = self.sim.wheel_positions()[1];
            let mut sim = Simulation::new(&model, dt, road, rear)?;
            if !sim.continue_from(&self.sim) {
                self.history.clear();
            }
            Some(sim)
        };
        let (shapes, point_x) = point_data(&model);
        let psd = psd_curves(&model, solver, &point_x);

        // Nothing failed: commit.
        if let Some(solver) = new_solver {
            self.damped = solver.modes().damped_frequencies();
            self.solver = solver;
            self.model_revision += 1;
        }
        if let Some(modes) = modes {
            self.modes = modes;
        }
        if let Some(road) = new_road {
            self.road = road;
        }
        self.road
            .set_grade_and_obstacle(scenario.road.grade, scenario.road.obstacle.clone());
        match new_sim {
            Some(sim) => self.sim = sim,
            None => self.sim.set_input(scenario.run.speed, model.contact_length),
        }
        self.dt = dt;
        self.history_every = history_every(dt);
        self.report = report;
        self.psd = psd;
        self.shapes = shapes;
        self.point_x = point_x;
        self.model = model;
        self.scenario = scenario.clone();
        self.revision += 1;
        self.reset_statistics();
        Ok(())
    }

    /// Restarts the running RMS (and the contact-loss counters) from now.
    pub fn reset_statistics(&mut self) {
        self.stats = [RunningStats::default(); 3 * POINTS];
        self.stats_since = self.sim.time();
        self.sim.reset_separation();
    }

    /// Puts the truck back at the start of the road, at rest.
    pub fn restart(&mut self) -> Result<(), ScenarioError> {
        self.sim = Simulation::new(&self.model, self.dt, &self.road, 0.0)?;
        self.history.clear();
        self.accumulator = 0.0;
        self.reset_statistics();
        Ok(())
    }

    /// Advances the simulation by `seconds` of simulated time, at most `max_steps` steps (the
    /// rest is dropped, so a slow frame slows the picture instead of piling up work). Returns the
    /// number of steps taken.
    pub fn advance(&mut self, seconds: f64, max_steps: usize) -> usize {
        self.accumulator += seconds.max(0.0);
        let wanted = (self.accumulator / self.dt).floor();
        let steps = if wanted > max_steps as f64 {
            self.accumulator = 0.0;
            max_steps
        } else {
            self.accumulator -= wanted * self.dt;
            wanted as usize
        };
        for _ in 0..steps {
            self.step();
        }
        self.last_steps = steps;
        steps
    }

    fn step(&mut self) {
        self.sim.step(&self.road);
        let mut sample = [0.0; CHANNELS];
        let road = self.sim.road_under_tyres();
        sample[0] = road[0].height;
        sample[1] = road[1].height;
        for (i, sh) in self.shapes.iter().enumerate() {
            let [d, v, a] = self.sim.beam_point(sh);
            self.stats[3 * i].push(d);
            self.stats[3 * i + 1].push(v);
            self.stats[3 * i + 2].push(a);
            sample[2 + i] = d;
        }
        self.steps_since_sample += 1;
        if self.steps_since_sample >= self.history_every {
            self.steps_since_sample = 0;
            self.history.push(self.sim.time(), sample);
        }
    }

    /// Running time-domain RMS since the last change: `[disp, vel, acc]` of point `i`.
    pub fn running_rms(&self, i: usize) -> [f64; 3] {
        [0, 1, 2].map(|q| self.stats[3 * i + q].rms())
    }

    /// Simulated seconds the running RMS covers.
    pub fn running_seconds(&self) -> f64 {
        self.sim.time() - self.stats_since
    }

    /// Whether each tyre (front, rear) is off the road right now.
    pub fn tyre_off_road(&self) -> [bool; 2] {
        let (s, d) = (self.sim.static_tyre_loads(), self.sim.tyre_forces());
        [s[0] + d[0] < 0.0, s[1] + d[1] < 0.0]
    }

    /// Whether each brace (front, rear) is in tension (slack, for a brace that can only push)
    /// right now.
    pub fn brace_slack(&self) -> [bool; 2] {
        let (s, d) = (self.sim.static_brace_loads(), self.sim.brace_forces());
        [s[0] + d[0] < 0.0, s[1] + d[1] < 0.0]
    }

    /// The road's summary as `beamride road --json` prints it, character for character.
    pub fn road_json(&self) -> String {
        serde_json::to_string(&self.road.summary()).unwrap_or_default()
    }

    /// The scenario and its stationary RMS in the shape `beamride rms --json` prints.
    pub fn state_json(&self) -> serde_json::Value {
        let r = &self.report;
        serde_json::json!({
            "scenario": self.scenario,
            "method": r.method,
            "points": r.points,
            "braces": r.braces,
            "tyres": r.tyres,
            "contact_length": r.contact_length,
            "relative_error": r.relative_error,
            "time_step": r.time_step,
            "separation": r.separation,
        })
    }
}

fn history_every(dt: f64) -> u64 {
    ((HISTORY_INTERVAL / dt).round() as u64).max(1)
}

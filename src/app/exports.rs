//! What the page can read of the app: its state, scenario TOML and road as the last frame left
//! them, and the frame-time readout (the browser test and the page's exported functions in
//! `web.rs` read these; natively nothing does).

use std::cell::RefCell;

thread_local! {
    static EXPORTED: RefCell<Exported> = const { RefCell::new(Exported::EMPTY) };
    static FRAME_TIME: RefCell<FrameTimes> = const { RefCell::new(FrameTimes::ZERO) };
}

/// The frame-time readout the page can read (see [`frame_time`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FrameTimes {
    /// Smoothed (mean) app frame time, ms.
    #[serde(rename = "frame_ms")]
    pub mean_ms: f64,
    /// Median app frame time, ms.
    #[serde(rename = "median_frame_ms")]
    pub median_ms: f64,
    /// Worst app frame time of the window, ms.
    #[serde(rename = "worst_frame_ms")]
    pub worst_ms: f64,
    /// Simulation time per frame, ms.
    pub simulation_ms: f64,
    /// Sweep time per frame, ms.
    pub sweeps_ms: f64,
    /// Simulation steps of the last frame.
    pub steps: usize,
    /// Frames drawn while the shown chart's sweep computed (edits excluded), in all.
    pub sweep_frames: usize,
    /// The app frame times of the last 300 of those, ms, oldest first (the page takes their
    /// worst and percentiles).
    pub sweep_frames_ms: Vec<f64>,
    /// Median time one row of the shown chart's sweep took to compute, ms (0 before any).
    pub sweep_row_ms: f64,
    /// Whether the sweeps run in the page's Web Worker (else within the frame).
    pub sweep_worker: bool,
    /// Frames the statistics cover.
    pub frames: usize,
}

impl FrameTimes {
    const ZERO: Self = Self {
        mean_ms: 0.0,
        median_ms: 0.0,
        worst_ms: 0.0,
        simulation_ms: 0.0,
        sweeps_ms: 0.0,
        steps: 0,
        sweep_frames: 0,
        sweep_frames_ms: Vec::new(),
        sweep_row_ms: 0.0,
        sweep_worker: false,
        frames: 0,
    };
}

/// What the page can read of the app (see `web.rs`).
struct Exported {
    /// [`super::Live::state_json`].
    state: String,
    /// The scenario as TOML.
    toml: String,
    /// [`super::Live::road_json`].
    road: String,
}

impl Exported {
    const EMPTY: Self = Self {
        state: String::new(),
        toml: String::new(),
        road: String::new(),
    };
}

/// The frame-time readout as JSON: smoothed and worst app frame time, simulation time per
/// frame (ms) and the steps of the last frame.
pub fn frame_time() -> String {
    FRAME_TIME.with(|f| serde_json::to_string(&*f.borrow()).unwrap_or_default())
}

/// The current scenario and its stationary RMS as JSON, in the shape of `beamride rms --json`
/// (empty before the first frame).
pub fn state() -> String {
    EXPORTED.with(|e| e.borrow().state.clone())
}

/// The current scenario as TOML.
pub fn toml() -> String {
    EXPORTED.with(|e| e.borrow().toml.clone())
}

/// The road's summary as JSON, in the shape of `beamride road --json` (its digest identifies the
/// realisation bit for bit).
pub fn road() -> String {
    EXPORTED.with(|e| e.borrow().road.clone())
}

/// Publishes the state, scenario TOML and road summary the page reads.
pub fn publish(state: String, toml: String, road: String) {
    EXPORTED.with(|e| *e.borrow_mut() = Exported { state, toml, road });
}

/// Refills the frame-time readout in place (`fill` gets last frame's, to reuse its buffers).
pub fn publish_frame_times(fill: impl FnOnce(&mut FrameTimes)) {
    FRAME_TIME.with(|f| fill(&mut f.borrow_mut()));
}

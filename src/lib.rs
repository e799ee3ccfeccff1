//! beamride: how a beam-shaped package carried on braces on a truck vibrates over a rough road.
//!
//! - [`physics`]: the model and its solvers (no UI);
#![doc = "- `cli` (native only): the command line."]
//! - [`app`]: the eframe/egui visualiser, native and wasm;
//! - [`palette`]: the point colours the app and the figures share.

pub mod app;
pub mod palette;
pub mod physics;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;

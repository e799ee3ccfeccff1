//! The app, headless (egui_kittest): controls, links, layout, lessons, readouts, the scene and the
//! snapshot images.
//!
//! One test binary of three (physics, cli, app): each links the whole crate, so fewer binaries
//! link faster. Each module is one file of `tests/`.

mod common;

mod app_advisor;
mod app_charts;
mod app_controls;
mod app_fragment;
mod app_layout;
mod app_lessons;
mod app_readouts;
mod app_road_file;
mod app_route;
mod app_scene;
mod app_snapshots;

//! The command line: every command's output, the golden outputs of the paper's defaults, and the
//! trip answers as the CLI prints them.
//!
//! One test binary of three (physics, cli, app): each links the whole crate, so fewer binaries
//! link faster. Each module is one file of `tests/`.

mod common;

mod advise_cli;
mod cli;
mod golden;
mod road_profiles_cli;
mod trip;

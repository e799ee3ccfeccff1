//! The physics of a beam-shaped package on braces on a half-car over a rough road.
//!
//! Knows nothing of any UI: the app and the CLI call into it. One file per part of the model:
//!
//! - [`scenario`]: every parameter, defaults (paper Table 1 with errata), validation;
//! - [`beam`]: Hermite elements, consistent mass, interpolation `w(x)`;
//! - [`vehicle`], [`braces`]: the half-car and the braces as elongations linear in `Z`;
//! - [`assembly`]: `M`, `K`, `C` by the one rule `k·a·aᵀ`;
//! - [`rayleigh`], [`modal`]: Rayleigh damping, undamped and complex modes;
//! - [`statics`], static deflections and loads;
//! - [`road`], [`contact`]: ISO 8608 realisations, point and patch contact, tyre footprints;
//! - [`integrator`], Newmark-β;
//! - [`spectral`], the exact stationary RMS;
//! - [`observables`], [`report`]: what is reported, by either method.

pub mod assembly;
pub mod beam;
pub mod braces;
pub mod contact;
pub mod error;
pub mod fft;
pub mod integrator;
pub mod modal;
pub mod observables;
pub mod rayleigh;
pub mod report;
pub mod road;
pub mod scenario;
pub mod spectral;
pub mod statics;
pub mod studies;
pub mod vehicle;

pub use assembly::Model;
pub use error::ScenarioError;
pub use report::{Method, Report};
pub use road::{RoadClass, RoadProfile};
pub use scenario::{ContactModel, Scenario};
pub use spectral::{RoadInput, SpectralSolver};

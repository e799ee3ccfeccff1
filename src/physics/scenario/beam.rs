//! The package's parameters: a free-free Euler-Bernoulli beam.

use serde::{Deserialize, Serialize};

use crate::physics::section::SectionParams;

/// The beam-shaped package: a free-free Euler-Bernoulli beam.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BeamParams {
    /// Beam length `L`, m.
    pub length: f64,
    /// Flexural rigidity `EI`, N·m².
    pub flexural_rigidity: f64,
    /// Mass per unit length `ρA`, kg/m.
    pub mass_per_length: f64,
    /// Number of equal Hermite-cubic elements (paper: 4).
    pub elements: usize,
    /// Rayleigh damping ratio `ζ` at the first two modes of the beam on its braces (paper: 0.02).
    pub damping_ratio: f64,
    /// The cross-section and material, for stress (default: the assumed concrete rectangle
    /// fitted to `EI` and `ρA`).
    pub section: SectionParams,
}

impl Default for BeamParams {
    fn default() -> Self {
        Self {
            length: 8.66,
            flexural_rigidity: 3.0e7,
            mass_per_length: 230.95,
            elements: 4,
            damping_ratio: 0.02,
            section: SectionParams::default(),
        }
    }
}

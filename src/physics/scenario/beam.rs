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
    /// Rayleigh damping ratio `ζ` at the first two modes of the beam on its braces (paper: 0.02);
    /// with the modal model, the ratio of every elastic mode `modal_damping_ratios` does not list.
    pub damping_ratio: f64,
    /// How the beam's damping is modelled (`docs/model.md` §20); the paper's Rayleigh fit on
    /// absolute velocities unless set.
    #[serde(skip_serializing_if = "DampingModel::is_paper")]
    pub damping_model: DampingModel,
    /// The modal model's damping ratio of each elastic mode of the free beam, lowest first;
    /// modes beyond the list take its last entry (empty: `damping_ratio` for every mode).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub modal_damping_ratios: Vec<f64>,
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
            damping_model: DampingModel::default(),
            modal_damping_ratios: Vec::new(),
            section: SectionParams::default(),
        }
    }
}

/// How the beam's damping is modelled: what moves it and what it damps against.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DampingModel {
    /// The paper's: `Cb = α·Mb + β·Kb` on the beam's absolute velocities, `α`, `β` fitted to
    /// `damping_ratio` at the first two modes of the beam on grounded braces. Its `α·Mb` term
    /// damps the beam's motion against the ground, not against the truck.
    #[default]
    Rayleigh,
    /// The same `α`, `β`, with `α·Mb` acting on the beam's velocity relative to the truck bed
    /// (the line through the braces' body points): no damper to the ground, and no force when
    /// the beam and the truck move together.
    RelativeRayleigh,
    /// Each elastic mode of the free beam damped at its own ratio (`modal_damping_ratios`,
    /// else `damping_ratio`), its rigid-body motion not at all.
    Modal,
}

impl DampingModel {
    /// Every model, in the order the app lists them.
    pub const ALL: [Self; 3] = [Self::Rayleigh, Self::RelativeRayleigh, Self::Modal];

    /// Whether this is the paper's model (the default a scenario file need not name).
    pub fn is_paper(&self) -> bool {
        *self == Self::Rayleigh
    }

    /// The name a scenario file, a link and the command line use.
    pub fn key(self) -> &'static str {
        match self {
            Self::Rayleigh => "rayleigh",
            Self::RelativeRayleigh => "relative-rayleigh",
            Self::Modal => "modal",
        }
    }
}

impl std::fmt::Display for DampingModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.key())
    }
}

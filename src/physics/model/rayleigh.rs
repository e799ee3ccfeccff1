//! Rayleigh damping of the beam, `Cb = α·Mb + β·Kb`, from a modal analysis of the beam on its
//! braces with the braces fixed to the ground (paper Section 3; `docs/model.md`).

use std::f64::consts::PI;

use nalgebra::DMatrix;

use super::beam::Beam;
use super::braces::PlacedBrace;
use crate::physics::eigen;
use crate::physics::error::ScenarioError;

/// Rayleigh coefficients and the two modes they were fitted to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rayleigh {
    /// Mass-proportional coefficient `α`, 1/s.
    pub alpha: f64,
    /// Stiffness-proportional coefficient `β`, s.
    pub beta: f64,
    /// First natural angular frequency of the beam on fixed braces, rad/s.
    pub omega1: f64,
    /// Second natural angular frequency of the beam on fixed braces, rad/s.
    pub omega2: f64,
}

impl Rayleigh {
    /// Coefficients giving damping ratio `zeta` at both `omega1` and `omega2`:
    /// `α = 2ζω1ω2/(ω1+ω2)`, `β = 2ζ/(ω1+ω2)`.
    pub fn fit(omega1: f64, omega2: f64, zeta: f64) -> Self {
        Self {
            alpha: 2.0 * zeta * omega1 * omega2 / (omega1 + omega2),
            beta: 2.0 * zeta / (omega1 + omega2),
            omega1,
            omega2,
        }
    }

    /// The damping ratio the Rayleigh model gives a mode of angular frequency `omega`:
    /// `ζ(ω) = α/(2ω) + β·ω/2`.
    pub fn damping_ratio(&self, omega: f64) -> f64 {
        self.alpha / (2.0 * omega) + self.beta * omega / 2.0
    }

    /// The two fitted natural frequencies, Hz.
    pub fn frequencies_hz(&self) -> [f64; 2] {
        [self.omega1 / (2.0 * PI), self.omega2 / (2.0 * PI)]
    }
}

/// Stiffness of the beam on its braces with the body end of each brace held fixed:
/// `Kb + Σ k·h·hᵀ`, `h` the Hermite interpolation row at the brace.
pub fn beam_on_fixed_braces(beam: &Beam, braces: &[PlacedBrace]) -> DMatrix<f64> {
    let mut k = beam.stiffness();
    let nb = beam.dofs();
    for b in braces {
        for &(i, ai) in b.elongation.iter().filter(|(i, _)| *i < nb) {
            for &(j, aj) in b.elongation.iter().filter(|(j, _)| *j < nb) {
                k[(i, j)] += b.brace.stiffness * ai * aj;
            }
        }
    }
    k
}

/// Fits the Rayleigh coefficients of `beam` on `braces` for damping ratio `zeta`.
pub fn fit_beam_on_braces(
    beam: &Beam,
    braces: &[PlacedBrace],
    zeta: f64,
) -> Result<Rayleigh, ScenarioError> {
    let modes = eigen::undamped_modes(&beam.mass_matrix(), &beam_on_fixed_braces(beam, braces))?;
    let w = &modes.angular_frequencies;
    if w.len() < 2 || w[0] <= 0.0 {
        return Err(ScenarioError::Numerical(
            "the beam on its braces has a rigid-body mode; Rayleigh damping needs two positive \
             natural frequencies: braces.front.stiffness, braces.rear.stiffness (1 to 1e14 N/m) \
             or beam.flexural_rigidity are too small for beam.mass_per_length"
                .into(),
        ));
    }
    Ok(Rayleigh::fit(w[0], w[1], zeta))
}

//! The beam's damping under each [`DampingModel`] (`docs/model.md` §20): the matrix it adds to
//! the system's `C`, and the distributed force field the bending moment's equilibrium needs.
//!
//! Each model's beam force is `−Cb·ż` on the beam's DOFs. The Rayleigh models' `α·Mb` term and
//! the modal model are a distributed force `−ρA·Σ N_j(ξ)·(G·ż)_j` (`N_j` the Hermite shape
//! functions: `Mb·G·ż` is that field's consistent nodal load), `G` an `nb × n` matrix; the
//! `β·Kb` term is the material's own (it is part of the section's internal moment).

use nalgebra::DMatrix;

use super::beam::Beam;
use super::braces::{self, PlacedBrace};
use super::dofs::{Dofs, LinearForm};
use super::rayleigh::Rayleigh;
use crate::physics::eigen;
use crate::physics::error::ScenarioError;
use crate::physics::scenario::{BeamParams, DampingModel};

/// Free-free Euler–Bernoulli beams have two rigid-body modes (bounce and pitch).
const RIGID_MODES: usize = 2;

/// The beam's damping as assembled.
#[derive(Clone, Debug)]
pub struct BeamDamping {
    /// Its part of the system's `C`, `n × n`.
    pub matrix: DMatrix<f64>,
    /// `G` of the distributed force `−ρA·N·G·ż`, `nb × n`; `None` for the paper's model, where
    /// it is `α` on the beam's own DOFs.
    pub distributed: Option<DMatrix<f64>>,
    /// Each elastic mode of the free beam and the ratio it is damped at (modal model only),
    /// `(ω rad/s, ζ)`.
    pub modal_ratios: Vec<(f64, f64)>,
}

/// The vertical motion of the truck bed under the beam's `x` (the line through the braces'
/// body points, mapped onto the beam through their beam positions) as a form of the bodies'
/// DOFs: at a brace, the motion of its body point.
pub fn bed_motion(braces: &[PlacedBrace], dofs: &Dofs, x: f64) -> LinearForm {
    let (front, rear) = (&braces[0], &braces[braces.len() - 1]);
    if front.body == rear.body {
        let (body, offset) = braces::bed_offset(braces, x);
        return dofs.body(body).point(offset, 1.0).to_vec();
    }
    let (l1, l2) = (front.brace.beam_position, rear.brace.beam_position);
    let t = (x - l2) / (l1 - l2);
    let mut form = Vec::new();
    for (brace, share) in [(front, t), (rear, 1.0 - t)] {
        form.extend(dofs.body(brace.body).point(brace.body_offset, share));
    }
    form
}

/// `B` (`nb × n`): the truck bed's motion in the beam's DOFs, each node's deflection and slope
/// of the bed line (a line, so the Hermite cubics carry it exactly between the nodes).
fn bed_in_beam_dofs(beam: &Beam, braces: &[PlacedBrace], dofs: &Dofs) -> DMatrix<f64> {
    let nb = dofs.beam;
    let mut b = DMatrix::zeros(nb, dofs.total);
    let h = beam.element_length();
    for node in 0..=beam.elements {
        let x = node as f64 * h;
        for (j, c) in bed_motion(braces, dofs, x) {
            b[(2 * node, j)] += c;
        }
        // The slope of a line: its rise over one metre.
        for (j, c) in bed_motion(braces, dofs, x + 1.0) {
            b[(2 * node + 1, j)] += c;
        }
        for (j, c) in bed_motion(braces, dofs, x) {
            b[(2 * node + 1, j)] -= c;
        }
    }
    b
}

/// Assembles the beam's damping of `params`' model.
pub fn assemble(
    params: &BeamParams,
    beam: &Beam,
    braces: &[PlacedBrace],
    dofs: &Dofs,
    rayleigh: &Rayleigh,
) -> Result<BeamDamping, ScenarioError> {
    let (n, nb) = (dofs.total, dofs.beam);
    let (mb, kb) = (beam.mass_matrix(), beam.stiffness());
    let mut matrix = DMatrix::zeros(n, n);
    match params.damping_model {
        DampingModel::Rayleigh => {
            matrix
                .view_mut((0, 0), (nb, nb))
                .copy_from(&(&mb * rayleigh.alpha + &kb * rayleigh.beta));
            Ok(BeamDamping {
                matrix,
                distributed: None,
                modal_ratios: Vec::new(),
            })
        }
        DampingModel::RelativeRayleigh => {
            // R·ż = the beam's velocity relative to the bed; α·Rᵀ·Mb·R is a damper between the
            // two (its reaction on the body), β·Kb acts on bending alone already.
            let mut r = -bed_in_beam_dofs(beam, braces, dofs);
            for i in 0..nb {
                r[(i, i)] += 1.0;
            }
            matrix += r.transpose() * &mb * &r * rayleigh.alpha;
            let mut block = matrix.view_mut((0, 0), (nb, nb));
            block += &kb * rayleigh.beta;
            Ok(BeamDamping {
                matrix,
                distributed: Some(r * rayleigh.alpha),
                modal_ratios: Vec::new(),
            })
        }
        DampingModel::Modal => {
            // Cb = Mb·Φ·diag(2ζω)·Φᵀ·Mb over the elastic modes (mass-normalised Φ): each is
            // damped at its ratio, the rigid-body modes (Mb-orthogonal to them) not at all.
            let modes = eigen::undamped_modes(&mb, &kb)?;
            let mut g = DMatrix::zeros(nb, nb);
            let mut modal_ratios = Vec::new();
            let listed = &params.modal_damping_ratios;
            for (k, &omega) in modes
                .angular_frequencies
                .iter()
                .enumerate()
                .skip(RIGID_MODES)
            {
                let i = k - RIGID_MODES;
                let zeta = listed
                    .get(i)
                    .or(listed.last())
                    .copied()
                    .unwrap_or(params.damping_ratio);
                let phi = modes.shapes.column(k);
                g += phi * phi.transpose() * (2.0 * zeta * omega);
                modal_ratios.push((omega, zeta));
            }
            let g = g * &mb;
            matrix.view_mut((0, 0), (nb, nb)).copy_from(&(&mb * &g));
            let mut distributed = DMatrix::zeros(nb, n);
            distributed.view_mut((0, 0), (nb, nb)).copy_from(&g);
            Ok(BeamDamping {
                matrix,
                distributed: Some(distributed),
                modal_ratios,
            })
        }
    }
}

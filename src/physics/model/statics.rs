//! Static equilibrium under gravity: `K·Z = F_g`, with the tyres resting on a flat road.
//!
//! The static brace and tyre loads come from the model itself, not from the paper's Eq. 5 (which
//! is misprinted; see `docs/model.md`). The two braces carry the beam as a statically determinate
//! pair of supports, so their loads are the moment balance `W·(L/2 − l2)/(l1 − l2)` and
//! `W·(l1 − L/2)/(l1 − l2)` whatever the beam's stiffness.

use nalgebra::DVector;

use super::{ConnectionKind, Structure};
use crate::physics::error::ScenarioError;
use crate::physics::scenario::GRAVITY;

/// Static deflections and loads.
#[derive(Clone, Debug)]
pub struct Statics {
    /// Static displacement `Z_s` (all DOFs), m and rad.
    pub displacement: DVector<f64>,
    /// Load the road carries at each axle's tyre, front first (positive: the road pushes up), N.
    pub tyre_loads: Vec<f64>,
    /// Compression of each brace, front first (positive: the brace pushes the beam up), N.
    pub brace_loads: Vec<f64>,
    /// Compression of each axle's suspension, front first, N.
    pub suspension_loads: Vec<f64>,
    /// Tension of each strap, N: its pretension (what it is tightened to at rest).
    pub strap_loads: Vec<f64>,
    /// Compression of each hitch, in the trailers' order (positive: the towed body rests on the
    /// coupling), N.
    pub hitch_loads: Vec<f64>,
    /// Compression of each axle group's pivot spring, N.
    pub group_loads: Vec<f64>,
}

impl Statics {
    /// Solves the static problem of `structure` under standard gravity.
    pub fn solve(structure: &Structure) -> Result<Self, ScenarioError> {
        let mut load = structure.gravity_load(GRAVITY);
        // A strap's pretension is its tension at rest: it pulls the beam down and the bed up
        // with `P`, and its stiffness does not share the static load (so that the tension at
        // rest is exactly `P`).
        let mut stiffness = structure.stiffness.clone();
        for s in &structure.straps {
            for &(i, a) in &s.elongation {
                load[i] -= s.strap.pretension * a;
                for &(j, b) in &s.elongation {
                    stiffness[(i, j)] -= s.strap.stiffness * a * b;
                }
            }
        }
        let displacement = stiffness
            .cholesky()
            .ok_or_else(|| {
                ScenarioError::Numerical("stiffness matrix is not positive definite".into())
            })?
            .solve(&load);
        let mut statics = Self {
            displacement,
            tyre_loads: Vec::new(),
            brace_loads: Vec::new(),
            suspension_loads: Vec::new(),
            strap_loads: Vec::new(),
            hitch_loads: Vec::new(),
            group_loads: Vec::new(),
        };
        for c in &structure.connections {
            let force = -c.stiffness
                * c.elongation
                    .iter()
                    .map(|&(i, a)| a * statics.displacement[i])
                    .sum::<f64>();
            match c.kind {
                ConnectionKind::Suspension(_) => statics.suspension_loads.push(force),
                ConnectionKind::Hitch(_) => statics.hitch_loads.push(force),
                ConnectionKind::GroupSuspension(_) => statics.group_loads.push(force),
                ConnectionKind::Tyre(_) => statics.tyre_loads.push(force),
                ConnectionKind::Brace(_) => statics.brace_loads.push(force),
                ConnectionKind::Strap(i) => statics
                    .strap_loads
                    .push(structure.straps[i].strap.pretension),
            }
        }
        Ok(statics)
    }

    /// Static deflection of the beam at `x`, m.
    pub fn beam_deflection(&self, structure: &Structure, x: f64) -> f64 {
        structure.beam.deflection(self.displacement.as_slice(), x)
    }
}

impl Statics {
    /// Static bending moment at `x` (sagging positive, as the dynamic
    /// [`Structure::bending_moment`]), N·m, from the equilibrium of the beam beyond `x`: its
    /// weight and the braces' static loads there, `−ρA·g·(L − x)²/2 + Σ_{l_i > x} (l_i − x)·R_i`.
    pub fn bending_moment(&self, structure: &Structure, x: f64) -> f64 {
        let beam = &structure.beam;
        let x = x.clamp(0.0, beam.length);
        let q = beam.mass_per_length * GRAVITY;
        let mut m = -q * (beam.length - x).powi(2) / 2.0;
        for (b, r) in structure.braces.iter().zip(&self.brace_loads) {
            let arm = b.brace.beam_position - x;
            if arm > 0.0 {
                m += arm * r;
            }
        }
        // A strap pulls the beam down with its tension.
        for (s, t) in structure.straps.iter().zip(&self.strap_loads) {
            let arm = s.strap.beam_position - x;
            if arm > 0.0 {
                m -= arm * t;
            }
        }
        m
    }

    /// The section of the largest static bending moment in magnitude, m from the left end: at a
    /// brace, or where the shear `ρA·g·(L − x) − Σ_{l_i > x} R_i` vanishes between braces (the
    /// moment is a parabola between them), whichever is larger; the first of equals.
    pub fn largest_moment_section(&self, structure: &Structure) -> f64 {
        let beam = &structure.beam;
        let q = beam.mass_per_length * GRAVITY;
        let mut cuts: Vec<f64> = structure
            .braces
            .iter()
            .map(|b| b.brace.beam_position)
            .chain(structure.straps.iter().map(|s| s.strap.beam_position))
            .collect();
        cuts.extend([0.0, beam.length]);
        cuts.sort_by(f64::total_cmp);
        let mut candidates = cuts.clone();
        for w in cuts.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            let braces: f64 = structure
                .braces
                .iter()
                .zip(&self.brace_loads)
                .filter(|(b, _)| b.brace.beam_position > mid)
                .map(|(_, r)| r)
                .sum();
            let straps: f64 = structure
                .straps
                .iter()
                .zip(&self.strap_loads)
                .filter(|(s, _)| s.strap.beam_position > mid)
                .map(|(_, t)| t)
                .sum();
            let beyond = braces - straps;
            let x = beam.length - beyond / q;
            if x > w[0] && x < w[1] {
                candidates.push(x);
            }
        }
        candidates.sort_by(f64::total_cmp);
        let mut best = (0.0, f64::NEG_INFINITY);
        for x in candidates {
            let m = self.bending_moment(structure, x).abs();
            if m > best.1 {
                best = (x, m);
            }
        }
        best.0
    }
}

//! What is reported: linear functionals of the state and the road input.
//!
//! An observable is `y = cᵀ·Z + dᵀ·Ż + eᵀ·Z̈ + Σ_i (e_i·r̄_i + g_i·dr̄_i/dt)`: beam deflection at
//! a point (`c = h(x)`), the bending moment (from the equilibrium of the beam beyond the section,
//! see [`Model::bending_moment_at`]), a brace force (`c = −k·a`, `d = −c·a`), a tyre force
//! (`c = −Kt` on the axle, plus the road). The same definition serves the Newmark run and the
//! spectral solver, so both report the same thing.

use super::assembly::{Elongation, Model};

/// Which quantity an observable is.
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// Beam deflection at `x` (m from the left end); its derivatives are velocity and
    /// acceleration.
    BeamDeflection {
        /// Point on the beam, m.
        x: f64,
    },
    /// Beam bending moment at `x` (sagging positive, as `EI·w''`), N·m.
    BendingMoment {
        /// Point on the beam, m.
        x: f64,
    },
    /// Dynamic compression of a brace (0 front, 1 rear), N.
    BraceForce(usize),
    /// Dynamic road load on a tyre (0 front, 1 rear), N (positive: the road pushes up).
    TyreForce(usize),
}

/// A linear functional of `Z`, `Ż` and the road under each tyre.
#[derive(Clone, Debug)]
pub struct Observable {
    /// Short label, e.g. `#1`.
    pub name: String,
    /// What it is.
    pub quantity: Quantity,
    /// Coefficients on `Z`.
    pub displacement: Elongation,
    /// Coefficients on `Ż`.
    pub velocity: Elongation,
    /// Coefficients on `Z̈`.
    pub acceleration: Elongation,
    /// Coefficients `(e_i, g_i)` on the road height and its time derivative under tyre `i`.
    pub road: [(f64, f64); 2],
}

impl Observable {
    /// Whether the first two time derivatives (velocity, acceleration) are reported too.
    pub fn has_derivatives(&self) -> bool {
        matches!(self.quantity, Quantity::BeamDeflection { .. })
    }
}

/// The paper's observation points: #1 the right end, #2 the quarter point, #3 the mid-point.
pub fn paper_points(length: f64) -> [(String, f64); 3] {
    [
        ("#1".to_owned(), length),
        ("#2".to_owned(), length / 4.0),
        ("#3".to_owned(), length / 2.0),
    ]
}

impl Model {
    /// Beam deflection at `x`.
    pub fn beam_deflection(&self, name: &str, x: f64) -> Observable {
        let s = self.beam.shape_functions(x);
        Observable {
            name: name.to_owned(),
            quantity: Quantity::BeamDeflection { x },
            displacement: (0..4).map(|i| (s.first_dof + i, s.value[i])).collect(),
            velocity: Vec::new(),
            acceleration: Vec::new(),
            road: [(0.0, 0.0); 2],
        }
    }

    /// Bending moment at `x`, from the dynamic equilibrium of the part of the beam beyond `x`
    /// (towards `x = L`): the moment about the section of its inertia `−ρA·ẅ`, of the
    /// mass-proportional damping `−α·ρA·ẇ`, and of the brace forces acting there,
    /// `M(x) = ∫ₓᴸ (ξ − x)·(−ρA)(ẅ + α·ẇ) dξ + Σ_{l_i > x} (l_i − x)·F_i`.
    ///
    /// Why not `EI·w''`: the curvature of cubic elements is only piecewise linear, so with the
    /// paper's four elements it misses the free ends' `M = 0` by some 4 % of the mid-span value,
    /// and the moment converges an order slower than the deflection. The equilibrium form is
    /// exactly 0 at both ends (the consistent mass keeps the model's global balance exact) and,
    /// at a section, is the whole internal moment `EI·(w'' + β·ẇ'')` the model carries,
    /// including its stiffness-proportional (material) damping.
    pub fn bending_moment_at(&self, name: &str, x: f64) -> Observable {
        let beam = &self.beam;
        let x = x.clamp(0.0, beam.length);
        let h = beam.element_length();
        // ∫ (ξ − x)·N_j(ξ) dξ over [x, L], element by element: the integrand is a quartic, which
        // 3-point Gauss–Legendre integrates exactly.
        let nodes = [-(0.6f64.sqrt()), 0.0, 0.6f64.sqrt()];
        let weights = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let mut lever = vec![0.0; 2 * (beam.elements + 1)];
        for e in 0..beam.elements {
            let (a, b) = ((e as f64 * h).max(x), (e + 1) as f64 * h);
            if b <= a {
                continue;
            }
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for (t, w) in nodes.iter().zip(weights) {
                let xi = mid + half * t;
                let s = beam.shape_functions(xi);
                for i in 0..4 {
                    lever[s.first_dof + i] += w * half * (xi - x) * s.value[i];
                }
            }
        }
        let rho_a = beam.mass_per_length;
        let alpha = self.rayleigh.alpha;
        let mut displacement: Elongation = Vec::new();
        let mut velocity: Elongation = lever
            .iter()
            .enumerate()
            .filter(|(_, g)| **g != 0.0)
            .map(|(j, g)| (j, -rho_a * alpha * g))
            .collect();
        let acceleration: Elongation = lever
            .iter()
            .enumerate()
            .filter(|(_, g)| **g != 0.0)
            .map(|(j, g)| (j, -rho_a * g))
            .collect();
        for i in 0..2 {
            let arm = self.braces[i].brace.beam_position - x;
            if arm > 0.0 {
                let f = self.brace_force(i);
                displacement.extend(f.displacement.iter().map(|&(j, c)| (j, arm * c)));
                velocity.extend(f.velocity.iter().map(|&(j, c)| (j, arm * c)));
            }
        }
        Observable {
            name: name.to_owned(),
            quantity: Quantity::BendingMoment { x },
            displacement,
            velocity,
            acceleration,
            road: [(0.0, 0.0); 2],
        }
    }

    /// Dynamic compression of brace `i` (0 front, 1 rear).
    pub fn brace_force(&self, i: usize) -> Observable {
        let b = &self.braces[i];
        let scaled =
            |k: f64| -> Elongation { b.elongation.iter().map(|&(j, a)| (j, -k * a)).collect() };
        Observable {
            name: ["brace 1", "brace 2"][i].to_owned(),
            quantity: Quantity::BraceForce(i),
            displacement: scaled(b.brace.stiffness),
            velocity: if b.brace.damping > 0.0 {
                scaled(b.brace.damping)
            } else {
                Vec::new()
            },
            acceleration: Vec::new(),
            road: [(0.0, 0.0); 2],
        }
    }

    /// Dynamic road load on tyre `i` (0 front, 1 rear): `Kt·(r̄ − y) + Ct·(dr̄/dt − ẏ)`.
    pub fn tyre_force(&self, i: usize) -> Observable {
        let (kt, ct) = self.vehicle.tyres()[i];
        let dof = self.vehicle.axle_dofs()[i];
        let mut road = [(0.0, 0.0); 2];
        road[i] = (kt, ct);
        Observable {
            name: ["tyre 1", "tyre 2"][i].to_owned(),
            quantity: Quantity::TyreForce(i),
            displacement: vec![(dof, -kt)],
            velocity: vec![(dof, -ct)],
            acceleration: Vec::new(),
            road,
        }
    }

    /// The standard report: deflection and bending moment at `points`, both brace forces and
    /// both tyre forces.
    pub fn standard_observables(&self, points: &[(String, f64)]) -> Vec<Observable> {
        let mut out: Vec<Observable> = points
            .iter()
            .map(|(name, x)| self.beam_deflection(name, *x))
            .collect();
        out.extend(
            points
                .iter()
                .map(|(name, x)| self.bending_moment_at(name, *x)),
        );
        out.extend([
            self.brace_force(0),
            self.brace_force(1),
            self.tyre_force(0),
            self.tyre_force(1),
        ]);
        out
    }
}

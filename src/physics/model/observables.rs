//! The linear functionals of the state the structure offers (see [`Functional`]): the beam's
//! deflection at a point, its deflection relative to the truck bed, the bending moment (from
//! the equilibrium of the beam beyond the section), a brace force and a tyre force.

use super::Structure;
use super::contacts::Contact;
use super::dofs::{BodyId, Functional, LinearForm};

impl Structure {
    /// Beam deflection `w(x)` at `x` (m from the left end), m.
    pub fn beam_deflection(&self, x: f64) -> Functional {
        let s = self.beam.shape_functions(x);
        Functional::of_displacement((0..4).map(|i| (s.first_dof + i, s.value[i])).collect())
    }

    /// The body whose bed the beam rides on at `x`: the one its braces stand on, or the
    /// nearer brace's when they stand on two.
    pub fn bed_body(&self, x: f64) -> BodyId {
        super::braces::bed_offset(&self.braces, x).0
    }

    /// Distance ahead of its body's centre of mass of the truck-bed point under the beam's `x`,
    /// m: the straight line through the braces' body attachments, mapped onto the beam through
    /// the braces' beam positions (so the relative deflection at a brace is its elongation).
    pub fn bed_offset(&self, x: f64) -> f64 {
        super::braces::bed_offset(&self.braces, x).1
    }

    /// Beam deflection relative to the truck bed, `w(x) − (yv + d(x)·θv)` with `d(x)` the
    /// [`Structure::bed_offset`], m: the bending a viewer riding on the truck sees. When the
    /// braces stand on two bodies (a girder on a tractor and a dolly) the "bed" is the chord
    /// between the two braces' body points, interpolated along the beam: the deflection
    /// relative to the girder's supports.
    pub fn relative_deflection(&self, x: f64) -> Functional {
        let mut f = self.beam_deflection(x);
        f.displacement.extend(
            super::beam_damping::bed_motion(&self.braces, &self.dofs, x)
                .into_iter()
                .map(|(j, c)| (j, -c)),
        );
        f
    }

    /// Bounce of body `body` at its centre of mass, m (up positive).
    pub fn body_bounce(&self, body: BodyId) -> Functional {
        Functional::of_displacement(vec![(self.dofs.body(body).bounce, 1.0)])
    }

    /// Pitch of body `body`, rad (nose up positive).
    pub fn body_pitch(&self, body: BodyId) -> Functional {
        Functional::of_displacement(vec![(self.dofs.body(body).pitch, 1.0)])
    }

    /// Dynamic compression of hitch `k` (the `k`-th coupling, in the trailers' order), N
    /// (positive: the towed body presses down on the coupling harder).
    pub fn hitch_force(&self, k: usize) -> Functional {
        let c = self
            .connections
            .iter()
            .filter(|c| matches!(c.kind, super::ConnectionKind::Hitch(_)))
            .nth(k)
            .expect("a hitch of the structure");
        spring_force(&c.elongation, -c.stiffness, -c.damping)
    }

    /// Bending moment at `x` (sagging positive, as `EI·w''`), N·m, from the dynamic equilibrium
    /// of the part of the beam beyond `x` (towards `x = L`): the moment about the section of its
    /// inertia `−ρA·ẅ`, of the mass-proportional damping `−α·ρA·ẇ` (or the damping model's own field, §20), and of the brace forces
    /// acting there, `M(x) = ∫ₓᴸ (ξ − x)·(−ρA)(ẅ + α·ẇ) dξ + Σ_{l_i > x} (l_i − x)·F_i`, less
    /// `(s_j − x)·T_j` of each strap beyond, which pulls the beam down with its tension.
    ///
    /// Why not `EI·w''`: the curvature of cubic elements is only piecewise linear, so with the
    /// paper's four elements it misses the free ends' `M = 0` by some 4 % of the mid-span value,
    /// and the moment converges an order slower than the deflection. The equilibrium form is
    /// exactly 0 at both ends (the consistent mass keeps the model's global balance exact) and,
    /// at a section, is the whole internal moment `EI·(w'' + β·ẇ'')` the model carries,
    /// including its stiffness-proportional (material) damping.
    pub fn bending_moment(&self, x: f64) -> Functional {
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
        let mut displacement: LinearForm = Vec::new();
        let mut velocity: LinearForm = match &self.beam_damping.distributed {
            // The paper's α on the beam's own velocities.
            None => lever
                .iter()
                .enumerate()
                .filter(|(_, g)| **g != 0.0)
                .map(|(j, g)| (j, -rho_a * alpha * g))
                .collect(),
            // The damping field −ρA·N·G·ż: its moment is −ρA·leverᵀ·G·ż.
            Some(g) => (0..g.ncols())
                .map(|k| {
                    (
                        k,
                        -rho_a * (0..g.nrows()).map(|j| lever[j] * g[(j, k)]).sum::<f64>(),
                    )
                })
                .filter(|(_, c)| *c != 0.0)
                .collect(),
        };
        let acceleration: LinearForm = lever
            .iter()
            .enumerate()
            .filter(|(_, g)| **g != 0.0)
            .map(|(j, g)| (j, -rho_a * g))
            .collect();
        let mut contacts: LinearForm = Vec::new();
        // A strap beyond the section pulls the beam down with its tension.
        for (i, s) in self.straps.iter().enumerate() {
            let arm = s.strap.beam_position - x;
            if arm > 0.0 {
                let f = self.strap_force(i);
                displacement.extend(f.displacement.iter().map(|&(j, c)| (j, -arm * c)));
                velocity.extend(f.velocity.iter().map(|&(j, c)| (j, -arm * c)));
                contacts.extend(f.contacts.iter().map(|&(j, c)| (j, -arm * c)));
            }
        }
        for (i, b) in self.braces.iter().enumerate() {
            let arm = b.brace.beam_position - x;
            if arm > 0.0 {
                let f = self.brace_force(i);
                displacement.extend(f.displacement.iter().map(|&(j, c)| (j, arm * c)));
                velocity.extend(f.velocity.iter().map(|&(j, c)| (j, arm * c)));
                contacts.extend(f.contacts.iter().map(|&(j, c)| (j, arm * c)));
            }
        }
        Functional {
            displacement,
            velocity,
            acceleration,
            contacts,
            ..Functional::default()
        }
    }

    /// Dynamic compression of brace `i` (0 front, 1 rear), N.
    pub fn brace_force(&self, i: usize) -> Functional {
        let b = &self.braces[i];
        Functional {
            contacts: vec![(self.contacts.index(Contact::Brace(i)), 1.0)],
            ..spring_force(&b.elongation, -b.brace.stiffness, -b.brace.damping)
        }
    }

    /// Dynamic tension of strap `i`, `k·e + c·ė`, N (positive: it pulls harder).
    pub fn strap_force(&self, i: usize) -> Functional {
        let s = &self.straps[i];
        Functional {
            contacts: vec![(self.contacts.index(Contact::Strap(i)), 1.0)],
            ..spring_force(&s.elongation, s.strap.stiffness, s.strap.damping)
        }
    }

    /// Dynamic road load on axle `i`'s tyre (0 front), N (positive: the road pushes up):
    /// `Kt·(r̄ − y) + Ct·(dr̄/dt − ẏ)`.
    pub fn tyre_force(&self, i: usize) -> Functional {
        let a = &self.vehicle.params.axles[i];
        let (kt, ct) = (a.tyre_stiffness, a.tyre_damping);
        let dof = self.dofs.axle(i);
        let mut road = vec![(0.0, 0.0); self.dofs.axles];
        road[i] = (kt, ct);
        Functional {
            displacement: vec![(dof, -kt)],
            velocity: vec![(dof, -ct)],
            road,
            contacts: vec![(self.contacts.index(Contact::Tyre(i)), 1.0)],
            ..Functional::default()
        }
    }
}

/// The force `k·e + c·ė` of a spring-damper of elongation `e` as a functional (no velocity
/// terms for an undamped one): `k`, `c` negative give its compression.
fn spring_force(elongation: &LinearForm, k: f64, c: f64) -> Functional {
    let scaled = |f: f64| -> LinearForm { elongation.iter().map(|&(j, a)| (j, f * a)).collect() };
    Functional {
        displacement: scaled(k),
        velocity: if c != 0.0 { scaled(c) } else { Vec::new() },
        ..Functional::default()
    }
}

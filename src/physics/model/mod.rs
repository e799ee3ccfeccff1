//! The structure `M·Z̈ + C·Ż + K·Z`: the beam, its braces and the vehicle, with no road.
//!
//! Every spring or damper has an elongation that is linear in `Z`, `e = aᵀZ`, and adds `k·a·aᵀ`
//! to `K` (or `c·a·aᵀ` to `C`); this one rule builds both matrices (`docs/model.md`), so the
//! paper's appendix matrices are never typed in. The structure depends on the scenario's beam,
//! braces and vehicle only ([`crate::physics::Scenario::same_structure`]); the road, the speed
//! and the contact are the input, built beside it.

pub(crate) mod beam;
pub(crate) mod beam_damping;
pub(crate) mod braces;
pub(crate) mod contacts;
pub(crate) mod dofs;
pub(crate) mod observables;
pub(crate) mod rayleigh;
pub(crate) mod static_shape;
pub(crate) mod statics;
pub(crate) mod straps;
pub(crate) mod vehicle;

use nalgebra::{DMatrix, DVector};

use crate::physics::eigen::{self, Modes};
use crate::physics::error::ScenarioError;
use crate::physics::scenario::Scenario;
use beam::Beam;
use beam_damping::BeamDamping;
use braces::PlacedBrace;
use contacts::{Contact, ContactLayout};
use dofs::{Dofs, LinearForm};
use rayleigh::Rayleigh;
use straps::PlacedStrap;
use vehicle::Vehicle;

/// What a spring-damper of the system is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectionKind {
    /// The suspension of axle `i` (0 is the front axle).
    Suspension(usize),
    /// The tyre of axle `i`, against a fixed road (the road enters as a load).
    Tyre(usize),
    /// Brace `i` (0 front, 1 rear).
    Brace(usize),
    /// Tie-down strap `i`.
    Strap(usize),
    /// The coupling of trailer `i` to the body ahead (its fifth wheel or drawbar), in the order
    /// of the trailers that have one.
    Hitch(usize),
    /// The spring between axle group `g`'s pivot and its body.
    GroupSuspension(usize),
}

/// One spring-damper of the system.
#[derive(Clone, Debug)]
pub struct Connection {
    /// What it is.
    pub kind: ConnectionKind,
    /// Stiffness, N/m.
    pub stiffness: f64,
    /// Damping, N·s/m.
    pub damping: f64,
    /// Elongation as a linear form of `Z`.
    pub elongation: LinearForm,
}

/// The assembled structure of one scenario.
#[derive(Clone, Debug)]
pub struct Structure {
    /// The package.
    pub beam: Beam,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The braces, front first.
    pub braces: Vec<PlacedBrace>,
    /// The tie-down straps, in the scenario's order.
    pub straps: Vec<PlacedStrap>,
    /// DOF layout.
    pub dofs: Dofs,
    /// The unilateral contacts (tyres, braces, straps) and the one order they are indexed in.
    pub contacts: ContactLayout,
    /// Every spring-damper: the suspensions, the groups' suspensions, the hitches, then the
    /// tyres (axle order), then the braces, then the straps.
    pub connections: Vec<Connection>,
    /// Mass matrix `M`.
    pub mass: DMatrix<f64>,
    /// Stiffness matrix `K` (tyres grounded on the road).
    pub stiffness: DMatrix<f64>,
    /// Damping matrix `C`: Rayleigh on the beam plus every damper.
    pub damping: DMatrix<f64>,
    /// The beam's Rayleigh damping.
    pub rayleigh: Rayleigh,
    /// The beam's damping under the scenario's model (its part of `damping`).
    pub beam_damping: BeamDamping,
}

/// Adds `k·a·aᵀ` to `matrix`.
fn add_form(matrix: &mut DMatrix<f64>, a: &LinearForm, k: f64) {
    for &(i, ai) in a {
        for &(j, aj) in a {
            matrix[(i, j)] += k * ai * aj;
        }
    }
}

impl Structure {
    /// Validates the scenario and assembles `M`, `K`, `C` of its beam, braces and vehicle.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        scenario.validate()?;
        let beam = Beam::new(&scenario.beam);
        let dofs = Dofs::new(
            scenario.beam.elements,
            scenario.vehicle.body_count(),
            scenario.vehicle.axles.len(),
            scenario.vehicle.groups.len(),
        );
        let vehicle = Vehicle {
            params: scenario.vehicle.clone(),
            dofs,
        };
        let braces = braces::place(&scenario.braces, &beam, &vehicle);
        let rayleigh = rayleigh::fit_beam_on_braces(&beam, &braces, scenario.beam.damping_ratio)?;

        let mut connections = Vec::new();
        for (i, a) in vehicle.axles().iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::Suspension(i),
                stiffness: a.suspension_stiffness,
                damping: a.suspension_damping,
                elongation: vehicle.suspension(i),
            });
        }
        for (g, group) in scenario.vehicle.groups.iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::GroupSuspension(g),
                stiffness: group.suspension_stiffness,
                damping: group.suspension_damping,
                elongation: vehicle.group_suspension(g),
            });
        }
        for (k, (towed, towing, hitch)) in vehicle.hitches().into_iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::Hitch(k),
                stiffness: hitch.stiffness,
                damping: hitch.damping,
                elongation: vehicle.hitch(towed, towing, &hitch),
            });
        }
        for (i, a) in vehicle.axles().iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::Tyre(i),
                stiffness: a.tyre_stiffness,
                damping: a.tyre_damping,
                elongation: vehicle.tyre(i),
            });
        }
        for (i, b) in braces.iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::Brace(i),
                stiffness: b.brace.stiffness,
                damping: b.brace.damping,
                elongation: b.elongation.clone(),
            });
        }

        let straps = straps::place(&scenario.straps, &beam, &vehicle, &braces);
        for (i, s) in straps.iter().enumerate() {
            connections.push(Connection {
                kind: ConnectionKind::Strap(i),
                stiffness: s.strap.stiffness,
                damping: s.strap.damping,
                elongation: s.elongation.clone(),
            });
        }

        let n = dofs.total;
        let nb = dofs.beam;
        let mut mass = DMatrix::zeros(n, n);
        let mut stiffness = DMatrix::zeros(n, n);
        let mut damping = DMatrix::zeros(n, n);
        let (mb, kb) = (beam.mass_matrix(), beam.stiffness());
        mass.view_mut((0, 0), (nb, nb)).copy_from(&mb);
        stiffness.view_mut((0, 0), (nb, nb)).copy_from(&kb);
        let beam_damping =
            beam_damping::assemble(&scenario.beam, &beam, &braces, &dofs, &rayleigh)?;
        damping.copy_from(&beam_damping.matrix);
        for (i, m) in vehicle.masses() {
            mass[(i, i)] = m;
        }
        for c in &connections {
            add_form(&mut stiffness, &c.elongation, c.stiffness);
            add_form(&mut damping, &c.elongation, c.damping);
        }
        let contacts = ContactLayout::new(dofs.axles, braces.len(), straps.len());
        Ok(Self {
            beam,
            vehicle,
            braces,
            straps,
            dofs,
            contacts,
            connections,
            mass,
            stiffness,
            damping,
            rayleigh,
            beam_damping,
        })
    }

    /// Number of axles.
    pub fn axle_count(&self) -> usize {
        self.dofs.axles
    }

    /// Natural modes of the whole undamped system, ascending.
    pub fn modes(&self) -> Result<Modes, ScenarioError> {
        eigen::undamped_modes(&self.mass, &self.stiffness)
    }

    /// The gravity load vector: the beam's weight as consistent nodal loads, each body's weight
    /// at its centre of mass, the axles' weights. N (and N·m).
    pub fn gravity_load(&self, gravity: f64) -> DVector<f64> {
        let mut f = DVector::zeros(self.dofs.total);
        f.rows_mut(0, self.dofs.beam)
            .copy_from(&self.beam.weight_load(gravity));
        let v = &self.vehicle.params;
        for body in self.dofs.body_ids() {
            f[self.dofs.body(body).bounce] = -v.body_inertia(body.0).0 * gravity;
        }
        for (i, a) in v.axles.iter().enumerate() {
            f[self.dofs.axle(i)] = -a.mass * gravity;
        }
        for (g, group) in v.groups.iter().enumerate() {
            f[self.dofs.group(g).bounce] = -group.mass * gravity;
        }
        f
    }

    /// Total weight of beam and vehicle, N.
    pub fn total_weight(&self, gravity: f64) -> f64 {
        let v = &self.vehicle.params;
        let mut mass = self.beam.mass() + v.body_mass;
        for t in &v.trailers {
            mass += t.mass;
        }
        for g in &v.groups {
            mass += g.mass;
        }
        for a in &v.axles {
            mass += a.mass;
        }
        mass * gravity
    }

    /// The spring-damper of `contact` as assembled into `K` and `C` (a tyre's against the road).
    pub fn contact_connection(&self, contact: Contact) -> Option<&Connection> {
        let kind = match contact {
            Contact::Tyre(w) => ConnectionKind::Tyre(w),
            Contact::Brace(i) => ConnectionKind::Brace(i),
            Contact::Strap(i) => ConnectionKind::Strap(i),
        };
        self.connections.iter().find(|c| c.kind == kind)
    }

    /// Each contact's impact frequency, rad/s, in the layout's order: `ω² = k·aᵀM⁻¹a` for its
    /// stiffness `k` and elongation form `a`, the frequency its spring alone has on the masses
    /// it touches (`aᵀM⁻¹a` is one over the mass a unit force along it meets first). A brace's
    /// landing or a tyre's return lasts about half this period, so it sets the step a run
    /// whose contacts may separate needs to resolve its impacts.
    pub fn impact_frequencies(&self) -> Vec<f64> {
        let Some(mass) = self.mass.clone().cholesky() else {
            return Vec::new();
        };
        self.contacts
            .iter()
            .map(|contact| {
                let Some(c) = self.contact_connection(contact) else {
                    return 0.0;
                };
                let mut a = DVector::zeros(self.dofs.total);
                for &(j, aj) in &c.elongation {
                    a[j] += aj;
                }
                let compliance = a.dot(&mass.solve(&a));
                (c.stiffness * compliance).max(0.0).sqrt()
            })
            .collect()
    }
}

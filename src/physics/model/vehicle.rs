//! The vehicle: rigid bodies (each a bounce `yv` and a pitch `θv`, nose up), the hitches that
//! couple a body to the one ahead, and the axles (`y_i`), each on its suspension under its body
//! and on its tyre; all about static equilibrium. Positions are in the vehicle frame (m ahead of
//! the first body's centre of mass).

use super::dofs::{BodyDofs, BodyId, Dofs, LinearForm};
use crate::physics::scenario::{Axle, Hitch, VehicleParams};

/// The vehicle inside the coupled system.
#[derive(Clone, Debug)]
pub struct Vehicle {
    /// The scenario's vehicle parameters.
    pub params: VehicleParams,
    /// Where the vehicle's unknowns sit in `Z`.
    pub dofs: Dofs,
}

impl Vehicle {
    /// The axles, front first.
    pub fn axles(&self) -> &[Axle] {
        &self.params.axles
    }

    /// The body axle `i`'s suspension holds up.
    pub fn axle_body(&self, i: usize) -> BodyId {
        BodyId(self.params.axle_body(i))
    }

    /// The DOF pair of `body` and its centre of mass in the vehicle frame, m.
    fn frame(&self, body: BodyId) -> (BodyDofs, f64) {
        (self.dofs.body(body), self.params.body_inertia(body.0).2)
    }

    /// `scale` times the vertical motion of `body`'s point at `x` in the vehicle frame.
    pub fn point(&self, body: BodyId, x: f64, scale: f64) -> [(usize, f64); 2] {
        let (dofs, centre) = self.frame(body);
        dofs.point(x - centre, scale)
    }

    /// Elongation of axle `i`'s suspension, `yv + p_i·θv − y_i` (`p_i` its position ahead of its
    /// body's centre of mass); for an axle of a group, the group's beam at the axle,
    /// `y_g + (p_i − c_g)·θ_g − y_i`.
    pub fn suspension(&self, i: usize) -> LinearForm {
        let x = self.params.axles[i].position;
        let mut form: LinearForm = match self.params.axle_group(i) {
            Some(g) => {
                let c = self.params.groups[g].position;
                self.dofs.group(g).point(x - c, 1.0).into()
            }
            None => self.point(self.axle_body(i), x, 1.0).into(),
        };
        form.push((self.dofs.axle(i), -1.0));
        form
    }

    /// Elongation of axle group `g`'s suspension: its body's point over the pivot less the
    /// pivot, `y_b + (c_g − c_b)·θ_b − y_g`.
    pub fn group_suspension(&self, g: usize) -> LinearForm {
        let group = &self.params.groups[g];
        let body = BodyId(self.params.group_body(g));
        let mut form: LinearForm = self.point(body, group.position, 1.0).into();
        form.push((self.dofs.group(g).bounce, -1.0));
        form
    }

    /// Elongation of axle `i`'s tyre against a fixed road, `y_i` (the road enters as a load).
    pub fn tyre(&self, i: usize) -> LinearForm {
        vec![(self.dofs.axle(i), 1.0)]
    }

    /// The hitches, as `(towed body, towing body, hitch)`, in the trailers' order.
    pub fn hitches(&self) -> Vec<(BodyId, BodyId, Hitch)> {
        self.params
            .hitches()
            .map(|(towed, towing, h)| (BodyId(towed), BodyId(towing), h.clone()))
            .collect()
    }

    /// Elongation of a hitch: the towed body's point at the coupling less the towing body's
    /// (positive: the towed body lifts off the coupling).
    pub fn hitch(&self, towed: BodyId, towing: BodyId, hitch: &Hitch) -> LinearForm {
        let mut form: LinearForm = self.point(towed, hitch.position, 1.0).into();
        form.extend(self.point(towing, hitch.position, -1.0));
        form
    }

    /// The mass of each vehicle DOF, `diag(mv, Iv, …, m_1, …)`, with its index.
    pub fn masses(&self) -> Vec<(usize, f64)> {
        let mut out = Vec::with_capacity(self.dofs.total - self.dofs.beam);
        for body in self.dofs.body_ids() {
            let (mass, inertia, _) = self.params.body_inertia(body.0);
            let d = self.dofs.body(body);
            out.push((d.bounce, mass));
            out.push((d.pitch, inertia));
        }
        out.extend(
            self.params
                .axles
                .iter()
                .enumerate()
                .map(|(i, a)| (self.dofs.axle(i), a.mass)),
        );
        for (g, group) in self.params.groups.iter().enumerate() {
            let d = self.dofs.group(g);
            out.push((d.bounce, group.mass));
            out.push((d.pitch, group.pitch_inertia));
        }
        out
    }

    /// Tyre stiffness and damping of each axle, `(Kt_i, Ct_i)`, front first.
    pub fn tyres(&self) -> Vec<(f64, f64)> {
        self.params
            .axles
            .iter()
            .map(|a| (a.tyre_stiffness, a.tyre_damping))
            .collect()
    }

    /// How far ahead of the last axle each axle is, m (0 for the last): the road coordinate of
    /// axle `i` is the last axle's plus this.
    pub fn leads(&self) -> Vec<f64> {
        let last = self.params.axles[self.params.axles.len() - 1].position;
        self.params
            .axles
            .iter()
            .map(|a| a.position - last)
            .collect()
    }
}

//! The vehicle: a rigid body (bounce `yv`, pitch `θv` nose up) on a list of axles (`y_i`), each
//! on its suspension and tyre, all about static equilibrium.

use super::dofs::{BodyId, Dofs, LinearForm};
use crate::physics::scenario::{Axle, VehicleParams};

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

    /// Elongation of axle `i`'s suspension, `yv + p_i·θv − y_i` (`p_i` its position ahead of the
    /// centre of mass).
    pub fn suspension(&self, i: usize) -> LinearForm {
        let body = self.dofs.body(BodyId::TRUCK);
        let mut form: LinearForm = body.point(self.params.axles[i].position, 1.0).into();
        form.push((self.dofs.axle(i), -1.0));
        form
    }

    /// Elongation of axle `i`'s tyre against a fixed road, `y_i` (the road enters as a load).
    pub fn tyre(&self, i: usize) -> LinearForm {
        vec![(self.dofs.axle(i), 1.0)]
    }

    /// The mass of each vehicle DOF, `diag(mv, Iv, m_1, …)`, with its index.
    pub fn masses(&self) -> Vec<(usize, f64)> {
        let body = self.dofs.body(BodyId::TRUCK);
        let mut out = vec![
            (body.bounce, self.params.body_mass),
            (body.pitch, self.params.body_pitch_inertia),
        ];
        out.extend(
            self.params
                .axles
                .iter()
                .enumerate()
                .map(|(i, a)| (self.dofs.axle(i), a.mass)),
        );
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

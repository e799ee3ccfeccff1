//! The braces: spring-dampers between a point of the beam and a point of the vehicle body.
//!
//! Brace 1 (front) holds the beam at `x = l1` and the body `b1·L0` ahead of its centre of mass;
//! its elongation is `w(l1) − (yv + b1·L0·θv)`. Brace 2 (rear) holds `x = l2` and the body
//! `b2·L0` behind: `w(l2) − (yv − b2·L0·θv)`. A negative elongation is compression, the state a
//! brace carrying the beam's weight is in.

use super::beam::Beam;
use super::dofs::{BodyId, LinearForm};
use super::vehicle::Vehicle;
use crate::physics::scenario::{Brace, BraceParams};

/// One brace placed in the coupled system.
#[derive(Clone, Debug)]
pub struct PlacedBrace {
    /// The scenario's brace.
    pub brace: Brace,
    /// The body it stands on.
    pub body: BodyId,
    /// Signed distance of the body attachment ahead of the centre of mass, m.
    pub body_offset: f64,
    /// The brace elongation as a linear form of `Z`, m per unit DOF.
    pub elongation: LinearForm,
}

/// Distance ahead of its body's centre of mass of the bed point under the beam's `x`, m, and
/// that body. When both braces stand on one body: the straight line through their body
/// attachments, mapped onto the beam through their beam positions (so the bed under a brace is
/// its attachment; the paper's truck). When they stand on two (a girder on a tractor and a
/// dolly): the bed of the nearer brace's body, level with the beam.
pub fn bed_offset(braces: &[PlacedBrace], x: f64) -> (BodyId, f64) {
    let (front, rear) = (&braces[0], &braces[braces.len() - 1]);
    let (l1, l2) = (front.brace.beam_position, rear.brace.beam_position);
    if front.body == rear.body {
        let offset =
            rear.body_offset + (x - l2) * (front.body_offset - rear.body_offset) / (l1 - l2);
        return (front.body, offset);
    }
    let nearer = if (x - l1).abs() <= (x - l2).abs() {
        front
    } else {
        rear
    };
    (
        nearer.body,
        nearer.body_offset + (x - nearer.brace.beam_position),
    )
}

/// Both braces, front first, each on the body it names (the first body when it names none).
pub fn place(params: &BraceParams, beam: &Beam, vehicle: &Vehicle) -> Vec<PlacedBrace> {
    let one = |brace: &Brace, body_offset: f64| {
        let body = BodyId(vehicle.params.body_index(&brace.body).unwrap_or(0));
        let s = beam.shape_functions(brace.beam_position);
        let mut elongation: LinearForm = (0..4).map(|i| (s.first_dof + i, s.value[i])).collect();
        elongation.extend(vehicle.dofs.body(body).point(body_offset, -1.0));
        PlacedBrace {
            brace: brace.clone(),
            body,
            body_offset,
            elongation,
        }
    };
    vec![
        one(&params.front, params.front.body_ratio * params.body_length),
        one(&params.rear, -params.rear.body_ratio * params.body_length),
    ]
}

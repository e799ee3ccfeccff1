//! Tie-down straps: each holds a point of the beam down to the truck bed under it, pulling but
//! never pushing. Its elongation is the beam's deflection relative to the bed there,
//! `w(x) − (yv + d(x)·θv)` with `d(x)` the line through the braces' body attachments (the same
//! truck bed as [`super::Structure::bed_offset`]); its tension is `P + k·e + c·ė`, with `P` the
//! pretension it is tightened to at rest.

use super::beam::Beam;
use super::braces::{PlacedBrace, bed_offset};
use super::dofs::{BodyId, LinearForm};
use super::vehicle::Vehicle;
use crate::physics::scenario::Strap;

/// One strap placed in the coupled system.
#[derive(Clone, Debug)]
pub struct PlacedStrap {
    /// The scenario's strap.
    pub strap: Strap,
    /// The body whose bed it is anchored to (the braces' body, or the nearer brace's).
    pub body: BodyId,
    /// Distance ahead of the body's centre of mass of the bed point it is anchored to, m.
    pub body_offset: f64,
    /// The strap's elongation as a linear form of `Z` (positive: stretched).
    pub elongation: LinearForm,
}

/// The straps, anchored to the bed under their beam points ([`bed_offset`]).
pub fn place(
    straps: &[Strap],
    beam: &Beam,
    vehicle: &Vehicle,
    braces: &[PlacedBrace],
) -> Vec<PlacedStrap> {
    straps
        .iter()
        .map(|strap| {
            let x = strap.beam_position;
            let (body, body_offset) = bed_offset(braces, x);
            let s = beam.shape_functions(x);
            let mut elongation: LinearForm =
                (0..4).map(|i| (s.first_dof + i, s.value[i])).collect();
            elongation.extend(vehicle.dofs.body(body).point(body_offset, -1.0));
            PlacedStrap {
                strap: strap.clone(),
                body,
                body_offset,
                elongation,
            }
        })
        .collect()
}

//! Named result channels: every reported quantity, with an id, a label, a unit and the linear
//! functional (and frequency weighting) that computes it.
//!
//! Reports, tables, CSV columns, JSON objects, the app's readouts and plots and the study rows
//! are all keyed by channel. A new quantity is a new [`Quantity`] and one line in
//! [`standard_channels`].

use serde::Serialize;

use crate::physics::model::Structure;
use crate::physics::model::dofs::{Functional, Weighting};

/// What a channel measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Beam deflection at a point, m.
    Displacement,
    /// Its rate, m/s.
    Velocity,
    /// Its second rate, m/s².
    Acceleration,
    /// Bending moment at a point (sagging positive), N·m.
    BendingMoment,
    /// Beam deflection relative to the truck bed under the point, m.
    RelativeDisplacement,
    /// Dynamic compression of a brace, N.
    BraceForce,
    /// Dynamic road load on an axle's tyre, N (positive: the road pushes up).
    TyreForce,
}

impl Quantity {
    /// Every quantity, in report order.
    pub const ALL: [Self; 7] = [
        Self::Displacement,
        Self::Velocity,
        Self::Acceleration,
        Self::BendingMoment,
        Self::RelativeDisplacement,
        Self::BraceForce,
        Self::TyreForce,
    ];

    /// Short key, used in channel ids and CSV columns.
    pub fn key(self) -> &'static str {
        match self {
            Self::Displacement => "disp",
            Self::Velocity => "vel",
            Self::Acceleration => "acc",
            Self::BendingMoment => "moment",
            Self::RelativeDisplacement => "rel_disp",
            Self::BraceForce | Self::TyreForce => "force",
        }
    }

    /// Name in words.
    pub fn name(self) -> &'static str {
        match self {
            Self::Displacement => "displacement",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
            Self::BendingMoment => "bending moment",
            Self::RelativeDisplacement => "displacement relative to the truck bed",
            Self::BraceForce => "brace force",
            Self::TyreForce => "tyre force",
        }
    }

    /// SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Displacement | Self::RelativeDisplacement => "m",
            Self::Velocity => "m/s",
            Self::Acceleration => "m/s²",
            Self::BendingMoment => "N·m",
            Self::BraceForce | Self::TyreForce => "N",
        }
    }

    /// The unit as it appears in CSV column names (`m_s2` for m/s²).
    pub fn unit_key(self) -> &'static str {
        match self {
            Self::Displacement | Self::RelativeDisplacement => "m",
            Self::Velocity => "m_s",
            Self::Acceleration => "m_s2",
            Self::BendingMoment => "n_m",
            Self::BraceForce | Self::TyreForce => "n",
        }
    }

    /// The factor and unit a reader is shown (mm for displacements).
    pub fn display(self) -> (f64, &'static str) {
        match self {
            Self::Displacement | Self::RelativeDisplacement => (1e3, "mm"),
            other => (1.0, other.unit()),
        }
    }

    /// Decimals a reader is shown in the [`Quantity::display`] unit (0.1 µm, 0.01 mm/s,
    /// 0.1 mm/s², 1 N·m, 1 N).
    pub fn decimals(self) -> usize {
        match self {
            Self::Displacement | Self::RelativeDisplacement | Self::Acceleration => 4,
            Self::Velocity => 5,
            Self::BendingMoment | Self::BraceForce | Self::TyreForce => 0,
        }
    }

    /// `si` (in [`Quantity::unit`]) as a reader is shown it: in the display unit, with
    /// [`Quantity::decimals`] decimals.
    pub fn format(self, si: f64) -> String {
        let (scale, _) = self.display();
        format!("{:.*}", self.decimals(), scale * si)
    }

    /// What it means, in a sentence (a tooltip, a table note).
    pub fn description(self) -> &'static str {
        match self {
            Self::Displacement => {
                "The beam's absolute vertical motion about static equilibrium: mostly the truck's \
                 body bouncing and pitching"
            }
            Self::Velocity => "The rate of the beam's absolute vertical motion",
            Self::Acceleration => "The beam's absolute vertical acceleration",
            Self::BendingMoment => {
                "The dynamic bending moment in the beam's section (sagging positive), from the \
                 equilibrium of the beam beyond it"
            }
            Self::RelativeDisplacement => {
                "The beam's deflection relative to the truck bed under the point: the bending \
                 (and brace compression) a viewer riding on the truck sees"
            }
            Self::BraceForce => "The dynamic compression of a brace (positive: pushes the beam up)",
            Self::TyreForce => "The dynamic road load on a tyre (positive: the road pushes up)",
        }
    }

    /// Whether it is a quantity of a beam point (else of a brace or an axle).
    pub fn at_point(self) -> bool {
        !matches!(self, Self::BraceForce | Self::TyreForce)
    }
}

/// Where a channel is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Location {
    /// Observation point `i` (0-based, in the scenario's order).
    Point(usize),
    /// Brace `i` (0 front).
    Brace(usize),
    /// Axle `i` (0 front).
    Axle(usize),
}

impl Location {
    /// Short key: `p1`, `brace1`, `tyre1` (numbered from 1).
    pub fn key(self) -> String {
        match self {
            Self::Point(i) => format!("p{}", i + 1),
            Self::Brace(i) => format!("brace{}", i + 1),
            Self::Axle(i) => format!("tyre{}", i + 1),
        }
    }
}

/// One observation point: its label and position.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObservationPoint {
    /// Label, `#1` … or the user's.
    pub name: String,
    /// Position from the beam's left end, m.
    pub x: f64,
}

/// A named result channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// Stable id, `p1.disp`, `brace2.force`, `tyre1.force`.
    pub id: String,
    /// Label for people, `#1 displacement`.
    pub label: String,
    /// What it measures.
    pub quantity: Quantity,
    /// Where.
    pub location: Location,
    /// How it is computed.
    pub functional: Functional,
    /// Refinement stage of the spectral integration: channels of a later stage never change
    /// the values of an earlier one (see `quadrature`).
    pub stage: usize,
}

impl Channel {
    fn new(
        quantity: Quantity,
        location: Location,
        name: &str,
        functional: Functional,
        stage: usize,
    ) -> Self {
        let label = if quantity.at_point() {
            format!("{name} {}", quantity.name())
        } else {
            format!("{name} force")
        };
        Self {
            id: format!("{}.{}", location.key(), quantity.key()),
            label,
            quantity,
            location,
            functional,
            stage,
        }
    }

    /// The channel's SI unit.
    pub fn unit(&self) -> &'static str {
        self.quantity.unit()
    }
}

/// Spectral stages: the paper's quantities first, then those added since (their values are then
/// those of the paper's quantities alone, whatever is added).
const PAPER_STAGE: usize = 0;
const ADDED_STAGE: usize = 1;

/// Every channel reported for `points` on `structure`, in report order: per point
/// displacement, velocity, acceleration; per point the bending moment; each brace; each tyre;
/// per point the displacement relative to the truck bed.
pub fn standard_channels(structure: &Structure, points: &[ObservationPoint]) -> Vec<Channel> {
    let mut out = Vec::new();
    for (i, p) in points.iter().enumerate() {
        let w = structure.beam_deflection(p.x);
        let at = Location::Point(i);
        out.push(Channel::new(
            Quantity::Displacement,
            at,
            &p.name,
            w.clone(),
            PAPER_STAGE,
        ));
        for (q, k) in [(Quantity::Velocity, 1), (Quantity::Acceleration, 2)] {
            let f = w.clone().weighted(Weighting::Derivative(k));
            out.push(Channel::new(q, at, &p.name, f, PAPER_STAGE));
        }
    }
    for (i, p) in points.iter().enumerate() {
        out.push(Channel::new(
            Quantity::BendingMoment,
            Location::Point(i),
            &p.name,
            structure.bending_moment(p.x),
            PAPER_STAGE,
        ));
    }
    for i in 0..structure.braces.len() {
        out.push(Channel::new(
            Quantity::BraceForce,
            Location::Brace(i),
            &format!("brace {}", i + 1),
            structure.brace_force(i),
            PAPER_STAGE,
        ));
    }
    for i in 0..structure.axle_count() {
        out.push(Channel::new(
            Quantity::TyreForce,
            Location::Axle(i),
            &format!("tyre {}", i + 1),
            structure.tyre_force(i),
            PAPER_STAGE,
        ));
    }
    for (i, p) in points.iter().enumerate() {
        out.push(Channel::new(
            Quantity::RelativeDisplacement,
            Location::Point(i),
            &p.name,
            structure.relative_deflection(p.x),
            ADDED_STAGE,
        ));
    }
    out
}

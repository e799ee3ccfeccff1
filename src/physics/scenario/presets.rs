//! The vehicles a user picks by name (`--vehicle NAME`, `vehicle.preset` in TOML, the app's
//! picker), each with the load arrangement it carries: where the braces stand, and for the long
//! girder the girder itself. Sources and assumptions: `docs/model.md`, "The vehicle presets".

use std::fmt;

use serde::{Deserialize, Serialize};

use super::beam::BeamParams;
use super::braces::{Brace, BraceParams};
use super::vehicle::{Axle, Hitch, Trailer, VehicleParams};

/// A vehicle and the arrangement of its load.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VehiclePreset {
    /// The paper's two-axle half-truck with its 8.66 m beam (the default, unchanged).
    #[default]
    Paper,
    /// The paper's truck with its rear axle split into a tandem 1.3 m apart, the group keeping
    /// the rear axle's mass, suspension and tyre in total.
    RigidTandem,
    /// VBI-2D's five-axle tractor-semitrailer, the paper's beam on the semitrailer's deck.
    TractorSemitrailer,
    /// A 30 m precast girder on a bolster over the tractor's drive axle and on a two-axle rear
    /// dolly: the girder is the only link between the two.
    TractorDolly,
}

impl VehiclePreset {
    /// Every preset, in the picker's order.
    pub const ALL: [Self; 4] = [
        Self::Paper,
        Self::RigidTandem,
        Self::TractorSemitrailer,
        Self::TractorDolly,
    ];

    /// Its name in the CLI, TOML and links.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::RigidTandem => "rigid-tandem",
            Self::TractorSemitrailer => "tractor-semitrailer",
            Self::TractorDolly => "tractor-dolly",
        }
    }

    /// Its name for people.
    pub fn label(self) -> &'static str {
        match self {
            Self::Paper => "The paper's truck",
            Self::RigidTandem => "Rigid truck, tandem rear axles",
            Self::TractorSemitrailer => "Tractor-semitrailer, five axles",
            Self::TractorDolly => "30 m girder on a tractor and a dolly",
        }
    }

    /// The preset of a name, or the list of names to choose from.
    pub fn from_name(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|p| p.name()).collect();
                format!("no vehicle \"{name}\": choose {}", names.join(", "))
            })
    }

    /// The preset whose vehicle `vehicle` is, if any (its braces and beam may differ). The
    /// presets' vehicles are built once: the app's picker asks every frame.
    pub fn of_vehicle(vehicle: &VehicleParams) -> Option<Self> {
        static VEHICLES: std::sync::OnceLock<Vec<(VehiclePreset, VehicleParams)>> =
            std::sync::OnceLock::new();
        let all =
            VEHICLES.get_or_init(|| Self::ALL.into_iter().map(|p| (p, p.parts().0)).collect());
        all.iter().find(|(_, v)| v == vehicle).map(|&(p, _)| p)
    }

    /// Its vehicle, its braces and the beam it carries: the paper's beam but for the girder.
    pub fn parts(self) -> (VehicleParams, BraceParams, BeamParams) {
        let (paper_braces, paper_beam) = (BraceParams::default(), BeamParams::default());
        match self {
            Self::Paper => (VehicleParams::default(), paper_braces, paper_beam),
            Self::RigidTandem => (rigid_tandem(), paper_braces, paper_beam),
            Self::TractorSemitrailer => {
                let on = |brace: Brace| Brace {
                    body: "semitrailer".into(),
                    ..brace
                };
                let braces = BraceParams {
                    front: on(paper_braces.front),
                    rear: on(paper_braces.rear),
                    ..paper_braces
                };
                (tractor_semitrailer(), braces, paper_beam)
            }
            Self::TractorDolly => tractor_dolly(),
        }
    }
}

impl fmt::Display for VehiclePreset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

fn axle(body: &str, position: f64, mass: f64, suspension: (f64, f64), tyre: (f64, f64)) -> Axle {
    Axle {
        body: body.to_owned(),
        group: String::new(),
        position,
        mass,
        suspension_stiffness: suspension.0,
        suspension_damping: suspension.1,
        tyre_stiffness: tyre.0,
        tyre_damping: tyre.1,
    }
}

/// The paper's truck, its rear axle split into two 1.3 m apart about the same place, each with
/// half its mass, stiffnesses and dampings (assumed: the group carries what the one axle did,
/// so the difference from the paper's truck is the tandem's spread alone).
fn rigid_tandem() -> VehicleParams {
    let paper = VehicleParams::default();
    let rear = &paper.axles[1];
    let half = |offset: f64| Axle {
        position: rear.position + offset,
        mass: rear.mass / 2.0,
        suspension_stiffness: rear.suspension_stiffness / 2.0,
        suspension_damping: rear.suspension_damping / 2.0,
        tyre_stiffness: rear.tyre_stiffness / 2.0,
        tyre_damping: rear.tyre_damping / 2.0,
        ..rear.clone()
    };
    VehicleParams {
        axles: vec![paper.axles[0].clone(), half(0.65), half(-0.65)],
        ..paper
    }
}

/// VBI-2D's tractor (`Vehicle_2A3` in its example input): 4500 kg, 4604 kg·m², its front axle
/// 0.5 m ahead of its centre of mass and its drive axle 2.5 m behind, the fifth wheel 2.15 m
/// behind. VBI-2D measures these rearward; the vehicle frame measures ahead.
///
/// The suspension dampers are assumed, not VBI-2D's: its example's 1 kN·s/m on every axle is
/// under 1 % of critical on these springs, where a truck's dampers give 10–30 %; 9 and
/// 20 kN·s/m give some 10 % on each axle's share of the loaded tractor.
fn vbi_tractor() -> (VehicleParams, f64) {
    let fifth_wheel = -2.15;
    let vehicle = VehicleParams {
        body_name: "tractor".into(),
        body_mass: 4500.0,
        body_pitch_inertia: 4604.0,
        axles: vec![
            axle("tractor", 0.5, 700.0, (400e3, 9e3), (1750e3, 1e4)),
            axle("tractor", -2.5, 1100.0, (1000e3, 20e3), (3500e3, 1e4)),
        ],
        trailers: Vec::new(),
        groups: Vec::new(),
    };
    (vehicle, fifth_wheel)
}

/// One of VBI-2D's semitrailer axles: 750 kg, 750 kN/m suspension, 3500 kN/m tyre; its damper
/// assumed, 15 kN·s/m (some 10 % of critical on its share of the semitrailer, as above).
fn vbi_trailer_axle(body: &str, position: f64) -> Axle {
    axle(body, position, 750.0, (750e3, 15e3), (3500e3, 1e4))
}

/// VBI-2D's five-axle tractor-semitrailer: the semitrailer (31 450 kg, 16 302 kg·m²) on the
/// fifth wheel, its kingpin 6.15 m ahead of its centre of mass, its tridem 1.8, 2.9 and 4.0 m
/// behind it. Its deck (assumed) is 13.6 m long, from 1.2 m ahead of the kingpin.
fn tractor_semitrailer() -> VehicleParams {
    let (mut vehicle, fifth_wheel) = vbi_tractor();
    let centre = fifth_wheel - 6.15;
    let front = fifth_wheel + 1.2;
    vehicle.trailers.push(Trailer {
        name: "semitrailer".into(),
        mass: 31_450.0,
        pitch_inertia: 16_302.0,
        position: centre,
        front,
        rear: front - 13.6,
        hitch: Some(Hitch {
            to: "tractor".into(),
            position: fifth_wheel,
            stiffness: Hitch::DEFAULT_STIFFNESS,
            damping: 0.0,
        }),
    });
    for d in [1.8, 2.9, 4.0] {
        vehicle
            .axles
            .push(vbi_trailer_axle("semitrailer", centre - d));
    }
    vehicle
}

/// The girder and its support: VBI-2D's tractor with a bolster on its fifth wheel, and 24 m
/// behind it a steerable dolly (assumed 3000 kg, 4000 kg·m², two of VBI-2D's trailer axles
/// 1.36 m apart under its bolster). The girder (assumed, a precast concrete beam of the kind
/// this carries): 30 m, 860 kg/m, EI 4.1e9 N·m², eight elements, the bolsters 3 m in from its
/// ends.
fn tractor_dolly() -> (VehicleParams, BraceParams, BeamParams) {
    let (mut vehicle, bolster) = vbi_tractor();
    let span = 24.0;
    let centre = bolster - span;
    vehicle.trailers.push(Trailer {
        name: "dolly".into(),
        mass: 3000.0,
        pitch_inertia: 4000.0,
        position: centre,
        front: centre + 2.0,
        rear: centre - 2.0,
        hitch: None,
    });
    for d in [0.68, -0.68] {
        vehicle.axles.push(vbi_trailer_axle("dolly", centre + d));
    }
    let beam = BeamParams {
        length: 30.0,
        flexural_rigidity: 4.1e9,
        mass_per_length: 860.0,
        elements: 8,
        ..BeamParams::default()
    };
    let paper = BraceParams::default();
    // The braces' body points are `±ratio·L0` from their body's centre of mass; with `L0 = 1`
    // the ratio is the distance: the front bolster 2.15 m behind the tractor's (a negative
    // ratio ahead), the rear one over the dolly's.
    let braces = BraceParams {
        front: Brace {
            body: "tractor".into(),
            beam_position: beam.length - 3.0,
            body_ratio: bolster,
            ..paper.front
        },
        rear: Brace {
            body: "dolly".into(),
            beam_position: 3.0,
            body_ratio: 0.0,
            ..paper.rear
        },
        body_length: 1.0,
    };
    (vehicle, braces, beam)
}

//! The vehicle's parameters: its bodies, the couplings between them, and its axles.
//!
//! Every position is in one frame, the **vehicle frame**: metres ahead of the first body's
//! centre of mass (negative behind). The paper's truck is one body on two axles; a
//! tractor-semitrailer adds a semitrailer coupled to the tractor's fifth wheel; a long girder
//! on a tractor and a rear dolly adds a dolly that only the girder joins to the tractor.

use serde::{Deserialize, Serialize};

/// The paper's wheelbase `S`, m, and axle positions `a1 = 0.519`, `a2 = 0.481` as fractions of it.
pub(super) const PAPER_WHEELBASE: f64 = 4.27;
pub(super) const PAPER_FRONT_RATIO: f64 = 0.519;
pub(super) const PAPER_REAR_RATIO: f64 = 0.481;

/// The first body's name when the scenario gives none.
pub const FIRST_BODY: &str = "truck";

/// One axle of the vehicle: unsprung mass, suspension and tyre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// The body its suspension holds up, by name; empty: the first body.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub body: String,
    /// The axle group it belongs to, by name (empty: none). Its suspension then links it to the
    /// group's beam at its position (a walking beam's end bushing), not to the body.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub group: String,
    /// Position of the axle in the vehicle frame, m ahead of the first body's centre of mass
    /// (negative behind). The paper's `a1·S` for the front axle and `−a2·S` for the rear one.
    pub position: f64,
    /// Unsprung (axle) mass `m`, kg.
    pub mass: f64,
    /// Suspension stiffness `Ks`, N/m.
    pub suspension_stiffness: f64,
    /// Suspension damping `Cs`, N·s/m.
    pub suspension_damping: f64,
    /// Tyre stiffness `Kt`, N/m.
    pub tyre_stiffness: f64,
    /// Tyre damping `Ct`, N·s/m.
    pub tyre_damping: f64,
}

/// A vertical coupling between a body and the one ahead of it (a fifth wheel and kingpin, a
/// drawbar eye): it carries vertical force and leaves both bodies free to pitch.
///
/// It is a stiff spring, not a constraint, so that each body keeps its own bounce and pitch in
/// `Z`; at the default stiffness it gives under a 100 kN kingpin load by 0.1 mm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hitch {
    /// The body it is coupled to, by name; empty: the first body.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub to: String,
    /// Position of the coupling in the vehicle frame, m.
    pub position: f64,
    /// Vertical stiffness of the coupling, N/m.
    #[serde(default = "Hitch::default_stiffness")]
    pub stiffness: f64,
    /// Vertical damping of the coupling, N·s/m.
    #[serde(default)]
    pub damping: f64,
}

impl Hitch {
    /// A fifth wheel's vertical stiffness when the scenario gives none, N/m (assumed: stiff
    /// enough to act as a pin, `docs/model.md`).
    pub const DEFAULT_STIFFNESS: f64 = 1.0e9;

    fn default_stiffness() -> f64 {
        Self::DEFAULT_STIFFNESS
    }
}

/// A body behind the first: a semitrailer on the tractor's fifth wheel (with a hitch), or a
/// dolly that only the load joins to the vehicle ahead (without).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trailer {
    /// Its name, for axles, braces, channels and messages: `semitrailer`, `dolly`.
    pub name: String,
    /// Its mass, kg.
    pub mass: f64,
    /// Its pitch moment of inertia about its centre of mass, kg·m².
    pub pitch_inertia: f64,
    /// Its centre of mass in the vehicle frame, m.
    pub position: f64,
    /// Its front end in the vehicle frame, m: its axles and hitch lie between its ends.
    pub front: f64,
    /// Its rear end in the vehicle frame, m.
    pub rear: f64,
    /// Its coupling to a body ahead; none for a dolly the load alone joins to the vehicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hitch: Option<Hitch>,
}

/// An axle group: a walking beam (or an equalising linkage) pivoted under a body, with the
/// group's axles at its ends. It has its own bounce and pitch, so it shares the load between its
/// axles whatever the road does under them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleGroup {
    /// Its name, for the axles that belong to it: `tandem`.
    pub name: String,
    /// The body it hangs from, by name; empty: the first body.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub body: String,
    /// Its pivot, in the vehicle frame, m (its centre of mass too).
    pub position: f64,
    /// The walking beam's own mass, kg (its axles keep theirs).
    pub mass: f64,
    /// Its pitch inertia about the pivot, kg·m².
    pub pitch_inertia: f64,
    /// Stiffness of the spring between the body and the pivot, N/m.
    pub suspension_stiffness: f64,
    /// Damping of that spring, N·s/m.
    pub suspension_damping: f64,
}

/// The vehicle: a first rigid body (bounce and pitch) and any bodies behind it, on axles listed
/// front to rear. The paper's half-car is one body on two axles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParams {
    /// The first body's name (the truck, or a tractor); empty: `truck`.
    #[serde(skip_serializing_if = "String::is_empty")]
    pub body_name: String,
    /// The first body's (sprung) mass `mv`, kg.
    pub body_mass: f64,
    /// The first body's pitch moment of inertia `Iv`, kg·m².
    pub body_pitch_inertia: f64,
    /// The axles, front first, each under the body its `body` names.
    pub axles: Vec<Axle>,
    /// The bodies behind the first, each after any body it is coupled to.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub trailers: Vec<Trailer>,
    /// Axle groups (walking beams), each under a body.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<AxleGroup>,
}

impl Default for VehicleParams {
    fn default() -> Self {
        let axle = |position, mass, ks, cs, kt, ct| Axle {
            body: String::new(),
            group: String::new(),
            position,
            mass,
            suspension_stiffness: ks,
            suspension_damping: cs,
            tyre_stiffness: kt,
            tyre_damping: ct,
        };
        Self {
            body_name: String::new(),
            body_mass: 1.7735e4,
            body_pitch_inertia: 1.47e5,
            axles: vec![
                axle(
                    PAPER_FRONT_RATIO * PAPER_WHEELBASE,
                    1500.0,
                    2.47e6,
                    3.0e4,
                    3.74e6,
                    3.9e3,
                ),
                axle(
                    -(PAPER_REAR_RATIO * PAPER_WHEELBASE),
                    1000.0,
                    4.23e6,
                    4.0e4,
                    4.6e6,
                    4.3e3,
                ),
            ],
            trailers: Vec::new(),
            groups: Vec::new(),
        }
    }
}

impl VehicleParams {
    /// Distance from the first to the last axle, m (the paper's wheelbase `S` for two axles).
    pub fn wheelbase(&self) -> f64 {
        match (self.axles.first(), self.axles.last()) {
            (Some(f), Some(r)) => f.position - r.position,
            _ => 0.0,
        }
    }

    /// Number of rigid bodies: the first and its trailers.
    pub fn body_count(&self) -> usize {
        1 + self.trailers.len()
    }

    /// The name of body `i` (0 the first).
    pub fn body_name_of(&self, i: usize) -> &str {
        match i {
            0 if self.body_name.is_empty() => FIRST_BODY,
            0 => &self.body_name,
            _ => &self.trailers[i - 1].name,
        }
    }

    /// The body a name (as axles, hitches and braces give it) refers to; empty names the first.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        if name.is_empty() {
            return Some(0);
        }
        (0..self.body_count()).find(|&i| self.body_name_of(i) == name)
    }

    /// Every body's name, first first, for messages: `tractor, semitrailer`.
    pub fn body_names(&self) -> String {
        (0..self.body_count())
            .map(|i| self.body_name_of(i).to_owned())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The vehicle in a few words for report headers: `2 axles`, or `5 axles under tractor,
    /// semitrailer`.
    pub fn summary(&self) -> String {
        if self.trailers.is_empty() {
            format!("{} axles", self.axles.len())
        } else {
            format!("{} axles under {}", self.axles.len(), self.body_names())
        }
    }

    /// Body `i`'s mass, kg, pitch inertia, kg·m², and centre of mass in the vehicle frame, m.
    pub fn body_inertia(&self, i: usize) -> (f64, f64, f64) {
        match i {
            0 => (self.body_mass, self.body_pitch_inertia, 0.0),
            _ => {
                let t = &self.trailers[i - 1];
                (t.mass, t.pitch_inertia, t.position)
            }
        }
    }

    /// The body axle `i` stands under (0 when its name is unknown, which validation refuses);
    /// a grouped axle stands under its group's body.
    pub fn axle_body(&self, i: usize) -> usize {
        match self.axle_group(i) {
            Some(g) => self.group_body(g),
            None => self.body_index(&self.axles[i].body).unwrap_or(0),
        }
    }

    /// The group axle `i` belongs to, if any (none when its name is unknown, which validation
    /// refuses).
    pub fn axle_group(&self, i: usize) -> Option<usize> {
        let name = &self.axles[i].group;
        if name.is_empty() {
            return None;
        }
        self.groups.iter().position(|g| g.name == *name)
    }

    /// The axles of group `g`, front first.
    pub fn group_axles(&self, g: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.axles.len()).filter(move |&i| self.axle_group(i) == Some(g))
    }

    /// The body group `g` hangs from.
    pub fn group_body(&self, g: usize) -> usize {
        self.body_index(&self.groups[g].body).unwrap_or(0)
    }

    /// The couplings, as `(towed body, towing body, hitch)`, in the trailers' order.
    pub fn hitches(&self) -> impl Iterator<Item = (usize, usize, &Hitch)> + '_ {
        self.trailers.iter().enumerate().filter_map(|(k, t)| {
            let hitch = t.hitch.as_ref()?;
            Some((k + 1, self.body_index(&hitch.to).unwrap_or(0), hitch))
        })
    }
}

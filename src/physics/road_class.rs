//! The ISO 8608 road classes and their roughness: the one piece of the road that the scenario
//! names (its grade), kept apart from the realisation so that the parameters do not depend on
//! the road synthesis.

use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const REFERENCE_FREQUENCY: f64 = 0.1;

/// ISO 8608 road classes, from very good (A) to very poor (H).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum RoadClass {
    /// `Gd(n0) = 16e-6 m³`.
    A,
    /// `Gd(n0) = 64e-6 m³` (the paper's default).
    #[default]
    B,
    /// `Gd(n0) = 256e-6 m³`.
    C,
    /// `Gd(n0) = 1024e-6 m³`.
    D,
    /// `Gd(n0) = 4096e-6 m³`.
    E,
    /// `Gd(n0) = 16384e-6 m³`.
    F,
    /// `Gd(n0) = 65536e-6 m³`.
    G,
    /// `Gd(n0) = 262144e-6 m³`.
    H,
}

impl RoadClass {
    /// Every class, best first.
    pub const ALL: [Self; 8] = [
        Self::A,
        Self::B,
        Self::C,
        Self::D,
        Self::E,
        Self::F,
        Self::G,
        Self::H,
    ];

    /// The class's geometric-mean roughness coefficient `Gd(n0)`, m³.
    pub fn roughness(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// The class in plain words, as a road: A–E as ISO 8608's classes are commonly read (very
    /// good to very poor), F–H, rougher than any kept road, as tracks.
    pub fn quality(self) -> &'static str {
        match self {
            Self::A => "very good road",
            Self::B => "good road",
            Self::C => "average road",
            Self::D => "poor road",
            Self::E => "very poor road",
            Self::F => "rough track",
            Self::G => "very rough track",
            Self::H => "extremely rough track",
        }
    }

    /// The class whose range holds a roughness `Gd(n0)`, m³: ISO 8608's limits lie a factor 2
    /// either side of each class's geometric mean (A below 32e-6, B 32e-6 to 128e-6, …, H from
    /// 131072e-6 up).
    pub fn of_roughness(roughness: f64) -> Self {
        Self::ALL
            .into_iter()
            .find(|c| roughness < 2.0 * c.roughness())
            .unwrap_or(Self::H)
    }

    /// The lower and upper limits of the class's `Gd(n0)`, m³ (A from 0, H without end).
    pub fn roughness_limits(self) -> (f64, f64) {
        let lower = if self == Self::A {
            0.0
        } else {
            0.5 * self.roughness()
        };
        let upper = if self == Self::H {
            f64::INFINITY
        } else {
            2.0 * self.roughness()
        };
        (lower, upper)
    }

    /// The class letter.
    pub fn letter(self) -> char {
        (b'A' + self as u8) as char
    }

    /// Variance of the road height on a band, `Gd(n0)·n0²·(1/nmin − 1/nmax)`, m².
    pub fn band_variance(self, band_min: f64, band_max: f64) -> f64 {
        self.roughness() * band_integral(band_min, band_max)
    }
}

impl std::fmt::Display for RoadClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.letter())
    }
}

impl FromStr for RoadClass {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim();
        Self::ALL
            .into_iter()
            .find(|c| t.len() == 1 && t.eq_ignore_ascii_case(&c.letter().to_string()))
            .ok_or_else(|| {
                format!("unknown road grade {s:?}: expected one of A, B, C, D, E, F, G, H")
            })
    }
}

/// `∫ (n/n0)^−2 dn` over `[a, b]`, cycles/m: the band integral of a unit-roughness PSD.
pub fn band_integral(a: f64, b: f64) -> f64 {
    if b <= a {
        0.0
    } else {
        REFERENCE_FREQUENCY * REFERENCE_FREQUENCY * (1.0 / a - 1.0 / b)
    }
}

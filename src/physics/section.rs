//! The beam's cross-section and material: what turns a bending moment into a stress
//! (`σ = M/W` at the extreme fibre) and a stress history into fatigue damage (the S–N curve).
//!
//! The paper gives only `EI` and `ρA`. Unless told otherwise, beamride assumes a solid concrete
//! rectangle fitted to both (`docs/model.md`, "Stress"): `A = ρA/ρ`, `I = EI/E`, so
//! `h = √(12·I/A)`, `b = A/h`, `W = b·h²/6`. A user may instead give the section modulus, or a
//! rectangle, a hollow rectangle or a tube of a material; such a section is checked against the
//! beam's `EI` and `ρA`.

use serde::{Deserialize, Serialize};

use super::bound::{Bound, End, FieldPath};
use super::error::ScenarioError;

/// Young's modulus of the assumed concrete, Pa (a round value near EN 1992-1-1's `Ecm` of
/// C25/30 to C35/45, 31–34 GPa).
pub const CONCRETE_YOUNGS_MODULUS: f64 = 30e9;
/// Density of the assumed concrete, kg/m³ (EN 1991-1-1, Table A.1: normal-weight concrete).
pub const CONCRETE_DENSITY: f64 = 2400.0;
/// How far a given section's `E·I` may lie from the beam's `EI`, relative.
pub const STIFFNESS_TOLERANCE: f64 = 0.10;
/// How much heavier than the beam's `ρA` a given section's `ρ·A` may be, relative (it may be
/// lighter: the package can carry mass its section does not, fuel or fittings).
pub const MASS_TOLERANCE: f64 = 0.10;

/// The shape of the beam's cross-section.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SectionShape {
    /// A solid rectangle of the material fitted to the beam's `EI` and `ρA` (the assumption
    /// when nothing is given).
    #[default]
    Fitted,
    /// A solid rectangle `width` × `height`.
    Rectangle,
    /// A box `width` × `height` with walls `wall` thick.
    HollowRectangle,
    /// A circular tube of outer `diameter` with walls `wall` thick (`wall = diameter/2`: solid).
    Tube,
    /// No shape: the elastic section modulus `section_modulus` given alone (what a report says
    /// of such a section; a file may name it or leave the shape out).
    Modulus,
}

impl SectionShape {
    /// Its name in the scenario file.
    pub fn key(self) -> &'static str {
        match self {
            Self::Fitted => "fitted",
            Self::Rectangle => "rectangle",
            Self::HollowRectangle => "hollow_rectangle",
            Self::Tube => "tube",
            Self::Modulus => "modulus",
        }
    }
}

/// `[beam.section]`: the section and its material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SectionParams {
    /// The shape; `fitted` (the default) unless dimensions are given.
    pub shape: SectionShape,
    /// Width `b` of a rectangle or box, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// Height `h` of a rectangle or box (in the plane of bending), m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Outer diameter of a tube, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diameter: Option<f64>,
    /// Wall thickness of a box or a tube, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall: Option<f64>,
    /// The elastic section modulus `W = I/c` given directly, m³ (instead of a shape).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub section_modulus: Option<f64>,
    /// Young's modulus `E` of the material, Pa (default: concrete, 30 GPa).
    pub youngs_modulus: f64,
    /// Density `ρ` of the material, kg/m³ (default: concrete, 2400 kg/m³).
    pub density: f64,
    /// The tensile stress the user does not want the trip to reach, Pa (for plain concrete its
    /// cracking stress, e.g. EN 1992-1-1's `fctm` = 2.9 MPa for C30/37); none: no check.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tensile_strength: Option<f64>,
}

impl Default for SectionParams {
    fn default() -> Self {
        Self {
            shape: SectionShape::Fitted,
            width: None,
            height: None,
            diameter: None,
            wall: None,
            section_modulus: None,
            youngs_modulus: CONCRETE_YOUNGS_MODULUS,
            density: CONCRETE_DENSITY,
            tensile_strength: None,
        }
    }
}

/// The section's properties as used.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Section {
    /// Its shape.
    pub shape: SectionShape,
    /// Whether it is the fitted rectangle beamride assumes (no dimensions nor `W` given).
    pub assumed: bool,
    /// Area `A`, m² (unknown when only `W` is given).
    pub area: Option<f64>,
    /// Second moment of area `I`, m⁴ (unknown when only `W` is given).
    pub second_moment: Option<f64>,
    /// Distance `c` from the neutral axis to the extreme fibre, m (unknown when only `W` is
    /// given).
    pub extreme_fibre: Option<f64>,
    /// Width of the fitted or given rectangle or box, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// Height of the fitted or given rectangle or box, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Elastic section modulus `W = I/c`, m³: the extreme-fibre stress is `M/W`.
    pub section_modulus: f64,
}

/// Area, second moment and extreme-fibre distance of a solid rectangle `b × h`.
pub fn rectangle(b: f64, h: f64) -> (f64, f64, f64) {
    (b * h, b * h.powi(3) / 12.0, h / 2.0)
}

/// The same for a box `b × h` with walls `t` (`2t` below both `b` and `h`).
pub fn hollow_rectangle(b: f64, h: f64, t: f64) -> (f64, f64, f64) {
    let (bi, hi) = (b - 2.0 * t, h - 2.0 * t);
    (
        b * h - bi * hi,
        (b * h.powi(3) - bi * hi.powi(3)) / 12.0,
        h / 2.0,
    )
}

/// The same for a tube of outer diameter `d` and wall `t` (`t ≤ d/2`).
pub fn tube(d: f64, t: f64) -> (f64, f64, f64) {
    let di = d - 2.0 * t;
    let pi = std::f64::consts::PI;
    (
        pi * (d * d - di * di) / 4.0,
        pi * (d.powi(4) - di.powi(4)) / 64.0,
        d / 2.0,
    )
}

impl SectionParams {
    /// Young's modulus `E`.
    pub const YOUNGS_MODULUS: Bound = Bound::positive("Pa");
    /// Density `ρ`.
    pub const DENSITY: Bound = Bound::positive("kg/m³");
    /// Tensile strength.
    pub const TENSILE_STRENGTH: Bound = Bound::positive("Pa");
    /// A width, height, diameter or wall.
    pub const DIMENSION: Bound = Bound::closed(1e-4, 100.0, "m");
    /// A given section modulus.
    pub const SECTION_MODULUS: Bound = Bound::closed(1e-9, 100.0, "m³");

    /// The section of a beam of flexural rigidity `ei` (N·m²) and mass per length `rho_a`
    /// (kg/m), or a named error: a dimension missing, out of range or given for another shape,
    /// or a section whose `E·I` or `ρ·A` does not fit the beam.
    pub fn section(&self, ei: f64, rho_a: f64) -> Result<Section, ScenarioError> {
        let at = FieldPath::new("beam").key("section");
        Self::YOUNGS_MODULUS.check(at.key("youngs_modulus"), self.youngs_modulus)?;
        Self::DENSITY.check(at.key("density"), self.density)?;
        if let Some(f) = self.tensile_strength {
            Self::TENSILE_STRENGTH.check(at.key("tensile_strength"), f)?;
        }
        let dims = [
            ("width", self.width),
            ("height", self.height),
            ("diameter", self.diameter),
            ("wall", self.wall),
        ];
        let needed: &[&str] = match self.shape {
            SectionShape::Fitted | SectionShape::Modulus => &[],
            SectionShape::Rectangle => &["width", "height"],
            SectionShape::HollowRectangle => &["width", "height", "wall"],
            SectionShape::Tube => &["diameter", "wall"],
        };
        for (name, value) in dims {
            let field = at.key(name);
            match (needed.contains(&name), value) {
                (true, Some(v)) => Self::DIMENSION.check(&field, v)?,
                (true, None) => {
                    return Err(ScenarioError::Inconsistent {
                        field: field.into(),
                        message: format!("a {} section needs it", self.shape.key()),
                    });
                }
                (false, Some(_)) => {
                    return Err(ScenarioError::Inconsistent {
                        field: field.into(),
                        message: format!(
                            "a {} section has no {name}; set beam.section.shape to the shape \
                             it belongs to",
                            self.shape.key()
                        ),
                    });
                }
                (false, None) => {}
            }
        }
        if let Some(w) = self.section_modulus {
            Self::SECTION_MODULUS.check(at.key("section_modulus"), w)?;
            if !matches!(self.shape, SectionShape::Fitted | SectionShape::Modulus) {
                return Err(ScenarioError::Inconsistent {
                    field: at.key("section_modulus").into(),
                    message: format!(
                        "give either the section modulus or a {} section's dimensions, not both",
                        self.shape.key()
                    ),
                });
            }
            return Ok(Section {
                shape: SectionShape::Modulus,
                assumed: false,
                area: None,
                second_moment: None,
                extreme_fibre: None,
                width: None,
                height: None,
                section_modulus: w,
            });
        }
        if self.shape == SectionShape::Modulus {
            return Err(ScenarioError::Inconsistent {
                field: at.key("section_modulus").into(),
                message: "a modulus section needs it (m³)".into(),
            });
        }
        let get = |v: Option<f64>| v.unwrap_or(0.0);
        let (b, h, d, t) = (
            get(self.width),
            get(self.height),
            get(self.diameter),
            get(self.wall),
        );
        let (area, second_moment, c) = match self.shape {
            SectionShape::Fitted | SectionShape::Modulus => {
                let area = rho_a / self.density;
                let i = ei / self.youngs_modulus;
                let h = (12.0 * i / area).sqrt();
                (area, i, h / 2.0)
            }
            SectionShape::Rectangle => rectangle(b, h),
            SectionShape::HollowRectangle => {
                Bound {
                    min: End::Inclusive(0.0),
                    max: End::Exclusive(b.min(h) / 2.0),
                    unit: "m",
                    why: "below half the smaller side",
                }
                .check(at.key("wall"), t)?;
                hollow_rectangle(b, h, t)
            }
            SectionShape::Tube => {
                Bound::closed(0.0, d / 2.0, "m")
                    .because("at most half the diameter: a solid bar")
                    .check(at.key("wall"), t)?;
                tube(d, t)
            }
        };
        let (width, height) = match self.shape {
            SectionShape::Fitted | SectionShape::Modulus => (Some(area / (2.0 * c)), Some(2.0 * c)),
            SectionShape::Rectangle | SectionShape::HollowRectangle => (Some(b), Some(h)),
            SectionShape::Tube => (None, None),
        };
        if self.shape != SectionShape::Fitted {
            let ei_section = self.youngs_modulus * second_moment;
            if ((ei_section - ei) / ei).abs() > STIFFNESS_TOLERANCE {
                return Err(ScenarioError::Inconsistent {
                    field: at.key("youngs_modulus").into(),
                    message: format!(
                        "the {} section gives E·I = {ei_section:.4e} N·m², but \
                         beam.flexural_rigidity = {ei:.4e} N·m²; they must agree within {:.0} % \
                         (change the dimensions, the material's E, or the beam's EI)",
                        self.shape.key(),
                        100.0 * STIFFNESS_TOLERANCE
                    ),
                });
            }
            let rho_a_section = self.density * area;
            if rho_a_section > rho_a * (1.0 + MASS_TOLERANCE) {
                return Err(ScenarioError::Inconsistent {
                    field: at.key("density").into(),
                    message: format!(
                        "the {} section weighs ρ·A = {rho_a_section:.4} kg/m, more than \
                         beam.mass_per_length = {rho_a} kg/m (by more than {:.0} %); a section \
                         cannot weigh more than the beam it belongs to",
                        self.shape.key(),
                        100.0 * MASS_TOLERANCE
                    ),
                });
            }
        }
        Ok(Section {
            shape: self.shape,
            assumed: self.shape == SectionShape::Fitted,
            area: Some(area),
            second_moment: Some(second_moment),
            extreme_fibre: Some(c),
            width,
            height,
            section_modulus: second_moment / c,
        })
    }
}

/// `[fatigue]`: a Basquin S–N curve `N(S) = N_ref·(S_ref/S)^m` for stress ranges `S`, used
/// with Palmgren–Miner's rule (no endurance limit: every cycle counts, the conservative reading).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SnCurve {
    /// Inverse slope `m` of the curve on log–log axes (3 for welded steel, 5 for rebar).
    pub slope: f64,
    /// The stress range `S_ref` that the detail survives `reference_cycles` times, Pa.
    pub reference_range: f64,
    /// `N_ref`, the cycles to failure at `reference_range`.
    pub reference_cycles: f64,
}

impl Default for SnCurve {
    /// EN 1993-1-9's detail category 71: `m = 3`, 71 MPa at 2·10⁶ cycles (a common welded
    /// steel detail; give your own for the package's material).
    fn default() -> Self {
        Self {
            slope: 3.0,
            reference_range: 71e6,
            reference_cycles: 2e6,
        }
    }
}

impl SnCurve {
    /// The curve's slope `m`.
    pub const SLOPE: Bound = Bound::closed(1.0, 20.0, "");
    /// The stress range at the reference cycles.
    pub const REFERENCE_RANGE: Bound = Bound::closed(1.0, 1e10, "Pa");
    /// The reference number of cycles.
    pub const REFERENCE_CYCLES: Bound = Bound::closed(1.0, 1e12, "cycles");

    /// Checks the curve's fields, named under `fatigue.`.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        Self::SLOPE.check("fatigue.slope", self.slope)?;
        Self::REFERENCE_RANGE.check("fatigue.reference_range", self.reference_range)?;
        Self::REFERENCE_CYCLES.check("fatigue.reference_cycles", self.reference_cycles)
    }

    /// Cycles to failure at stress range `range` (Pa): `N_ref·(S_ref/S)^m`.
    pub fn cycles_to_failure(&self, range: f64) -> f64 {
        self.reference_cycles * (self.reference_range / range).powf(self.slope)
    }

    /// Miner's damage of one cycle of range `range` (Pa), `1/N(S)`.
    pub fn damage_per_cycle(&self, range: f64) -> f64 {
        (range / self.reference_range).powf(self.slope) / self.reference_cycles
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn a_rectangles_modulus_is_b_h_squared_over_six() {
        let (a, i, c) = rectangle(0.3, 0.5);
        assert!(rel(a, 0.15) < 1e-15);
        assert!(rel(i / c, 0.3 * 0.25 / 6.0) < 1e-14);
        // A box with vanishing walls tends to nothing, with walls of half the side to solid.
        let (ab, ib, _) = hollow_rectangle(0.3, 0.5, 0.15 - 1e-12);
        assert!(rel(ab, a) < 1e-9 && rel(ib, i) < 1e-9);
        let (at, it, ct) = tube(0.2, 0.1);
        let pi = std::f64::consts::PI;
        assert!(rel(at, pi * 0.01) < 1e-14);
        assert!(rel(it / ct, pi * 0.2f64.powi(3) / 32.0) < 1e-14);
    }

    #[test]
    fn the_fitted_section_reproduces_ei_and_rho_a() {
        let p = SectionParams::default();
        let (ei, rho_a) = (3.0e7, 230.95);
        let s = p.section(ei, rho_a).unwrap();
        assert!(s.assumed);
        let (b, h) = (s.width.unwrap(), s.height.unwrap());
        let (a, i, c) = rectangle(b, h);
        assert!(rel(p.youngs_modulus * i, ei) < 1e-12);
        assert!(rel(p.density * a, rho_a) < 1e-12);
        assert!(rel(s.section_modulus, i / c) < 1e-12);
    }

    #[test]
    fn a_section_that_does_not_fit_the_beam_is_named() {
        let p = SectionParams {
            shape: SectionShape::Rectangle,
            width: Some(0.3),
            height: Some(0.3),
            ..SectionParams::default()
        };
        // E·I = 30e9 · 0.3⁴/12 = 2.0e7 ≠ 3e7.
        let e = p.section(3.0e7, 230.95).unwrap_err();
        assert!(e.to_string().contains("beam.section.youngs_modulus"), "{e}");
        let missing = SectionParams {
            shape: SectionShape::Tube,
            diameter: Some(0.4),
            ..SectionParams::default()
        };
        let e = missing.section(3.0e7, 230.95).unwrap_err();
        assert!(e.to_string().contains("beam.section.wall"), "{e}");
        let both = SectionParams {
            section_modulus: Some(1e-3),
            width: Some(0.3),
            ..SectionParams::default()
        };
        let e = both.section(3.0e7, 230.95).unwrap_err();
        assert!(e.to_string().contains("beam.section.width"), "{e}");
    }
}

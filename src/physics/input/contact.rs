//! Tyre-road contact: point contact, or the road averaged over a footprint (patch contact).
//!
//! With patch contact the tyre force is the point-contact force on the footprint average
//! `r̄(s) = (1/lc)·∫ r(ξ) dξ` over `[s − lc/2, s + lc/2]` (paper Eqs. 9, 16–20 once the static
//! tyre deflection, balanced by Eqs. 17–18, is taken out). On a harmonic of spatial frequency
//! `n` the average is the filter `sinc(π·n·lc)`; [`super::road::RoadProfile::footprint`]
//! evaluates it in space.

use crate::physics::error::ScenarioError;
use crate::physics::model::Structure;
use crate::physics::model::statics::Statics;
use crate::physics::scenario::{ContactParams, GRAVITY, TyreData};

/// The footprint filter on a harmonic of spatial frequency `n` (cycles/m) for a footprint of
/// length `contact_length` (m): `sin(π·n·lc)/(π·n·lc)`, 1 for point contact.
pub fn footprint_filter(n: f64, contact_length: f64) -> f64 {
    let x = std::f64::consts::PI * n * contact_length;
    if x.abs() < 1e-8 {
        // sin(x)/x = 1 − x²/6 + …
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Constant `a` of the paper's Eqs. 12–13 for heavy vehicles.
pub const TYRE_A: f64 = 22.54;
/// Constant `b` of the paper's Eqs. 12–13 for heavy vehicles.
pub const TYRE_B: f64 = -21.54;
/// The factor of the paper's Eq. 11.
pub const EQ11_FACTOR: f64 = 12.5;

/// Unit of the weight `G` in Eq. 11: kN, with the tyre width and radius in m and the pressure
/// in Pa.
///
/// Eq. 11 is dimensionless in any coherent unit system, and there it cannot be used: for the
/// paper's truck (`G = 218 kN`, `R = 0.45 m`, `P = 280 kPa`) and six 0.3 m tyres,
/// `12.5·G/(n·lb·R·P) = 12.0 > 1`; a coherent argument below 1 needs `n·lb > 22 m` of tyre width.
/// The printed constant fits the old engineering units tonne-force, cm and kgf/cm² (280 kPa is
/// the 2.8 kgf/cm² of Chinese tyre tables): `G[tf]/(lb[cm]·R[cm]·P[kgf/cm²])` equals
/// `G[kN]/(lb[m]·R[m]·P[Pa])` to 0.03 %, which is what this factor computes. That reading is an
/// interpretation (the paper states no units); `docs/paper-comparison.md` discusses it.
pub const EQ11_WEIGHT_UNIT: f64 = 1e3;

/// Every intermediate of the paper's Eqs. 11–15 for one vehicle.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Footprint {
    /// The argument of Eq. 11, `12.5·G/(n·lb·R·P)` with `G` in kN ([`EQ11_WEIGHT_UNIT`]).
    pub eq11_argument: f64,
    /// Average tyre deflection `Δ` at the standard pressure (Eq. 11), m.
    pub mean_deflection: f64,
    /// Static load per tyre `Q_i` of each axle (the axle load shared by the axle's tyres, the
    /// tyre count split evenly over the axles), N.
    pub tyre_loads: Vec<f64>,
    /// "Practical" inflation pressures `P_wi` (Eq. 12), Pa.
    pub practical_pressures: Vec<f64>,
    /// Parameter factors `α_i = Q_i/(lb·R·P_wi)` (Eq. 13).
    pub alpha: Vec<f64>,
    /// Stiffness factors `β_i = a·e^(b·α_i)` (Eq. 13).
    pub beta: Vec<f64>,
    /// Central tyre deflections `Δ_i` (Eq. 14), m.
    pub deflections: Vec<f64>,
    /// Footprint lengths `l_txi = 2γ·√(2RΔ_i − Δ_i²)` (Eq. 15), m.
    pub lengths: Vec<f64>,
}

/// The paper's Eqs. 11–15: the footprint of each axle's tyres from tyre data, the total
/// weight `total_weight` (N) and the static axle loads `axle_loads` (N).
///
/// - Eq. 11: `Δ = [1 − √(1 − (12.5·G/(n·lb·R·P))²)]·R`, `G` in kN (see [`EQ11_WEIGHT_UNIT`]);
/// - Eq. 12: `P_w1 = √(−a·b/√(2Δ/R))·Q_1/(lb·R)`, `P_wi = (Q_i/Q_1)·P_w1`;
/// - Eq. 13: `α_i = Q_i/(lb·R·P_wi)`, `β_i = a·e^(b·α_i)`;
/// - Eq. 14: `Δ_i = (1 − √(1 − (α_i·β_i)²))·R`;
/// - Eq. 15: `l_txi = 2γ·√(2R·Δ_i − Δ_i²)`.
///
/// Eqs. 12–15 are homogeneous in the loads (`Q_i/(lb·R)` and `P_wi` scale together), so whatever
/// the units, every `α_i = (2Δ/R)^(1/4)/√(−a·b)`: all tyres get the same footprint, and it
/// depends on the loads, the width and the pressure only through Eq. 11.
pub fn footprint(
    tyre: &TyreData,
    radius: f64,
    area_ratio: f64,
    total_weight: f64,
    axle_loads: &[f64],
) -> Result<Footprint, ScenarioError> {
    let n = tyre.count as f64;
    let (lb, p) = (tyre.width, tyre.pressure);
    if !(total_weight > 0.0 && axle_loads.iter().all(|&q| q > 0.0)) {
        return Err(ScenarioError::Inconsistent {
            field: "contact.tyre".into(),
            message: format!(
                "Eqs. 11–13 need a positive weight and positive axle loads, got G = \
                 {total_weight:.1} N and Q = {axle_loads:?} N"
            ),
        });
    }
    // Eq. 11: the average tyre deflection at the standard pressure.
    let x = EQ11_FACTOR * (total_weight / EQ11_WEIGHT_UNIT) / (n * lb * radius * p);
    if !(x > 0.0 && x < 1.0) {
        let needed = EQ11_FACTOR * (total_weight / EQ11_WEIGHT_UNIT) / (radius * p);
        return Err(ScenarioError::Inconsistent {
            field: "contact.tyre".into(),
            message: format!(
                "the tyres cannot carry the weight: Eq. 11 needs 12.5·G/(n·lb·R·P) < 1 (G in \
                 kN, lb and R in m, P in Pa), got {x:.3}; the tyre count times the width must \
                 exceed {needed:.3} m at this pressure"
            ),
        });
    }
    let mean_deflection = (1.0 - (1.0 - x * x).sqrt()) * radius;
    let per_axle = (n / axle_loads.len() as f64).max(1.0);
    let tyre_loads: Vec<f64> = axle_loads.iter().map(|q| q / per_axle).collect();
    // Eq. 12: practical inflation pressures.
    let pw1 = (-TYRE_A * TYRE_B / (2.0 * mean_deflection / radius).sqrt()).sqrt() * tyre_loads[0]
        / (lb * radius);
    let practical_pressures: Vec<f64> = tyre_loads
        .iter()
        .enumerate()
        .map(|(i, q)| if i == 0 { pw1 } else { q / tyre_loads[0] * pw1 })
        .collect();
    let axles = tyre_loads.len();
    let mut f = Footprint {
        eq11_argument: x,
        mean_deflection,
        tyre_loads,
        practical_pressures,
        alpha: vec![0.0; axles],
        beta: vec![0.0; axles],
        deflections: vec![0.0; axles],
        lengths: vec![0.0; axles],
    };
    for i in 0..axles {
        // Eqs. 13 and 14.
        let alpha = f.tyre_loads[i] / (lb * radius * f.practical_pressures[i]);
        let beta = TYRE_A * (TYRE_B * alpha).exp();
        let ab = alpha * beta;
        if !(ab > 0.0 && ab < 1.0) {
            return Err(ScenarioError::Inconsistent {
                field: "contact.tyre".into(),
                message: format!("Eq. 14 needs 0 < α·β < 1, got {ab:.3}"),
            });
        }
        let d = (1.0 - (1.0 - ab * ab).sqrt()) * radius;
        f.alpha[i] = alpha;
        f.beta[i] = beta;
        f.deflections[i] = d;
        // Eq. 15.
        f.lengths[i] = 2.0 * area_ratio * (2.0 * radius * d - d * d).sqrt();
    }
    Ok(f)
}

/// Eqs. 11–15 for a structure: its total weight and static tyre (axle) loads.
pub fn structure_footprint(
    structure: &Structure,
    contact: &ContactParams,
    tyre: &TyreData,
) -> Result<Footprint, ScenarioError> {
    let statics = Statics::solve(structure)?;
    footprint(
        tyre,
        contact.tyre_radius,
        contact.area_ratio,
        structure.total_weight(GRAVITY),
        &statics.tyre_loads,
    )
}

/// The footprint length used for every tyre when it is derived from tyre data: the mean of the
/// axles' Eq. 15 lengths (equal, see [`footprint`]), m.
pub fn derived_footprint_length(
    structure: &Structure,
    contact: &ContactParams,
    tyre: &TyreData,
) -> Result<f64, ScenarioError> {
    let l = structure_footprint(structure, contact, tyre)?.lengths;
    Ok(l.iter().sum::<f64>() / l.len() as f64)
}

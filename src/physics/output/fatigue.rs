//! Fatigue damage of a stationary Gaussian stress from its spectral moments, by Palmgren–Miner's
//! rule on a Basquin S–N curve: the narrow-band (Rayleigh) estimate, an upper bound for a
//! broad-band stress, and Dirlik's (1985) empirical distribution of rainflow ranges, the one the
//! time runs' rainflow counts ([`super::rainflow`]) are compared with. The formulas and their
//! sources are in `docs/model.md`, "Fatigue".
//!
//! The moments are those of [`SpectralMoments`], `m_k = ∫ ω^k·S(f) df` in rad/s; the ratios
//! Dirlik uses do not depend on whether `ω` or `f` is used, the peak rate does (it is in Hz
//! here).

use std::f64::consts::{PI, SQRT_2};

use serde::Serialize;

use crate::physics::section::SnCurve;
use crate::physics::solve::spectral::SpectralMoments;

/// Mean rate of peaks (maxima), `(1/2π)·√(m4/m2)`, Hz; 0 for a stress that does not move.
pub fn peak_rate(m: &SpectralMoments) -> f64 {
    if m.m2 > 0.0 && m.m4 > 0.0 {
        (m.m4 / m.m2).sqrt() / (2.0 * PI)
    } else {
        0.0
    }
}

/// `∫ S^m·p_R(S) dS` for Rayleigh-distributed ranges of a narrow-band process of variance `m0`:
/// `(2√(2·m0))^m·Γ(1 + m/2)`, Pa^m.
fn rayleigh_range_moment(m0: f64, slope: f64) -> f64 {
    (2.0 * (2.0 * m0).sqrt()).powf(slope) * libm::tgamma(1.0 + slope / 2.0)
}

/// Narrow-band damage rate, per second: every zero up-crossing a cycle, its range twice a
/// Rayleigh amplitude, `ν0·(2√(2 m0))^m·Γ(1 + m/2)/(N_ref·S_ref^m)` (Bendat 1964; Miles 1954).
pub fn narrow_band_damage_rate(m: &SpectralMoments, curve: &SnCurve) -> f64 {
    if m.m0 <= 0.0 || m.m2 <= 0.0 {
        return 0.0;
    }
    let nu0 = (m.m2 / m.m0).sqrt() / (2.0 * PI);
    nu0 * rayleigh_range_moment(m.m0, curve.slope)
        / (curve.reference_cycles * curve.reference_range.powf(curve.slope))
}

/// Dirlik's parameters of a stress's moments: the weights `D1`, `D2`, `D3` of the exponential,
/// Rayleigh and unit Rayleigh parts of the range density, their scales `Q`, `R`, and the
/// bandwidth parameters `x_m` and `γ = α2` they follow from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Dirlik {
    /// Mean frequency over peak frequency, `(m1/m0)·√(m2/m4)`.
    pub x_m: f64,
    /// Irregularity factor `γ = m2/√(m0·m4)`.
    pub gamma: f64,
    /// Weight of the exponential part.
    pub d1: f64,
    /// Weight of the Rayleigh part of scale `R`.
    pub d2: f64,
    /// Weight of the unit Rayleigh part.
    pub d3: f64,
    /// Scale of the exponential part.
    pub q: f64,
    /// Scale of the Rayleigh part.
    pub r: f64,
    /// `√m0`, Pa: ranges are measured in `Z = S/(2√m0)`.
    pub sigma: f64,
}

impl Dirlik {
    /// Dirlik's parameters, or `None` for a stress that does not move or moments too close to
    /// a pure tone for his fit (`γ` within 1e-9 of 1, where the narrow-band result holds).
    pub fn of(m: &SpectralMoments) -> Option<Self> {
        if !(m.m0 > 0.0 && m.m1 > 0.0 && m.m2 > 0.0 && m.m4 > 0.0) {
            return None;
        }
        let x_m = m.m1 / m.m0 * (m.m2 / m.m4).sqrt();
        let gamma = m.m2 / (m.m0 * m.m4).sqrt();
        if gamma.is_nan() || gamma >= 1.0 - 1e-9 {
            return None;
        }
        let g2 = gamma * gamma;
        let d1 = 2.0 * (x_m - g2) / (1.0 + g2);
        let r = (gamma - x_m - d1 * d1) / (1.0 - gamma - d1 + d1 * d1);
        let d2 = (1.0 - gamma - d1 + d1 * d1) / (1.0 - r);
        let d3 = 1.0 - d1 - d2;
        let q = 1.25 * (gamma - d3 - d2 * r) / d1;
        let out = Self {
            x_m,
            gamma,
            d1,
            d2,
            d3,
            q,
            r,
            sigma: m.m0.sqrt(),
        };
        [d1, d2, d3, q, r]
            .iter()
            .all(|v| v.is_finite())
            .then_some(out)
    }

    /// Density of rainflow ranges at range `s` (Pa), per Pa: `p(S) = [D1/Q·e^(−Z/Q) +
    /// D2·Z/R²·e^(−Z²/2R²) + D3·Z·e^(−Z²/2)]/(2√m0)`, `Z = S/(2√m0)`.
    pub fn range_density(&self, s: f64) -> f64 {
        if s < 0.0 {
            return 0.0;
        }
        let z = s / (2.0 * self.sigma);
        let r2 = self.r * self.r;
        (self.d1 / self.q * (-z / self.q).exp()
            + self.d2 * z / r2 * (-z * z / (2.0 * r2)).exp()
            + self.d3 * z * (-z * z / 2.0).exp())
            / (2.0 * self.sigma)
    }

    /// `∫ S^m·p(S) dS` in closed form, Pa^m:
    /// `(2√m0)^m·[D1·Q^m·Γ(1+m) + √2^m·Γ(1+m/2)·(D2·|R|^m + D3)]`.
    pub fn range_moment(&self, slope: f64) -> f64 {
        (2.0 * self.sigma).powf(slope)
            * (self.d1 * self.q.powf(slope) * libm::tgamma(1.0 + slope)
                + SQRT_2.powf(slope)
                    * libm::tgamma(1.0 + slope / 2.0)
                    * (self.d2 * self.r.abs().powf(slope) + self.d3))
    }
}

/// Dirlik's damage rate, per second: peaks at `(1/2π)·√(m4/m2)` per second, each a rainflow
/// cycle of Dirlik's range density. For a stress too close to a pure tone for his fit, the
/// narrow-band rate (which it then equals).
pub fn dirlik_damage_rate(m: &SpectralMoments, curve: &SnCurve) -> f64 {
    match Dirlik::of(m) {
        Some(d) => {
            peak_rate(m) * d.range_moment(curve.slope)
                / (curve.reference_cycles * curve.reference_range.powf(curve.slope))
        }
        None => narrow_band_damage_rate(m, curve),
    }
}

/// A stress channel's fatigue over the trip.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Damage {
    /// Dirlik's damage per hour.
    pub dirlik_per_hour: f64,
    /// The narrow-band damage per hour (an upper bound for a broad-band stress).
    pub narrow_band_per_hour: f64,
    /// Dirlik's damage over the trip: the share of the fatigue life it uses.
    pub dirlik_trip: f64,
    /// The narrow-band damage over the trip.
    pub narrow_band_trip: f64,
}

impl Damage {
    /// The damage of a stress with moments `m` over `duration` s on `curve`.
    pub fn new(m: &SpectralMoments, curve: &SnCurve, duration: f64) -> Self {
        let (d, nb) = (
            dirlik_damage_rate(m, curve),
            narrow_band_damage_rate(m, curve),
        );
        Self {
            dirlik_per_hour: d * 3600.0,
            narrow_band_per_hour: nb * 3600.0,
            dirlik_trip: d * duration,
            narrow_band_trip: nb * duration,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    /// Moments of a flat band from `a` to `b` Hz of one-sided density `s`.
    fn band(a: f64, b: f64, s: f64) -> SpectralMoments {
        let m = |k: i32| {
            let w = |f: f64| (2.0 * PI).powi(k) * f.powi(k + 1) / (k + 1) as f64;
            s * (w(b) - w(a))
        };
        SpectralMoments {
            m0: m(0),
            m1: m(1),
            m2: m(2),
            m4: m(4),
        }
    }

    #[test]
    fn dirliks_density_integrates_to_one_and_to_its_moment() {
        for (a, b) in [(1.0, 2.0), (0.5, 10.0), (0.1, 30.0)] {
            let m = band(a, b, 2.0);
            let d = Dirlik::of(&m).expect("a band has Dirlik parameters");
            assert!((d.d1 + d.d2 + d.d3 - 1.0).abs() < 1e-12);
            // Trapezoids on a fine grid out to 16 σ of range.
            let (n, top) = (200_000, 16.0 * d.sigma);
            let h = top / n as f64;
            let (mut p, mut s3) = (0.0, 0.0);
            for i in 0..=n {
                let s = i as f64 * h;
                let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                p += w * h * d.range_density(s);
                s3 += w * h * s.powi(3) * d.range_density(s);
            }
            assert!((p - 1.0).abs() < 1e-6, "∫p = {p}");
            assert!((s3 / d.range_moment(3.0) - 1.0).abs() < 1e-6);
        }
    }

    /// For a narrow band Dirlik tends to the Rayleigh ranges, and for a broad one it lies
    /// below: the narrow-band result is the upper bound.
    #[test]
    fn narrow_band_bounds_dirlik_and_meets_it_for_a_narrow_band() {
        let curve = SnCurve::default();
        let narrow = band(5.0, 5.05, 1e12);
        let r = dirlik_damage_rate(&narrow, &curve) / narrow_band_damage_rate(&narrow, &curve);
        assert!((r - 1.0).abs() < 0.02, "narrow band: Dirlik/NB = {r}");
        for slope in [3.0, 4.0, 5.0] {
            let curve = SnCurve {
                slope,
                ..SnCurve::default()
            };
            let broad = band(0.5, 20.0, 1e12);
            assert!(dirlik_damage_rate(&broad, &curve) < narrow_band_damage_rate(&broad, &curve));
        }
    }

    /// Narrow band at `f0`: ν0 = f0, ranges 2× Rayleigh amplitudes; with m = 2 the mean square
    /// range is 8·m0, so the damage rate is `f0·8·m0/(N_ref·S_ref²)`.
    #[test]
    fn the_narrow_band_rate_in_closed_form() {
        let w = 2.0 * PI * 4.0;
        let m0 = 9e12;
        let m = SpectralMoments {
            m0,
            m1: m0 * w,
            m2: m0 * w * w,
            m4: m0 * w.powi(4),
        };
        let curve = SnCurve {
            slope: 2.0,
            reference_range: 1e6,
            reference_cycles: 1e6,
        };
        let expected = 4.0 * 8.0 * m0 / (1e6 * 1e12);
        assert!((narrow_band_damage_rate(&m, &curve) / expected - 1.0).abs() < 1e-12);
        assert!((peak_rate(&m) - 4.0).abs() < 1e-12);
    }
}

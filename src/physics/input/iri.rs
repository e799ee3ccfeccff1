//! The International Roughness Index of a profile: the average rectified suspension stroke
//! rate of the World Bank's golden quarter car at 80 km/h, in m/km (ASTM E1926; Sayers 1995;
//! `docs/model.md` §17).
//!
//! The profile is smoothed by a 250 mm moving average, then drives the quarter car with the
//! height varying linearly between points (the standard's assumption); each interval is
//! stepped exactly by the matrix exponential of the car's state equations.

use nalgebra::{Matrix4, SMatrix, Vector4};
use num_complex::Complex64;
use serde::Serialize;

/// `k_t/m_s`, s⁻² (the golden car's tyre).
pub const GOLDEN_TYRE_RATE: f64 = 653.0;
/// `k_s/m_s`, s⁻² (its suspension spring).
pub const GOLDEN_SPRING_RATE: f64 = 63.3;
/// `c_s/m_s`, s⁻¹ (its damper).
pub const GOLDEN_DAMPER_RATE: f64 = 6.0;
/// `m_u/m_s` (unsprung over sprung mass).
pub const GOLDEN_MASS_RATIO: f64 = 0.15;
/// The simulated speed, m/s (80 km/h).
pub const IRI_SPEED: f64 = 80.0 / 3.6;
/// Base length of the moving average, m.
pub const IRI_BASE_LENGTH: f64 = 0.25;
/// The car starts on the profile's mean slope over its first 11 m, as the standard says.
pub const IRI_LEAD_IN: f64 = 11.0;
/// Length of the sections reported one by one, m.
pub const IRI_SECTION_LENGTH: f64 = 100.0;

/// The IRI of a profile, over the whole and per section.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Iri {
    /// Over the whole profile, m/km.
    pub overall: f64,
    /// Per section of [`IRI_SECTION_LENGTH`] from the start (the last may be shorter).
    pub sections: Vec<IriSection>,
    /// Points of the moving average (`max(1, round(0.25 m / spacing))`).
    pub average_points: usize,
}

/// The IRI over one section of a profile.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IriSection {
    /// Start, m from the profile's first point.
    pub start: f64,
    /// End, m.
    pub end: f64,
    /// IRI, m/km.
    pub iri: f64,
}

/// Points of the 250 mm moving average on a grid of `spacing` m.
pub fn moving_average_points(spacing: f64) -> usize {
    ((IRI_BASE_LENGTH / spacing).round() as usize).max(1)
}

/// The moving average's gain on a sinusoid of `wavelength` m sampled every `spacing` m:
/// `|sin(π·k·Δx/λ) / (k·sin(π·Δx/λ))|` for `k` points.
pub fn moving_average_gain(wavelength: f64, spacing: f64) -> f64 {
    let k = moving_average_points(spacing) as f64;
    let a = std::f64::consts::PI * spacing / wavelength;
    ((k * a).sin() / (k * a.sin())).abs()
}

/// The golden car's stroke rate over speed, `ω·|Z_s − Z_u|/(V·|H|)`, for a road sinusoid of
/// `wavelength` m and height amplitude `|H|` driven at 80 km/h, 1/m; times `2/π` (a sinusoid's
/// mean rectified value over its amplitude), the amplitude and 1000 it is the sinusoid's IRI.
pub fn golden_car_stroke_gain(wavelength: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * IRI_SPEED / wavelength;
    let (k1, k2, c, mu) = (
        GOLDEN_TYRE_RATE,
        GOLDEN_SPRING_RATE,
        GOLDEN_DAMPER_RATE,
        GOLDEN_MASS_RATIO,
    );
    let a = Complex64::new(k2, w * c);
    let w2 = Complex64::new(w * w, 0.0);
    // Sprung mass: (a − ω²)·Zs = a·Zu; unsprung: (a + k1 − μω²)·Zu − a·Zs = k1·H.
    let unsprung = k1 / (a + k1 - mu * w2 - a * a / (a - w2));
    let stroke = unsprung * w2 / (a - w2);
    w * stroke.norm() / IRI_SPEED
}

/// The IRI of `heights` on a grid of `spacing` m.
pub fn iri(heights: &[f64], spacing: f64) -> Iri {
    let k = moving_average_points(spacing);
    let smoothed: Vec<f64> = if heights.len() >= k {
        let mut sum: f64 = heights[..k].iter().sum();
        let mut out = Vec::with_capacity(heights.len() - k + 1);
        out.push(sum / k as f64);
        for j in k..heights.len() {
            sum += heights[j] - heights[j - k];
            out.push(sum / k as f64);
        }
        out
    } else {
        vec![heights.iter().sum::<f64>() / heights.len().max(1) as f64]
    };
    let dt = spacing / IRI_SPEED;
    let (phi, ramp_height, ramp_rate) = hold_transition(dt);

    if smoothed.len() < 2 {
        return Iri {
            overall: 0.0,
            sections: Vec::new(),
            average_points: k,
        };
    }
    let lead = ((IRI_LEAD_IN / spacing).round() as usize).clamp(1, smoothed.len() - 1);
    let rate = IRI_SPEED * (smoothed[lead] - smoothed[0]) / (lead as f64 * spacing);
    // At rest on the line through the start and the point 11 m on: springs unloaded.
    let mut x = Vector4::new(smoothed[0], rate, smoothed[0], rate);
    let per_section = ((IRI_SECTION_LENGTH / spacing).round() as usize).max(1);
    let mut sections = Vec::new();
    let (mut total, mut section_sum, mut section_steps) = (0.0, 0.0, 0usize);
    let mut section_start = 0usize;
    for j in 1..smoothed.len() {
        let u0 = smoothed[j - 1];
        let rate = (smoothed[j] - u0) / dt;
        x = phi * x + ramp_height * u0 + ramp_rate * rate;
        let stroke = (x[1] - x[3]).abs() / IRI_SPEED;
        total += stroke;
        section_sum += stroke;
        section_steps += 1;
        if section_steps == per_section || j + 1 == smoothed.len() {
            sections.push(IriSection {
                start: section_start as f64 * spacing,
                end: j as f64 * spacing,
                iri: 1000.0 * section_sum / section_steps as f64,
            });
            section_start = j;
            section_sum = 0.0;
            section_steps = 0;
        }
    }
    Iri {
        overall: 1000.0 * total / (smoothed.len() - 1) as f64,
        sections,
        average_points: k,
    }
}

/// The exact step of the golden car over `dt` with the road height varying linearly: `x₁ =
/// Φ·x₀ + Γ₀·u₀ + Γ₁·u̇`, from the exponential of the state matrix augmented by the height
/// and its rate (whose own derivatives are the rate and zero).
fn hold_transition(dt: f64) -> (Matrix4<f64>, Vector4<f64>, Vector4<f64>) {
    let (k1, k2, c, mu) = (
        GOLDEN_TYRE_RATE,
        GOLDEN_SPRING_RATE,
        GOLDEN_DAMPER_RATE,
        GOLDEN_MASS_RATIO,
    );
    // States [zs, żs, zu, żu, u, u̇].
    #[rustfmt::skip]
    let augmented = SMatrix::<f64, 6, 6>::from_row_slice(&[
        0.0,      1.0,     0.0,               0.0,     0.0,     0.0,
        -k2,      -c,      k2,                c,       0.0,     0.0,
        0.0,      0.0,     0.0,               1.0,     0.0,     0.0,
        k2 / mu,  c / mu,  -(k1 + k2) / mu,   -c / mu, k1 / mu, 0.0,
        0.0,      0.0,     0.0,               0.0,     0.0,     1.0,
        0.0,      0.0,     0.0,               0.0,     0.0,     0.0,
    ]) * dt;
    let e = augmented.exp();
    (
        e.fixed_view::<4, 4>(0, 0).into_owned(),
        e.fixed_view::<4, 1>(0, 4).into_owned(),
        e.fixed_view::<4, 1>(0, 5).into_owned(),
    )
}

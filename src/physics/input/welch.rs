//! The displacement PSD of a road profile by Welch's method, and its third-octave band
//! averages (`docs/model.md` §17).
//!
//! Segments of a power-of-two number of points, a Hann window, 50 % overlap, each segment's
//! mean removed; the one-sided density `G(n) = 2·Δx·|X(n)|²/Σw²` averaged over the segments,
//! so that `Σ G·Δn` is the profile's variance (up to the window's leakage).

use std::f64::consts::PI;

use num_complex::Complex64;
use rustfft::FftPlanner;
use serde::Serialize;

/// Fewest points of a Welch segment.
const MIN_SEGMENT_POINTS: usize = 64;

/// Segments are at most a quarter of the profile, so at least seven are averaged.
const SEGMENTS_PER_PROFILE: usize = 4;

/// The lowest frequency a segment resolves, in frequency lines: below it the Hann window's
/// main lobe (two lines wide) reaches zero frequency.
const LOWEST_RESOLVED_LINE: f64 = 4.0;

/// Bands per octave of the smoothed PSD.
pub const BANDS_PER_OCTAVE: f64 = 3.0;

/// A one-sided displacement PSD.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Psd {
    /// Spatial frequencies of the lines, cycles/m (zero excluded).
    pub frequencies: Vec<f64>,
    /// Density at each line, m³ (m²/(cycles/m)).
    pub density: Vec<f64>,
    /// Points per segment.
    pub segment_points: usize,
    /// Segments averaged.
    pub segments: usize,
    /// The band the estimate resolves, cycles/m: from four lines of a segment to half the
    /// profile's Nyquist frequency.
    pub resolved: (f64, f64),
}

/// The PSD averaged over one band of frequencies.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BandAverage {
    /// Lower edge, cycles/m.
    pub low: f64,
    /// Upper edge, cycles/m.
    pub high: f64,
    /// Geometric centre, cycles/m.
    pub centre: f64,
    /// Mean density of the lines in the band, m³.
    pub density: f64,
    /// Lines averaged.
    pub lines: usize,
}

/// Welch's estimate of the PSD of `heights` on a grid of `spacing` m.
pub fn welch(heights: &[f64], spacing: f64) -> Psd {
    let n = heights.len();
    let segment_points = if n < 2 * MIN_SEGMENT_POINTS {
        prev_power_of_two(n).max(2)
    } else {
        prev_power_of_two(n / SEGMENTS_PER_PROFILE).max(MIN_SEGMENT_POINTS)
    };
    let step = (segment_points / 2).max(1);
    let window: Vec<f64> = (0..segment_points)
        .map(|j| 0.5 - 0.5 * (2.0 * PI * j as f64 / segment_points as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::<f64>::new().plan_fft_forward(segment_points);
    let lines = segment_points / 2;
    let mut sum = vec![0.0; lines];
    let mut buffer = vec![Complex64::new(0.0, 0.0); segment_points];
    let mut segments = 0;
    let mut start = 0;
    while start + segment_points <= n {
        let part = &heights[start..start + segment_points];
        let mean = part.iter().sum::<f64>() / segment_points as f64;
        for ((b, h), w) in buffer.iter_mut().zip(part).zip(&window) {
            *b = Complex64::new((h - mean) * w, 0.0);
        }
        fft.process(&mut buffer);
        for (s, x) in sum.iter_mut().zip(&buffer[1..=lines]) {
            *s += x.norm_sqr();
        }
        segments += 1;
        start += step;
    }
    let dn = 1.0 / (segment_points as f64 * spacing);
    let scale = 2.0 * spacing / (window_power * segments.max(1) as f64);
    let frequencies = (1..=lines).map(|k| k as f64 * dn).collect();
    // The Nyquist line is not doubled.
    let density = sum
        .iter()
        .enumerate()
        .map(|(k, s)| if k + 1 == lines { 0.5 } else { 1.0 } * scale * s)
        .collect();
    Psd {
        frequencies,
        density,
        segment_points,
        segments,
        resolved: (LOWEST_RESOLVED_LINE * dn, 0.25 / spacing),
    }
}

impl Psd {
    /// Third-octave band averages of the lines, over the bands of the series `2^(k/3)` cycles/m
    /// (edges a sixth of an octave either side of each centre) that lie wholly inside `band`.
    pub fn band_averages(&self, band: (f64, f64)) -> Vec<BandAverage> {
        let half = 2f64.powf(0.5 / BANDS_PER_OCTAVE);
        let first = (BANDS_PER_OCTAVE * (band.0 * half).log2()).ceil() as i32;
        let last = (BANDS_PER_OCTAVE * (band.1 / half).log2()).floor() as i32;
        (first..=last)
            .filter_map(|k| {
                let centre = 2f64.powf(k as f64 / BANDS_PER_OCTAVE);
                let (low, high) = (centre / half, centre * half);
                let (sum, lines) = self
                    .frequencies
                    .iter()
                    .zip(&self.density)
                    .filter(|(f, _)| (low..high).contains(*f))
                    .fold((0.0, 0), |(s, c), (_, d)| (s + d, c + 1));
                (lines > 0).then(|| BandAverage {
                    low,
                    high,
                    centre,
                    density: sum / lines as f64,
                    lines,
                })
            })
            .collect()
    }
}

fn prev_power_of_two(n: usize) -> usize {
    if n == 0 {
        0
    } else {
        1 << (usize::BITS - 1 - n.leading_zeros())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sinusoids_power_lands_on_its_line() {
        // 1 m amplitude at 0.5 cycles/m: variance 0.5 m², all of it within the window's lobe.
        let dx = 0.05;
        let h: Vec<f64> = (0..40_000)
            .map(|i| (2.0 * PI * 0.5 * i as f64 * dx).sin())
            .collect();
        let psd = welch(&h, dx);
        let dn = psd.frequencies[0];
        let variance: f64 = psd.density.iter().sum::<f64>() * dn;
        assert!((variance - 0.5).abs() < 1e-3, "{variance}");
        let peak = psd
            .density
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, _)| psd.frequencies[k]);
        assert!((peak.unwrap_or(0.0) - 0.5).abs() <= dn);
    }

    #[test]
    fn bands_are_third_octaves_inside_the_band() {
        let psd = Psd {
            frequencies: (1..=1000).map(|k| k as f64 * 0.01).collect(),
            density: vec![1.0; 1000],
            segment_points: 2000,
            segments: 1,
            resolved: (0.04, 10.0),
        };
        let bands = psd.band_averages((0.1, 5.0));
        assert!(bands.iter().all(|b| b.low >= 0.1 && b.high <= 5.0));
        for w in bands.windows(2) {
            assert!((w[1].centre / w[0].centre - 2f64.cbrt()).abs() < 1e-12);
            assert!((w[1].low - w[0].high).abs() < 1e-12);
        }
        assert!(bands.iter().all(|b| (b.density - 1.0).abs() < 1e-12));
    }
}

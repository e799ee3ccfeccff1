//! The road: ISO 8608 roughness (paper Appendix 3, corrected as in `docs/model.md`).
//!
//! One-sided displacement PSD `Gd(n) = Gd(n0)·(n/n0)^−2`, `n0 = 0.1` cycles/m, on the band
//! `[nmin, nmax]`. A realisation is a sum of harmonics at the grid frequencies `n_k = k/P` of a
//! road of period `P`, with amplitudes `√(2·∫Gd dn)` over each harmonic's cell (so the variance of
//! the realisation is the band integral exactly) and independent uniform phases drawn from a
//! seeded ChaCha8 stream. The sum is evaluated on a spatial grid by inverse FFT, together with the
//! road's slope, curvature and running integral; between grid points a cubic Hermite interpolant
//! gives the road at any position, and the running integral gives the footprint average exactly.
//!
//! Portability: the same seed gives the same road natively and in wasm, bit for bit. The phases
//! (ChaCha8) and amplitudes are IEEE arithmetic, the trigonometry is libm's (pure Rust), and the
//! inverse FFT is rustfft's scalar code with platform-independent twiddles (see `fft`).
//! [`RoadProfile::digest`] fingerprints a realisation so the two builds can be compared.

use std::f64::consts::PI;
use std::hash::Hasher;
use std::sync::Arc;

use num_complex::{Complex, Complex64};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use super::fft::{InverseFft, PortableF64};
use crate::physics::measured_profile::MeasuredProfile;
use crate::physics::road_class::{RoadClass, band_integral};
use crate::physics::scenario::{Obstacle, RoadParams, Scenario};

use crate::physics::scenario::{
    MAX_ROAD_GRID as MAX_GRID, ROAD_GRID_POINTS_PER_WAVELENGTH as GRID_POINTS_PER_WAVELENGTH,
};

/// One harmonic of a realisation (unit roughness, `Gd(n0) = 1 m³`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// Spatial frequency, cycles/m.
    pub frequency: f64,
    /// Amplitude for `Gd(n0) = 1 m³`, m.
    pub amplitude: f64,
    /// Phase, rad.
    pub phase: f64,
}

/// Road height and slope at a point (or averaged over a footprint).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoadSample {
    /// Height `r`, m.
    pub height: f64,
    /// Slope `dr/ds`, m/m.
    pub slope: f64,
}

/// A road the tyres drive on: the height and slope under a tyre at road coordinate `s` (m),
/// for a footprint of `contact_length` m (0: point contact). One realisation
/// ([`RoadProfile`]), or a route's legs joined into one road ([`super::route_road::RouteRoad`]).
pub trait Road {
    /// The road under a tyre at `s`, m and m/m.
    fn under_tyre(&self, s: f64, contact_length: f64) -> RoadSample;
}

impl Road for RoadProfile {
    #[inline(always)]
    fn under_tyre(&self, s: f64, contact_length: f64) -> RoadSample {
        RoadProfile::under_tyre(self, s, contact_length)
    }
}

/// One realisation of the road, periodic in `s` with period [`RoadProfile::period`].
#[derive(Clone, Debug)]
pub struct RoadProfile {
    grade: RoadClass,
    /// `√Gd(n0)` of `grade`.
    scale: f64,
    band: (f64, f64),
    seed: u64,
    period: f64,
    dx: f64,
    /// Unit-roughness samples per grid point: `[R, r, r', r'']` (running integral, height,
    /// slope, curvature).
    samples: GridSamples,
    /// FNV-1a of the grid spacing and every sample's bits (see `digest`), once asked.
    samples_digest: std::sync::OnceLock<u64>,
    /// Mean square of the unit-roughness heights over the grid.
    unit_mean_square: f64,
    harmonics: Vec<Harmonic>,
    obstacle: Option<Obstacle>,
    /// The measured profile this road is made of, if it is not synthetic.
    measured: Option<Arc<MeasuredProfile>>,
}

impl RoadProfile {
    /// The road a time run of `scenario` drives on: period at least `run.speed · run.duration`
    /// ([`Scenario::run_road_length`]), so a long enough record covers exactly one period. The
    /// one road `simulate`, `rms --method newmark` and `road` use for a scenario.
    pub fn for_run(scenario: &Scenario) -> Self {
        Self::generate(&scenario.road, scenario.run_road_length())
    }

    /// A realisation of the road of `params` whose period is at least `min_period` m.
    ///
    /// The period is `max(min_period, 10/nmin)` so that the lowest band frequency has at least
    /// ten grid harmonics below it… rounded to a power-of-two grid that resolves `nmax` with 16
    /// points per wavelength; very long roads (over 2^22 points) are capped and then repeat.
    ///
    /// A road of a measured profile (`road.profile`, read) is that profile instead, whatever
    /// `min_period`: see [`RoadProfile::of_measured`].
    pub fn generate(params: &RoadParams, min_period: f64) -> Self {
        if let Some(profile) = params.profile.as_ref().and_then(|p| p.profile()) {
            return Self::of_measured(params, profile.clone());
        }
        let (n_min, n_max) = (params.band_min, params.band_max);
        let period = min_period.max(10.0 / n_min);
        let target_dx = 1.0 / (GRID_POINTS_PER_WAVELENGTH * n_max);
        let points = ((period / target_dx).ceil() as usize)
            .next_power_of_two()
            .clamp(1024, MAX_GRID);
        let dx = if (period / target_dx).ceil() as usize > MAX_GRID {
            target_dx
        } else {
            period / points as f64
        };
        let period = dx * points as f64;
        let dn = 1.0 / period;

        // The transform's plan (its twiddles) and the harmonics are independent: side by side.
        let (fft, harmonics) = side_by_side(
            || InverseFft::new(points),
            || harmonics_of(params.seed, points, dn, (n_min, n_max)),
        );
        let scale = params.grade.roughness().sqrt();
        Self::of_harmonics(params, harmonics, (points, dx, period, scale), None, &fft)
    }

    /// The road of `harmonics` (unit roughness, spaced `1/period`) on a grid of `points` spaced
    /// `dx` over `period` m, scaled by `scale`, with the band, seed and obstacle of `params`:
    /// what a synthetic and a measured road share. `fft` is planned for `points`.
    fn of_harmonics(
        params: &RoadParams,
        harmonics: Vec<Harmonic>,
        (points, dx, period, scale): (usize, f64, f64, f64),
        measured: Option<Arc<MeasuredProfile>>,
        fft: &InverseFft,
    ) -> Self {
        let samples = synthesise(&harmonics, points, 1.0 / period, fft);
        let unit_mean_square =
            samples.iter().map(|v| v[1] * v[1]).sum::<f64>() / samples.len() as f64;
        Self {
            grade: params.grade,
            scale,
            band: (params.band_min, params.band_max),
            seed: params.seed,
            period,
            dx,
            samples,
            samples_digest: std::sync::OnceLock::new(),
            unit_mean_square,
            harmonics,
            obstacle: params.obstacle.clone(),
            measured,
        }
    }

    /// The road of a measured profile, periodic with the profile's period (it repeats after
    /// its last point): the profile's own harmonics (its DFT) whose cells `k/P ± 1/(2P)` meet
    /// the band `[nmin, nmax]` of `params`, on a grid of 16 points per wavelength of `nmax`, as
    /// a synthetic road's are (`docs/model.md` §17). The grade and seed do not apply.
    pub fn of_measured(params: &RoadParams, profile: Arc<MeasuredProfile>) -> Self {
        let (n_min, n_max) = (params.band_min, params.band_max);
        let heights = profile.heights();
        let n = heights.len();
        let period = profile.period();
        let dn = 1.0 / period;
        let fft = rustfft::FftPlanner::<f64>::new().plan_fft_forward(n);
        let mut spectrum: Vec<Complex64> =
            heights.iter().map(|&h| Complex64::new(h, 0.0)).collect();
        fft.process(&mut spectrum);
        // The centred ramp, to take out the slope the band's harmonics do not explain.
        let mid = 0.5 * (n as f64 - 1.0);
        let mut ramp: Vec<Complex64> = (0..n)
            .map(|j| Complex64::new((j as f64 - mid) * profile.spacing(), 0.0))
            .collect();
        fft.process(&mut ramp);
        let in_band = |k: usize| {
            let k = k.min(n - k);
            let f = k as f64 * dn;
            k > 0 && 2 * k < n && f + 0.5 * dn > n_min && f - 0.5 * dn < n_max
        };
        // Least squares of h = a + b·x + (the band's harmonics), for b: by Frisch–Waugh–Lovell
        // and Parseval, the ramp against the heights outside the band. A road that is its
        // band's harmonics (a synthetic road written out) keeps them exactly; a measured grade
        // comes out whole.
        let (mut cross, mut power) = (0.0, 0.0);
        for k in (0..n).filter(|&k| !in_band(k)) {
            cross += (ramp[k] * spectrum[k].conj()).re;
            power += ramp[k].norm_sqr();
        }
        let slope = if power > 0.0 { cross / power } else { 0.0 };
        // h = Σ a·cos(2πks/P + φ) with a = 2|X_k|/N, φ = arg X_k; below Nyquist only.
        let harmonics: Vec<Harmonic> = (1..n.div_ceil(2))
            .filter(|&k| in_band(k))
            .map(|k| {
                let x = spectrum[k] - slope * ramp[k];
                Harmonic {
                    frequency: k as f64 * dn,
                    amplitude: 2.0 * x.norm() / n as f64,
                    phase: x.arg(),
                }
            })
            .collect();
        let target_dx = 1.0 / (GRID_POINTS_PER_WAVELENGTH * n_max);
        let highest = harmonics
            .last()
            .map_or(1, |h| (h.frequency / dn).round() as usize);
        // Validation keeps the grid within MAX_GRID; the grid must hold the highest harmonic.
        let points = ((period / target_dx).ceil() as usize)
            .max(2 * highest + 2)
            .next_power_of_two()
            .clamp(1024, MAX_GRID);
        let dx = period / points as f64;
        let fft = InverseFft::new(points);
        Self::of_harmonics(
            params,
            harmonics,
            (points, dx, period, 1.0),
            Some(profile),
            &fft,
        )
    }

    /// The measured profile this road is made of, if it is not synthetic.
    pub fn measured(&self) -> Option<&MeasuredProfile> {
        self.measured.as_deref()
    }

    /// Whether this realisation already is the one `params` asks for (up to grade and obstacle,
    /// which are cheap to change), with a period of at least `min_period`.
    pub fn matches(&self, params: &RoadParams, min_period: f64) -> bool {
        let wanted = params.profile.as_ref().and_then(|p| p.profile());
        match (&self.measured, wanted) {
            (Some(a), Some(b)) => {
                Arc::ptr_eq(a, b) && self.band == (params.band_min, params.band_max)
            }
            (None, None) => {
                self.band == (params.band_min, params.band_max)
                    && self.seed == params.seed
                    && self.period >= min_period
            }
            _ => false,
        }
    }

    /// Changes the grade (a pure rescaling of the same realisation; a measured profile keeps
    /// its own heights) and the obstacle.
    pub fn set_grade_and_obstacle(&mut self, grade: RoadClass, obstacle: Option<Obstacle>) {
        self.grade = grade;
        if self.measured.is_none() {
            self.scale = grade.roughness().sqrt();
        }
        self.obstacle = obstacle;
    }

    /// The road class.
    pub fn grade(&self) -> RoadClass {
        self.grade
    }

    /// Seed of the phases (a measured road keeps its scenario's, unused).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The band `(nmin, nmax)`, cycles/m.
    pub fn band(&self) -> (f64, f64) {
        self.band
    }

    /// Period of the realisation, m.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The harmonics at unit roughness; multiply amplitudes by [`RoadProfile::scale`].
    pub fn harmonics(&self) -> &[Harmonic] {
        &self.harmonics
    }

    /// `√Gd(n0)` of the grade, m^1.5: the factor from unit roughness to this road.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The obstacle, if any.
    pub fn obstacle(&self) -> Option<&Obstacle> {
        self.obstacle.as_ref()
    }

    /// Grid values of the random part (no obstacle) at the grid points: `(s, r)`, m.
    pub fn grid_heights(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        let scale = self.scale;
        self.samples
            .iter()
            .enumerate()
            .map(move |(j, v)| (j as f64 * self.dx, scale * v[1]))
    }

    /// What identifies and characterises this realisation (what `beamride road --json` prints
    /// and the web app exports).
    pub fn summary(&self) -> RoadSummary {
        RoadSummary {
            grade: self.grade,
            seed: self.seed,
            band_min: self.band.0,
            band_max: self.band.1,
            period_m: self.period,
            grid_points: self.samples.len(),
            grid_spacing_m: self.dx,
            rms_height_m: self.scale * self.unit_mean_square.sqrt(),
            band_rms_m: match &self.measured {
                // A measured road's band holds exactly its harmonics' variance.
                Some(_) => self
                    .harmonics
                    .iter()
                    .map(|h| 0.5 * h.amplitude * h.amplitude)
                    .sum::<f64>()
                    .sqrt(),
                None => self.grade.band_variance(self.band.0, self.band.1).sqrt(),
            },
            digest: self.digest(),
            profile: self.measured.as_ref().map(|p| p.source().to_owned()),
        }
    }

    /// A fingerprint of the realisation, as 16 hex digits: FNV-1a over the bits of the grid
    /// spacing and every grid sample (hashed once, the first time it is asked), then of the grade's
    /// scale. Equal digests natively and in wasm mean the same road, bit for bit.
    pub fn digest(&self) -> String {
        // FNV-1a is a chain of dependent multiplies a byte (0.16 s for 2^22 points): hashed
        // when first asked, not for every run that never shows it. A faster hash would change
        // the digests the golden outputs pin.
        let samples_digest = *self.samples_digest.get_or_init(|| {
            let mut hasher = fnv::FnvHasher::default();
            hasher.write(&self.dx.to_bits().to_le_bytes());
            for sample in self.samples.iter() {
                for x in sample {
                    hasher.write(&x.to_bits().to_le_bytes());
                }
            }
            hasher.finish()
        });
        let mut hasher = fnv::FnvHasher::default();
        hasher.write(&samples_digest.to_le_bytes());
        hasher.write(&self.scale.to_bits().to_le_bytes());
        format!("{:016x}", hasher.finish())
    }

    /// The grid cell holding `s` and the cubic Hermite basis there. The grid length is a power
    /// of two, so wrapping into the period is a mask (two's complement makes it right for
    /// negative `s` too) instead of a floating-point remainder.
    #[inline(always)]
    fn locate(&self, s: f64) -> Cell {
        let u = s / self.dx;
        let f = u.floor();
        let t = u - f;
        let mask = self.samples.len() - 1;
        let j = (f as i64 as usize) & mask;
        let (t2, t3) = (t * t, t * t * t);
        Cell {
            a: j,
            b: (j + 1) & mask,
            basis: [
                2.0 * t3 - 3.0 * t2 + 1.0,
                self.dx * (t3 - 2.0 * t2 + t),
                -2.0 * t3 + 3.0 * t2,
                self.dx * (t3 - t2),
            ],
        }
    }

    /// Channel `c` (0 = R, 1 = r, 2 = r') of the unit-roughness samples in `cell`, with channel
    /// `c + 1` as its derivative.
    #[inline(always)]
    fn interpolate(&self, cell: &Cell, c: usize) -> f64 {
        let (a, b, h) = (
            self.samples.at(cell.a),
            self.samples.at(cell.b),
            &cell.basis,
        );
        h[0] * a[c] + h[1] * a[c + 1] + h[2] * b[c] + h[3] * b[c + 1]
    }

    /// Road height and slope at road coordinate `s` (point contact), m and m/m.
    #[inline(always)]
    pub fn point(&self, s: f64) -> RoadSample {
        let scale = self.scale;
        let cell = self.locate(s);
        let mut sample = RoadSample {
            height: scale * self.interpolate(&cell, 1),
            slope: scale * self.interpolate(&cell, 2),
        };
        if let Some(o) = &self.obstacle {
            sample.height += obstacle_height(o, s);
            sample.slope += obstacle_slope(o, s);
        }
        sample
    }

    /// Road height and slope averaged over a footprint of length `contact_length` centred on
    /// `s` (patch contact), m and m/m. The average of the slope is the height difference across
    /// the footprint over its length, exactly.
    #[inline(always)]
    pub fn footprint(&self, s: f64, contact_length: f64) -> RoadSample {
        if contact_length < 1e-6 {
            return self.point(s);
        }
        let h = 0.5 * contact_length;
        let scale = self.scale;
        let (lo, hi) = (s - h, s + h);
        let (cell_lo, cell_hi) = (self.locate(lo), self.locate(hi));
        // The running integral is periodic (the road has no mean), so its difference across a
        // footprint that straddles the period boundary is still exact.
        let integral = self.interpolate(&cell_hi, 0) - self.interpolate(&cell_lo, 0);
        let rise = self.interpolate(&cell_hi, 1) - self.interpolate(&cell_lo, 1);
        let mut sample = RoadSample {
            height: scale * integral / contact_length,
            slope: scale * rise / contact_length,
        };
        if let Some(o) = &self.obstacle {
            sample.height += (obstacle_integral(o, hi) - obstacle_integral(o, lo)) / contact_length;
            sample.slope += (obstacle_height(o, hi) - obstacle_height(o, lo)) / contact_length;
        }
        sample
    }

    /// The road under a tyre: point contact when `contact_length` is 0, else the footprint.
    #[inline(always)]
    pub fn under_tyre(&self, s: f64, contact_length: f64) -> RoadSample {
        if contact_length > 0.0 {
            self.footprint(s, contact_length)
        } else {
            self.point(s)
        }
    }
}

/// Summary of a road realisation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadSummary {
    /// ISO 8608 class.
    pub grade: RoadClass,
    /// Seed of the phases.
    pub seed: u64,
    /// Band, cycles/m.
    pub band_min: f64,
    /// Band, cycles/m.
    pub band_max: f64,
    /// Period of the realisation, m.
    pub period_m: f64,
    /// Grid points per period.
    pub grid_points: usize,
    /// Grid spacing, m.
    pub grid_spacing_m: f64,
    /// RMS height over the grid, m (equals `band_rms_m` up to round-off: the amplitudes are
    /// exact band integrals).
    pub rms_height_m: f64,
    /// `√∫Gd dn` over the band, m.
    pub band_rms_m: f64,
    /// [`RoadProfile::digest`].
    pub digest: String,
    /// The measured profile the road is made of (its file), if it is not synthetic.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile: Option<String>,
}

/// A grid cell and the cubic Hermite basis `[h00, dx·h10, h01, dx·h11]` at a point in it.
struct Cell {
    a: usize,
    b: usize,
    basis: [f64; 4],
}

/// The harmonics of a synthetic road of `points` grid points spaced `dn` cycles/m apart on
/// the band `(n_min, n_max)`: every grid harmonic's phase drawn in order from `seed` (so a seed
/// means the same thing on every band), kept where its cell meets the band.
fn harmonics_of(seed: u64, points: usize, dn: f64, (n_min, n_max): (f64, f64)) -> Vec<Harmonic> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut harmonics = Vec::new();
    for k in 1..points / 2 {
        let phase = 2.0 * PI * rng.random::<f64>();
        let n = k as f64 * dn;
        // Cell of harmonic k; the first cell reaches down to 0 so no band power is lost.
        let lo = if k == 1 { 0.0 } else { n - 0.5 * dn };
        let hi = n + 0.5 * dn;
        let power = band_integral(lo.max(n_min), hi.min(n_max));
        if power > 0.0 {
            harmonics.push(Harmonic {
                frequency: n,
                amplitude: (2.0 * power).sqrt(),
                phase,
            });
        }
    }
    harmonics
}

/// The unit-roughness samples at the grid points as the two packed transforms leave them:
/// `low[j] = R + i·r`, `high[j] = r' + i·r''`. Not interleaved into one array: that copy would
/// touch another 128 MB at 2^22 points, and a run's look-ups stay in cache either way (the
/// tyres move a fraction of a grid step per time step).
#[derive(Clone, Debug)]
struct GridSamples {
    low: Vec<Complex<PortableF64>>,
    high: Vec<Complex<PortableF64>>,
}

impl GridSamples {
    fn len(&self) -> usize {
        self.low.len()
    }

    /// `[R, r, r', r'']` at grid point `j`.
    #[inline(always)]
    fn at(&self, j: usize) -> [f64; 4] {
        let (low, high) = (self.low[j], self.high[j]);
        [low.re.0, low.im.0, high.re.0, high.im.0]
    }

    /// `[R, r, r', r'']` at every grid point in order.
    fn iter(&self) -> impl Iterator<Item = [f64; 4]> + '_ {
        (0..self.len()).map(|j| self.at(j))
    }
}

/// Evaluates `[R, r, r', r'']` of the harmonics on `points` grid points by two packed inverse
/// FFTs (each packs two real signals as real and imaginary part).
fn synthesise(harmonics: &[Harmonic], points: usize, dn: f64, fft: &InverseFft) -> GridSamples {
    // Built in the FFT's own number type, so that no 2^22-point buffer is copied in or out.
    let zero = Complex::new(PortableF64(0.0), PortableF64(0.0));
    let mut first = vec![zero; points];
    let mut second = vec![zero; points];
    let i = Complex64::new(0.0, 1.0);
    let portable = |c: Complex64| Complex::new(PortableF64(c.re), PortableF64(c.im));
    for h in harmonics {
        let k = (h.frequency / dn).round() as usize;
        // Portable trigonometry: the same bits natively and in wasm.
        let c = Complex64::new(libm::cos(h.phase), libm::sin(h.phase)) * h.amplitude;
        let w = 2.0 * PI * h.frequency;
        let height = c;
        let slope = i * w * c;
        let curvature = -w * w * c;
        let integral = -i * c / w;
        // A real cosine series with one-sided coefficient d has the two-sided spectrum d/2 at
        // +k and conj(d)/2 at −k; packing signals a and b as a + i·b.
        let pack = |buf: &mut [Complex<PortableF64>], a: Complex64, b: Complex64| {
            buf[k] += portable(0.5 * (a + i * b));
            buf[points - k] += portable(0.5 * (a.conj() + i * b.conj()));
        };
        pack(&mut first, integral, height);
        pack(&mut second, slope, curvature);
    }
    // The two transforms are independent (each keeps its bits).
    let (low, high) = side_by_side(|| fft.transform(&first), || fft.transform(&second));
    GridSamples { low, high }
}

/// `a()` and `b()`, on two threads natively (one in wasm, which has one).
fn side_by_side<A: Send, B: Send>(
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        rayon::join(a, b)
    }
    #[cfg(target_arch = "wasm32")]
    {
        (a(), b())
    }
}

/// Height of a (1 − cos) obstacle, m.
fn obstacle_height(o: &Obstacle, s: f64) -> f64 {
    let u = s - o.position;
    if u <= 0.0 || u >= o.length {
        0.0
    } else {
        0.5 * o.height * (1.0 - libm::cos(2.0 * PI * u / o.length))
    }
}

/// Slope of a (1 − cos) obstacle, m/m.
fn obstacle_slope(o: &Obstacle, s: f64) -> f64 {
    let u = s - o.position;
    if u <= 0.0 || u >= o.length {
        0.0
    } else {
        0.5 * o.height * (2.0 * PI / o.length) * libm::sin(2.0 * PI * u / o.length)
    }
}

/// Running integral of a (1 − cos) obstacle from far behind it, m².
fn obstacle_integral(o: &Obstacle, s: f64) -> f64 {
    let u = (s - o.position).clamp(0.0, o.length);
    0.5 * o.height * (u - o.length / (2.0 * PI) * libm::sin(2.0 * PI * u / o.length))
}

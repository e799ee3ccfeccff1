//! The exact stationary RMS from the frequency domain.
//!
//! For an observable `y` with transfer function `Hy(f)` from a unit road harmonic (both tyres,
//! the rear one delayed by `S/v`, each filtered by the footprint), the stationary variance is
//! `σ² = ∫ |Hy(f)|²·Sr(f) df` over `[v·nmin, v·nmax]` with `Sr(f) = Gd(f/v)/v`; its first two
//! time derivatives have `|2πf|²` and `|2πf|⁴` more.
//!
//! `Hy` comes from a modal superposition of the damped, non-proportionally damped system in
//! state space (`docs/model.md`): with `A = VΛV⁻¹`, the modal coordinates are
//! `q_k = Σ_i w_ki·(Kt_i + iωCt_i)·u_i / (iω − λ_k)`, so one frequency costs `2n` complex
//! divisions, not a dense solve. The integral is taken over `ln f` by global adaptive
//! Gauss–Kronrod (7/15 points) started with breakpoints at every damped natural frequency in
//! the band, refining the panel with the largest error until every variance's estimated error
//! is below the relative tolerance.

use std::f64::consts::PI;

use num_complex::Complex64;

use super::assembly::Model;
use super::contact::footprint_filter;
use super::error::ScenarioError;
use super::modal::ComplexModes;
use super::observables::Observable;
use super::road::{Harmonic, REFERENCE_FREQUENCY, RoadClass};

/// Default relative tolerance on each variance (an RMS error of half of it, 0.005 %).
pub const DEFAULT_TOLERANCE: f64 = 1e-4;

/// Largest number of panels before giving up refining.
const MAX_PANELS: usize = 4000;

/// The road input as the spectral solver sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadInput {
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Roughness coefficient `Gd(n0)`, m³.
    pub roughness: f64,
    /// Band `(nmin, nmax)`, cycles/m.
    pub band: (f64, f64),
    /// Footprint length, m (0 for point contact).
    pub contact_length: f64,
}

impl RoadInput {
    /// The input of a model's scenario.
    pub fn of(model: &Model) -> Self {
        let s = &model.scenario;
        Self {
            speed: s.run.speed,
            roughness: s.road.grade.roughness(),
            band: (s.road.band_min, s.road.band_max),
            contact_length: model.contact_length,
        }
    }

    /// With another grade.
    pub fn with_grade(self, grade: RoadClass) -> Self {
        Self {
            roughness: grade.roughness(),
            ..self
        }
    }

    /// Road PSD in time, `Sr(f) = Gd(f/v)/v`, m²/Hz.
    pub fn time_psd(&self, f: f64) -> f64 {
        let n = f / self.speed;
        self.roughness * (n / REFERENCE_FREQUENCY).powi(-2) / self.speed
    }

    /// Temporal frequency band `[v·nmin, v·nmax]`, Hz.
    pub fn frequency_band(&self) -> (f64, f64) {
        (self.speed * self.band.0, self.speed * self.band.1)
    }
}

/// Per observable: residues on the modal coordinates and the road feedthrough.
#[derive(Clone, Debug)]
struct Projection {
    on_displacement: Vec<Complex64>,
    on_velocity: Vec<Complex64>,
    /// On the modal coordinates of `Z`; `Z̈ = −ω²·Z` exactly in the frequency domain.
    on_acceleration: Vec<Complex64>,
    road: [(f64, f64); 2],
    orders: usize,
}

/// Variances of an observable and (for beam points) of its first two time derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Variances {
    /// `σ²` of the observable, its rate and its second rate (the last two only for beam
    /// points; 0 otherwise).
    pub value: [f64; 3],
}

impl Variances {
    /// RMS values, `√σ²`.
    pub fn rms(&self) -> [f64; 3] {
        self.value.map(f64::sqrt)
    }
}

/// The frequency-domain solver of one model.
#[derive(Clone, Debug)]
pub struct SpectralSolver {
    modes: ComplexModes,
    tyres: [(f64, f64); 2],
    axles: [usize; 2],
    wheelbase: f64,
}

/// Result of an adaptive integration.
#[derive(Clone, Debug)]
pub struct SpectralResult {
    /// Variances per observable.
    pub variances: Vec<Variances>,
    /// Integrand evaluations used.
    pub evaluations: usize,
    /// Largest estimated relative error of any variance.
    pub relative_error: f64,
}

impl SpectralSolver {
    /// Decomposes the damped system of `model`.
    pub fn new(model: &Model) -> Result<Self, ScenarioError> {
        Ok(Self {
            modes: ComplexModes::new(&model.mass, &model.damping, &model.stiffness)?,
            tyres: model.vehicle.tyres(),
            axles: model.vehicle.axle_dofs(),
            wheelbase: model.vehicle.params.wheelbase,
        })
    }

    /// The complex modes.
    pub fn modes(&self) -> &ComplexModes {
        &self.modes
    }

    fn project(&self, o: &Observable) -> Projection {
        let n = self.modes.dofs;
        let m = 2 * n;
        let dot = |form: &[(usize, f64)], k: usize| -> Complex64 {
            form.iter()
                .map(|&(j, c)| self.modes.shapes[k * n + j] * c)
                .sum()
        };
        Projection {
            on_displacement: (0..m).map(|k| dot(&o.displacement, k)).collect(),
            on_velocity: if o.velocity.is_empty() {
                Vec::new()
            } else {
                (0..m)
                    .map(|k| dot(&o.velocity, k) * self.modes.eigenvalues[k])
                    .collect()
            },
            on_acceleration: if o.acceleration.is_empty() {
                Vec::new()
            } else {
                (0..m).map(|k| dot(&o.acceleration, k)).collect()
            },
            road: o.road,
            orders: if o.has_derivatives() { 3 } else { 1 },
        }
    }

    /// Wheel input phasors `[front, rear]` for a unit road harmonic at `f` Hz.
    fn wheel_inputs(&self, input: &RoadInput, f: f64) -> [Complex64; 2] {
        let filter = footprint_filter(f / input.speed, input.contact_length);
        // The front tyre meets the road S/v earlier than the rear.
        let lead = Complex64::from_polar(filter, 2.0 * PI * f * self.wheelbase / input.speed);
        [lead, Complex64::new(filter, 0.0)]
    }

    /// Modal coordinates for unit road harmonic at `f`, into `q`.
    fn modal_response(&self, u: [Complex64; 2], f: f64, q: &mut [Complex64]) {
        let w = 2.0 * PI * f;
        let iw = Complex64::new(0.0, w);
        let n = self.modes.dofs;
        let loads = [
            (self.tyres[0].0 + iw * self.tyres[0].1) * u[0],
            (self.tyres[1].0 + iw * self.tyres[1].1) * u[1],
        ];
        for (k, qk) in q.iter_mut().enumerate() {
            let ml = &self.modes.modal_loads[k * n..];
            *qk = (ml[self.axles[0]] * loads[0] + ml[self.axles[1]] * loads[1])
                / (iw - self.modes.eigenvalues[k]);
        }
    }

    fn evaluate(p: &Projection, q: &[Complex64], u: [Complex64; 2], w: f64) -> Complex64 {
        let iw = Complex64::new(0.0, w);
        let mut y: Complex64 = p.on_displacement.iter().zip(q).map(|(a, b)| a * b).sum();
        if !p.on_velocity.is_empty() {
            y += p
                .on_velocity
                .iter()
                .zip(q)
                .map(|(a, b)| a * b)
                .sum::<Complex64>();
        }
        if !p.on_acceleration.is_empty() {
            y -= w
                * w
                * p.on_acceleration
                    .iter()
                    .zip(q)
                    .map(|(a, b)| a * b)
                    .sum::<Complex64>();
        }
        for (wheel, &(e, g)) in p.road.iter().enumerate() {
            if e != 0.0 || g != 0.0 {
                y += (e + iw * g) * u[wheel];
            }
        }
        y
    }

    /// Transfer functions of `observables` from a unit road harmonic at `f` Hz.
    pub fn transfer(
        &self,
        input: &RoadInput,
        observables: &[Observable],
        f: f64,
    ) -> Vec<Complex64> {
        let projections: Vec<Projection> = observables.iter().map(|o| self.project(o)).collect();
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let u = self.wheel_inputs(input, f);
        self.modal_response(u, f, &mut q);
        projections
            .iter()
            .map(|p| Self::evaluate(p, &q, u, 2.0 * PI * f))
            .collect()
    }

    /// One-sided response PSD of an observable at each of `frequencies`, (unit)²/Hz.
    pub fn response_psd(&self, input: &RoadInput, o: &Observable, frequencies: &[f64]) -> Vec<f64> {
        let p = self.project(o);
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        frequencies
            .iter()
            .map(|&f| {
                let u = self.wheel_inputs(input, f);
                self.modal_response(u, f, &mut q);
                Self::evaluate(&p, &q, u, 2.0 * PI * f).norm_sqr() * input.time_psd(f)
            })
            .collect()
    }

    /// Integrand values (variance densities per unit `ln f`) of every component at `f`.
    fn densities(
        &self,
        input: &RoadInput,
        projections: &[Projection],
        q: &mut [Complex64],
        f: f64,
        out: &mut [f64],
    ) {
        let u = self.wheel_inputs(input, f);
        self.modal_response(u, f, q);
        let w = 2.0 * PI * f;
        // Sr(f)·f: the Jacobian of the ln f variable.
        let weight = input.time_psd(f) * f;
        let mut c = 0;
        for p in projections {
            let y2 = Self::evaluate(p, q, u, w).norm_sqr() * weight;
            let mut factor = 1.0;
            for _ in 0..p.orders {
                out[c] = y2 * factor;
                factor *= w * w;
                c += 1;
            }
        }
    }

    /// Stationary variances of `observables` with relative error below `tolerance`.
    pub fn variances(
        &self,
        input: &RoadInput,
        observables: &[Observable],
        tolerance: f64,
    ) -> SpectralResult {
        let projections: Vec<Projection> = observables.iter().map(|o| self.project(o)).collect();
        let components: usize = projections.iter().map(|p| p.orders).sum();
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let (f_lo, f_hi) = input.frequency_band();
        let (a, b) = (f_lo.ln(), f_hi.ln());

        // Breakpoints: a uniform start plus every damped natural frequency inside the band.
        let mut cuts: Vec<f64> = (0..=8).map(|i| a + (b - a) * i as f64 / 8.0).collect();
        for l in &self.modes.eigenvalues {
            let f = l.im / (2.0 * PI);
            if f > f_lo && f < f_hi {
                cuts.push(f.ln());
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|x, y| (*x - *y).abs() < 1e-9 * (b - a));

        let mut scratch = vec![0.0; components];
        let mut evaluations = 0;
        let mut panel = |lo: f64, hi: f64, evaluations: &mut usize| -> Panel {
            let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
            let mut kronrod = vec![0.0; components];
            let mut gauss = vec![0.0; components];
            for (i, &x) in KRONROD_NODES.iter().enumerate() {
                let points: &[f64] = if x == 0.0 { &[0.0] } else { &[-x, x] };
                for &t in points {
                    self.densities(
                        input,
                        &projections,
                        &mut q,
                        (mid + half * t).exp(),
                        &mut scratch,
                    );
                    *evaluations += 1;
                    for c in 0..components {
                        kronrod[c] += KRONROD_WEIGHTS[i] * scratch[c];
                        if i % 2 == 1 {
                            gauss[c] += GAUSS_WEIGHTS[i / 2] * scratch[c];
                        }
                    }
                }
            }
            let error = kronrod
                .iter()
                .zip(&gauss)
                .map(|(k, g)| (k - g).abs() * half)
                .collect();
            Panel {
                lo,
                hi,
                value: kronrod.iter().map(|k| k * half).collect(),
                error,
            }
        };

        let mut panels: Vec<Panel> = cuts
            .windows(2)
            .map(|w| panel(w[0], w[1], &mut evaluations))
            .collect();
        let mut relative_error;
        loop {
            let mut total = vec![0.0; components];
            let mut error = vec![0.0; components];
            for p in &panels {
                for c in 0..components {
                    total[c] += p.value[c];
                    error[c] += p.error[c];
                }
            }
            let scale: Vec<f64> = total
                .iter()
                .map(|t| t.abs().max(f64::MIN_POSITIVE))
                .collect();
            relative_error = (0..components)
                .map(|c| error[c] / scale[c])
                .fold(0.0, f64::max);
            if relative_error <= tolerance || panels.len() >= MAX_PANELS {
                break;
            }
            // Split the panel contributing most to the worst relative error.
            let worst = (0..panels.len())
                .max_by(|&i, &j| {
                    let ei = (0..components)
                        .map(|c| panels[i].error[c] / scale[c])
                        .fold(0.0, f64::max);
                    let ej = (0..components)
                        .map(|c| panels[j].error[c] / scale[c])
                        .fold(0.0, f64::max);
                    ei.total_cmp(&ej)
                })
                .unwrap_or(0);
            let old = panels.swap_remove(worst);
            let mid = 0.5 * (old.lo + old.hi);
            panels.push(panel(old.lo, mid, &mut evaluations));
            panels.push(panel(mid, old.hi, &mut evaluations));
        }

        let mut variances = Vec::with_capacity(projections.len());
        let mut c = 0;
        for p in &projections {
            let mut v = Variances::default();
            for order in 0..p.orders {
                v.value[order] = panels.iter().map(|pan| pan.value[c]).sum::<f64>().max(0.0);
                c += 1;
            }
            variances.push(v);
        }
        SpectralResult {
            variances,
            evaluations,
            relative_error,
        }
    }

    /// Variances of `observables` on the discrete harmonics of one road realisation: the exact
    /// time average over a whole period of that (periodic) road, `Σ |Hy(v·n_k)|²·A_k²/2`.
    pub fn discrete_variances(
        &self,
        input: &RoadInput,
        observables: &[Observable],
        harmonics: &[Harmonic],
    ) -> Vec<Variances> {
        let projections: Vec<Projection> = observables.iter().map(|o| self.project(o)).collect();
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let mut out = vec![Variances::default(); projections.len()];
        for h in harmonics {
            let f = input.speed * h.frequency;
            let u = self.wheel_inputs(input, f);
            self.modal_response(u, f, &mut q);
            let w = 2.0 * PI * f;
            let power = input.roughness * h.amplitude * h.amplitude / 2.0;
            for (p, v) in projections.iter().zip(out.iter_mut()) {
                let y2 = Self::evaluate(p, &q, u, w).norm_sqr() * power;
                let mut factor = 1.0;
                for order in 0..p.orders {
                    v.value[order] += y2 * factor;
                    factor *= w * w;
                }
            }
        }
        out
    }
}

#[derive(Clone, Debug)]
struct Panel {
    lo: f64,
    hi: f64,
    value: Vec<f64>,
    error: Vec<f64>,
}

/// Kronrod 15-point nodes on [−1, 1] (non-negative half, descending; odd indices are the Gauss
/// 7-point nodes).
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];

/// Kronrod 15-point weights matching [`KRONROD_NODES`].
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];

/// Gauss 7-point weights at the odd Kronrod nodes.
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

//! The exact stationary RMS from the frequency domain.
//!
//! For a functional `y` with transfer function `Hy(f)` from a unit road harmonic (every axle,
//! each delayed by its distance behind the first over `v`, each filtered by the footprint), the
//! stationary variance is `σ² = ∫ |W(f)·Hy(f)|²·Sr(f) df` over `[v·nmin, v·nmax]` with
//! `Sr(f) = Gd(f/v)/v` and `W` the functional's frequency weighting (`|2πf|²` per time
//! derivative).
//!
//! `Hy` comes from a modal superposition of the damped, non-proportionally damped system in
//! state space (`docs/model.md`): with `A = VΛV⁻¹`, the modal coordinates are
//! `q_k = Σ_i w_ki·(Kt_i + iωCt_i)·u_i / (iω − λ_k)`, so one frequency costs `2n` complex
//! divisions, not a dense solve. The integral is taken over `ln f` by the adaptive Gauss–Kronrod
//! of `quadrature`, started with breakpoints at every damped natural frequency in the band.

use std::borrow::Borrow;
use std::f64::consts::PI;

use num_complex::Complex64;

use super::quadrature;
use crate::physics::eigen::ComplexModes;
use crate::physics::error::ScenarioError;
use crate::physics::input::contact::footprint_filter;
use crate::physics::input::excitation::RoadInput;
use crate::physics::input::road::Harmonic;
use crate::physics::model::Structure;
use crate::physics::model::dofs::Functional;

/// Default relative tolerance on each variance (an RMS error of half of it, 0.005 %).
pub const DEFAULT_TOLERANCE: f64 = 1e-4;

/// Per distinct functional: residues on the modal coordinates and the road feedthrough.
#[derive(Clone, Debug)]
struct Projection {
    on_displacement: Vec<Complex64>,
    on_velocity: Vec<Complex64>,
    /// On the modal coordinates of `Z`; `Z̈ = −ω²·Z` exactly in the frequency domain.
    on_acceleration: Vec<Complex64>,
    road: Vec<(f64, f64)>,
}

/// The projections of a list of functionals, each distinct set of coefficients once.
struct Projections {
    distinct: Vec<Projection>,
    /// For each functional: its projection and its weighting.
    of: Vec<(usize, crate::physics::model::dofs::Weighting)>,
}

/// The frequency-domain solver of one structure.
#[derive(Clone, Debug)]
pub struct SpectralSolver {
    modes: ComplexModes,
    tyres: Vec<(f64, f64)>,
    axles: Vec<usize>,
    /// Each axle's distance ahead of the last one, m.
    leads: Vec<f64>,
}

/// Result of an adaptive integration.
#[derive(Clone, Debug)]
pub struct SpectralResult {
    /// The variance of each functional, (unit)².
    pub variances: Vec<f64>,
    /// Integrand evaluations used.
    pub evaluations: usize,
    /// Largest estimated relative error of any variance.
    pub relative_error: f64,
}

impl SpectralResult {
    /// RMS values, `√σ²`.
    pub fn rms(&self) -> Vec<f64> {
        self.variances.iter().map(|v| v.sqrt()).collect()
    }
}

impl SpectralSolver {
    /// Decomposes the damped system of `structure`.
    pub fn new(structure: &Structure) -> Result<Self, ScenarioError> {
        Ok(Self {
            modes: ComplexModes::new(&structure.mass, &structure.damping, &structure.stiffness)?,
            tyres: structure.vehicle.tyres(),
            axles: structure.dofs.axle_dofs().collect(),
            leads: structure.vehicle.leads(),
        })
    }

    /// The complex modes.
    pub fn modes(&self) -> &ComplexModes {
        &self.modes
    }

    fn project(&self, o: &Functional) -> Projection {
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
            road: o.road.clone(),
        }
    }

    fn projections<F: Borrow<Functional>>(&self, functionals: &[F]) -> Projections {
        let mut firsts: Vec<&Functional> = Vec::new();
        let mut distinct = Vec::new();
        let mut of = Vec::with_capacity(functionals.len());
        for f in functionals {
            let f = f.borrow();
            let index = match firsts.iter().position(|g| g.same_coefficients(f)) {
                Some(i) => i,
                None => {
                    firsts.push(f);
                    distinct.push(self.project(f));
                    distinct.len() - 1
                }
            };
            of.push((index, f.weighting));
        }
        Projections { distinct, of }
    }

    /// Axle input phasors for a unit road harmonic at `f` Hz.
    fn wheel_inputs(&self, input: &RoadInput, f: f64, u: &mut [Complex64]) {
        let filter = footprint_filter(f / input.speed, input.contact_length);
        // An axle `lead` ahead of the last one meets the road lead/v earlier.
        for (ui, lead) in u.iter_mut().zip(&self.leads) {
            *ui = Complex64::from_polar(filter, 2.0 * PI * f * lead / input.speed);
        }
    }

    /// Modal coordinates for unit road harmonic at `f` with axle inputs `u`, into `q`.
    fn modal_response(&self, u: &[Complex64], f: f64, q: &mut [Complex64]) {
        let w = 2.0 * PI * f;
        let iw = Complex64::new(0.0, w);
        let n = self.modes.dofs;
        let mut loads = [Complex64::new(0.0, 0.0); crate::physics::scenario::MAX_AXLES];
        for (l, (&(kt, ct), ui)) in loads.iter_mut().zip(self.tyres.iter().zip(u)) {
            *l = (kt + iw * ct) * ui;
        }
        let loads = &loads[..self.axles.len()];
        for (k, qk) in q.iter_mut().enumerate() {
            let ml = &self.modes.modal_loads[k * n..];
            let mut acc = ml[self.axles[0]] * loads[0];
            for (&dof, load) in self.axles.iter().zip(loads).skip(1) {
                acc += ml[dof] * load;
            }
            *qk = acc / (iw - self.modes.eigenvalues[k]);
        }
    }

    fn evaluate(p: &Projection, q: &[Complex64], u: &[Complex64], w: f64) -> Complex64 {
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

    /// Transfer functions (unweighted) of `functionals` from a unit road harmonic at `f` Hz.
    pub fn transfer<F: Borrow<Functional>>(
        &self,
        input: &RoadInput,
        functionals: &[F],
        f: f64,
    ) -> Vec<Complex64> {
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let mut u = vec![Complex64::new(0.0, 0.0); self.axles.len()];
        self.wheel_inputs(input, f, &mut u);
        self.modal_response(&u, f, &mut q);
        functionals
            .iter()
            .map(|o| Self::evaluate(&self.project(o.borrow()), &q, &u, 2.0 * PI * f))
            .collect()
    }

    /// One-sided response PSD of a functional (weighted) at each of `frequencies`, (unit)²/Hz.
    pub fn response_psd(&self, input: &RoadInput, o: &Functional, frequencies: &[f64]) -> Vec<f64> {
        let p = self.project(o);
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let mut u = vec![Complex64::new(0.0, 0.0); self.axles.len()];
        frequencies
            .iter()
            .map(|&f| {
                self.wheel_inputs(input, f, &mut u);
                self.modal_response(&u, f, &mut q);
                let w = 2.0 * PI * f;
                Self::evaluate(&p, &q, &u, w).norm_sqr() * input.time_psd(f) * o.weighting.power(w)
            })
            .collect()
    }

    /// Stationary variances of `functionals` with relative error below `tolerance`.
    pub fn variances<F: Borrow<Functional>>(
        &self,
        input: &RoadInput,
        functionals: &[F],
        tolerance: f64,
    ) -> SpectralResult {
        let mut stages = self.variances_in_stages(input, &[functionals], tolerance);
        stages.swap_remove(0)
    }

    /// Stationary variances of several lists of functionals, each list converged (and its
    /// values frozen) before the next refines further: adding a later list never changes an
    /// earlier one's values. The evaluations are shared and counted in every result.
    pub fn variances_in_stages<F: Borrow<Functional>>(
        &self,
        input: &RoadInput,
        stages: &[&[F]],
        tolerance: f64,
    ) -> Vec<SpectralResult> {
        let all: Vec<&Functional> = stages
            .iter()
            .flat_map(|s| s.iter().map(Borrow::borrow))
            .collect();
        let projections = self.projections(&all);
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let mut u = vec![Complex64::new(0.0, 0.0); self.axles.len()];
        let mut y2 = vec![0.0; projections.distinct.len()];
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

        let sizes: Vec<usize> = stages.iter().map(|s| s.len()).collect();
        let integrals = quadrature::integrate(&cuts, &sizes, tolerance, |ln_f, out| {
            let f = ln_f.exp();
            self.wheel_inputs(input, f, &mut u);
            self.modal_response(&u, f, &mut q);
            let w = 2.0 * PI * f;
            // Sr(f)·f: the Jacobian of the ln f variable.
            let weight = input.time_psd(f) * f;
            for (y, p) in y2.iter_mut().zip(&projections.distinct) {
                *y = Self::evaluate(p, &q, &u, w).norm_sqr() * weight;
            }
            for (o, &(p, weighting)) in out.iter_mut().zip(&projections.of) {
                *o = y2[p] * weighting.power(w);
            }
        });
        integrals
            .stages
            .into_iter()
            .map(|s| SpectralResult {
                variances: s.values,
                evaluations: integrals.evaluations,
                relative_error: s.relative_error,
            })
            .collect()
    }

    /// Variances of `functionals` on the discrete harmonics of one road realisation: the exact
    /// time average over a whole period of that (periodic) road, `Σ |W·Hy(v·n_k)|²·A_k²/2`.
    pub fn discrete_variances<F: Borrow<Functional>>(
        &self,
        input: &RoadInput,
        functionals: &[F],
        harmonics: &[Harmonic],
    ) -> Vec<f64> {
        let projections = self.projections(functionals);
        let mut q = vec![Complex64::new(0.0, 0.0); 2 * self.modes.dofs];
        let mut u = vec![Complex64::new(0.0, 0.0); self.axles.len()];
        let mut out = vec![0.0; functionals.len()];
        let mut y2 = vec![0.0; projections.distinct.len()];
        for h in harmonics {
            let f = input.speed * h.frequency;
            self.wheel_inputs(input, f, &mut u);
            self.modal_response(&u, f, &mut q);
            let w = 2.0 * PI * f;
            let power = input.roughness * h.amplitude * h.amplitude / 2.0;
            for (y, p) in y2.iter_mut().zip(&projections.distinct) {
                *y = Self::evaluate(p, &q, &u, w).norm_sqr() * power;
            }
            for (v, &(p, weighting)) in out.iter_mut().zip(&projections.of) {
                *v += y2[p] * weighting.power(w);
            }
        }
        out
    }
}

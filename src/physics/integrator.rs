//! Newmark-β time stepping, average acceleration (`γ = 1/2`, `β = 1/4`: unconditionally stable,
//! no numerical damping), of the dynamic part of the motion about static equilibrium.
//!
//! The effective stiffness `K̂ = K + a0·M + a1·C` is factored once per scenario; the step is then
//! `u' = K̂⁻¹·(p' + M·m + C·c)` with `m = a0·u + a2·v + a3·a` and `c = a1·u + a4·v + a5·a`,
//! which uses the precomputed gain `G = K̂⁻¹·[M | C | e_front | e_rear]` (`n × (2n + 2)`): the
//! road enters only at the two axles. The step allocates nothing.

use nalgebra::{DMatrix, DVector};

use super::assembly::{Elongation, Model};
use super::beam::ShapeFunctions;
use super::error::ScenarioError;
use super::observables::Observable;
use super::road::{RoadProfile, RoadSample};
use super::statics::Statics;

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// The stepping operator of one model and time step.
#[derive(Clone, Debug)]
pub struct Newmark {
    n: usize,
    dt: f64,
    /// `K̂⁻¹·[M | C | e_front | e_rear]` in row blocks (see `GainBlocks`).
    gain: GainBlocks,
    a0: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    a4: f64,
    a5: f64,
    a6: f64,
    a7: f64,
}

impl Newmark {
    /// Factors the effective stiffness of `model` for step `dt` (s).
    pub fn new(model: &Model, dt: f64) -> Result<Self, ScenarioError> {
        assert!(dt > 0.0 && dt.is_finite(), "time step must be positive");
        let n = model.dofs.total;
        let a0 = 1.0 / (BETA * dt * dt);
        let a1 = GAMMA / (BETA * dt);
        let a2 = 1.0 / (BETA * dt);
        let a3 = 1.0 / (2.0 * BETA) - 1.0;
        let a4 = GAMMA / BETA - 1.0;
        let a5 = dt / 2.0 * (GAMMA / BETA - 2.0);
        let a6 = dt * (1.0 - GAMMA);
        let a7 = GAMMA * dt;
        let (m, c, k) = (&model.mass, &model.damping, &model.stiffness);
        let k_hat = k + m * a0 + c * a1;
        let chol = k_hat.cholesky().ok_or_else(|| {
            ScenarioError::Numerical("effective stiffness is not positive definite".into())
        })?;
        let mut rhs = DMatrix::zeros(n, 2 * n + 2);
        rhs.view_mut((0, 0), (n, n)).copy_from(m);
        rhs.view_mut((0, n), (n, n)).copy_from(c);
        let axles = model.vehicle.axle_dofs();
        rhs[(axles[0], 2 * n)] = 1.0;
        rhs[(axles[1], 2 * n + 1)] = 1.0;
        Ok(Self {
            n,
            dt,
            gain: GainBlocks::new(&chol.solve(&rhs)),
            a0,
            a1,
            a2,
            a3,
            a4,
            a5,
            a6,
            a7,
        })
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
}

/// Rows of a gain block: its outputs stay in registers while the columns stream past.
const BLOCK: usize = 8;

/// A dense `rows × cols` matrix stored for a fast product with a vector: rows in blocks of
/// `BLOCK` (the last one zero-padded), each block column-major and contiguous. The product is
/// then, per block, a stream of whole-column multiply-adds into `BLOCK` accumulators, with no
/// load or store of the output inside the loop (a plain column-major product reloads and stores
/// every output once per column, which costs more than the arithmetic at this size).
#[derive(Clone, Debug)]
struct GainBlocks {
    rows: usize,
    cols: usize,
    /// Block `b`, column `j`, row `r` at `(b·cols + j)·BLOCK + r`.
    data: Vec<f64>,
}

impl GainBlocks {
    fn new(m: &DMatrix<f64>) -> Self {
        let (rows, cols) = m.shape();
        let blocks = rows.div_ceil(BLOCK);
        let mut data = vec![0.0; blocks * cols * BLOCK];
        for b in 0..blocks {
            for j in 0..cols {
                for r in 0..BLOCK.min(rows - b * BLOCK) {
                    data[(b * cols + j) * BLOCK + r] = m[(b * BLOCK + r, j)];
                }
            }
        }
        Self { rows, cols, data }
    }

    /// Rows rounded up to whole blocks: the length `apply` writes.
    fn padded_rows(&self) -> usize {
        self.rows.div_ceil(BLOCK) * BLOCK
    }

    /// `out = self · x`, with `x.len() == cols` and `out.len() == padded_rows()`; the padded
    /// rows come out 0.
    fn apply(&self, x: &[f64], out: &mut [f64]) {
        assert_eq!(x.len(), self.cols);
        assert_eq!(out.len(), self.padded_rows());
        for (block, out) in self
            .data
            .chunks_exact(self.cols * BLOCK)
            .zip(out.chunks_exact_mut(BLOCK))
        {
            let mut acc = [0.0; BLOCK];
            for (column, &xj) in block.chunks_exact(BLOCK).zip(x) {
                for r in 0..BLOCK {
                    acc[r] += column[r] * xj;
                }
            }
            out.copy_from_slice(&acc);
        }
    }
}

/// Counts of the moments the linear model stops being physical.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Separation {
    /// Steps in which each tyre's total load (static + dynamic) was negative: the tyre would
    /// have to pull the road, i.e. the wheel leaves the ground.
    pub tyre_loss_steps: [u64; 2],
    /// First time each tyre lost contact, s.
    pub first_tyre_loss: [Option<f64>; 2],
    /// Steps in which each brace's total compression was negative: the brace is in tension
    /// (the beam would lift off a brace that can only push).
    pub brace_tension_steps: [u64; 2],
    /// First time each brace went into tension, s.
    pub first_brace_tension: [Option<f64>; 2],
}

impl Separation {
    /// Whether anything left the linear regime.
    pub fn any(&self) -> bool {
        self.tyre_loss_steps
            .iter()
            .chain(&self.brace_tension_steps)
            .any(|&n| n > 0)
    }
}

/// A running Newmark simulation of one model over one road.
#[derive(Clone, Debug)]
pub struct Simulation {
    stepper: Newmark,
    /// Time, s.
    time: f64,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    /// The next displacement, padded to whole row blocks of the gain.
    u_next: Vec<f64>,
    /// Scratch: the gain's input `[a0·u + a2·v + a3·a, a1·u + a4·v + a5·a, p_front, p_rear]`.
    input: Vec<f64>,
    speed: f64,
    wheelbase: f64,
    contact_length: f64,
    tyres: [(f64, f64); 2],
    axles: [usize; 2],
    road_now: [RoadSample; 2],
    static_tyre_loads: [f64; 2],
    static_brace_loads: [f64; 2],
    /// Each brace's force as coefficients on `Z` and on `Ż`.
    brace_forms: [(Elongation, Elongation); 2],
    separation: Separation,
    /// Current dynamic tyre loads and brace compressions, N.
    tyre_forces: [f64; 2],
    brace_forces: [f64; 2],
    /// Road coordinate of the rear tyre, m (the front one is `S` ahead).
    rear_position: f64,
}

impl Simulation {
    /// Starts at time 0 with the rear tyre at road coordinate `rear_position` (m), settled
    /// quasi-statically on the road there (see `start`).
    pub fn new(
        model: &Model,
        dt: f64,
        road: &RoadProfile,
        rear_position: f64,
    ) -> Result<Self, ScenarioError> {
        let stepper = Newmark::new(model, dt)?;
        let statics = Statics::solve(model)?;
        let n = stepper.n;
        let u_next = vec![0.0; stepper.gain.padded_rows()];
        let brace_form = |i: usize| {
            let o = model.brace_force(i);
            (o.displacement, o.velocity)
        };
        let mut sim = Self {
            stepper,
            time: 0.0,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            u_next,
            input: vec![0.0; 2 * n + 2],
            speed: model.scenario.run.speed,
            wheelbase: model.vehicle.params.wheelbase,
            contact_length: model.contact_length,
            tyres: model.vehicle.tyres(),
            axles: model.vehicle.axle_dofs(),
            road_now: [RoadSample::default(); 2],
            static_tyre_loads: statics.tyre_loads,
            static_brace_loads: statics.brace_loads,
            brace_forms: [brace_form(0), brace_form(1)],
            separation: Separation::default(),
            tyre_forces: [0.0; 2],
            brace_forces: [0.0; 2],
            rear_position,
        };
        sim.start(model, road)?;
        Ok(sim)
    }

    /// Starts settled on the road: the quasi-static response to the road load now
    /// (`K·u = p`, `K·v = ṗ` with `ṗ = Kt·v·r̄'`) and the acceleration that balances it
    /// (`M·a = p − C·v − K·u`). Starting from rest instead would kick every mode, including
    /// high ones that average acceleration never damps.
    fn start(&mut self, model: &Model, road: &RoadProfile) -> Result<(), ScenarioError> {
        let n = self.stepper.n;
        let p = self.road_loads(road, self.rear_position);
        let not_pd = || ScenarioError::Numerical("matrix is not positive definite".into());
        let k = model.stiffness.clone().cholesky().ok_or_else(not_pd)?;
        let mut load = DVector::zeros(n);
        let mut rate = DVector::zeros(n);
        for w in 0..2 {
            load[self.axles[w]] = p[w];
            rate[self.axles[w]] = self.tyres[w].0 * self.speed * self.road_now[w].slope;
        }
        let u = k.solve(&load);
        let v = k.solve(&rate);
        let residual = &load - &model.damping * &v - &model.stiffness * &u;
        let a = model
            .mass
            .clone()
            .cholesky()
            .ok_or_else(not_pd)?
            .solve(&residual);
        self.u.copy_from_slice(u.as_slice());
        self.v.copy_from_slice(v.as_slice());
        self.a.copy_from_slice(a.as_slice());
        self.update_forces();
        Ok(())
    }

    /// Road coordinates of the front and rear tyre now, m.
    pub fn wheel_positions(&self) -> [f64; 2] {
        [self.rear_position + self.wheelbase, self.rear_position]
    }

    /// The tyre loads `Kt·r̄ + Ct·v·r̄'` with the rear tyre at `rear` (and remembers the road).
    fn road_loads(&mut self, road: &RoadProfile, rear: f64) -> [f64; 2] {
        let s = [rear + self.wheelbase, rear];
        let mut p = [0.0; 2];
        for w in 0..2 {
            let r = road.under_tyre(s[w], self.contact_length);
            self.road_now[w] = r;
            let (kt, ct) = self.tyres[w];
            p[w] = kt * r.height + ct * self.speed * r.slope;
        }
        p
    }

    /// Advances one time step.
    pub fn step(&mut self, road: &RoadProfile) {
        let n = self.stepper.n;
        let t_next = self.time + self.stepper.dt;
        let rear_next = self.rear_position + self.speed * self.stepper.dt;
        let p = self.road_loads(road, rear_next);
        let st = &self.stepper;
        let (inertia, rest) = self.input.split_at_mut(n);
        let (viscous, loads) = rest.split_at_mut(n);
        // Zipped slices rather than indices, so that these loops vectorise without bounds checks.
        let state = self.u.iter().zip(&self.v).zip(&self.a);
        for ((m, c), ((&u, &v), &a)) in inertia.iter_mut().zip(viscous.iter_mut()).zip(state) {
            *m = st.a0 * u + st.a2 * v + st.a3 * a;
            *c = st.a1 * u + st.a4 * v + st.a5 * a;
        }
        loads.copy_from_slice(&p);
        st.gain.apply(&self.input, &mut self.u_next);
        let state = self
            .u
            .iter_mut()
            .zip(self.v.iter_mut())
            .zip(self.a.iter_mut());
        for (((u, v), a), &u_next) in state.zip(&self.u_next) {
            let a_new = st.a0 * (u_next - *u) - st.a2 * *v - st.a3 * *a;
            *v += st.a6 * *a + st.a7 * a_new;
            *a = a_new;
            *u = u_next;
        }
        self.time = t_next;
        self.rear_position = rear_next;
        self.update_forces();
    }

    fn update_forces(&mut self) {
        for w in 0..2 {
            let (kt, ct) = self.tyres[w];
            let dof = self.axles[w];
            let r = self.road_now[w];
            let f = kt * (r.height - self.u[dof]) + ct * (self.speed * r.slope - self.v[dof]);
            self.tyre_forces[w] = f;
            if self.static_tyre_loads[w] + f < 0.0 {
                self.separation.tyre_loss_steps[w] += 1;
                self.separation.first_tyre_loss[w].get_or_insert(self.time);
            }
            let (du, dv) = &self.brace_forms[w];
            let fb: f64 = du.iter().map(|&(j, c)| c * self.u[j]).sum::<f64>()
                + dv.iter().map(|&(j, c)| c * self.v[j]).sum::<f64>();
            self.brace_forces[w] = fb;
            if self.static_brace_loads[w] + fb < 0.0 {
                self.separation.brace_tension_steps[w] += 1;
                self.separation.first_brace_tension[w].get_or_insert(self.time);
            }
        }
    }

    /// Changes speed (m/s) and footprint length (m) on the fly; the model is unchanged, only
    /// the road input is, so the motion carries on smoothly.
    pub fn set_input(&mut self, speed: f64, contact_length: f64) {
        self.speed = speed;
        self.contact_length = contact_length;
    }

    /// Continues the motion of `other` (a simulation of a model with the same DOFs, e.g. before a
    /// brace-stiffness change): copies its state, time and road position. Returns `false` and
    /// changes nothing when the DOF counts differ (e.g. the element count changed).
    pub fn continue_from(&mut self, other: &Simulation) -> bool {
        if other.u.len() != self.u.len() {
            return false;
        }
        self.u.copy_from_slice(&other.u);
        self.v.copy_from_slice(&other.v);
        self.a.copy_from_slice(&other.a);
        self.time = other.time;
        self.rear_position = other.rear_position;
        self.road_now = other.road_now;
        self.update_forces();
        true
    }

    /// Time since the start, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Dynamic displacement `Z` about static equilibrium.
    pub fn displacement(&self) -> &[f64] {
        &self.u
    }

    /// Velocity `Ż`.
    pub fn velocity(&self) -> &[f64] {
        &self.v
    }

    /// Acceleration `Z̈`.
    pub fn acceleration(&self) -> &[f64] {
        &self.a
    }

    /// The road (footprint-averaged for patch contact) under the front and rear tyre now.
    pub fn road_under_tyres(&self) -> [RoadSample; 2] {
        self.road_now
    }

    /// Dynamic road load on the front and rear tyre now, N.
    pub fn tyre_forces(&self) -> [f64; 2] {
        self.tyre_forces
    }

    /// Dynamic compression of the front and rear brace now, N.
    pub fn brace_forces(&self) -> [f64; 2] {
        self.brace_forces
    }

    /// Static tyre loads, N.
    pub fn static_tyre_loads(&self) -> [f64; 2] {
        self.static_tyre_loads
    }

    /// Static brace compressions, N.
    pub fn static_brace_loads(&self) -> [f64; 2] {
        self.static_brace_loads
    }

    /// Contact loss and brace tension seen so far.
    pub fn separation(&self) -> Separation {
        self.separation
    }

    /// Forgets the separation counts (e.g. after a warm-up).
    pub fn reset_separation(&mut self) {
        self.separation = Separation::default();
    }

    /// Value of an observable now (`cᵀZ + dᵀŻ + eᵀZ̈ + road terms`).
    pub fn observe(&self, o: &Observable) -> f64 {
        let mut y: f64 = o
            .displacement
            .iter()
            .map(|&(j, c)| c * self.u[j])
            .sum::<f64>()
            + o.velocity.iter().map(|&(j, c)| c * self.v[j]).sum::<f64>()
            + o.acceleration
                .iter()
                .map(|&(j, c)| c * self.a[j])
                .sum::<f64>();
        for w in 0..2 {
            let (e, g) = o.road[w];
            y += e * self.road_now[w].height + g * self.speed * self.road_now[w].slope;
        }
        y
    }

    /// Deflection, velocity and acceleration of the beam at the point of `s`.
    pub fn beam_point(&self, s: &ShapeFunctions) -> [f64; 3] {
        let dot = |z: &[f64]| (0..4).map(|i| s.value[i] * z[s.first_dof + i]).sum::<f64>();
        [dot(&self.u), dot(&self.v), dot(&self.a)]
    }
}

/// Mean, mean square and extreme of a signal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunningStats {
    /// Number of samples.
    pub count: u64,
    sum: f64,
    sum_sq: f64,
    /// Largest absolute value seen.
    pub max_abs: f64,
}

impl RunningStats {
    /// Adds one sample.
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        self.sum += x;
        self.sum_sq += x * x;
        self.max_abs = self.max_abs.max(x.abs());
    }

    /// Mean.
    pub fn mean(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            self.sum / self.count as f64
        }
    }

    /// RMS about the mean (the standard deviation).
    pub fn rms(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let m = self.mean();
        (self.sum_sq / self.count as f64 - m * m).max(0.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The blocked product equals nalgebra's for every row count around the block size,
    /// with the padded rows left at zero.
    #[test]
    fn gain_blocks_multiply_like_the_dense_matrix() {
        for rows in 1..=3 * BLOCK + 1 {
            let cols = rows + 3;
            let m = DMatrix::from_fn(rows, cols, |i, j| ((i * 7 + j * 13) % 11) as f64 - 5.0);
            let x = DVector::from_fn(cols, |j, _| 0.5 + j as f64 * 0.25);
            let g = GainBlocks::new(&m);
            let mut out = vec![f64::NAN; g.padded_rows()];
            g.apply(x.as_slice(), &mut out);
            let expected = &m * &x;
            for i in 0..rows {
                assert!((out[i] - expected[i]).abs() <= 1e-12 * expected[i].abs().max(1.0));
            }
            assert!(out[rows..].iter().all(|&y| y == 0.0));
        }
    }
}

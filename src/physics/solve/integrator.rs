//! Newmark-β time stepping, average acceleration (`γ = 1/2`, `β = 1/4`: unconditionally stable,
//! no numerical damping), of the dynamic part of the motion about static equilibrium.
//!
//! The effective stiffness `K̂ = K + a0·M + a1·C` is factored once per scenario; the step is then
//! `u' = K̂⁻¹·(p' + M·m + C·c)` with `m = a0·u + a2·v + a3·a` and `c = a1·u + a4·v + a5·a`,
//! which uses the precomputed gain `G = K̂⁻¹·[M | C | e_1 | … | e_na]` (`n × (2n + na)`, see
//! `gain`): the road enters only at the axles. The step allocates nothing.

use nalgebra::{DMatrix, DVector};

use crate::physics::error::ScenarioError;
use crate::physics::input::excitation::RoadInput;
use crate::physics::input::road::{Road, RoadSample};
use crate::physics::model::Structure;
use crate::physics::model::beam::ShapeFunctions;
use crate::physics::model::contacts::{Contact, ContactLayout};
use crate::physics::model::dofs::{Functional, LinearForm, apply};
use crate::physics::model::statics::Statics;
use crate::physics::scenario::{MAX_AXLES, Scenario};
use crate::physics::solve::gain::GainBlocks;
use crate::physics::solve::unilateral::{ContactEvents, ContactLaw, MAX_CONTACTS, Unilateral};

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// The stepping operator of one model and time step.
#[derive(Clone, Debug)]
pub struct Newmark {
    n: usize,
    dt: f64,
    /// `K̂⁻¹·[M | C | e_1 | … | e_na]` in row blocks (see `GainBlocks`).
    gain: GainBlocks,
    /// The factored effective stiffness `K̂`, for the unilateral contacts' `K̂⁻¹·a_i`.
    k_hat: nalgebra::linalg::Cholesky<f64, nalgebra::Dyn>,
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
    /// Factors the effective stiffness of `structure` for step `dt` (s).
    pub fn new(structure: &Structure, dt: f64) -> Result<Self, ScenarioError> {
        assert!(dt > 0.0 && dt.is_finite(), "time step must be positive");
        let n = structure.dofs.total;
        let na = structure.dofs.axles;
        let a0 = 1.0 / (BETA * dt * dt);
        let a1 = GAMMA / (BETA * dt);
        let a2 = 1.0 / (BETA * dt);
        let a3 = 1.0 / (2.0 * BETA) - 1.0;
        let a4 = GAMMA / BETA - 1.0;
        let a5 = dt / 2.0 * (GAMMA / BETA - 2.0);
        let a6 = dt * (1.0 - GAMMA);
        let a7 = GAMMA * dt;
        let (m, c, k) = (&structure.mass, &structure.damping, &structure.stiffness);
        let k_hat = k + m * a0 + c * a1;
        let chol = k_hat.cholesky().ok_or_else(|| {
            ScenarioError::Numerical("effective stiffness is not positive definite".into())
        })?;
        let mut rhs = DMatrix::zeros(n, 2 * n + na);
        rhs.view_mut((0, 0), (n, n)).copy_from(m);
        rhs.view_mut((0, n), (n, n)).copy_from(c);
        for (w, dof) in structure.dofs.axle_dofs().enumerate() {
            rhs[(dof, 2 * n + w)] = 1.0;
        }
        Ok(Self {
            n,
            dt,
            gain: GainBlocks::new(&chol.solve(&rhs)),
            k_hat: chol,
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
}

impl Newmark {
    /// The step's history terms `a0·u + a2·v + a3·a` and `a1·u + a4·v + a5·a` into the gain's
    /// first `2n` inputs.
    #[inline]
    fn history(&self, u: &[f64], v: &[f64], a: &[f64], input: &mut [f64]) {
        let (inertia, rest) = input.split_at_mut(self.n);
        let viscous = &mut rest[..self.n];
        // Zipped slices rather than indices, so that these loops vectorise without bounds checks.
        let state = u.iter().zip(v).zip(a);
        for ((m, c), ((&u, &v), &a)) in inertia.iter_mut().zip(viscous.iter_mut()).zip(state) {
            *m = self.a0 * u + self.a2 * v + self.a3 * a;
            *c = self.a1 * u + self.a4 * v + self.a5 * a;
        }
    }

    /// The state at the step's end from the new displacement `u_next`.
    #[inline]
    fn update(&self, u: &mut [f64], v: &mut [f64], a: &mut [f64], u_next: &[f64]) {
        let state = u.iter_mut().zip(v.iter_mut()).zip(a.iter_mut());
        for (((u, v), a), &u_next) in state.zip(u_next) {
            let a_new = self.a0 * (u_next - *u) - self.a2 * *v - self.a3 * *a;
            *v += self.a6 * *a + self.a7 * a_new;
            *a = a_new;
            *u = u_next;
        }
    }
}

/// Each contact's spring force (N, negative when it would pull) in state `u` over the road
/// `road_now`.
fn contact_springs(uni: &Unilateral, u: &[f64], road_now: &[RoadSample]) -> [f64; MAX_CONTACTS] {
    let mut spring = [0.0; MAX_CONTACTS];
    for (f, law) in spring.iter_mut().zip(uni.laws()) {
        let rho = law.axle.map_or(0.0, |w| road_now[w].height);
        *f = law.spring(apply(&law.form, u), rho);
    }
    spring
}

/// Each axle's road input `(r̄, dr̄/dt)` for the unilateral contacts, on the stack.
#[inline]
fn road_terms(road_now: &[RoadSample], speed: f64) -> [(f64, f64); MAX_AXLES] {
    let mut road = [(0.0, 0.0); MAX_AXLES];
    for (term, r) in road.iter_mut().zip(road_now) {
        *term = (r.height, speed * r.slope);
    }
    road
}

/// One step, as an operation `pulp` runs with the processor's SIMD enabled: the step's loops
/// and its dense product compiled again for that level (wider vectors, `floor` in one
/// instruction), with the same operations in the same order, so the same bits.
struct Step<'a, R: Road + ?Sized> {
    sim: &'a mut Simulation,
    road: &'a R,
}

impl<R: Road + ?Sized> pulp::WithSimd for Step<'_, R> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        self.sim.step_in(simd, self.road);
    }
}

/// Counts of the moments the linear model stops being physical.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Separation {
    /// Steps in which each axle's tyre load (static + dynamic) was negative: the tyre would
    /// have to pull the road, i.e. the wheel leaves the ground.
    pub tyre_loss_steps: Vec<u64>,
    /// Times each tyre left the road: runs of such steps, counted at their first step.
    pub tyre_loss_episodes: Vec<u64>,
    /// First time each tyre lost contact, s.
    pub first_tyre_loss: Vec<Option<f64>>,
    /// Steps in which each brace's total compression was negative: the brace is in tension
    /// (the beam would lift off a brace that can only push).
    pub brace_tension_steps: Vec<u64>,
    /// Times each brace went slack: runs of such steps, counted at their first step.
    pub brace_slack_episodes: Vec<u64>,
    /// First time each brace went into tension, s.
    pub first_brace_tension: Vec<Option<f64>>,
    /// Whether each tyre was off the road in the last step (an episode goes on while it is).
    tyre_lost_last: Vec<bool>,
    /// Whether each brace was slack in the last step.
    brace_slack_last: Vec<bool>,
}

impl Separation {
    fn new(axles: usize, braces: usize) -> Self {
        Self {
            tyre_loss_steps: vec![0; axles],
            tyre_loss_episodes: vec![0; axles],
            first_tyre_loss: vec![None; axles],
            brace_tension_steps: vec![0; braces],
            brace_slack_episodes: vec![0; braces],
            first_brace_tension: vec![None; braces],
            tyre_lost_last: vec![false; axles],
            brace_slack_last: vec![false; braces],
        }
    }

    /// Whether anything left the linear regime.
    pub fn any(&self) -> bool {
        self.tyre_loss_steps
            .iter()
            .chain(&self.brace_tension_steps)
            .any(|&n| n > 0)
    }

    fn clear(&mut self) {
        self.tyre_loss_steps.fill(0);
        self.tyre_loss_episodes.fill(0);
        self.first_tyre_loss.fill(None);
        self.brace_tension_steps.fill(0);
        self.brace_slack_episodes.fill(0);
        self.first_brace_tension.fill(None);
        // A separation under way when the counts restart is counted as one of the new ones.
        self.tyre_lost_last.fill(false);
        self.brace_slack_last.fill(false);
    }
}

/// The steps of a time run: a whole number of steps fills the measured duration exactly (the
/// step is shortened by less than one part in the step count), and the warm-up is rounded up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    /// Time step, s.
    pub dt: f64,
    /// Steps before the measurement starts.
    pub warm_steps: u64,
    /// Measured steps.
    pub steps: u64,
}

/// Steps per period of the fastest contact's impact oscillation
/// ([`Structure::impact_frequencies`]) that the automatic step of a run whose contacts may
/// separate takes: a landing, half such a period, is then resolved in 20 steps, where the lift-off
/// counts and the impact-driven acceleration RMS have converged (`docs/model.md` section 15).
pub const IMPACT_STEPS_PER_PERIOD: f64 = 40.0;

/// The smallest step the automatic choice goes down to, s: below it a stiffer contact is left
/// less resolved rather than a run made endless (the report gives the step used).
pub const MIN_AUTO_TIME_STEP: f64 = 1e-4;

/// The time step a run of `s` on `structure` takes, s: the user's, or [`Scenario::time_step`]'s
/// choice from the road, and for contacts that may separate, short enough to resolve the
/// fastest contact's impacts ([`IMPACT_STEPS_PER_PERIOD`], no shorter than
/// [`MIN_AUTO_TIME_STEP`]).
pub fn run_time_step(s: &Scenario, structure: &Structure) -> f64 {
    let road = s.time_step();
    if s.run.time_step.is_some() || !s.run.nonlinear {
        return road;
    }
    let fastest = structure
        .impact_frequencies()
        .into_iter()
        .fold(0.0, f64::max);
    if fastest <= 0.0 {
        return road;
    }
    let impacts = 2.0 * std::f64::consts::PI / fastest / IMPACT_STEPS_PER_PERIOD;
    road.min(impacts.max(MIN_AUTO_TIME_STEP))
}

impl TimeGrid {
    /// The grid of a run of `s` on `structure` (its step [`run_time_step`]).
    pub fn of(s: &Scenario, structure: &Structure) -> Self {
        let steps = (s.run.duration / run_time_step(s, structure))
            .ceil()
            .max(1.0) as u64;
        let dt = s.run.duration / steps as f64;
        Self {
            dt,
            warm_steps: (s.run.warm_up / dt).ceil() as u64,
            steps,
        }
    }

    /// Road coordinate of the last axle when the warm-up starts, so that it is at 0 when the
    /// measurement starts, m.
    pub fn start_position(&self, speed: f64) -> f64 {
        -speed * self.warm_steps as f64 * self.dt
    }
}

/// A running Newmark simulation of one structure over one road.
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
    /// Scratch: the gain's input `[a0·u + a2·v + a3·a, a1·u + a4·v + a5·a, p_1, …, p_na]`.
    input: Vec<f64>,
    speed: f64,
    contact_length: f64,
    /// Each axle's road coordinate ahead of the last axle's, m.
    leads: Vec<f64>,
    tyres: Vec<(f64, f64)>,
    axles: Vec<usize>,
    road_now: Vec<RoadSample>,
    static_tyre_loads: Vec<f64>,
    static_brace_loads: Vec<f64>,
    /// Each brace's force as coefficients on `Z` and on `Ż`.
    brace_forms: Vec<(LinearForm, LinearForm)>,
    /// Each strap's dynamic tension as coefficients on `Z` and on `Ż`.
    strap_forms: Vec<(LinearForm, LinearForm)>,
    static_strap_loads: Vec<f64>,
    /// Current dynamic strap tensions, N.
    strap_forces: Vec<f64>,
    separation: Separation,
    /// Current dynamic tyre loads and brace compressions, N.
    tyre_forces: Vec<f64>,
    brace_forces: Vec<f64>,
    /// Road coordinate of the last axle's tyre, m (the others are ahead by `leads`).
    rear_position: f64,
    /// The tyres and braces as unilateral contacts, when they may open.
    unilateral: Option<Unilateral>,
    /// Work the road has done on the tyres since the start, J.
    road_work: f64,
    /// Each tyre's total force (N) and the road height under it (m) at the last (sub-)step's
    /// end, for the work of the next.
    tyre_contact: Vec<(f64, f64)>,
    /// The contacts and their order (`excess`, the unilateral laws and events).
    contacts: ContactLayout,
    /// Each contact's actual dynamic force minus its linear one, in the layout's order, N: 0
    /// while closed, `−static − linear` while open.
    excess: Vec<f64>,
}

impl Simulation {
    /// Starts at time 0 with the last axle at road coordinate `rear_position` (m), settled
    /// quasi-statically on the road there (see `start`).
    pub fn new(
        structure: &Structure,
        input: &RoadInput,
        dt: f64,
        road: &(impl Road + ?Sized),
        rear_position: f64,
    ) -> Result<Self, ScenarioError> {
        let stepper = Newmark::new(structure, dt)?;
        let statics = Statics::solve(structure)?;
        let n = stepper.n;
        let na = structure.dofs.axles;
        let u_next = vec![0.0; stepper.gain.padded_rows()];
        let brace_forms = (0..structure.braces.len())
            .map(|i| {
                let o = structure.brace_force(i);
                (o.displacement, o.velocity)
            })
            .collect();
        let braces = structure.braces.len();
        let strap_forms: Vec<(LinearForm, LinearForm)> = (0..structure.straps.len())
            .map(|i| {
                let o = structure.strap_force(i);
                (o.displacement, o.velocity)
            })
            .collect();
        let mut sim = Self {
            stepper,
            time: 0.0,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            u_next,
            input: vec![0.0; 2 * n + na],
            speed: input.speed,
            contact_length: input.contact_length,
            leads: structure.vehicle.leads(),
            tyres: structure.vehicle.tyres(),
            axles: structure.dofs.axle_dofs().collect(),
            road_now: vec![RoadSample::default(); na],
            static_tyre_loads: statics.tyre_loads,
            static_brace_loads: statics.brace_loads,
            brace_forms,
            separation: Separation::new(na, braces),
            tyre_forces: vec![0.0; na],
            brace_forces: vec![0.0; braces],
            rear_position,
            unilateral: None,
            road_work: 0.0,
            tyre_contact: vec![(0.0, 0.0); na],
            contacts: structure.contacts,
            excess: vec![0.0; structure.contacts.len()],
            strap_forms,
            static_strap_loads: statics.strap_loads,
            strap_forces: vec![0.0; structure.straps.len()],
        };
        sim.start(structure, road)?;
        Ok(sim)
    }

    /// Starts settled on the road: the quasi-static response to the road load now
    /// (`K·u = p`, `K·v = ṗ` with `ṗ = Kt·v·r̄'`) and the acceleration that balances it
    /// (`M·a = p − C·v − K·u`). Starting from rest instead would kick every mode, including
    /// high ones that average acceleration never damps.
    fn start(
        &mut self,
        structure: &Structure,
        road: &(impl Road + ?Sized),
    ) -> Result<(), ScenarioError> {
        let n = self.stepper.n;
        self.road_loads(road, self.rear_position);
        let not_pd = || ScenarioError::Numerical("matrix is not positive definite".into());
        let k = structure.stiffness.clone().cholesky().ok_or_else(not_pd)?;
        let mut load = DVector::zeros(n);
        let mut rate = DVector::zeros(n);
        for w in 0..self.axles.len() {
            load[self.axles[w]] = self.input[2 * n + w];
            rate[self.axles[w]] = self.tyres[w].0 * self.speed * self.road_now[w].slope;
        }
        let u = k.solve(&load);
        let v = k.solve(&rate);
        let residual = &load - &structure.damping * &v - &structure.stiffness * &u;
        let a = structure
            .mass
            .clone()
            .cholesky()
            .ok_or_else(not_pd)?
            .solve(&residual);
        self.u.copy_from_slice(u.as_slice());
        self.v.copy_from_slice(v.as_slice());
        self.a.copy_from_slice(a.as_slice());
        self.update_forces();
        self.tally_road_work(false);
        Ok(())
    }

    /// Road coordinate of axle `i`'s tyre now, m.
    pub fn axle_position(&self, i: usize) -> f64 {
        self.rear_position + self.leads[i]
    }

    /// Road coordinate of the last axle's tyre now, m.
    pub fn rear_position(&self) -> f64 {
        self.rear_position
    }

    /// Writes the tyre loads `Kt·r̄ + Ct·v·r̄'` with the last axle at `rear` into the gain's
    /// load inputs (and remembers the road).
    #[inline(always)]
    fn road_loads(&mut self, road: &(impl Road + ?Sized), rear: f64) {
        let n = self.stepper.n;
        let loads = &mut self.input[2 * n..];
        let axles = loads.iter_mut().zip(&mut self.road_now).zip(&self.leads);
        for (((load, now), lead), &(kt, ct)) in axles.zip(&self.tyres) {
            let r = road.under_tyre(rear + lead, self.contact_length);
            *now = r;
            *load = kt * r.height + ct * self.speed * r.slope;
        }
    }

    /// Advances one time step.
    #[inline]
    pub fn step(&mut self, road: &(impl Road + ?Sized)) {
        let arch = self.stepper.gain.arch();
        arch.dispatch(Step { sim: self, road });
    }

    /// [`Simulation::step`], compiled for the SIMD level of `simd`.
    #[inline(always)]
    fn step_in<S: pulp::Simd>(&mut self, simd: S, road: &(impl Road + ?Sized)) {
        let n = self.stepper.n;
        let t_next = self.time + self.stepper.dt;
        let rear_next = self.rear_position + self.speed * self.stepper.dt;
        self.road_loads(road, rear_next);
        self.stepper
            .history(&self.u, &self.v, &self.a, &mut self.input);
        self.stepper
            .gain
            .apply_in(simd, &self.input, &mut self.u_next);
        if let Some(uni) = &mut self.unilateral {
            let road_terms = road_terms(&self.road_now, self.speed);
            uni.correct(
                &mut self.u_next,
                &self.input[n..2 * n],
                &road_terms[..self.road_now.len()],
            );
        }
        self.stepper
            .update(&mut self.u, &mut self.v, &mut self.a, &self.u_next);
        if let Some(uni) = &self.unilateral {
            uni.fix_acceleration(&mut self.a);
        }
        self.time = t_next;
        self.rear_position = rear_next;
        self.update_forces();
        self.tally_road_work(true);
        self.record_contacts();
    }

    /// Adds the work the road did on the tyres over the last step, by the trapezoidal rule
    /// `½(F + F')·(r̄' − r̄)` on each tyre's total force `F` (the measure by which average
    /// acceleration keeps an undamped linear system's energy balance exactly; for a tyre that
    /// left or met the road within the step, `F'` is the virtual end force the step applied);
    /// or, with `add` false, only notes the forces and road now.
    #[inline(always)]
    fn tally_road_work(&mut self, add: bool) {
        for w in 0..self.axles.len() {
            let force = self.static_tyre_loads[w] + self.tyre_forces[w];
            let height = self.road_now[w].height;
            let (before, was) = self.tyre_contact[w];
            if add {
                let applied = force - self.unilateral.as_ref().map_or(0.0, |u| u.jump(w));
                self.road_work += 0.5 * (before + applied) * (height - was);
            }
            self.tyre_contact[w] = (force, height);
        }
    }

    /// Work the road has done on the tyres since the simulation started, J: the energy it put
    /// into the truck and its load (less what it took back). With every damper off, the
    /// motion's energy about static equilibrium changes by exactly this much.
    pub fn road_work(&self) -> f64 {
        self.road_work
    }

    /// Hands the step's contact forces to the unilateral contacts' event log.
    fn record_contacts(&mut self) {
        let Some(uni) = &self.unilateral else {
            return;
        };
        let mut total = [0.0; MAX_CONTACTS];
        for ((t, law), contact) in total.iter_mut().zip(uni.laws()).zip(self.contacts.iter()) {
            *t = law.static_force + self.contact_force(contact);
        }
        let (nc, time, dt) = (self.contacts.len(), self.time, self.stepper.dt);
        if let Some(uni) = &mut self.unilateral {
            uni.record(time, dt, &total[..nc]);
        }
    }

    /// The dynamic force of `contact` after the last step (a tyre's road load, a brace's
    /// compression, a strap's tension), N.
    pub fn contact_force(&self, contact: Contact) -> f64 {
        match contact {
            Contact::Tyre(i) => self.tyre_forces[i],
            Contact::Brace(i) => self.brace_forces[i],
            Contact::Strap(i) => self.strap_forces[i],
        }
    }

    /// Tells the unilateral contacts the state they start the next step from (after it was
    /// set from outside the step).
    fn sync_contacts(&mut self) {
        if let Some(uni) = &mut self.unilateral {
            let spring = contact_springs(uni, &self.u, &self.road_now);
            let nc = uni.laws().len();
            uni.set_spring_forces(&spring[..nc]);
        }
    }

    /// Lets the tyres leave the road and the beam lift off its braces (`on`), or holds them
    /// as the linear model does. Built for `structure`, the one this simulation runs.
    pub fn set_unilateral(&mut self, structure: &Structure, on: bool) {
        if !on {
            self.unilateral = None;
            self.excess.fill(0.0);
            self.update_forces();
            return;
        }
        // A brace's or strap's spring-damper as assembled into `K` and `C`.
        let connection = |contact: Contact| {
            structure
                .contact_connection(contact)
                .map(|c| (c.elongation.clone(), c.stiffness, c.damping))
                .unwrap_or_default()
        };
        let laws: Vec<ContactLaw> = self
            .contacts
            .iter()
            .map(|contact| match contact {
                Contact::Tyre(w) => {
                    let (kt, ct) = self.tyres[w];
                    ContactLaw {
                        form: vec![(self.axles[w], 1.0)],
                        stiffness: kt,
                        damping: ct,
                        static_force: self.static_tyre_loads[w],
                        axle: Some(w),
                    }
                }
                Contact::Brace(i) => {
                    let (form, stiffness, damping) = connection(contact);
                    ContactLaw {
                        form,
                        stiffness,
                        damping,
                        static_force: self.static_brace_loads[i],
                        axle: None,
                    }
                }
                // A strap is a contact whose "compression" is its tension: its form is minus
                // its elongation, its static force the pretension.
                Contact::Strap(i) => {
                    let (form, stiffness, damping) = connection(contact);
                    ContactLaw {
                        form: form.iter().map(|&(j, a)| (j, -a)).collect(),
                        stiffness,
                        damping,
                        static_force: self.static_strap_loads[i],
                        axle: None,
                    }
                }
            })
            .collect();
        let n = self.stepper.n;
        let k_hat = &self.stepper.k_hat;
        let solve = |a: &[f64]| -> Vec<f64> {
            k_hat
                .solve(&DVector::from_column_slice(a))
                .as_slice()
                .to_vec()
        };
        // `M` is positive definite whenever `K̂ = K + a0·M + a1·C` factored; if it somehow did
        // not factor, a switched contact's acceleration is left as the step left it.
        let mass = structure.mass.clone().cholesky();
        let solve_mass = |a: &[f64]| -> Vec<f64> {
            mass.as_ref().map_or_else(
                || vec![0.0; a.len()],
                |m| m.solve(&DVector::from_column_slice(a)).as_slice().to_vec(),
            )
        };
        self.unilateral = Some(Unilateral::new(laws, n, self.stepper.a1, solve, solve_mass));
        self.sync_contacts();
        self.update_forces();
    }

    /// The unilateral contacts' events since the last [`Simulation::reset_separation`] (tyres
    /// in axle order, then braces); none when the contacts are held.
    pub fn contact_events(&self) -> Option<&[ContactEvents]> {
        self.unilateral.as_ref().map(Unilateral::events)
    }

    /// Whether the contacts may open (see [`Simulation::set_unilateral`]).
    pub fn is_unilateral(&self) -> bool {
        self.unilateral.is_some()
    }

    /// The contacts and the order of their indices.
    pub fn contacts(&self) -> ContactLayout {
        self.contacts
    }

    /// The name of contact `i` for people: `tyre 1`, `brace 2`, `strap 1`.
    pub fn contact_name(&self, i: usize) -> String {
        self.contacts
            .contact(i)
            .map_or_else(|| format!("contact {}", i + 1), Contact::name)
    }

    /// Whether contact `i` (in the layout's order) is open now.
    pub fn contact_open(&self, i: usize) -> bool {
        self.unilateral.as_ref().is_some_and(|u| u.is_open(i))
    }

    /// Gap of contact `i` now (0 when closed or held), m.
    pub fn contact_gap(&self, i: usize) -> f64 {
        self.unilateral.as_ref().map_or(0.0, |u| u.gap(i))
    }

    #[inline(always)]
    fn update_forces(&mut self) {
        // Every per-axle slice cut to the axle count up front, so the loops index without bounds
        // checks (a two-axle loop is the step's hot path).
        let (u, v, time, speed) = (&self.u, &self.v, self.time, self.speed);
        let layout = self.contacts;
        let uni = self.unilateral.as_ref();
        // Contact `i` carries nothing in this step: open, when the contacts may separate.
        let open = |i: usize| uni.is_some_and(|u| u.is_open(i));
        let na = self.axles.len();
        let sep = &mut self.separation;
        let (tyres, axles, road_now) = (&self.tyres[..na], &self.axles[..na], &self.road_now[..na]);
        let (forces, loads) = (&mut self.tyre_forces[..na], &self.static_tyre_loads[..na]);
        for w in 0..na {
            let (kt, ct) = tyres[w];
            let (dof, r) = (axles[w], road_now[w]);
            let linear = kt * (r.height - u[dof]) + ct * (speed * r.slope - v[dof]);
            // An open tyre carries nothing: its dynamic force is minus its static load. A held
            // one (the linear model) is off the road when its total load would pull. Either
            // way a step counts once.
            let i = layout.index(Contact::Tyre(w));
            let (actual, lost) = match uni {
                Some(_) if open(i) => (-loads[w], true),
                Some(_) => (linear, false),
                None => (linear, loads[w] + linear < 0.0),
            };
            self.excess[i] = actual - linear;
            forces[w] = actual;
            if lost {
                sep.tyre_loss_steps[w] += 1;
                sep.first_tyre_loss[w].get_or_insert(time);
                if !sep.tyre_lost_last[w] {
                    sep.tyre_loss_episodes[w] += 1;
                }
            }
            sep.tyre_lost_last[w] = lost;
        }
        let nb = self.brace_forms.len();
        let (forms, forces) = (&self.brace_forms[..nb], &mut self.brace_forces[..nb]);
        let loads = &self.static_brace_loads[..nb];
        for b in 0..nb {
            let (du, dv) = &forms[b];
            let linear = apply(du, u) + apply(dv, v);
            let i = layout.index(Contact::Brace(b));
            let (actual, slack) = match uni {
                Some(_) if open(i) => (-loads[b], true),
                Some(_) => (linear, false),
                None => (linear, loads[b] + linear < 0.0),
            };
            self.excess[i] = actual - linear;
            forces[b] = actual;
            if slack {
                sep.brace_tension_steps[b] += 1;
                sep.first_brace_tension[b].get_or_insert(time);
                if !sep.brace_slack_last[b] {
                    sep.brace_slack_episodes[b] += 1;
                }
            }
            sep.brace_slack_last[b] = slack;
        }
        let ns = self.strap_forms.len();
        for s in 0..ns {
            let (du, dv) = &self.strap_forms[s];
            let linear = apply(du, u) + apply(dv, v);
            let i = layout.index(Contact::Strap(s));
            // A slack strap carries nothing: its dynamic tension is minus its pretension.
            let actual = if open(i) {
                -self.static_strap_loads[s]
            } else {
                linear
            };
            self.excess[i] = actual - linear;
            self.strap_forces[s] = actual;
        }
    }

    /// Changes the speed (m/s) the next step drives at: a route's speed changes along it.
    pub fn set_speed(&mut self, speed: f64) {
        self.speed = speed;
    }

    /// Speed, m/s.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Changes speed (m/s) and footprint length (m) on the fly; the structure is unchanged, only
    /// the road input is, so the motion carries on smoothly.
    pub fn set_input(&mut self, input: &RoadInput) {
        self.speed = input.speed;
        self.contact_length = input.contact_length;
    }

    /// Continues the motion of `other` (a simulation of a structure with the same DOFs, e.g.
    /// before a brace-stiffness change): copies its state, time and road position. Returns
    /// `false` and changes nothing when the DOF counts differ (e.g. the element count changed).
    pub fn continue_from(&mut self, other: &Simulation) -> bool {
        if other.u.len() != self.u.len() || other.axles.len() != self.axles.len() {
            return false;
        }
        self.u.copy_from_slice(&other.u);
        self.v.copy_from_slice(&other.v);
        self.a.copy_from_slice(&other.a);
        self.time = other.time;
        self.rear_position = other.rear_position;
        self.road_now.copy_from_slice(&other.road_now);
        self.sync_contacts();
        self.update_forces();
        self.tally_road_work(false);
        true
    }

    /// Time step, s.
    pub fn time_step(&self) -> f64 {
        self.stepper.dt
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

    /// The road (footprint-averaged for patch contact) under each axle's tyre now.
    pub fn road_under_tyres(&self) -> &[RoadSample] {
        &self.road_now
    }

    /// Dynamic road load on each axle's tyre now, N.
    pub fn tyre_forces(&self) -> &[f64] {
        &self.tyre_forces
    }

    /// Dynamic compression of each brace now, N.
    pub fn brace_forces(&self) -> &[f64] {
        &self.brace_forces
    }

    /// Dynamic tension of each strap now, N.
    pub fn strap_forces(&self) -> &[f64] {
        &self.strap_forces
    }

    /// Strap pretensions, N.
    pub fn static_strap_loads(&self) -> &[f64] {
        &self.static_strap_loads
    }

    /// Static tyre loads, N.
    pub fn static_tyre_loads(&self) -> &[f64] {
        &self.static_tyre_loads
    }

    /// Static brace compressions, N.
    pub fn static_brace_loads(&self) -> &[f64] {
        &self.static_brace_loads
    }

    /// Contact loss and brace tension seen so far.
    pub fn separation(&self) -> &Separation {
        &self.separation
    }

    /// Forgets the separation counts and the contact events (e.g. after a warm-up).
    pub fn reset_separation(&mut self) {
        self.separation.clear();
        let time = self.time;
        if let Some(uni) = &mut self.unilateral {
            uni.reset_events(time);
        }
    }

    /// Value of a functional now.
    pub fn observe(&self, f: &Functional) -> f64 {
        // `(r̄_i, dr̄_i/dt)` under each axle, on the stack: the step need not keep them.
        let road = road_terms(&self.road_now, self.speed);
        let linear = f.evaluate(&self.u, &self.v, &self.a, &road[..self.road_now.len()]);
        if self.unilateral.is_none() {
            return linear;
        }
        linear + apply(&f.contacts, &self.excess)
    }

    /// The state an [`Observer`](super::observer::Observer) reads, into `out`:
    /// `[Z | Ż | Z̈ | r̄₁, dr̄₁/dt, … | each contact's actual minus linear force]` (the last 0
    /// unless the contacts may separate).
    pub(crate) fn write_observed_state(&self, out: &mut [f64]) {
        let n = self.u.len();
        let (z, rest) = out.split_at_mut(n);
        let (zdot, rest) = rest.split_at_mut(n);
        let (zddot, rest) = rest.split_at_mut(n);
        let (road, rest) = rest.split_at_mut(2 * self.road_now.len());
        let (excess, _) = rest.split_at_mut(self.excess.len());
        z.copy_from_slice(&self.u);
        zdot.copy_from_slice(&self.v);
        zddot.copy_from_slice(&self.a);
        let terms = road_terms(&self.road_now, self.speed);
        for (term, &(height, rate)) in road.chunks_exact_mut(2).zip(&terms) {
            term[0] = height;
            term[1] = rate;
        }
        if self.unilateral.is_some() {
            excess.copy_from_slice(&self.excess);
        } else {
            excess.fill(0.0);
        }
    }

    /// Deflection, velocity and acceleration of the beam at the point of `s`.
    pub fn beam_point(&self, s: &ShapeFunctions) -> [f64; 3] {
        let dot = |z: &[f64]| (0..4).map(|i| s.value[i] * z[s.first_dof + i]).sum::<f64>();
        [dot(&self.u), dot(&self.v), dot(&self.a)]
    }
}

/// Mean, variance and extreme of a signal, by Welford's update: the running mean and the sum of
/// squared deviations from it, so a long record of a signal with a large mean keeps its digits
/// (`Σx²/n − m²` subtracts two nearly equal numbers).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunningStats {
    /// Number of samples.
    pub count: u64,
    mean: f64,
    /// `Σ (x − mean)²`.
    deviations: f64,
    /// Largest absolute value seen.
    pub max_abs: f64,
}

impl RunningStats {
    /// Adds one sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        let delta = x - self.mean;
        self.mean += delta / self.count as f64;
        self.deviations += delta * (x - self.mean);
        self.max_abs = self.max_abs.max(x.abs());
    }

    /// Mean.
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// RMS about the mean (the standard deviation).
    pub fn rms(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        (self.deviations / self.count as f64).max(0.0).sqrt()
    }
}

//! Unilateral contacts in the time run: a tyre pushes on the road but never pulls it (the wheel
//! leaves the road and lands again), a brace pushes the beam up but never pulls it down (the
//! beam lifts off and lands). The linear model lets both pull; here a contact whose spring
//! would pull is open, and carries no force.
//!
//! **Method.** About static equilibrium, an open contact `i` (elongation form `a_i`, stiffness
//! `k_i`, damping `c_i`, static compression `F_s,i`, road input `ρ_i` for a tyre) removes its
//! spring and damper from `K` and `C`, its road load from `p`, and adds the load `−F_s,i·a_i`
//! that cancels its static preload. Newmark's effective stiffness becomes the low-rank update
//! `K̂_O = K̂ − Σ_{i∈O} (k_i + a1·c_i)·a_i·a_iᵀ`, so the step of an open set `O` follows from the
//! linear step `y = K̂⁻¹·r` by the Woodbury identity with the precomputed `w_i = K̂⁻¹·a_i` and
//! `S_ij = a_iᵀ·w_j`:
//! `u' = y + Σ_{j∈O} w_j·(x_j − β_j)`, `(D⁻¹ − S_OO)·x = a_Oᵀ·y − S_OO·β`, with
//! `D = diag(k_i + a1·c_i)` and `β_i = k_i·ρ'_i + c_i·ρ̇'_i + F_s,i + c_i·a_iᵀ·c_hist` (the
//! removed road load, preload and damper history). With no contact open the step is the linear
//! one, bit for bit. Which contacts are open is found by an active-set iteration within the
//! step: a contact is open when its spring force `F_s,i − k_i·(a_iᵀ·u' − ρ'_i)` at the end of
//! the step is negative (the spring alone decides, so a damped contact separates when it comes
//! back to its undeformed length: the Kelvin–Voigt contact of the restitution formula). Small
//! dense solves on the stack; the step allocates nothing.

use crate::physics::model::dofs::{LinearForm, apply};

/// Most contacts a structure has: `MAX_AXLES` tyres, two braces, `MAX_STRAPS` straps.
pub const MAX_CONTACTS: usize =
    crate::physics::scenario::MAX_AXLES + 2 + crate::physics::scenario::MAX_STRAPS;
/// Most passes of the active-set iteration within one step.
const MAX_PASSES: usize = 2 * MAX_CONTACTS;

/// One contact as the time run sees it.
#[derive(Clone, Debug)]
pub struct ContactLaw {
    /// Elongation as a linear form of `Z` (a tyre: the axle's height; a brace: its extension).
    pub form: LinearForm,
    /// Stiffness, N/m.
    pub stiffness: f64,
    /// Damping, N·s/m.
    pub damping: f64,
    /// Static compression, N.
    pub static_force: f64,
    /// The axle whose road the contact rides on (tyres), or none (braces).
    pub axle: Option<usize>,
}

/// What one contact did during a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct ContactEvents {
    /// Times it opened (a tyre left the road, the beam lifted off a brace).
    pub lift_offs: u64,
    /// Steps it was open.
    pub open_steps: u64,
    /// Longest time open, s (opening and closing times interpolated within their steps).
    pub longest_open: f64,
    /// Largest gap while open, m.
    pub largest_gap: f64,
    /// Largest force of a landing's impact: the first maximum of the total compression after
    /// it closed, N.
    pub peak_impact: f64,
    /// Largest total compression at any time, N.
    pub peak_force: f64,
    /// When it last opened, s (while open).
    #[serde(skip)]
    opened_at: Option<f64>,
    /// The rising force of a landing not yet past its peak, N.
    #[serde(skip)]
    landing: Option<f64>,
}

/// The unilateral contacts of a simulation and the precomputed parts of their step.
#[derive(Clone, Debug)]
pub struct Unilateral {
    laws: Vec<ContactLaw>,
    /// DOF count.
    n: usize,
    /// `w_i = K̂⁻¹·a_i`, contact by contact (`n` each).
    w: Vec<f64>,
    /// `S_ij = a_iᵀ·w_j`, row-major.
    s: Vec<f64>,
    /// `k_i + a1·c_i`.
    d: Vec<f64>,
    /// Open contacts, bit `i`.
    open: u32,
    /// Spring force of each contact at the last step's end, N.
    spring: Vec<f64>,
    events: Vec<ContactEvents>,
    /// Scratch: the linear step `y`.
    base: Vec<f64>,
}

impl Unilateral {
    /// The contacts `laws` of a structure whose effective stiffness solves with `solve`
    /// (`K̂⁻¹·x`), for Newmark's `a1`.
    pub fn new(
        laws: Vec<ContactLaw>,
        n: usize,
        a1: f64,
        solve: impl Fn(&[f64]) -> Vec<f64>,
    ) -> Self {
        let nc = laws.len();
        assert!(nc <= MAX_CONTACTS, "at most {MAX_CONTACTS} contacts");
        let mut w = Vec::with_capacity(nc * n);
        for law in &laws {
            let mut a = vec![0.0; n];
            for &(j, c) in &law.form {
                a[j] += c;
            }
            w.extend(solve(&a));
        }
        let mut s = vec![0.0; nc * nc];
        for i in 0..nc {
            for j in 0..nc {
                s[i * nc + j] = apply(&laws[i].form, &w[j * n..(j + 1) * n]);
            }
        }
        let d = laws.iter().map(|l| l.stiffness + a1 * l.damping).collect();
        let spring = laws.iter().map(|l| l.static_force).collect();
        Self {
            events: vec![ContactEvents::default(); nc],
            laws,
            n,
            w,
            s,
            d,
            open: 0,
            spring,
            base: vec![0.0; n],
        }
    }

    /// The contacts, tyres (axle order) then braces.
    pub fn laws(&self) -> &[ContactLaw] {
        &self.laws
    }

    /// The open contacts, bit `i` for contact `i`.
    pub fn open_set(&self) -> u32 {
        self.open
    }

    /// Opens exactly the contacts of `open` (bit `i` for contact `i`): the starting guess of
    /// the next step's active set.
    pub fn set_open_set(&mut self, open: u32) {
        self.open = open;
    }

    /// Whether contact `i` is open now.
    pub fn is_open(&self, i: usize) -> bool {
        self.open & (1 << i) != 0
    }

    /// Gap of contact `i` now (0 when closed), m.
    pub fn gap(&self, i: usize) -> f64 {
        if self.is_open(i) {
            -self.spring[i] / self.laws[i].stiffness
        } else {
            0.0
        }
    }

    /// What each contact did since the last [`Unilateral::reset_events`].
    pub fn events(&self) -> &[ContactEvents] {
        &self.events
    }

    /// Forgets the events (after a warm-up).
    pub fn reset_events(&mut self, time: f64) {
        for (i, e) in self.events.iter_mut().enumerate() {
            *e = ContactEvents::default();
            if self.open & (1 << i) != 0 {
                e.opened_at = Some(time);
            }
        }
    }

    /// The road input `(ρ', ρ̇')` of contact `law` for the road `road[axle] = (r̄, dr̄/dt)`.
    fn road_of(law: &ContactLaw, road: &[(f64, f64)]) -> (f64, f64) {
        law.axle.map_or((0.0, 0.0), |w| road[w])
    }

    /// Turns the linear step `u_next` (`K̂⁻¹·r` with every contact closed) into the step with
    /// the contacts that are open at its end; `c_hist = a1·u + a4·v + a5·a` is the damper
    /// history of the step, `road` the road `(r̄, dr̄/dt)` under each axle at its end.
    pub fn correct(&mut self, u_next: &mut [f64], c_hist: &[f64], road: &[(f64, f64)]) {
        let n = self.n;
        self.base.copy_from_slice(&u_next[..n]);
        // β_i and a_iᵀ·y, on the stack.
        let mut beta = [0.0; MAX_CONTACTS];
        let mut ay = [0.0; MAX_CONTACTS];
        for (i, law) in self.laws.iter().enumerate() {
            let (rho, rate) = Self::road_of(law, road);
            beta[i] = law.stiffness * rho
                + law.damping * rate
                + law.static_force
                + law.damping * apply(&law.form, c_hist);
            ay[i] = apply(&law.form, &self.base);
        }
        let mut open = self.open;
        let mut solved = open;
        for _ in 0..MAX_PASSES {
            self.solve_open(open, &beta, &ay, u_next);
            solved = open;
            let mut next = 0u32;
            for (i, law) in self.laws.iter().enumerate() {
                let (rho, _) = Self::road_of(law, road);
                let f = law.static_force - law.stiffness * (apply(&law.form, u_next) - rho);
                if f < 0.0 {
                    next |= 1 << i;
                }
            }
            if next == open {
                break;
            }
            open = next;
        }
        // `u_next` is the step of the last set solved for (the settled one, unless the passes ran
        // out).
        self.open = solved;
    }

    /// `u = y + Σ_{j∈O} w_j·(x_j − β_j)` for open set `open`.
    fn solve_open(
        &self,
        open: u32,
        beta: &[f64; MAX_CONTACTS],
        ay: &[f64; MAX_CONTACTS],
        u: &mut [f64],
    ) {
        let n = self.n;
        u[..n].copy_from_slice(&self.base);
        if open == 0 {
            return;
        }
        let nc = self.laws.len();
        let mut list = [0usize; MAX_CONTACTS];
        let mut m = 0;
        for (i, slot) in (0..nc).filter(|i| open & (1 << i) != 0).zip(0..) {
            list[slot] = i;
            m += 1;
        }
        // Q·x = b with Q = D⁻¹ − S_OO, b = a_Oᵀ·y − S_OO·β_O; Gaussian elimination with partial
        // pivoting on the stack (Q is symmetric positive definite, at most MAX_CONTACTS²).
        let mut q = [[0.0; MAX_CONTACTS]; MAX_CONTACTS];
        let mut b = [0.0; MAX_CONTACTS];
        for r in 0..m {
            let i = list[r];
            b[r] = ay[i];
            for c in 0..m {
                let j = list[c];
                let sij = self.s[i * nc + j];
                q[r][c] = -sij;
                b[r] -= sij * beta[j];
            }
            q[r][r] += 1.0 / self.d[i];
        }
        for col in 0..m {
            let pivot = (col..m)
                .max_by(|&x, &y| q[x][col].abs().total_cmp(&q[y][col].abs()))
                .unwrap_or(col);
            q.swap(col, pivot);
            b.swap(col, pivot);
            let p = q[col][col];
            let pivot_row = q[col];
            for r in col + 1..m {
                let f = q[r][col] / p;
                for (qc, pc) in q[r][col..m].iter_mut().zip(&pivot_row[col..m]) {
                    *qc -= f * pc;
                }
                b[r] -= f * b[col];
            }
        }
        let mut x = [0.0; MAX_CONTACTS];
        for r in (0..m).rev() {
            let mut acc = b[r];
            for c in r + 1..m {
                acc -= q[r][c] * x[c];
            }
            x[r] = acc / q[r][r];
        }
        for r in 0..m {
            let j = list[r];
            let coef = x[r] - beta[j];
            for (ui, wj) in u[..n].iter_mut().zip(&self.w[j * n..(j + 1) * n]) {
                *ui += coef * wj;
            }
        }
    }

    /// Records the step that ended at `time` (of length `dt`): each contact's spring force
    /// `spring` and total compression `total` (static + dynamic) there.
    pub fn record(&mut self, time: f64, dt: f64, spring: &[f64], total: &[f64]) {
        for (i, e) in self.events.iter_mut().enumerate() {
            let (before, now) = (self.spring[i], spring[i]);
            // When the spring force passed zero within the step, by linear interpolation.
            let crossing = || {
                let s = before / (before - now);
                time - dt
                    + dt * if s.is_finite() {
                        s.clamp(0.0, 1.0)
                    } else {
                        1.0
                    }
            };
            let open = self.open & (1 << i) != 0;
            match (e.opened_at, open) {
                (None, true) => {
                    e.lift_offs += 1;
                    e.opened_at = Some(crossing());
                    e.landing = None;
                }
                (Some(t0), false) => {
                    e.longest_open = e.longest_open.max(crossing() - t0);
                    e.opened_at = None;
                    e.landing = Some(total[i]);
                }
                _ => {}
            }
            if open {
                e.open_steps += 1;
                e.largest_gap = e.largest_gap.max(-now / self.laws[i].stiffness);
            } else {
                e.peak_force = e.peak_force.max(total[i]);
                if let Some(peak) = e.landing {
                    if total[i] >= peak {
                        e.landing = Some(total[i]);
                    } else {
                        e.peak_impact = e.peak_impact.max(peak);
                        e.landing = None;
                    }
                }
            }
            self.spring[i] = now;
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    /// A rigid mass `m` resting on a unilateral spring-damper under gravity, stepped by
    /// average-acceleration Newmark about its static equilibrium (as the simulation does), from
    /// the upward velocity `v0`. Returns the contact's record and the velocities at each
    /// lift-off and landing (`(time, velocity, opening)`).
    fn bounce(
        k: f64,
        c: f64,
        v0: f64,
        dt: f64,
        steps: usize,
    ) -> (ContactEvents, Vec<(f64, f64, bool)>) {
        let (m, g) = (100.0, 9.81);
        let (a0, a1, a2, a3, a4, a5) = (4.0 / (dt * dt), 2.0 / dt, 4.0 / dt, 1.0, 1.0, 0.0);
        let k_hat = k + a0 * m + a1 * c;
        let law = ContactLaw {
            form: vec![(0, 1.0)],
            stiffness: k,
            damping: c,
            static_force: m * g,
            axle: None,
        };
        let mut uni = Unilateral::new(vec![law], 1, a1, |a| vec![a[0] / k_hat]);
        let (mut u, mut v, mut a) = (0.0, v0, 0.0);
        // Start at equilibrium moving up: the contact balances at rest, so the start's
        // acceleration is that of the spring and damper.
        a = (-k * u - c * v) / m + 0.0 * a;
        let mut changes = Vec::new();
        let mut was_open = false;
        for step in 1..=steps {
            let c_hist = [a1 * u + a4 * v + a5 * a];
            let mut next = [(m * (a0 * u + a2 * v + a3 * a) + c * c_hist[0]) / k_hat];
            uni.correct(&mut next, &c_hist, &[]);
            let a_new = a0 * (next[0] - u) - a2 * v - a3 * a;
            v += dt / 2.0 * (a + a_new);
            a = a_new;
            u = next[0];
            let t = step as f64 * dt;
            let open = uni.is_open(0);
            let spring = m * g - k * u;
            let total = if open { 0.0 } else { spring - c * v };
            uni.record(t, dt, &[spring], &[total]);
            if open != was_open {
                changes.push((t, v, open));
                was_open = open;
            }
        }
        (uni.events()[0], changes)
    }

    /// Undamped: the mass leaves with the speed it landed with, and the contact lasts the
    /// part of a harmonic period about equilibrium from the contact point back to it:
    /// `(2π − 2·acos(δ/R))/ω`, `δ = mg/k`, `R = √(δ² + (v/ω)²)`.
    #[test]
    fn an_undamped_drop_lasts_the_harmonic_arc_and_keeps_its_speed() {
        let (m, g, k): (f64, f64, f64) = (100.0, 9.81, 1e6);
        let w = (k / m).sqrt();
        let dt = 2.0 * std::f64::consts::PI / w / 4000.0;
        let (events, changes) = bounce(k, 0.0, 2.0, dt, 400_000);
        assert!(events.lift_offs >= 3, "{events:?}");
        // Landing, then lift-off: their velocities and the time between.
        let landings: Vec<_> = changes.windows(2).filter(|p| !p[0].2 && p[1].2).collect();
        assert!(!landings.is_empty());
        for p in landings {
            let (t_land, v_land) = (p[0].0, p[0].1);
            let (t_off, v_off) = (p[1].0, p[1].1);
            let delta = m * g / k;
            let r = (delta * delta + (v_land / w).powi(2)).sqrt();
            let expected = (2.0 * std::f64::consts::PI - 2.0 * (delta / r).acos()) / w;
            assert!(
                ((t_off - t_land) - expected).abs() < 3.0 * dt,
                "{} vs {expected}",
                t_off - t_land
            );
            assert!(
                (v_off + v_land).abs() < 1e-2 * v_land.abs(),
                "{v_off} vs {v_land}"
            );
        }
        // The flight between: up at v, down at −v under gravity alone, 2v/g.
        let flights: Vec<_> = changes.windows(2).filter(|p| p[0].2 && !p[1].2).collect();
        for p in flights {
            let (t_off, v_off, t_land) = (p[0].0, p[0].1, p[1].0);
            assert!(((t_land - t_off) - 2.0 * v_off / g).abs() < 3.0 * dt);
        }
        assert!((events.longest_open - 2.0 * 2.0 / g).abs() < 0.05 * 2.0 * 2.0 / g);
    }

    /// Undamped: the energy `½mv² + mgu + ½k·c²` (`c = max(0, δ − u)` the spring's compression,
    /// `δ = mg/k`) after bounce upon bounce is the energy it started with, within the error of
    /// switching at step ends (of order the energy a step's overshoot into an open or closed
    /// spring stores: measured 1.1e-6 of the total at 4000 steps a contact period).
    #[test]
    fn undamped_bounces_keep_their_energy() {
        let (m, g, k): (f64, f64, f64) = (100.0, 9.81, 1e6);
        let w = (k / m).sqrt();
        let dt = 2.0 * std::f64::consts::PI / w / 4000.0;
        let delta = m * g / k;
        let energy = |u: f64, v: f64| {
            let c = (delta - u).max(0.0);
            0.5 * m * v * v + m * g * u + 0.5 * k * c * c
        };
        // The same stepping as `bounce`, keeping the state.
        let (a0, a1, a2) = (4.0 / (dt * dt), 2.0 / dt, 4.0 / dt);
        let k_hat = k + a0 * m;
        let law = ContactLaw {
            form: vec![(0, 1.0)],
            stiffness: k,
            damping: 0.0,
            static_force: m * g,
            axle: None,
        };
        let mut uni = Unilateral::new(vec![law], 1, a1, |a| vec![a[0] / k_hat]);
        let (mut u, mut v, mut a) = (0.0, 2.0, 0.0);
        let e0 = energy(u, v);
        let mut worst: f64 = 0.0;
        for step in 1..=400_000 {
            let c_hist = [a1 * u + v];
            let mut next = [m * (a0 * u + a2 * v + a) / k_hat];
            uni.correct(&mut next, &c_hist, &[]);
            let a_new = a0 * (next[0] - u) - a2 * v - a;
            v += dt / 2.0 * (a + a_new);
            a = a_new;
            u = next[0];
            let spring = m * g - k * u;
            uni.record(step as f64 * dt, dt, &[spring], &[spring.max(0.0)]);
            worst = worst.max((energy(u, v) - e0).abs() / e0);
        }
        assert!(uni.events()[0].lift_offs >= 3);
        assert!(worst < 1e-5, "largest energy error {worst:e} of the total");
    }

    /// Damped, fast against gravity (`v ≫ δ·ω`): contact for `π/ω_d` and a rebound velocity
    /// ratio `exp(−ζπ/√(1 − ζ²))`, the Kelvin–Voigt restitution.
    #[test]
    fn a_damped_impact_rebounds_by_the_restitution_of_its_damping_ratio() {
        let (m, k): (f64, f64) = (100.0, 1e10);
        let w = (k / m).sqrt();
        for zeta in [0.05f64, 0.2] {
            let c = 2.0 * zeta * (k * m).sqrt();
            let wd = w * (1.0 - zeta * zeta).sqrt();
            let dt = 2.0 * std::f64::consts::PI / w / 4000.0;
            let (_, changes) = bounce(k, c, 1.0, dt, 2_000_000);
            let p = changes
                .windows(2)
                .find(|p| !p[0].2 && p[1].2)
                .expect("a landing and a lift-off");
            let (t_land, v_land, t_off, v_off) = (p[0].0, p[0].1, p[1].0, p[1].1);
            let e = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
            assert!(
                ((-v_off / v_land) - e).abs() < 0.01 * e,
                "ζ {zeta}: {} vs {e}",
                -v_off / v_land
            );
            let duration = std::f64::consts::PI / wd;
            assert!(((t_off - t_land) - duration).abs() < 0.01 * duration + 3.0 * dt);
        }
    }
}

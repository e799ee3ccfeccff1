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
//! `u' = y + Σ_i w_i·e_i`, with `e_i` the force contact `i` applies at the step's end less its
//! linear one (0 closed, `−F_lin,i = d_i·z_i − β_i` open, `D = diag(d_i)`, `d_i = k_i + a1·c_i`,
//! `β_i = k_i·ρ'_i + c_i·ρ̇'_i + F_s,i + c_i·a_iᵀ·c_hist`: the removed road load, preload and
//! damper history) and `z = a_Oᵀ·y + S·e(z)` solved for the elongations `z_i = a_iᵀ·u'`. A contact
//! is open when its spring force `F_s,i − k_i·(z_i − ρ'_i)` is negative (the spring alone
//! decides, so a damped contact separates when it comes back to its undeformed length: the
//! Kelvin–Voigt contact of the restitution formula). One that opens or closes within the step
//! applies the discrete gradient of its spring energy instead (see [`Law`]), which keeps the
//! step's energy balance exact, so `e(z)` is piecewise smooth and the system is solved by
//! Newton's method, its first pass assuming that nothing switches. With no contact open the step
//! is the linear one, bit for bit. Small dense solves on the stack; the step allocates nothing.

use crate::physics::model::dofs::{LinearForm, apply};

/// Most contacts a structure has: `MAX_AXLES` tyres, two braces, `MAX_STRAPS` straps.
pub const MAX_CONTACTS: usize =
    crate::physics::scenario::MAX_AXLES + 2 + crate::physics::scenario::MAX_STRAPS;
/// Most passes of the Newton solve within one step.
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

impl ContactLaw {
    /// Its spring force (N, negative when it would pull) at elongation `z = aᵀ·u` (m) over the
    /// road height `road` (m; 0 for a brace or strap).
    pub fn spring(&self, z: f64, road: f64) -> f64 {
        self.static_force - self.stiffness * (z - road)
    }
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
    /// When it last closed (landed), s.
    #[serde(skip)]
    landed_at: Option<f64>,
}

impl ContactEvents {
    /// When it last closed (a wheel met the road, the beam landed on a brace), s; the closing
    /// time interpolated within its step.
    pub fn last_landing(&self) -> Option<f64> {
        self.landed_at
    }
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
    /// `F_s,i / k_i`, m: the scale of a contact's elongation for the solve's tolerance.
    static_gap: Vec<f64>,
    /// Open contacts, bit `i`.
    open: u32,
    /// Spring force of each contact at the last recorded step's end, N (for the event log).
    spring: Vec<f64>,
    /// Spring force of each contact at the last corrected step's end, N: the next step's start.
    spring_end: Vec<f64>,
    /// `M⁻¹·a_i`, contact by contact (`n` each), for the acceleration after a switch.
    m_inv_a: Vec<f64>,
    /// The last step's true end force less the applied one, per contact, N.
    jump: Vec<f64>,
    /// Whether any `jump` is non-zero.
    jumped: bool,
    events: Vec<ContactEvents>,
    /// Scratch: the linear step `y`.
    base: Vec<f64>,
}

impl Unilateral {
    /// The contacts `laws` of a structure whose effective stiffness solves with `solve`
    /// (`K̂⁻¹·x`) and mass matrix with `solve_mass` (`M⁻¹·x`), for Newmark's `a1`; at rest.
    pub fn new(
        laws: Vec<ContactLaw>,
        n: usize,
        a1: f64,
        solve: impl Fn(&[f64]) -> Vec<f64>,
        solve_mass: impl Fn(&[f64]) -> Vec<f64>,
    ) -> Self {
        let nc = laws.len();
        assert!(nc <= MAX_CONTACTS, "at most {MAX_CONTACTS} contacts");
        let mut w = Vec::with_capacity(nc * n);
        let mut m_inv_a = Vec::with_capacity(nc * n);
        for law in &laws {
            let mut a = vec![0.0; n];
            for &(j, c) in &law.form {
                a[j] += c;
            }
            w.extend(solve(&a));
            m_inv_a.extend(solve_mass(&a));
        }
        let mut s = vec![0.0; nc * nc];
        for i in 0..nc {
            for j in 0..nc {
                s[i * nc + j] = apply(&laws[i].form, &w[j * n..(j + 1) * n]);
            }
        }
        let d = laws.iter().map(|l| l.stiffness + a1 * l.damping).collect();
        let static_gap = laws.iter().map(|l| l.static_force / l.stiffness).collect();
        let spring: Vec<f64> = laws.iter().map(|l| l.static_force).collect();
        Self {
            events: vec![ContactEvents::default(); nc],
            spring_end: spring.clone(),
            m_inv_a,
            jump: vec![0.0; nc],
            jumped: false,
            laws,
            n,
            w,
            s,
            d,
            static_gap,
            open: 0,
            spring,
            base: vec![0.0; n],
        }
    }

    /// The contacts, tyres (axle order) then braces.
    pub fn laws(&self) -> &[ContactLaw] {
        &self.laws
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
    /// unilateral contacts; `c_hist = a1·u + a4·v + a5·a` is the damper history of the step,
    /// `road` the road `(r̄, dr̄/dt)` under each axle at its end.
    ///
    /// With `z_i = a_iᵀ·u'` and `e_i` the force contact `i` applies at the step's end less its
    /// linear (closed, bilateral) force, `u' = y + Σ w_i·e_i` and `z = a_Oᵀ·y + S·e(z)`, solved
    /// by Newton's method (exact in one pass where no contact switches; none at all where every
    /// contact stays closed, so that step is the linear one bit for bit). A contact closed at
    /// both ends has `e = 0`, one open at both `e = −F_lin`; one that opens or closes within the
    /// step applies the discrete gradient of its spring energy `V = ½k·max(0, δ)²` (see the
    /// module's documentation), with its damper on when it is closed at the end.
    pub fn correct(&mut self, u_next: &mut [f64], c_hist: &[f64], road: &[(f64, f64)]) {
        let n = self.n;
        let nc = self.laws.len();
        self.base.copy_from_slice(&u_next[..n]);
        // Per contact, on the stack: β_i, a_iᵀ·y, the road height ρ'_i.
        let mut beta = [0.0; MAX_CONTACTS];
        let mut zy = [0.0; MAX_CONTACTS];
        let mut rho = [0.0; MAX_CONTACTS];
        for (i, law) in self.laws.iter().enumerate() {
            let (height, rate) = Self::road_of(law, road);
            rho[i] = height;
            beta[i] = law.stiffness * height
                + law.damping * rate
                + law.static_force
                + law.damping * apply(&law.form, c_hist);
            zy[i] = apply(&law.form, &self.base);
        }
        let mut z = zy;
        let mut e = [0.0; MAX_CONTACTS];
        let mut de = [0.0; MAX_CONTACTS];
        let mut law_of = [Law::Closed; MAX_CONTACTS];
        // Each contact's spring force at `z` (kept up to date with it, so no loop recomputes it).
        let mut spring = [0.0; MAX_CONTACTS];
        for i in 0..nc {
            spring[i] = self.laws[i].spring(z[i], rho[i]);
        }
        let mut jac = [[0.0; MAX_CONTACTS]; MAX_CONTACTS];
        let mut active = [0usize; MAX_CONTACTS];
        for pass in 0..MAX_PASSES {
            // The first pass assumes that no contact switches (a linear solve from `y`, exact
            // when that holds, as it does in most steps); the next follow the laws at the iterate.
            // Only the contacts that are not closed, A, are coupled (a closed one has de = 0).
            let mut m = 0;
            let mut settled = true;
            let mut linear = true;
            for i in 0..nc {
                let start = self.spring_end[i];
                let actual = Law::of(start, spring[i]);
                let used = if pass == 0 {
                    Law::of(start, start)
                } else {
                    actual
                };
                law_of[i] = used;
                settled &= used == actual;
                if used == Law::Closed {
                    (e[i], de[i]) = (0.0, 0.0);
                } else {
                    let lin = beta[i] - self.d[i] * z[i];
                    (e[i], de[i]) =
                        used.excess(start, spring[i], lin, self.laws[i].stiffness, self.d[i]);
                    linear &= used == Law::Open;
                    active[m] = i;
                    m += 1;
                }
            }
            if m == 0 && settled {
                break;
            }
            // R = z − z_y − S·e and J = I − S·diag(de): Newton's step J_AA·Δ_A = −R_A, and a
            // closed contact follows, Δ_i = −R_i + Σ_{j∈A} S_ij·de_j·Δ_j.
            let mut residual = [0.0; MAX_CONTACTS];
            let mut converged = true;
            for i in 0..nc {
                let row = &self.s[i * nc..(i + 1) * nc];
                let mut r = z[i] - zy[i];
                for &j in &active[..m] {
                    r -= row[j] * e[j];
                }
                residual[i] = r;
                converged &= r.abs() <= 1e-13 * (z[i].abs() + self.static_gap[i]);
            }
            if converged && settled {
                break;
            }
            let mut rhs = [0.0; MAX_CONTACTS];
            for (r, &i) in active[..m].iter().enumerate() {
                let row = &self.s[i * nc..(i + 1) * nc];
                for (c, &j) in active[..m].iter().enumerate() {
                    jac[r][c] = -row[j] * de[j];
                }
                jac[r][r] += 1.0;
                rhs[r] = -residual[i];
            }
            solve_dense(&mut jac, &mut rhs, m);
            let mut step = [0.0; MAX_CONTACTS];
            for (r, &i) in active[..m].iter().enumerate() {
                step[i] = rhs[r];
            }
            // The new iterate; a pass whose laws are all linear solved its system exactly, so if
            // the laws at the new iterate are the ones it used, that is the answer (the usual
            // step ends here, after one solve).
            let mut same = true;
            for i in 0..nc {
                if law_of[i] == Law::Closed {
                    let row = &self.s[i * nc..(i + 1) * nc];
                    let mut d = -residual[i];
                    for &j in &active[..m] {
                        d += row[j] * de[j] * step[j];
                    }
                    step[i] = d;
                }
                z[i] += step[i];
                spring[i] = self.laws[i].spring(z[i], rho[i]);
                same &= Law::of(self.spring_end[i], spring[i]) == law_of[i];
            }
            if linear && same {
                break;
            }
        }
        // Each contact's excess at the solution, u' = y + Σ w_i·e_i, the open set, the start of
        // the next step, the jumps.
        let mut open = 0u32;
        self.jumped = false;
        for i in 0..nc {
            let start = self.spring_end[i];
            let excess = match law_of[i] {
                Law::Closed => 0.0,
                l => {
                    let lin = beta[i] - self.d[i] * z[i];
                    l.excess(start, spring[i], lin, self.laws[i].stiffness, self.d[i])
                        .0
                }
            };
            if excess != 0.0 {
                for (ui, wi) in u_next[..n].iter_mut().zip(&self.w[i * n..(i + 1) * n]) {
                    *ui += excess * wi;
                }
            }
            if spring[i] < 0.0 {
                open |= 1 << i;
            }
            self.jump[i] = law_of[i].jump(start, spring[i]);
            self.jumped |= self.jump[i] != 0.0;
            self.spring_end[i] = spring[i];
        }
        self.open = open;
    }

    /// The true force of each contact at the step's end less the one the step applied, N: the
    /// discrete gradient's virtual end force of a contact that switched, 0 for the others.
    pub fn jump(&self, i: usize) -> f64 {
        self.jump[i]
    }

    /// Makes the acceleration at the step's end the true one, `M·a = f` with each switched
    /// contact's true force instead of the virtual one its step applied (`a += Σ M⁻¹a_i·Δ_i`),
    /// so that the next step starts from the equation of motion and keeps its energy balance.
    pub fn fix_acceleration(&self, a: &mut [f64]) {
        if !self.jumped {
            return;
        }
        let n = self.n;
        for (i, &jump) in self.jump.iter().enumerate() {
            if jump != 0.0 {
                for (ai, mi) in a[..n].iter_mut().zip(&self.m_inv_a[i * n..(i + 1) * n]) {
                    *ai += jump * mi;
                }
            }
        }
    }

    /// Takes each contact's spring force now (N, negative when open) as the state the next step
    /// starts from, e.g. after the motion was replaced; opens the contacts whose spring pulls.
    pub fn set_spring_forces(&mut self, spring: &[f64]) {
        self.open = 0;
        for (i, &f) in spring.iter().enumerate() {
            self.spring_end[i] = f;
            if f < 0.0 {
                self.open |= 1 << i;
            }
        }
        self.spring.copy_from_slice(&self.spring_end);
        self.jump.fill(0.0);
        self.jumped = false;
    }

    /// Records the step that ended at `time` (of length `dt`), with each contact's total
    /// compression `total` (static + dynamic) there.
    pub fn record(&mut self, time: f64, dt: f64, total: &[f64]) {
        for (i, e) in self.events.iter_mut().enumerate() {
            let (before, now) = (self.spring[i], self.spring_end[i]);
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
                    let closed = crossing();
                    e.longest_open = e.longest_open.max(closed - t0);
                    e.landed_at = Some(closed);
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

/// How a contact's force over a step follows from its spring force at the step's start and end.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Law {
    /// Closed at both ends: the linear force.
    Closed,
    /// Open at both ends: no force.
    Open,
    /// Closed at the start, open at the end.
    Opening,
    /// Open at the start, closed at the end.
    Closing,
}

impl Law {
    /// Which, for spring force `start` at the step's start and `end` at its end (negative:
    /// open).
    fn of(start: f64, end: f64) -> Self {
        match (start < 0.0, end < 0.0) {
            (false, false) => Self::Closed,
            (true, true) => Self::Open,
            (false, true) => Self::Opening,
            (true, false) => Self::Closing,
        }
    }

    /// The discrete gradient's virtual spring force at the step's end, `2·F̄ − F_start` with
    /// `F̄ = (V(δ') − V(δ))/(δ' − δ)` written in spring forces `f = k·δ`, for a switching
    /// contact; and its derivative with respect to the end spring force.
    fn virtual_spring(self, start: f64, end: f64) -> (f64, f64) {
        match self {
            // F̄ = ½f²/(f − f'), F* = f·f'/(f − f').
            Self::Opening => {
                let gap = start - end;
                (start * end / gap, start * start / (gap * gap))
            }
            // F̄ = ½f'²/(f' − f), F* = f'²/(f' − f) (nothing pushed at the start).
            Self::Closing => {
                let gap = end - start;
                (end * end / gap, end * (end - 2.0 * start) / (gap * gap))
            }
            Self::Closed => (end, 1.0),
            Self::Open => (0.0, 0.0),
        }
    }

    /// `e`, the force applied at the step's end less the linear force `lin = β − d·z`, and its
    /// derivative with respect to `z = aᵀ·u'` (`∂f'/∂z = −k`, `∂lin/∂z = −d`), for spring
    /// forces `start` and `end`.
    fn excess(self, start: f64, end: f64, lin: f64, k: f64, d: f64) -> (f64, f64) {
        match self {
            Self::Closed => (0.0, 0.0),
            Self::Open => (-lin, d),
            // Open at the end: the virtual spring force alone, no damper.
            Self::Opening => {
                let (f, df) = self.virtual_spring(start, end);
                (f - lin, d - k * df)
            }
            // Closed at the end: the virtual spring force and the damper's linear force.
            Self::Closing => {
                let (f, df) = self.virtual_spring(start, end);
                (f - end, k * (1.0 - df))
            }
        }
    }

    /// The true spring force at the step's end less the virtual one applied.
    fn jump(self, start: f64, end: f64) -> f64 {
        match self {
            Self::Closed | Self::Open => 0.0,
            Self::Opening | Self::Closing => end.max(0.0) - self.virtual_spring(start, end).0,
        }
    }
}

/// Solves `a·x = b` in place (`b` becomes `x`) for the leading `m × m` block, by Gaussian
/// elimination with partial pivoting.
fn solve_dense(a: &mut [[f64; MAX_CONTACTS]; MAX_CONTACTS], b: &mut [f64; MAX_CONTACTS], m: usize) {
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        b.swap(col, pivot);
        let p = a[col][col];
        let pivot_row = a[col];
        for r in col + 1..m {
            let f = a[r][col] / p;
            for (qc, pc) in a[r][col..m].iter_mut().zip(&pivot_row[col..m]) {
                *qc -= f * pc;
            }
            b[r] -= f * b[col];
        }
    }
    for r in (0..m).rev() {
        let mut acc = b[r];
        for c in r + 1..m {
            acc -= a[r][c] * b[c];
        }
        b[r] = acc / a[r][r];
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    /// A rigid mass `m` (kg) on one unilateral spring-damper (`k` N/m, `c` N·s/m) under gravity
    /// `g`, stepped by average-acceleration Newmark about its static equilibrium as the
    /// simulation steps (`a3 = a4 = 1`, `a5 = 0`).
    struct OneMass {
        m: f64,
        c: f64,
        dt: f64,
        k_hat: f64,
        a0: f64,
        a1: f64,
        a2: f64,
        uni: Unilateral,
        u: f64,
        v: f64,
        a: f64,
    }

    impl OneMass {
        /// At equilibrium moving up at `v0`: the contact balances at rest, so the start's
        /// acceleration is that of the spring and damper.
        fn new(m: f64, g: f64, k: f64, c: f64, dt: f64, v0: f64) -> Self {
            let (a0, a1, a2) = (4.0 / (dt * dt), 2.0 / dt, 4.0 / dt);
            let k_hat = k + a0 * m + a1 * c;
            let law = ContactLaw {
                form: vec![(0, 1.0)],
                stiffness: k,
                damping: c,
                static_force: m * g,
                axle: None,
            };
            let uni = Unilateral::new(vec![law], 1, a1, |a| vec![a[0] / k_hat], |a| vec![a[0] / m]);
            Self {
                m,
                c,
                dt,
                k_hat,
                a0,
                a1,
                a2,
                uni,
                u: 0.0,
                v: v0,
                a: -c * v0 / m,
            }
        }

        fn step(&mut self) {
            let c_hist = [self.a1 * self.u + self.v];
            let inertia = self.a0 * self.u + self.a2 * self.v + self.a;
            let mut next = [(self.m * inertia + self.c * c_hist[0]) / self.k_hat];
            self.uni.correct(&mut next, &c_hist, &[]);
            let a_new = self.a0 * (next[0] - self.u) - self.a2 * self.v - self.a;
            self.v += self.dt / 2.0 * (self.a + a_new);
            self.u = next[0];
            let mut fixed = [a_new];
            self.uni.fix_acceleration(&mut fixed);
            self.a = fixed[0];
        }
    }

    /// A rigid mass resting on a unilateral spring-damper under gravity, from the upward
    /// velocity `v0`. Returns the contact's record and the velocities at each lift-off and
    /// landing (`(time, velocity, opening)`).
    fn bounce(
        k: f64,
        c: f64,
        v0: f64,
        dt: f64,
        steps: usize,
    ) -> (ContactEvents, Vec<(f64, f64, bool)>) {
        let (m, g) = (100.0, 9.81);
        let mut mass = OneMass::new(m, g, k, c, dt, v0);
        let mut changes = Vec::new();
        let mut was_open = false;
        for step in 1..=steps {
            mass.step();
            let (u, v, uni) = (mass.u, mass.v, &mut mass.uni);
            let t = step as f64 * dt;
            let open = uni.is_open(0);
            let spring = m * g - k * u;
            let total = if open { 0.0 } else { spring - c * v };
            uni.record(t, dt, &[total]);
            if open != was_open {
                changes.push((t, v, open));
                was_open = open;
            }
        }
        (mass.uni.events()[0], changes)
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
    /// `δ = mg/k`) after bounce upon bounce is the energy it started with: a switching step
    /// applies the discrete gradient of the spring's energy, so only the Newton solve's tolerance
    /// and round-off remain (measured 8.8e-9 of the total at 4000 steps a contact period;
    /// switching at step ends instead, 1.1e-6).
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
        let mut mass = OneMass::new(m, g, k, 0.0, dt, 2.0);
        let e0 = energy(mass.u, mass.v);
        let mut worst: f64 = 0.0;
        for step in 1..=400_000 {
            mass.step();
            let spring = m * g - k * mass.u;
            mass.uni.record(step as f64 * dt, dt, &[spring.max(0.0)]);
            worst = worst.max((energy(mass.u, mass.v) - e0).abs() / e0);
        }
        let uni = &mass.uni;
        assert!(uni.events()[0].lift_offs >= 3);
        assert!(worst < 1e-7, "largest energy error {worst:e} of the total");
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

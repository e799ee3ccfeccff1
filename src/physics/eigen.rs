//! Modal analysis: the undamped natural modes (`K·φ = ω²·M·φ`) and the complex modes of the
//! damped, non-proportionally damped system in state space, used by the spectral solver.

use faer::linalg::solvers::DenseSolveCore;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::error::ScenarioError;

/// Undamped natural modes, ascending.
#[derive(Clone, Debug)]
pub struct Modes {
    /// Natural angular frequencies `ω`, rad/s (a rigid-body mode gives 0).
    pub angular_frequencies: Vec<f64>,
    /// Mass-normalised mode shapes, one per column (`φᵀ·M·φ = 1`).
    pub shapes: DMatrix<f64>,
}

impl Modes {
    /// Natural frequencies, Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.angular_frequencies
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }
}

/// Solves `K·φ = ω²·M·φ` for symmetric `K` and symmetric positive definite `M` by reducing it
/// with the Cholesky factor of `M` to a symmetric standard problem.
pub fn undamped_modes(
    mass: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
) -> Result<Modes, ScenarioError> {
    let n = mass.nrows();
    let chol = mass
        .clone()
        .cholesky()
        .ok_or_else(|| ScenarioError::Numerical("mass matrix is not positive definite".into()))?;
    let l = chol.l();
    // A = L⁻¹ K L⁻ᵀ
    let x = l
        .solve_lower_triangular(stiffness)
        .ok_or_else(|| ScenarioError::Numerical("singular Cholesky factor".into()))?;
    let a = l
        .solve_lower_triangular(&x.transpose())
        .ok_or_else(|| ScenarioError::Numerical("singular Cholesky factor".into()))?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let lt = l.transpose();
    let mut shapes = DMatrix::zeros(n, n);
    let mut angular_frequencies = Vec::with_capacity(n);
    for (col, &i) in order.iter().enumerate() {
        angular_frequencies.push(eig.eigenvalues[i].max(0.0).sqrt());
        let y: DVector<f64> = eig.eigenvectors.column(i).into_owned();
        let phi = lt
            .solve_upper_triangular(&y)
            .ok_or_else(|| ScenarioError::Numerical("singular Cholesky factor".into()))?;
        shapes.set_column(col, &phi);
    }
    Ok(Modes {
        angular_frequencies,
        shapes,
    })
}

/// Complex modes of `M·z̈ + C·ż + K·z = f` in the state space `x = [z; ż]`,
/// `ẋ = A·x + [0; M⁻¹f]`, `A = [0, I; −M⁻¹K, −M⁻¹C]`, diagonalised as `A = V·Λ·V⁻¹`.
#[derive(Clone, Debug)]
pub struct ComplexModes {
    /// Eigenvalues `λk` of `A` (`Re λ < 0` for a damped, grounded system), 1/s.
    pub eigenvalues: Vec<Complex64>,
    /// Displacement part of each right eigenvector, `φk = V[0..n, k]`, column-major `n × 2n`.
    pub shapes: Vec<Complex64>,
    /// Rows of `V⁻¹` applied to `[0; M⁻¹]`: for DOF `j`, `left[k·n + j]` is the modal load of
    /// mode `k` per unit force on DOF `j`.
    pub modal_loads: Vec<Complex64>,
    /// Number of DOFs `n`.
    pub dofs: usize,
}

impl ComplexModes {
    /// Decomposes the damped system.
    pub fn new(
        mass: &DMatrix<f64>,
        damping: &DMatrix<f64>,
        stiffness: &DMatrix<f64>,
    ) -> Result<Self, ScenarioError> {
        let n = mass.nrows();
        let m_inv = mass
            .clone()
            .cholesky()
            .ok_or_else(|| ScenarioError::Numerical("mass matrix is not positive definite".into()))?
            .inverse();
        let mk = &m_inv * stiffness;
        let mc = &m_inv * damping;
        let a = faer::Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => f64::from(u8::from(j - n == i)),
            (false, true) => -mk[(i - n, j)],
            (false, false) => -mc[(i - n, j - n)],
        });
        let eig = a
            .eigen()
            .map_err(|e| ScenarioError::Numerical(format!("eigen-decomposition failed: {e:?}")))?;
        let s = eig.S();
        let u = eig.U();
        let m = 2 * n;
        let eigenvalues: Vec<Complex64> = (0..m)
            .map(|k| {
                let z = s[k];
                Complex64::new(z.re, z.im)
            })
            .collect();
        let v = faer::Mat::<faer::c64>::from_fn(m, m, |i, j| u[(i, j)]);
        let v_inv = v.partial_piv_lu().inverse();
        let mut shapes = vec![Complex64::new(0.0, 0.0); n * m];
        for k in 0..m {
            for i in 0..n {
                let z = v[(i, k)];
                shapes[k * n + i] = Complex64::new(z.re, z.im);
            }
        }
        // modal load of mode k per unit force on DOF j: Σ_i V⁻¹[k, n+i]·M⁻¹[i, j]
        let mut modal_loads = vec![Complex64::new(0.0, 0.0); m * n];
        for k in 0..m {
            for j in 0..n {
                let mut acc = Complex64::new(0.0, 0.0);
                for i in 0..n {
                    let z = v_inv[(k, n + i)];
                    acc += Complex64::new(z.re, z.im) * m_inv[(i, j)];
                }
                modal_loads[k * n + j] = acc;
            }
        }
        // A badly conditioned eigenvector matrix means nearly defective modes: the modal sum
        // would be inaccurate, so say so instead of returning noise.
        let vs = faer::Mat::<faer::c64>::from_fn(m, m, |i, k| v[(i, k)] * s[k]);
        let reproduced = &vs * &v_inv;
        let mut residual = 0.0f64;
        let mut norm = 0.0f64;
        for j in 0..m {
            for i in 0..m {
                let (z, aij) = (reproduced[(i, j)], a[(i, j)]);
                // Comparisons, not f64::max: a NaN stays in `residual` (f64::max would drop
                // it), and in wasm f64::max is a library call.
                for e in [(z.re - aij).abs(), z.im.abs()] {
                    if e > residual || e.is_nan() {
                        residual = e;
                    }
                }
                if aij.abs() > norm {
                    norm = aij.abs();
                }
            }
        }
        if residual.is_nan() || residual > 1e-8 * norm {
            return Err(ScenarioError::Numerical(format!(
                "the damped modes do not reproduce the system (relative residual {:.1e}); the \
                 system is nearly defective",
                residual / norm
            )));
        }
        Ok(Self {
            eigenvalues,
            shapes,
            modal_loads,
            dofs: n,
        })
    }

    /// Damped natural frequency `|Im λ|/2π` (Hz) and damping ratio `−Re λ/|λ|` of each
    /// oscillating mode (one of each conjugate pair), ascending.
    pub fn damped_frequencies(&self) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = self
            .eigenvalues
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| (l.im / (2.0 * std::f64::consts::PI), -l.re / l.norm()))
            .collect();
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }
}

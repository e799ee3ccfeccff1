//! The package: a free-free Euler-Bernoulli beam of equal Hermite-cubic elements.
//!
//! Nodal unknowns are `[w0, φ0, w1, φ1, …, w_nel, φ_nel]` (deflection in m, positive up; rotation
//! `φ = dw/dx` in rad). Element matrices are the classical ones:
//! stiffness `EI/l³·[12, 6l, −12, 6l; …]`, consistent mass `ρA·l/420·[156, 22l, 54, −13l; …]`.

use nalgebra::{DMatrix, DVector};

use crate::physics::scenario::BeamParams;

/// A discretised beam: element length and the global mass and stiffness matrices.
#[derive(Clone, Debug)]
pub struct Beam {
    /// Beam length `L`, m.
    pub length: f64,
    /// Flexural rigidity `EI`, N·m².
    pub flexural_rigidity: f64,
    /// Mass per unit length `ρA`, kg/m.
    pub mass_per_length: f64,
    /// Number of elements.
    pub elements: usize,
}

/// The four Hermite shape functions and their derivatives at one point of an element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeFunctions {
    /// Index of the first beam DOF of the element (`2·e`).
    pub first_dof: usize,
    /// `N1..N4` (paper Eq. 4), dimensionless for `N1, N3`, m for `N2, N4`.
    pub value: [f64; 4],
    /// `dN/dx`.
    pub slope: [f64; 4],
    /// `d²N/dx²`.
    pub curvature: [f64; 4],
}

impl Beam {
    /// The beam of a scenario.
    pub fn new(p: &BeamParams) -> Self {
        Self {
            length: p.length,
            flexural_rigidity: p.flexural_rigidity,
            mass_per_length: p.mass_per_length,
            elements: p.elements,
        }
    }

    /// Element length `l = L / nel`, m.
    pub fn element_length(&self) -> f64 {
        self.length / self.elements as f64
    }

    /// Number of beam DOFs, `2·(nel + 1)`.
    pub fn dofs(&self) -> usize {
        2 * (self.elements + 1)
    }

    /// Total mass `ρA·L`, kg.
    pub fn mass(&self) -> f64 {
        self.mass_per_length * self.length
    }

    /// Element stiffness matrix, N/m (and N·m/rad, N·m).
    pub fn element_stiffness(&self) -> [[f64; 4]; 4] {
        let l = self.element_length();
        let k = self.flexural_rigidity / (l * l * l);
        let l2 = l * l;
        [
            [12.0 * k, 6.0 * l * k, -12.0 * k, 6.0 * l * k],
            [6.0 * l * k, 4.0 * l2 * k, -6.0 * l * k, 2.0 * l2 * k],
            [-12.0 * k, -6.0 * l * k, 12.0 * k, -6.0 * l * k],
            [6.0 * l * k, 2.0 * l2 * k, -6.0 * l * k, 4.0 * l2 * k],
        ]
    }

    /// Element consistent mass matrix, kg (and kg·m, kg·m²).
    pub fn element_mass(&self) -> [[f64; 4]; 4] {
        let l = self.element_length();
        let m = self.mass_per_length * l / 420.0;
        let l2 = l * l;
        [
            [156.0 * m, 22.0 * l * m, 54.0 * m, -13.0 * l * m],
            [22.0 * l * m, 4.0 * l2 * m, 13.0 * l * m, -3.0 * l2 * m],
            [54.0 * m, 13.0 * l * m, 156.0 * m, -22.0 * l * m],
            [-13.0 * l * m, -3.0 * l2 * m, -22.0 * l * m, 4.0 * l2 * m],
        ]
    }

    /// Global stiffness of the free-free beam (`dofs × dofs`).
    pub fn stiffness(&self) -> DMatrix<f64> {
        self.assemble(&self.element_stiffness())
    }

    /// Global consistent mass of the beam (`dofs × dofs`).
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        self.assemble(&self.element_mass())
    }

    fn assemble(&self, element: &[[f64; 4]; 4]) -> DMatrix<f64> {
        let n = self.dofs();
        let mut global = DMatrix::zeros(n, n);
        for e in 0..self.elements {
            let o = 2 * e;
            for (i, row) in element.iter().enumerate() {
                for (j, value) in row.iter().enumerate() {
                    global[(o + i, o + j)] += value;
                }
            }
        }
        global
    }

    /// Consistent nodal loads of the beam's own weight (`−ρA·g` per metre), N and N·m.
    pub fn weight_load(&self, gravity: f64) -> DVector<f64> {
        let l = self.element_length();
        let q = -self.mass_per_length * gravity;
        let mut f = DVector::zeros(self.dofs());
        for e in 0..self.elements {
            let o = 2 * e;
            f[o] += q * l / 2.0;
            f[o + 1] += q * l * l / 12.0;
            f[o + 2] += q * l / 2.0;
            f[o + 3] -= q * l * l / 12.0;
        }
        f
    }

    /// Shape functions of the element holding `x` (m from the left end, clamped to the beam).
    pub fn shape_functions(&self, x: f64) -> ShapeFunctions {
        let l = self.element_length();
        let x = x.clamp(0.0, self.length);
        // The right end belongs to the last element.
        let e = ((x / l).floor() as usize).min(self.elements - 1);
        let xi = (x - e as f64 * l) / l;
        let (xi2, xi3) = (xi * xi, xi * xi * xi);
        ShapeFunctions {
            first_dof: 2 * e,
            value: [
                1.0 - 3.0 * xi2 + 2.0 * xi3,
                l * (xi - 2.0 * xi2 + xi3),
                3.0 * xi2 - 2.0 * xi3,
                l * (xi3 - xi2),
            ],
            slope: [
                (-6.0 * xi + 6.0 * xi2) / l,
                1.0 - 4.0 * xi + 3.0 * xi2,
                (6.0 * xi - 6.0 * xi2) / l,
                3.0 * xi2 - 2.0 * xi,
            ],
            curvature: [
                (-6.0 + 12.0 * xi) / (l * l),
                (-4.0 + 6.0 * xi) / l,
                (6.0 - 12.0 * xi) / (l * l),
                (6.0 * xi - 2.0) / l,
            ],
        }
    }

    /// Deflection `w(x)` from the beam's nodal values (the first `dofs` entries of `z`), m.
    pub fn deflection(&self, z: &[f64], x: f64) -> f64 {
        let s = self.shape_functions(x);
        (0..4).map(|i| s.value[i] * z[s.first_dof + i]).sum()
    }

    /// Bending moment `EI·w''(x)`, N·m.
    pub fn bending_moment(&self, z: &[f64], x: f64) -> f64 {
        let s = self.shape_functions(x);
        self.flexural_rigidity
            * (0..4)
                .map(|i| s.curvature[i] * z[s.first_dof + i])
                .sum::<f64>()
    }
}

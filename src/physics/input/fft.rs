//! rustfft with twiddle factors that are the same bits on every platform.
//!
//! rustfft's scalar code is plain IEEE arithmetic, so its output is a pure function of its input
//! and its twiddle factors. The twiddles, though, come from the platform's `cos`/`sin` (glibc
//! natively, the musl-derived libm in wasm), which differ in the last bit for a few per cent of
//! the angles. rustfft converts every twiddle with `FromPrimitive::from_f64`, so this module runs
//! it on [`PortableF64`], an `f64` whose `from_f64` recognises a cosine or sine of a dyadic
//! angle `2π·j/2^22` (every twiddle of a power-of-two length up to 2^22 is one) and returns
//! libm's cosine of that angle instead: a pure-Rust function, the same bits everywhere, and at
//! least as accurate as the platform's. Any other value passes through unchanged (rustfft
//! converts no other constant for these lengths but `√½`, which is a twiddle too).

use std::cell::RefCell;
use std::f64::consts::PI;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

use num_complex::Complex;
use num_traits::{FromPrimitive, Num, One, Signed, Zero};

/// `log2` of the finest angle grid: twiddles of every power-of-two length up to `2^GRID_BITS`
/// lie on it.
const GRID_BITS: i32 = 22;

/// How far (absolute) a value may be from a grid cosine to count as that twiddle.
const TOLERANCE: f64 = 16.0 * f64::EPSILON;

/// An `f64` for rustfft whose conversion from `f64` makes twiddle factors portable.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
#[repr(transparent)]
pub struct PortableF64(pub f64);

thread_local! {
    /// The grid cosines of the length [`InverseFft::new`] is planning: a twiddle's snap is then a
    /// table look-up, not a `cos` each (rustfft converts some 5·10⁶ values planning 2^22 points).
    static PLANNING: RefCell<Option<GridCosines>> = const { RefCell::new(None) };
}

/// `cos(2π·j/n)` for `j = 0..=n/4`, by libm: the values [`exact_twiddle`] snaps to for the
/// twiddles of length `n`. `2π/n` is `2π/2^GRID_BITS` times a power of two, so `(2π/n)·j` is
/// the same double as `(2π/2^GRID_BITS)·j'` for the same angle, and so is its cosine.
struct GridCosines {
    step: f64,
    cosines: Vec<f64>,
}

impl GridCosines {
    fn new(n: usize) -> Self {
        let step = 2.0 * PI / n as f64;
        let cosines = (0..=n / 4).map(|j| libm::cos(step * j as f64)).collect();
        Self { step, cosines }
    }

    /// The grid cosine `a` (in `(0, 1]`) is, if it is one of this length's.
    fn snap(&self, a: f64) -> Option<f64> {
        // The index only needs `acos` to well within half a grid step (7.5e-7 rad at 2^22
        // points): Hastings' polynomial (Abramowitz & Stegun 4.4.46, |error| ≤ 2.2e-8 rad) does,
        // at a fraction of libm's cost; the table check below catches any miss, which then takes
        // the exact path. A positive value's `as` cast after `+ 0.5` is its rounding.
        let j = (hastings_acos(a) / self.step + 0.5) as usize;
        let c = *self.cosines.get(j)?;
        ((c - a).abs() <= TOLERANCE).then_some(c)
    }
}

/// `acos(a)` for `a` in `[0, 1]` to within 2.2e-8 rad (Abramowitz & Stegun 4.4.46 give 2e-8;
/// its ten-digit coefficients reach 2.18e-8).
fn hastings_acos(a: f64) -> f64 {
    const C: [f64; 8] = [
        1.570_796_305_0,
        -0.214_598_801_6,
        0.088_978_987_4,
        -0.050_174_304_6,
        0.030_891_881_0,
        -0.017_088_125_6,
        0.006_670_090_1,
        -0.001_262_491_1,
    ];
    let poly = C.iter().rev().fold(0.0, |acc, &c| acc * a + c);
    (1.0 - a).sqrt() * poly
}

/// The portable value of `x` if it is (to within `TOLERANCE`) the cosine or sine of a twiddle
/// angle, else `x`: the planning length's table when there is one, else [`exact_twiddle`]
/// (both give the same bits for a twiddle of that length).
fn portable_twiddle(x: f64) -> f64 {
    let a = x.abs();
    if !(a > 0.0 && a <= 1.0) {
        return x;
    }
    match PLANNING.with_borrow(|grid| grid.as_ref().and_then(|g| g.snap(a))) {
        Some(c) => c.copysign(x),
        None => exact_twiddle(x),
    }
}

/// The portable value of `x` if it is (to within `TOLERANCE`) the cosine or sine of `2π·j/2^GRID_BITS`
/// for an integer `j`, else `x`.
fn exact_twiddle(x: f64) -> f64 {
    let a = x.abs();
    if !(a > 0.0 && a <= 1.0) {
        return x;
    }
    // Every |cos| or |sin| of a grid angle is |cos| of a first-quadrant grid angle; recover its
    // index. acos is ill-conditioned near 1, but even there an ulp of `a` moves the angle by far
    // less than half a grid step (1.5e-6 rad), so the rounded index does not depend on the
    // platform's last bit.
    let step = 2.0 * PI / f64::from(1 << GRID_BITS);
    let j = (libm::acos(a) / step).round();
    let portable = libm::cos(step * j);
    // The tolerance is absolute: rustfft's angle `−2π/N·k` is itself rounded, by up to about
    // |angle|·ε, so its cosine can be off by a few 1e-16 even where the cosine is small.
    if (portable - a).abs() <= TOLERANCE {
        portable.copysign(x)
    } else {
        x
    }
}

/// An inverse FFT (unnormalised, `x_n = Σ X_k·e^{+2πikn/N}`) of one power-of-two length, the
/// same bits natively and in wasm. Planning computes the twiddles, so plan once per length.
pub struct InverseFft {
    fft: std::sync::Arc<dyn rustfft::Fft<PortableF64>>,
}

impl InverseFft {
    /// Plans the transform of length `n`, a power of two up to 2^22.
    pub fn new(n: usize) -> Self {
        assert!(
            n.is_power_of_two() && n.trailing_zeros() <= GRID_BITS as u32,
            "portable FFT length must be a power of two up to 2^{GRID_BITS}"
        );
        PLANNING.set(Some(GridCosines::new(n)));
        let fft = rustfft::FftPlanner::<PortableF64>::new().plan_fft_inverse(n);
        PLANNING.set(None);
        Self { fft }
    }

    /// The transform of `spectrum` (of the planned length), in the portable number type.
    ///
    /// Out of place, leaving `spectrum` as it is: the in-place transform would need a scratch
    /// buffer as long as the signal (64 MB at 2^22 points) and copy it back, for the same
    /// arithmetic in the same order, so the same bits.
    pub fn transform(&self, spectrum: &[Complex<PortableF64>]) -> Vec<Complex<PortableF64>> {
        assert_eq!(
            spectrum.len(),
            self.fft.len(),
            "spectrum length is not the planned length"
        );
        let zero = Complex::new(PortableF64(0.0), PortableF64(0.0));
        let mut signal = vec![zero; spectrum.len()];
        let mut scratch = vec![zero; self.fft.get_immutable_scratch_len()];
        self.fft
            .process_immutable_with_scratch(spectrum, &mut signal, &mut scratch);
        signal
    }

    /// Transforms `buffer` (of the planned length) in place (the tests' form; the road builds
    /// its spectra in the portable type and calls [`InverseFft::transform`]).
    #[cfg(test)]
    pub fn process(&self, buffer: &mut [num_complex::Complex64]) {
        assert_eq!(
            buffer.len(),
            self.fft.len(),
            "buffer length is not the planned length"
        );
        let mut data: Vec<Complex<PortableF64>> = buffer
            .iter()
            .map(|c| Complex::new(PortableF64(c.re), PortableF64(c.im)))
            .collect();
        self.fft.process(&mut data);
        for (out, c) in buffer.iter_mut().zip(&data) {
            *out = num_complex::Complex64::new(c.re.0, c.im.0);
        }
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident $assign_trait:ident $assign_method:ident $op:tt),*) => {$(
        impl $trait for PortableF64 {
            type Output = Self;
            #[inline]
            fn $method(self, rhs: Self) -> Self {
                Self(self.0 $op rhs.0)
            }
        }
        impl $assign_trait for PortableF64 {
            #[inline]
            fn $assign_method(&mut self, rhs: Self) {
                self.0 = self.0 $op rhs.0;
            }
        }
    )*};
}

binary_ops!(
    Add add AddAssign add_assign +,
    Sub sub SubAssign sub_assign -,
    Mul mul MulAssign mul_assign *,
    Div div DivAssign div_assign /,
    Rem rem RemAssign rem_assign %
);

impl Neg for PortableF64 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self(-self.0)
    }
}

impl Zero for PortableF64 {
    fn zero() -> Self {
        Self(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

impl One for PortableF64 {
    fn one() -> Self {
        Self(1.0)
    }
}

impl Num for PortableF64 {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Self)
    }
}

impl Signed for PortableF64 {
    fn abs(&self) -> Self {
        Self(self.0.abs())
    }
    fn abs_sub(&self, other: &Self) -> Self {
        Self((self.0 - other.0).max(0.0))
    }
    fn signum(&self) -> Self {
        Self(self.0.signum())
    }
    fn is_positive(&self) -> bool {
        self.0 > 0.0
    }
    fn is_negative(&self) -> bool {
        self.0 < 0.0
    }
}

impl FromPrimitive for PortableF64 {
    fn from_i64(n: i64) -> Option<Self> {
        Some(Self(n as f64))
    }
    fn from_u64(n: u64) -> Option<Self> {
        Some(Self(n as f64))
    }
    fn from_f64(n: f64) -> Option<Self> {
        Some(Self(portable_twiddle(n)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    /// `cos` and `sin` of `−2π·k/n` from a first-quadrant angle, where libm is accurate to an
    /// ulp and the angle's rounding error is smallest.
    fn reduced_cos_sin(k: usize, n: usize) -> (f64, f64) {
        let quarter = n / 4;
        let k = k % n;
        let first = |m: usize| libm::cos(2.0 * PI * m as f64 / n as f64);
        // cos(2πk/n) and sin(2πk/n) by quadrant; sin(−θ) = −sin θ.
        let (c, s) = if n < 4 {
            (if k == 0 { 1.0 } else { -1.0 }, 0.0)
        } else {
            match (k / quarter, k % quarter) {
                (0, r) => (first(r), first(quarter - r)),
                (1, r) => (-first(quarter - r), first(r)),
                (2, r) => (-first(r), -first(quarter - r)),
                (_, r) => (first(quarter - r), -first(r)),
            }
        };
        (c, -s)
    }

    /// Every cosine and sine of every angle rustfft uses for lengths 2^1..2^16 snaps to the
    /// cosine of the same exact first-quadrant angle.
    #[test]
    fn twiddles_snap_to_libm_values() {
        for bits in 1..=16 {
            let n = 1usize << bits;
            for k in 0..n {
                let angle = -2.0 * PI / n as f64 * k as f64;
                for (x, reference) in [
                    (angle.cos(), libm::cos(angle)),
                    (angle.sin(), libm::sin(angle)),
                ] {
                    let snapped = portable_twiddle(x);
                    // Snapped means moved onto the grid cosine, which is at least as accurate.
                    let exact = reduced_cos_sin(k, n);
                    let truth = if x == angle.cos() { exact.0 } else { exact.1 };
                    assert!(
                        (snapped - truth).abs() <= f64::EPSILON,
                        "n {n} k {k}: {x} -> {snapped}"
                    );
                    // And the snap is a function of the exact value: libm's own result for the
                    // same angle snaps to the same bits.
                    assert_eq!(snapped.to_bits(), portable_twiddle(reference).to_bits());
                }
            }
        }
    }

    /// The table planning uses gives the plan the same twiddles, so the same bits, as snapping
    /// each value on its own: against a plan made with no table (and run in place).
    #[test]
    fn the_planning_table_changes_no_bit() {
        for bits in [3, 10, 16] {
            let n = 1usize << bits;
            let spectrum: Vec<Complex<PortableF64>> = (0..n)
                .map(|k| {
                    let c = Complex64::from_polar(1.0, (k as f64 * 0.37).sin() * 3.0);
                    Complex::new(PortableF64(c.re), PortableF64(c.im))
                })
                .collect();
            let tabled = InverseFft::new(n).transform(&spectrum);
            let mut untabled = spectrum;
            assert!(PLANNING.with_borrow(Option::is_none));
            rustfft::FftPlanner::<PortableF64>::new()
                .plan_fft_inverse(n)
                .process(&mut untabled);
            for (a, b) in tabled.iter().zip(&untabled) {
                assert_eq!(a.re.0.to_bits(), b.re.0.to_bits(), "length {n}");
                assert_eq!(a.im.0.to_bits(), b.im.0.to_bits(), "length {n}");
            }
        }
    }

    /// The table snaps exactly the values the exact path snaps, at the grid's own angles.
    #[test]
    fn the_table_snaps_as_the_exact_path_does() {
        let n = 1 << 12;
        let grid = GridCosines::new(n);
        for k in 0..n {
            let angle = -2.0 * PI / n as f64 * k as f64;
            for x in [angle.cos(), angle.sin()] {
                let a = x.abs();
                if a > 0.0 && a <= 1.0 {
                    let tabled = grid.snap(a).map(|c| c.copysign(x));
                    assert_eq!(tabled.map(f64::to_bits), Some(exact_twiddle(x).to_bits()));
                }
            }
        }
    }

    /// Hastings' `acos` is within 2.2e-8 rad of libm's over `[0, 1]`: far inside the half grid
    /// step (7.5e-7 rad at 2^22 points) the table's index needs.
    #[test]
    fn hastings_acos_is_within_its_bound() {
        let worst = (0..=100_000)
            .map(|i| {
                let a = f64::from(i) / 100_000.0;
                (hastings_acos(a) - libm::acos(a)).abs()
            })
            .fold(0.0, f64::max);
        assert!(worst <= 2.2e-8, "largest error {worst:e}");
    }

    /// Values that are not twiddles pass through (the grid cosines nearest 0.5 or 0.3 are some
    /// 1e-6 away, far beyond the tolerance).
    #[test]
    fn other_values_are_unchanged() {
        for x in [
            0.0,
            0.5,
            -0.3,
            0.123_456_789,
            1.5,
            -2.0,
            f64::INFINITY,
            f64::NAN,
        ] {
            let y = portable_twiddle(x);
            assert!(
                y.to_bits() == x.to_bits() || (x.is_nan() && y.is_nan()),
                "{x} -> {y}"
            );
        }
    }

    /// The transform is the inverse DFT: against a direct sum on a small length.
    #[test]
    fn inverse_matches_the_direct_sum() {
        let n = 64;
        let spectrum: Vec<Complex64> = (0..n)
            .map(|k| Complex64::new((k as f64 * 0.37).sin(), (k as f64 * 0.91).cos()))
            .collect();
        let mut fast = spectrum.clone();
        InverseFft::new(n).process(&mut fast);
        for (m, y) in fast.iter().enumerate() {
            let direct: Complex64 = spectrum
                .iter()
                .enumerate()
                .map(|(k, x)| x * Complex64::from_polar(1.0, 2.0 * PI * (k * m) as f64 / n as f64))
                .sum();
            assert!((y - direct).norm() < 1e-12, "sample {m}: {y} vs {direct}");
        }
    }

    /// As accurate as rustfft on plain `f64`: the two differ only by round-off (at 2^16 points,
    /// on a spectrum of unit-modulus coefficients).
    #[test]
    fn as_accurate_as_the_platform_twiddles() {
        let n = 1 << 16;
        let spectrum: Vec<Complex64> = (0..n)
            .map(|k| Complex64::from_polar(1.0, libm::sin(k as f64 * 0.7) * 3.0))
            .collect();
        let mut portable = spectrum.clone();
        InverseFft::new(n).process(&mut portable);
        let mut plain = spectrum;
        rustfft::FftPlanner::<f64>::new()
            .plan_fft_inverse(n)
            .process(&mut plain);
        let scale = (n as f64).sqrt();
        let worst = portable
            .iter()
            .zip(&plain)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        assert!(worst < 1e-12 * scale, "largest difference {worst}");
    }
}

//! The Newmark step's gain `G = K̂⁻¹·[M | C | e_1 | … | e_na]`, stored for a fast product with
//! a vector: the one dense product of every step.
//!
//! The product runs in the widest SIMD the processor has (AVX2 here, chosen at run time by
//! `pulp`, the crate faer already brings), and each output's sum is still taken column by
//! column, one multiply and one add at a time: no fused multiply-add, no reassociation. So the
//! bits are those of the plain scalar loop on every machine and in wasm, and only the speed
//! depends on the processor.

use nalgebra::DMatrix;

/// Rows of a gain block: a multiple of the widest vector (8 doubles in AVX-512).
const BLOCK: usize = 8;

/// Blocks the product runs side by side (32 rows: 8 AVX2 registers of accumulators).
const GROUP: usize = 4;

/// A dense `rows × cols` matrix stored for a fast product with a vector: rows padded to whole
/// blocks of `BLOCK` and taken up to `GROUP` blocks at a time, each group column-major and
/// contiguous. The product is then, per group, a stream of whole-column multiply-adds into up
/// to 32 accumulators held in registers. Several blocks side by side matter more than the
/// vector width: each accumulator's sum is a chain of dependent adds (four cycles each), and
/// only enough independent chains keep the adder busy.
#[derive(Clone, Debug)]
pub(crate) struct GainBlocks {
    rows: usize,
    cols: usize,
    /// Each group's blocks; group `g`'s column `j`, row `r` (in the group) at
    /// `start_g + j·8·blocks_g + r`.
    groups: Vec<usize>,
    data: Vec<f64>,
    /// The processor's SIMD level, found once.
    arch: pulp::Arch,
}

/// One product `out = G·x`, as an operation `pulp` runs with the processor's SIMD enabled (the
/// step runs the whole step so; the tests run the product alone).
#[cfg(test)]
struct Product<'a> {
    gain: &'a GainBlocks,
    x: &'a [f64],
    out: &'a mut [f64],
}

#[cfg(test)]
impl pulp::WithSimd for Product<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        self.gain.apply_in(simd, self.x, self.out);
    }
}

/// `out = G·x` for one group of rows stored column-major in `data`, `V` vectors of `S` a
/// column: each output's sum taken over the columns in order, one multiply and one add at a
/// time (lane by lane, what the scalar loop does).
#[inline(always)]
fn group_product<S: pulp::Simd, const V: usize>(simd: S, data: &[f64], x: &[f64], out: &mut [f64]) {
    let rows = V * S::F64_LANES;
    let mut acc = [simd.splat_f64s(0.0); V];
    for (column, &xj) in data.chunks_exact(rows).zip(x) {
        let (column, _) = S::as_simd_f64s(column);
        // A fixed-size view, so that the loop unrolls and the accumulators stay in registers.
        let Some(column) = column.first_chunk::<V>() else {
            return;
        };
        let xj = simd.splat_f64s(xj);
        for v in 0..V {
            acc[v] = simd.add_f64s(acc[v], simd.mul_f64s(column[v], xj));
        }
    }
    let (out, _) = S::as_mut_simd_f64s(out);
    out.copy_from_slice(&acc);
}

impl GainBlocks {
    pub(crate) fn new(m: &DMatrix<f64>) -> Self {
        let (rows, cols) = m.shape();
        let blocks = rows.div_ceil(BLOCK);
        let groups: Vec<usize> = (0..blocks)
            .step_by(GROUP)
            .map(|b| GROUP.min(blocks - b))
            .collect();
        let mut data = Vec::with_capacity(blocks * BLOCK * cols);
        let mut first = 0;
        for &g in &groups {
            for j in 0..cols {
                for r in first..first + g * BLOCK {
                    data.push(if r < rows { m[(r, j)] } else { 0.0 });
                }
            }
            first += g * BLOCK;
        }
        Self {
            rows,
            cols,
            groups,
            data,
            arch: pulp::Arch::new(),
        }
    }

    /// Rows rounded up to whole blocks: the length `apply` writes.
    pub(crate) fn padded_rows(&self) -> usize {
        self.rows.div_ceil(BLOCK) * BLOCK
    }

    /// The processor's SIMD level, for a caller that runs more than the product in it.
    pub(crate) fn arch(&self) -> pulp::Arch {
        self.arch
    }

    /// `out = self · x`, with `x.len() == cols` and `out.len() == padded_rows()`; the padded
    /// rows come out 0.
    #[cfg(test)]
    pub(crate) fn apply(&self, x: &[f64], out: &mut [f64]) {
        self.arch.dispatch(Product { gain: self, x, out });
    }

    /// [`GainBlocks::apply`] in the vectors of `simd` (a caller already running at the
    /// processor's SIMD level passes its own).
    #[inline(always)]
    pub(crate) fn apply_in<S: pulp::Simd>(&self, simd: S, x: &[f64], out: &mut [f64]) {
        assert_eq!(x.len(), self.cols);
        assert_eq!(out.len(), self.padded_rows());
        let (mut data, mut out) = (&self.data[..], out);
        for &g in &self.groups {
            let rows = g * BLOCK;
            let (here, rest) = data.split_at(rows * self.cols);
            let (into, later) = out.split_at_mut(rows);
            // Vectors a column: a group is 8, 16, 24 or 32 rows, a vector 1, 2, 4 or 8 lanes.
            match rows / S::F64_LANES {
                1 => group_product::<S, 1>(simd, here, x, into),
                2 => group_product::<S, 2>(simd, here, x, into),
                3 => group_product::<S, 3>(simd, here, x, into),
                4 => group_product::<S, 4>(simd, here, x, into),
                6 => group_product::<S, 6>(simd, here, x, into),
                8 => group_product::<S, 8>(simd, here, x, into),
                12 => group_product::<S, 12>(simd, here, x, into),
                16 => group_product::<S, 16>(simd, here, x, into),
                24 => group_product::<S, 24>(simd, here, x, into),
                _ => group_product::<S, 32>(simd, here, x, into),
            }
            (data, out) = (rest, later);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    /// The blocked product equals nalgebra's for every row count around the block size,
    /// with the padded rows left at zero; and the product at this processor's SIMD level and
    /// at none has the plain scalar loop's bits.
    #[test]
    fn gain_blocks_multiply_like_the_dense_matrix() {
        for rows in (1..=3 * BLOCK + 1).chain([GROUP * BLOCK + 5, 2 * GROUP * BLOCK]) {
            let cols = rows + 3;
            let m = DMatrix::from_fn(rows, cols, |i, j| {
                (((i * 7 + j * 13) % 11) as f64 - 5.0) / 3.0 + 1e-3 * (i as f64).sin()
            });
            let x = DVector::from_fn(cols, |j, _| 0.5 + (j as f64 * 0.37).cos());
            let g = GainBlocks::new(&m);
            let mut out = vec![f64::NAN; g.padded_rows()];
            g.apply(x.as_slice(), &mut out);
            let expected = &m * &x;
            for i in 0..rows {
                assert!((out[i] - expected[i]).abs() <= 1e-12 * expected[i].abs().max(1.0));
            }
            assert!(out[rows..].iter().all(|&y| y == 0.0));
            // The plain loop of one block at a time, as the gain was applied before the
            // blocks ran side by side: the same bits.
            let mut plain = vec![0.0; g.padded_rows()];
            for (i, p) in plain.iter_mut().enumerate().take(rows) {
                let mut acc = 0.0;
                for j in 0..cols {
                    acc += m[(i, j)] * x[j];
                }
                *p = acc;
            }
            let bits = |v: &[f64]| v.iter().map(|y| y.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&out), bits(&plain), "{rows} rows");
            let mut scalar = vec![f64::NAN; g.padded_rows()];
            g.apply_in(pulp::Scalar::new(), x.as_slice(), &mut scalar);
            assert_eq!(bits(&scalar), bits(&plain), "{rows} rows, scalar");
        }
    }
}

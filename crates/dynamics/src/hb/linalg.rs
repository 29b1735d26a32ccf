//! Dense LU (faer, partial pivoting) on preallocated storage, for the small bordered Newton systems.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Mat, MatMut, Par};

/// A square system of size up to `capacity`, factored in place by faer's partial-pivoting LU.
///
/// Every buffer is allocated once in [`DenseLu::new`]; [`DenseLu::factor`] and [`DenseLu::solve`]
/// allocate nothing.
pub(crate) struct DenseLu {
    a: Mat<f64>,
    n: usize,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    stack: MemBuffer,
    factored: bool,
}

/// The matrix was (numerically) singular or held a non-finite entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Singular {
    /// The smallest `|U_ii|` relative to the largest.
    pub(crate) pivot_ratio: f64,
}

/// A pivot ratio below this is treated as a singular matrix (about 100 times the unit roundoff).
const PIVOT_RATIO_MIN: f64 = 1e-14;

impl DenseLu {
    pub(crate) fn new(capacity: usize) -> Self {
        let req = StackReq::or(
            factor::lu_in_place_scratch::<usize, f64>(
                capacity,
                capacity,
                Par::Seq,
                Default::default(),
            ),
            solve::solve_in_place_scratch::<usize, f64>(capacity, 1, Par::Seq),
        );
        Self {
            a: Mat::zeros(capacity, capacity),
            n: 0,
            perm: vec![0; capacity],
            perm_inv: vec![0; capacity],
            stack: MemBuffer::new(req),
            factored: false,
        }
    }

    /// The leading `n × n` block, to be filled before [`DenseLu::factor`].
    pub(crate) fn matrix(&mut self, n: usize) -> MatMut<'_, f64> {
        self.n = n;
        self.factored = false;
        self.a.as_mut().submatrix_mut(0, 0, n, n)
    }

    /// Factors the block filled through [`DenseLu::matrix`]. Returns `log|det|` and the sign of the
    /// determinant on success.
    pub(crate) fn factor(&mut self) -> Result<(f64, f64), Singular> {
        let n = self.n;
        let block = self.a.as_mut().submatrix_mut(0, 0, n, n);
        let mut finite = true;
        for j in 0..n {
            for i in 0..n {
                finite &= block[(i, j)].is_finite();
            }
        }
        if !finite {
            return Err(Singular {
                pivot_ratio: f64::NAN,
            });
        }
        let (info, _) = factor::lu_in_place(
            block,
            &mut self.perm[..n],
            &mut self.perm_inv[..n],
            Par::Seq,
            MemStack::new(&mut self.stack),
            Default::default(),
        );
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        let mut log_det = 0.0;
        let mut sign = if info.transposition_count % 2 == 0 {
            1.0
        } else {
            -1.0
        };
        for i in 0..n {
            let u = self.a[(i, i)];
            lo = lo.min(u.abs());
            hi = hi.max(u.abs());
            log_det += u.abs().ln();
            if u < 0.0 {
                sign = -sign;
            }
        }
        let pivot_ratio = if hi > 0.0 { lo / hi } else { 0.0 };
        if pivot_ratio.is_nan() || pivot_ratio < PIVOT_RATIO_MIN {
            return Err(Singular { pivot_ratio });
        }
        self.factored = true;
        Ok((log_det, sign))
    }

    /// Solves `A x = b` in place (`b.len()` is the factored size) with the last factorization.
    pub(crate) fn solve(&mut self, b: &mut [f64]) {
        let n = self.n;
        debug_assert!(self.factored && b.len() == n);
        let perm = PermRef::new_checked(&self.perm[..n], &self.perm_inv[..n], n);
        let lu = self.a.as_ref().submatrix(0, 0, n, n);
        solve::solve_in_place(
            lu,
            lu,
            perm,
            MatMut::from_column_major_slice_mut(b, n, 1),
            Par::Seq,
            MemStack::new(&mut self.stack),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_small_system_and_reports_the_determinant() {
        let mut lu = DenseLu::new(4);
        let rows = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
        {
            let mut m = lu.matrix(3);
            for (i, r) in rows.iter().enumerate() {
                for (j, &x) in r.iter().enumerate() {
                    m[(i, j)] = x;
                }
            }
        }
        let (log_det, sign) = lu.factor().unwrap();
        // det = 2(12 − 1) − 1(4 − 0) = 18.
        assert!((sign * log_det.exp() - 18.0).abs() < 1e-12);
        let mut b = [3.0, 5.0, 5.0]; // A·(1, 1, 1)
        lu.solve(&mut b);
        for x in b {
            assert!((x - 1.0).abs() < 1e-14);
        }
        // Singular.
        {
            let mut m = lu.matrix(2);
            m[(0, 0)] = 1.0;
            m[(0, 1)] = 2.0;
            m[(1, 0)] = 2.0;
            m[(1, 1)] = 4.0;
        }
        assert!(lu.factor().is_err());
    }
}

//! Dense LU (faer, partial pivoting) on preallocated storage, real and complex, as in the
//! dynamics crate's harmonic-balance Newton, with the rows equilibrated first (each divided by
//! its largest entry): the Reynolds rows of a long inlet carry ε = H³/(η̄λ̄) with H up to
//! X²/2, so row magnitudes span many decades (1e11 at M = 0.1 with a 250 b inlet), which
//! would otherwise defeat the pivot-ratio test and degrade partial pivoting.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Mat, MatMut, Par, c64};

/// A pivot ratio below this is treated as a singular matrix (about 100 times the unit roundoff).
const PIVOT_RATIO_MIN: f64 = 1e-14;

/// The matrix was (numerically) singular or held a non-finite entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Singular {
    /// The smallest `|U_ii|` relative to the largest (NaN for a non-finite entry).
    pub(crate) pivot_ratio: f64,
}

macro_rules! dense_lu {
    ($name:ident, $t:ty, $abs:expr, $finite:expr) => {
        /// A square system of size up to `capacity`, factored in place by faer's
        /// partial-pivoting LU; the buffers are allocated once, at the first `matrix`.
        pub(crate) struct $name {
            capacity: usize,
            a: Mat<$t>,
            n: usize,
            /// 1/max_j |a_ij| of each row of the last factorisation.
            row_scale: Vec<f64>,
            perm: Vec<usize>,
            perm_inv: Vec<usize>,
            stack: MemBuffer,
        }

        impl $name {
            pub(crate) fn new(capacity: usize) -> Self {
                Self {
                    capacity,
                    a: Mat::new(),
                    n: 0,
                    row_scale: Vec::new(),
                    perm: Vec::new(),
                    perm_inv: Vec::new(),
                    stack: MemBuffer::new(StackReq::EMPTY),
                }
            }

            /// The leading `n × n` block, to be filled before `factor`.
            pub(crate) fn matrix(&mut self, n: usize) -> MatMut<'_, $t> {
                let capacity = self.capacity;
                if self.a.nrows() < capacity {
                    let req = StackReq::or(
                        factor::lu_in_place_scratch::<usize, $t>(
                            capacity,
                            capacity,
                            Par::Seq,
                            Default::default(),
                        ),
                        solve::solve_in_place_scratch::<usize, $t>(capacity, 1, Par::Seq),
                    );
                    self.a = Mat::zeros(capacity, capacity);
                    self.row_scale = vec![1.0; capacity];
                    self.perm = vec![0; capacity];
                    self.perm_inv = vec![0; capacity];
                    self.stack = MemBuffer::new(req);
                }
                self.n = n;
                self.a.as_mut().submatrix_mut(0, 0, n, n)
            }

            /// Factors the block filled through `matrix`.
            pub(crate) fn factor(&mut self) -> Result<(), Singular> {
                let n = self.n;
                let block = self.a.as_mut().submatrix_mut(0, 0, n, n);
                let mut finite = true;
                for j in 0..n {
                    for i in 0..n {
                        finite &= $finite(block[(i, j)]);
                    }
                }
                if !finite {
                    return Err(Singular {
                        pivot_ratio: f64::NAN,
                    });
                }
                let scale = &mut self.row_scale[..n];
                scale.fill(0.0);
                for j in 0..n {
                    for (i, s) in scale.iter_mut().enumerate() {
                        *s = s.max($abs(block[(i, j)]));
                    }
                }
                if scale.iter().any(|&s| s == 0.0) {
                    return Err(Singular { pivot_ratio: 0.0 });
                }
                for s in scale.iter_mut() {
                    *s = 1.0 / *s;
                }
                let mut block = block;
                for j in 0..n {
                    for (i, &s) in scale.iter().enumerate() {
                        block[(i, j)] *= s;
                    }
                }
                factor::lu_in_place(
                    block,
                    &mut self.perm[..n],
                    &mut self.perm_inv[..n],
                    Par::Seq,
                    MemStack::new(&mut self.stack),
                    Default::default(),
                );
                let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
                for i in 0..n {
                    let u: f64 = $abs(self.a[(i, i)]);
                    lo = lo.min(u);
                    hi = hi.max(u);
                }
                let pivot_ratio = if hi > 0.0 { lo / hi } else { 0.0 };
                if pivot_ratio.is_nan() || pivot_ratio < PIVOT_RATIO_MIN {
                    return Err(Singular { pivot_ratio });
                }
                Ok(())
            }

            /// Solves `A x = b` in place with the last factorisation.
            pub(crate) fn solve(&mut self, b: &mut [$t]) {
                let n = self.n;
                debug_assert!(b.len() == n);
                for (x, &s) in b.iter_mut().zip(&self.row_scale[..n]) {
                    *x *= s;
                }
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
    };
}

dense_lu!(DenseLu, f64, |x: f64| x.abs(), |x: f64| x.is_finite());
dense_lu!(ComplexLu, c64, |x: c64| x.norm(), |x: c64| x.re.is_finite()
    && x.im.is_finite());

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_real_and_complex_systems() {
        let mut lu = DenseLu::new(3);
        let rows = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
        {
            let mut m = lu.matrix(3);
            for (i, r) in rows.iter().enumerate() {
                for (j, &x) in r.iter().enumerate() {
                    m[(i, j)] = x;
                }
            }
        }
        lu.factor().expect("regular");
        let mut b = [3.0, 5.0, 5.0];
        lu.solve(&mut b);
        assert!(b.iter().all(|x| (x - 1.0).abs() < 1e-14));

        let mut clu = ComplexLu::new(2);
        {
            let mut m = clu.matrix(2);
            m[(0, 0)] = c64::new(1.0, 1.0);
            m[(0, 1)] = c64::new(0.0, 0.0);
            m[(1, 0)] = c64::new(1.0, 0.0);
            m[(1, 1)] = c64::new(0.0, 2.0);
        }
        clu.factor().expect("regular");
        // x = (1, i): b = ((1+i), 1 + 2i·i) = (1+i, −1)
        let mut b = [c64::new(1.0, 1.0), c64::new(-1.0, 0.0)];
        clu.solve(&mut b);
        assert!((b[0] - c64::new(1.0, 0.0)).norm() < 1e-14);
        assert!((b[1] - c64::new(0.0, 1.0)).norm() < 1e-14);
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

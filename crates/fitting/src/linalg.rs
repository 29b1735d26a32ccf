//! Small dense least-squares kernels (nalgebra), with column equilibration.

use nalgebra::{DMatrix, DVector};

use crate::FitError;
use crate::prec::RCOND_MIN;

/// Euclidean norms of the columns of `a`.
fn column_norms(a: &DMatrix<f64>) -> DVector<f64> {
    DVector::from_iterator(a.ncols(), a.column_iter().map(|c| c.norm()))
}

/// Solve `min ‖A β − rhs‖₂` for a tall `A` (rows ≥ columns) by Householder QR of the
/// column-equilibrated matrix. Returns `β`.
///
/// # Errors
/// [`FitError::Degenerate`] if a column is zero or the triangular factor is numerically singular.
pub(crate) fn lstsq(a: &DMatrix<f64>, rhs: &DVector<f64>) -> Result<DVector<f64>, FitError> {
    let p = a.ncols();
    let scale = column_norms(a);
    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(FitError::Degenerate {
            reason: "a column of the design is zero or not finite",
            rcond: 0.0,
        });
    }
    let mut scaled = a.clone();
    for (mut col, s) in scaled.column_iter_mut().zip(scale.iter()) {
        col /= *s;
    }
    let qr = scaled.qr();
    let r = qr.r();
    let diag = r.diagonal().map(f64::abs);
    let rcond = diag.min() / diag.max();
    if rcond.is_nan() || rcond < RCOND_MIN {
        return Err(FitError::Degenerate {
            reason: "the least-squares design is numerically rank-deficient",
            rcond: if rcond.is_finite() { rcond } else { 0.0 },
        });
    }
    let mut qtb = rhs.clone();
    qr.q_tr_mul(&mut qtb);
    let head = qtb.rows(0, p).into_owned();
    let beta_scaled = r
        .solve_upper_triangular(&head)
        .ok_or(FitError::Degenerate {
            reason: "the least-squares design is singular",
            rcond: 0.0,
        })?;
    Ok(beta_scaled.component_div(&scale))
}

/// `(JᵀJ)⁻¹` for a tall Jacobian `J`, through the SVD of the column-equilibrated `J`
/// (`J D⁻¹ = U Σ Vᵀ` gives `(JᵀJ)⁻¹ = D⁻¹ V Σ⁻² Vᵀ D⁻¹`), so the normal matrix is never formed.
///
/// # Errors
/// [`FitError::Degenerate`] if a column is zero or the reciprocal condition number of the
/// equilibrated `J` is below [`RCOND_MIN`].
pub(crate) fn inverse_normal_matrix(j: &DMatrix<f64>) -> Result<DMatrix<f64>, FitError> {
    let p = j.ncols();
    let scale = column_norms(j);
    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(FitError::Degenerate {
            reason: "a column of the Jacobian at the optimum is zero or not finite",
            rcond: 0.0,
        });
    }
    let mut scaled = j.clone();
    for (mut col, s) in scaled.column_iter_mut().zip(scale.iter()) {
        col /= *s;
    }
    // The SVD of a small, finite, equilibrated matrix converges; a cap on the sweeps keeps a
    // pathological input from looping.
    let svd = nalgebra::SVD::try_new(scaled, false, true, f64::EPSILON, 10_000).ok_or(
        FitError::Degenerate {
            reason: "the SVD of the Jacobian did not converge",
            rcond: 0.0,
        },
    )?;
    let sv = &svd.singular_values;
    let rcond = sv.min() / sv.max();
    if rcond.is_nan() || rcond < RCOND_MIN {
        return Err(FitError::Degenerate {
            reason: "the Jacobian at the optimum is numerically rank-deficient \
                     (parameters not separately identifiable)",
            rcond: if rcond.is_finite() { rcond } else { 0.0 },
        });
    }
    let v_t = svd
        .v_t
        .as_ref()
        .expect("invariant: the SVD was computed with compute_v = true");
    let mut inv = DMatrix::<f64>::zeros(p, p);
    for a in 0..p {
        for b in 0..p {
            let mut sum = 0.0;
            for (k, s) in sv.iter().enumerate() {
                sum += v_t[(k, a)] * v_t[(k, b)] / (s * s);
            }
            inv[(a, b)] = sum / (scale[a] * scale[b]);
        }
    }
    Ok(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lstsq_recovers_exact_solution_of_a_badly_scaled_system() {
        // Columns differing by 1e20 in scale: equilibration makes this harmless.
        let a =
            DMatrix::from_row_slice(4, 2, &[1e-10, 1e10, 2e-10, 1e10, 3e-10, 2e10, 5e-10, 1e10]);
        let beta = DVector::from_vec(vec![3e10, -2e-10]);
        let rhs = &a * &beta;
        let got = lstsq(&a, &rhs).unwrap();
        for i in 0..2 {
            assert!((got[i] - beta[i]).abs() <= 1e-13 * beta[i].abs());
        }
    }

    #[test]
    fn inverse_normal_matrix_matches_closed_form_2x2() {
        // J = [1 u_i] with u = (-1, 0, 1): JᵀJ = diag(3, 2).
        let j = DMatrix::from_row_slice(3, 2, &[1.0, -1.0, 1.0, 0.0, 1.0, 1.0]);
        let inv = inverse_normal_matrix(&j).unwrap();
        assert!((inv[(0, 0)] - 1.0 / 3.0).abs() < 1e-15);
        assert!((inv[(1, 1)] - 0.5).abs() < 1e-15);
        assert!(inv[(0, 1)].abs() < 1e-15);
    }

    #[test]
    fn singular_jacobian_is_degenerate() {
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 2.0, 1.0, 2.0, 1.0, 2.0]);
        assert!(matches!(
            inverse_normal_matrix(&j),
            Err(FitError::Degenerate { .. })
        ));
        let rhs = DVector::from_vec(vec![1.0, 1.0, 1.0]);
        assert!(matches!(lstsq(&j, &rhs), Err(FitError::Degenerate { .. })));
    }
}

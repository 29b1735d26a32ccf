//! One pseudo-arclength step (tangent predictor, Newton corrector in the plane orthogonal to the
//! tangent, new tangent from the same factorization), shared by the branch in `Ω` and the fold
//! curves in `(Ω, F)`.

use super::newton::{Constraint, Newton, NewtonControl, NewtonFailure, NewtonReport};
use super::system::System;

/// Why a step was rejected.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum StepRejection {
    /// The corrector failed.
    Newton(NewtonFailure, NewtonReport),
    /// The tangent turned by more than the allowed angle, or the corrector moved farther from the
    /// predictor than the step length (a jump to another part of the curve).
    Turn,
}

/// Buffers of one step.
pub(crate) struct Stepper {
    pred: Vec<f64>,
    row: Vec<f64>,
    z: Vec<f64>,
}

impl Stepper {
    pub(crate) fn new(dim: usize) -> Self {
        Self {
            pred: vec![0.0; dim],
            row: vec![0.0; dim],
            z: vec![0.0; dim],
        }
    }

    /// From `u` with scaled unit tangent `t`, a step of scaled length `ds`: the new point in `un`, its
    /// scaled unit tangent (oriented along `t`) in `tn`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn step<S: System>(
        &mut self,
        newton: &mut Newton,
        sys: &mut S,
        u: &[f64],
        t: &[f64],
        ds: f64,
        scales: &[f64],
        control: NewtonControl,
        cos_turn: f64,
        un: &mut [f64],
        tn: &mut [f64],
    ) -> Result<NewtonReport, StepRejection> {
        let dim = u.len();
        for i in 0..dim {
            self.pred[i] = u[i] + ds * scales[i] * t[i];
            self.row[i] = t[i] / scales[i];
        }
        let value: f64 = (0..dim).map(|i| self.row[i] * self.pred[i]).sum();
        un.copy_from_slice(&self.pred);
        let rep = newton
            .solve(
                sys,
                un,
                Constraint::Plane {
                    row: &self.row,
                    value,
                },
                scales,
                control,
            )
            .map_err(|(f, r)| StepRejection::Newton(f, r))?;
        newton.tangent(dim, &mut self.z);
        let turned = !scaled_unit(&self.z, scales, tn)
            || (0..dim).map(|i| t[i] * tn[i]).sum::<f64>() < cos_turn;
        let off: f64 = (0..dim)
            .map(|i| ((un[i] - self.pred[i]) / scales[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        if turned || off > ds {
            return Err(StepRejection::Turn);
        }
        Ok(rep)
    }
}

/// The scaled distance between two points.
pub(crate) fn scaled_distance(a: &[f64], b: &[f64], scales: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(scales)
        .map(|((x, y), s)| ((x - y) / s).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// `out = z ./ scales`, normalized to unit length; returns false when the norm is not positive.
pub(crate) fn scaled_unit(z: &[f64], scales: &[f64], out: &mut [f64]) -> bool {
    let mut norm = 0.0;
    for i in 0..z.len() {
        out[i] = z[i] / scales[i];
        norm += out[i] * out[i];
    }
    let norm = norm.sqrt();
    if !(norm > 0.0 && norm.is_finite()) {
        return false;
    }
    for o in out.iter_mut().take(z.len()) {
        *o /= norm;
    }
    true
}

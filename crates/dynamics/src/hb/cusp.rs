//! Two-parameter continuation of the folds in `(Ω, F)` through the cusp.

use wheelrail_validate::positive;

use crate::error::{DynamicsError, Result};

use super::aft::EvalFailure;
use super::branch::hb_branch;
use super::context::{Context, harmonic};
use super::continuation::{StepRejection, Stepper, scaled_distance, scaled_unit};
use super::fold::{fold_scales, solve_fold_fixed_force};
use super::newton::{Constraint, NewtonControl, NewtonFailure, NewtonReport};
use super::system::FoldSystem;
use super::{
    Cusp, CuspDiagnostics, CuspSettings, FoldCurve, FoldCurveEnd, FoldCurvePoint, SecondDerivatives,
};
use crate::types::{HbFailure, HbPoint};

/// Cap on the secant iterations locating the cusp.
const LOCATE_MAX: u32 = 60;

/// A `|φ|` (with `|c| = 1`) above this renormalizes `φ` and `c` (the null vector has turned by more
/// than 60° from the normalization vector).
const PHI_RENORMALIZE: f64 = 2.0;

/// The cusp of the fold curves of `Z'' + g(Z, Z') = F cos(Ωτ)` and the two fold curves from it up to
/// `force_max`.
///
/// The branch at `force_max` is traced with `settings.branch` ([`hb_branch`]); from its first
/// located fold, the fold-extended system (harmonic balance, `J_x φ = 0`, `c·φ = 1`) is continued in
/// `(x, φ, Ω, F)` by pseudo-arclength towards decreasing `F`. Where `dF/ds` changes sign the fold
/// curve turns in `F`: that minimum of `F` is the cusp, located by the secant method (Illinois) on
/// `dF/ds` along the curve; past it the continuation runs up the second fold curve to `force_max`.
/// Below the cusp force there is one stable response at every `Ω` (no hysteresis).
///
/// # Errors
/// [`DynamicsError::InvalidInput`] for `force_max` not finite and > 0 or invalid settings; the
/// errors of [`hb_branch`] at `force_max`; [`DynamicsError::HarmonicBalance`] with
/// [`HbFailure::NoFold`] when that branch has no located fold (no hysteresis up to `force_max`),
/// [`HbFailure::CuspNotFound`] when the fold curve reaches `F ≤ 0` or comes back to `force_max`
/// without turning, [`HbFailure::StepBelowFloor`], [`HbFailure::PointCap`] or
/// [`HbFailure::NewtonFailed`], each with the last good fold point.
pub fn hb_cusp<M: SecondDerivatives>(
    model: &M,
    force_max: f64,
    settings: &CuspSettings,
) -> Result<Cusp> {
    positive("force_max", force_max)?;
    settings.validate()?;
    let branch = hb_branch(model, force_max, &settings.branch)?;
    let Some(start) = branch.folds.iter().find(|f| f.located) else {
        let peak = branch
            .points
            .iter()
            .max_by(|a, b| a.s1.total_cmp(&b.s1))
            .expect("a branch has at least its start point");
        return Err(DynamicsError::HarmonicBalance {
            reason: HbFailure::NoFold,
            omega: peak.omega,
            force: force_max,
            iterations: 0,
            residual: peak.residual,
            step: 0.0,
            last_good: Some(Box::new(peak.clone())),
        });
    };
    let mut ctx = Context::new(model, force_max, &settings.branch);
    let n = ctx.n;
    let dim = 2 * n + 2;
    let mut fsys = FoldSystem::new(model, ctx.h, settings.branch.samples());
    let scales = fold_scales(n, ctx.amplitude_scale, ctx.window, force_max);
    let mut u = Vec::with_capacity(dim);
    u.extend_from_slice(&start.coefficients);
    u.extend_from_slice(&start.null_vector);
    u.push(start.omega);
    u.push(force_max);
    fsys.c.copy_from_slice(&start.null_vector);
    solve_fold_fixed_force(&mut ctx, &mut fsys, &mut u, &scales, force_max)
        .map_err(|(f, rep)| newton_error(&mut ctx, f, rep, &u, 0.0))?;
    // Tangent towards decreasing F.
    let mut z = vec![0.0; dim];
    let mut t = vec![0.0; dim];
    ctx.newton.tangent(dim, &mut z);
    if !scaled_unit(&z, &scales, &mut t) {
        return Err(newton_error(
            &mut ctx,
            NewtonFailure::Singular,
            no_report(),
            &u,
            0.0,
        ));
    }
    if t[2 * n + 1] > 0.0 {
        t.iter_mut().for_each(|v| *v = -*v);
    }

    let cos_turn = settings.branch.max_turn.cos();
    let mut stepper = Stepper::new(dim);
    let mut un = vec![0.0; dim];
    let mut tn = vec![0.0; dim];
    let mut ds = settings.step_initial;
    let mut descending = vec![curve_point(&ctx, &u)];
    let mut ascending: Vec<FoldCurvePoint> = Vec::new();
    let mut cusp_u: Option<(Vec<f64>, f64, u32)> = None;
    let mut rejected = 0u32;
    let mut end_u: Option<Vec<f64>> = None;
    let mut boundary = false;
    let mut second_end = FoldCurveEnd::ForceMax;
    while end_u.is_none() {
        if descending.len() + ascending.len() >= settings.max_points as usize {
            return Err(fail(&mut ctx, HbFailure::PointCap, no_report(), &u, ds));
        }
        let control = NewtonControl {
            max_step: 4.0 * ds + 1e-9,
            ..ctx.corrector(ds)
        };
        let result = stepper.step(
            &mut ctx.newton,
            &mut fsys,
            &u,
            &t,
            ds,
            &scales,
            control,
            cos_turn,
            &mut un,
            &mut tn,
        );
        ctx.iterations += match &result {
            Ok(r) | Err(StepRejection::Newton(_, r)) => r.iterations,
            Err(StepRejection::Turn) => 0,
        };
        // An accepted fold point must keep its orbit in contact (as on the branch).
        let result = result.and_then(|rep| {
            let mut x = un[..n].to_vec();
            x.push(un[2 * n]);
            match ctx.contact_floquet_at(&x) {
                Ok(_) => Ok(rep),
                Err(e) => Err(StepRejection::Newton(NewtonFailure::Eval(e), rep)),
            }
        });
        let rep = match result {
            Ok(rep) => rep,
            Err(why) => {
                rejected += 1;
                ds *= 0.5;
                boundary |= matches!(
                    why,
                    StepRejection::Newton(NewtonFailure::Eval(EvalFailure::Undefined { .. }), _)
                ) || fsys.hb.s.separated;
                if ds < settings.step_min {
                    let rep = match why {
                        StepRejection::Newton(_, r) => r,
                        StepRejection::Turn => no_report(),
                    };
                    if cusp_u.is_some() {
                        // The second fold curve stops short of force_max: at the contact-loss
                        // boundary, or where its corrector no longer converges.
                        let (force, omega) = (u[2 * n + 1], u[2 * n]);
                        second_end = if boundary {
                            FoldCurveEnd::ContactLoss { force, omega }
                        } else {
                            FoldCurveEnd::NotConverged {
                                force,
                                omega,
                                residual: rep.residual,
                            }
                        };
                        end_u = Some(u.clone());
                        continue;
                    }
                    let reason = if boundary {
                        HbFailure::ContactLoss
                    } else {
                        HbFailure::StepBelowFloor
                    };
                    return Err(fail(&mut ctx, reason, rep, &u, ds));
                }
                continue;
            }
        };
        boundary = false;
        let (f_old, f_new) = (u[2 * n + 1], un[2 * n + 1]);
        if f_new <= 0.0 {
            return Err(fail(&mut ctx, HbFailure::CuspNotFound, rep, &u, ds));
        }
        if cusp_u.is_none() && tn[2 * n + 1] > 0.0 {
            // dF/ds turned from − to +: the cusp lies between u and un.
            let located = locate_cusp(&mut ctx, &mut fsys, &scales, &u, &t, &un)?;
            cusp_u = Some(located);
        } else if cusp_u.is_none() && f_new > force_max {
            return Err(fail(&mut ctx, HbFailure::CuspNotFound, rep, &u, ds));
        }
        if cusp_u.is_some() && f_new > force_max {
            // The end point at F = force_max on the chord.
            let lambda = (force_max - f_old) / (f_new - f_old);
            let mut ue: Vec<f64> = (0..dim).map(|i| u[i] + lambda * (un[i] - u[i])).collect();
            ue[2 * n + 1] = force_max;
            solve_fold_fixed_force(&mut ctx, &mut fsys, &mut ue, &scales, force_max)
                .map_err(|(f, r)| newton_error(&mut ctx, f, r, &u, ds))?;
            ascending.push(curve_point(&ctx, &ue));
            end_u = Some(ue);
            continue;
        }
        let p = curve_point(&ctx, &un);
        if cusp_u.is_some() {
            ascending.push(p);
        } else {
            descending.push(p);
        }
        u.copy_from_slice(&un);
        t.copy_from_slice(&tn);
        renormalize(&mut ctx, &mut fsys, &scales, &mut u, &mut t)?;
        if rep.iterations <= 3 {
            ds = (ds * settings.branch.step_grow).min(settings.step_max);
        }
    }
    let (cu, cusp_d_omega_ds, locate_iterations) =
        cusp_u.expect("the loop ends only after the cusp");
    let ue = end_u.expect("the loop ends with the end point");
    let cusp_point = curve_point(&ctx, &cu);
    let mut first = vec![cusp_point];
    first.extend(descending.iter().rev().copied());
    let mut second = vec![cusp_point];
    second.extend(ascending);
    let end_omega = ue[2 * n];
    let partner = if matches!(second_end, FoldCurveEnd::ForceMax) {
        branch
            .folds
            .iter()
            .filter(|f| f.located && (f.omega - start.omega).abs() > 1e-9)
            .min_by(|a, b| {
                (a.omega - end_omega)
                    .abs()
                    .total_cmp(&(b.omega - end_omega).abs())
            })
    } else {
        None
    };
    let total_points = (first.len() + second.len()) as u32;
    Ok(Cusp {
        cusp_force: cusp_point.force,
        cusp_omega: cusp_point.omega,
        cusp_s1: cusp_point.s1,
        force_max,
        fold_curves: vec![
            FoldCurve {
                kind: Some(start.kind),
                end: FoldCurveEnd::ForceMax,
                points: first,
            },
            FoldCurve {
                kind: partner.map(|f| f.kind),
                end: second_end,
                points: second,
            },
        ],
        diagnostics: CuspDiagnostics {
            points: total_points,
            rejected_steps: rejected,
            newton_iterations: ctx.iterations,
            locate_iterations,
            cusp_d_omega_ds,
            end_omega_mismatch: partner.map(|f| (f.omega - end_omega).abs()),
        },
    })
}

fn no_report() -> NewtonReport {
    NewtonReport {
        iterations: 0,
        residual: f64::INFINITY,
        step: 0.0,
    }
}

fn curve_point<M: SecondDerivatives>(ctx: &Context<'_, M>, u: &[f64]) -> FoldCurvePoint {
    let n = ctx.n;
    FoldCurvePoint {
        force: u[2 * n + 1],
        omega: u[2 * n],
        s1: u[1].hypot(u[2]),
    }
}

/// The harmonic-balance point of a fold-system vector (for error reports).
fn fold_point<M: SecondDerivatives>(ctx: &mut Context<'_, M>, uf: &[f64]) -> HbPoint {
    let n = ctx.n;
    let force = uf[2 * n + 1];
    let saved = ctx.sys.force;
    ctx.sys.force = force;
    let mut u = uf[..n].to_vec();
    u.push(uf[2 * n]);
    let point = match ctx.floquet_at(&u) {
        Ok(fl) => ctx.make_point(&u, &fl, 0.0, 0.0, 0),
        Err(_) => {
            let (s1, phase1) = harmonic(&u[..n], 1);
            let (s2, phase2) = harmonic(&u[..n], 2);
            HbPoint {
                omega: u[n],
                force,
                s0: u[0],
                s1,
                s2,
                phase1,
                phase2,
                stable: false,
                floquet_max_abs: 1.0,
                floquet_multipliers: [[1.0, 0.0], [0.0, 0.0]],
                z_min: u[0] - s1,
                z_max: u[0] + s1,
                contact_loss: false,
                d_omega_ds: 0.0,
                arclength: 0.0,
                newton_iterations: 0,
                residual: 0.0,
                coefficients: u[..n].to_vec(),
            }
        }
    };
    ctx.sys.force = saved;
    point
}

fn fail<M: SecondDerivatives>(
    ctx: &mut Context<'_, M>,
    reason: HbFailure,
    rep: NewtonReport,
    uf: &[f64],
    step: f64,
) -> DynamicsError {
    let point = fold_point(ctx, uf);
    DynamicsError::HarmonicBalance {
        reason,
        omega: point.omega,
        force: point.force,
        iterations: rep.iterations,
        residual: rep.residual,
        step,
        last_good: Some(Box::new(point)),
    }
}

fn newton_error<M: SecondDerivatives>(
    ctx: &mut Context<'_, M>,
    _failure: NewtonFailure,
    rep: NewtonReport,
    uf: &[f64],
    step: f64,
) -> DynamicsError {
    fail(ctx, HbFailure::NewtonFailed, rep, uf, step)
}

/// Keeps `φ` and the normalization vector `c` close: when `|φ|` (with `|c| = 1`, `c·φ = 1`) exceeds
/// [`PHI_RENORMALIZE`], both become `φ/|φ|` and the tangent is recomputed in the new gauge.
fn renormalize<M: SecondDerivatives>(
    ctx: &mut Context<'_, M>,
    fsys: &mut FoldSystem<'_, M>,
    scales: &[f64],
    u: &mut [f64],
    t: &mut [f64],
) -> Result<()> {
    let n = ctx.n;
    let norm = u[n..2 * n].iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm <= PHI_RENORMALIZE {
        return Ok(());
    }
    u[n..2 * n].iter_mut().for_each(|v| *v /= norm);
    fsys.c.copy_from_slice(&u[n..2 * n]);
    let dim = u.len();
    let row: Vec<f64> = (0..dim).map(|i| t[i] / scales[i]).collect();
    let mut z = vec![0.0; dim];
    ctx.newton
        .tangent_at(fsys, u, &row, &mut z)
        .map_err(|f| newton_error(ctx, f, no_report(), u, 0.0))?;
    if !scaled_unit(&z, scales, t) {
        return Err(newton_error(
            ctx,
            NewtonFailure::Singular,
            no_report(),
            u,
            0.0,
        ));
    }
    Ok(())
}

/// The zero of `dF/ds` between `ua` (tangent `ta`, `dF/ds < 0`) and `ub` (`dF/ds > 0`) by the
/// Illinois method on the arclength `σ` from `ua` along `ta`; returns the cusp's `u`, its `dΩ/ds` and
/// the number of iterations.
fn locate_cusp<M: SecondDerivatives>(
    ctx: &mut Context<'_, M>,
    fsys: &mut FoldSystem<'_, M>,
    scales: &[f64],
    ua: &[f64],
    ta: &[f64],
    ub: &[f64],
) -> Result<(Vec<f64>, f64, u32)> {
    let n = ctx.n;
    let dim = ua.len();
    let row: Vec<f64> = (0..dim).map(|i| ta[i] / scales[i]).collect();
    let mut work = vec![0.0; dim];
    let mut z = vec![0.0; dim];
    let mut t = vec![0.0; dim];
    let control = ctx.standalone();
    let mut iterations = 0u32;
    // dF/ds and dΩ/ds at the curve point σ from ua along ta.
    let mut eval = |ctx: &mut Context<'_, M>,
                    sigma: f64,
                    work: &mut Vec<f64>|
     -> std::result::Result<(f64, f64), (NewtonFailure, NewtonReport)> {
        for i in 0..dim {
            work[i] = ua[i] + sigma * scales[i] * ta[i];
        }
        let value: f64 = (0..dim).map(|i| row[i] * work[i]).sum();
        let rep = ctx.newton.solve(
            fsys,
            work,
            Constraint::Plane { row: &row, value },
            scales,
            control,
        )?;
        ctx.iterations += rep.iterations;
        ctx.newton.tangent(dim, &mut z);
        if !scaled_unit(&z, scales, &mut t) {
            return Err((NewtonFailure::Singular, rep));
        }
        Ok((t[2 * n + 1], t[2 * n]))
    };
    let hi0: f64 = (0..dim).map(|i| ta[i] * (ub[i] - ua[i]) / scales[i]).sum();
    let (mut lo, mut f_lo) = (0.0, ta[2 * n + 1]);
    let mut hi = hi0.max(1e-12).max(0.5 * scaled_distance(ua, ub, scales));
    let (mut f_hi, _) =
        eval(ctx, hi, &mut work).map_err(|(f, r)| newton_error(ctx, f, r, ua, hi))?;
    if f_hi <= 0.0 {
        hi = scaled_distance(ua, ub, scales);
        f_hi = eval(ctx, hi, &mut work)
            .map_err(|(f, r)| newton_error(ctx, f, r, ua, hi))?
            .0;
    }
    if f_hi <= 0.0 {
        // No bracket along the chord: take the end with the smaller F.
        let u = if ua[2 * n + 1] <= ub[2 * n + 1] {
            ua
        } else {
            ub
        };
        return Ok((u.to_vec(), 0.0, 0));
    }
    let mut side = 0i8;
    let mut best = (f_hi.abs(), hi);
    let mut d_omega = 0.0;
    while iterations < LOCATE_MAX {
        iterations += 1;
        let sigma = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        let (f, dw) =
            eval(ctx, sigma, &mut work).map_err(|(e, r)| newton_error(ctx, e, r, ua, sigma))?;
        if f.abs() < best.0 {
            best = (f.abs(), sigma);
            d_omega = dw;
        }
        if f.abs() < 1e-13 || (hi - lo).abs() < 1e-13 {
            break;
        }
        if f < 0.0 {
            lo = sigma;
            f_lo = f;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = sigma;
            f_hi = f;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
    }
    let sigma = best.1;
    let (_, dw) =
        eval(ctx, sigma, &mut work).map_err(|(e, r)| newton_error(ctx, e, r, ua, sigma))?;
    let _ = d_omega;
    Ok((work, dw, iterations))
}

//! Pseudo-arclength continuation of the harmonic-balance branch in `Ω`.

use crate::error::{DynamicsError, Result};
use crate::model::Oscillator;
use crate::types::{Direction, HbFailure, HbPoint};

use super::SecondDerivatives;
use super::aft::EvalFailure;
use super::context::{Context, check};
use super::continuation::{StepRejection, Stepper, scaled_distance, scaled_unit};
use super::floquet::FloquetResult;
use super::fold::locate_folds;
use super::newton::{NewtonFailure, NewtonReport};
use super::{BranchEnd, BranchSegment, FoldKind, HbBranch, HbDiagnostics, HbSettings};

/// The traced branch before fold location: points, their `u = [x, Ω]` and unit tangents.
pub(crate) struct Trace {
    pub(crate) points: Vec<HbPoint>,
    /// `u` of every point, flattened (`n + 1` each).
    pub(crate) us: Vec<f64>,
    /// Scaled unit tangent of every point, flattened.
    pub(crate) ts: Vec<f64>,
    /// `i` such that `dΩ/ds` changes sign between points `i` and `i + 1`.
    pub(crate) brackets: Vec<usize>,
    pub(crate) end: BranchEnd,
    pub(crate) direction: Direction,
    pub(crate) rejected: u32,
    pub(crate) stages: u32,
    pub(crate) step_range: (f64, f64),
}

/// The periodic-solution branch of `Z'' + g(Z, Z') = F cos(Ωτ)` over `[omega_min, omega_max]`, by
/// harmonic balance and pseudo-arclength continuation, with the Floquet stability of every point and
/// its folds located and classified (see the crate documentation for the method).
///
/// The branch starts at `omega_min` (Newton from the response linearized at rest, with a force ramp
/// if needed), follows the solution curve through folds (so it traces unstable middle branches)
/// and ends where it leaves the window (the last point exactly at the bound) or, for the Taylor
/// model, where the orbit reaches `1 + Z = 0` ([`BranchEnd::ContactLoss`]).
///
/// # Errors
/// [`DynamicsError::InvalidInput`] / [`DynamicsError::InvalidCount`] for `force` not finite and
/// positive or invalid settings; [`DynamicsError::HarmonicBalance`] when the start fails
/// ([`HbFailure::NewtonFailed`], [`HbFailure::ContactLoss`]), the step falls below `step_min`
/// ([`HbFailure::StepBelowFloor`]), the point cap is reached ([`HbFailure::PointCap`]) or the end
/// point at the bound does not converge, each with the last good point.
pub fn hb_branch<M: SecondDerivatives>(
    model: &M,
    force: f64,
    settings: &HbSettings,
) -> Result<HbBranch> {
    check(force, settings)?;
    let mut ctx = Context::new(model, force, settings);
    let first = trace(&mut ctx, Direction::Up)?;
    let mut traces = vec![first];
    if matches!(traces[0].end, BranchEnd::ContactLoss { .. }) {
        // The curve beyond the contact-loss region: a second segment from omega_max.
        traces.push(trace(&mut ctx, Direction::Down)?);
    }
    let mut points = Vec::new();
    let mut folds = Vec::new();
    let mut segments = Vec::new();
    let (mut rejected, mut step_range) = (0, (f64::INFINITY, 0.0_f64));
    let start_force_stages = traces[0].stages;
    for tr in traces {
        let offset = points.len();
        for mut f in locate_folds(&mut ctx, &tr) {
            f.after_point += offset;
            folds.push(f);
        }
        segments.push(BranchSegment {
            start: offset,
            len: tr.points.len(),
            direction: tr.direction,
            end: tr.end,
        });
        rejected += tr.rejected;
        step_range = (
            step_range.0.min(tr.step_range.0),
            step_range.1.max(tr.step_range.1),
        );
        points.extend(tr.points);
    }
    let jump_up_omega = folds
        .iter()
        .filter(|f| f.kind == FoldKind::JumpUp)
        .map(|f| f.omega)
        .reduce(f64::min);
    let jump_down_omega = folds
        .iter()
        .filter(|f| f.kind == FoldKind::JumpDown)
        .map(|f| f.omega)
        .reduce(f64::max);
    let max_residual = points.iter().map(|p| p.residual).fold(0.0_f64, f64::max);
    let diagnostics = HbDiagnostics {
        harmonics: settings.harmonics,
        time_samples: settings.samples() as u32,
        floquet_steps: settings.floquet_steps,
        amplitude_scale: ctx.amplitude_scale,
        points: points.len() as u32,
        rejected_steps: rejected,
        newton_iterations: ctx.iterations,
        start_force_stages,
        max_residual,
        step_range,
        max_liouville_defect: ctx.liouville_defect,
    };
    Ok(HbBranch {
        points,
        segments,
        folds,
        jump_up_omega,
        jump_down_omega,
        diagnostics,
    })
}

/// An accepted step not yet added to the branch: `u`, tangent, Newton report, Floquet result.
type Candidate = (Vec<f64>, Vec<f64>, NewtonReport, FloquetResult);

/// Why a continuation step was rejected.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Rejection {
    Step(StepRejection),
    Undefined,
}

fn no_report() -> NewtonReport {
    NewtonReport {
        iterations: 0,
        residual: f64::INFINITY,
        step: 0.0,
    }
}

/// Traces one segment from `omega_min` (`direction` Up, towards increasing `Ω`) or from `omega_max`
/// (Down).
fn trace<M: Oscillator>(ctx: &mut Context<'_, M>, direction: Direction) -> Result<Trace> {
    let s = ctx.settings;
    let n = ctx.n;
    let dim = n + 1;
    let (omega_start, sign) = match direction {
        Direction::Up => (s.omega_min, 1.0),
        Direction::Down => (s.omega_max, -1.0),
    };
    let (mut u, stages) = ctx.start_at(omega_start)?;
    // Tangent at the start, oriented into the window: border row ±e_Ω.
    let mut row = vec![0.0; dim];
    row[n] = sign / ctx.window;
    let mut z = vec![0.0; dim];
    let mut t = vec![0.0; dim];
    ctx.newton
        .tangent_at(&mut ctx.sys, &u, &row, &mut z)
        .map_err(|f| ctx.failure(f, omega_start, no_report(), 0.0, None))?;
    if !scaled_unit(&z, &ctx.scales, &mut t) {
        t.fill(0.0);
        t[n] = sign;
    }
    let fl = ctx
        .contact_floquet_at(&u)
        .map_err(|e| ctx.failure(NewtonFailure::Eval(e), omega_start, no_report(), 0.0, None))?;
    let first = ctx.make_point(&u, &fl, t[n], 0.0, ctx.iterations);
    let mut trace = Trace {
        points: vec![first],
        us: u.clone(),
        ts: t.clone(),
        brackets: Vec::new(),
        end: BranchEnd::OmegaMax,
        direction,
        rejected: 0,
        stages,
        step_range: (f64::INFINITY, 0.0),
    };
    let cos_turn = s.max_turn.cos();
    let mut ds = s.step_initial;
    let mut arclength = 0.0;
    let mut stepper = Stepper::new(dim);
    let mut un = vec![0.0; dim];
    let mut tn = vec![0.0; dim];
    // After a step met the contact-loss boundary: bisection on the step length from the last point,
    // `(valid, invalid, best valid candidate)`, so the branch ends within `step_min` of the boundary
    // with a single extra point.
    let mut bisect: Option<(f64, f64, Option<Candidate>)> = None;
    loop {
        if trace.points.len() >= s.max_points as usize {
            let last = trace.points.last().expect("the branch has its start point");
            return Err(DynamicsError::HarmonicBalance {
                reason: HbFailure::PointCap,
                omega: last.omega,
                force: ctx.force(),
                iterations: 0,
                residual: last.residual,
                step: ds,
                last_good: Some(Box::new(last.clone())),
            });
        }
        let ds_try = bisect.as_ref().map_or(ds, |(lo, hi, _)| 0.5 * (lo + hi));
        let control = ctx.corrector(ds_try);
        let result = stepper.step(
            &mut ctx.newton,
            &mut ctx.sys,
            &u,
            &t,
            ds_try,
            &ctx.scales,
            control,
            cos_turn,
            &mut un,
            &mut tn,
        );
        ctx.iterations += match &result {
            Ok(r) | Err(StepRejection::Newton(_, r)) => r.iterations,
            Err(StepRejection::Turn) => 0,
        };
        let outcome = match result {
            Err(why) => Err(Rejection::Step(why)),
            Ok(rep) => match ctx.contact_floquet_at(&un) {
                Ok(fl) => Ok((rep, fl)),
                Err(EvalFailure::Undefined { .. }) => Err(Rejection::Undefined),
                Err(e) => Err(Rejection::Step(StepRejection::Newton(
                    NewtonFailure::Eval(e),
                    rep,
                ))),
            },
        };
        let omega_try = un[n];
        let inside = omega_try <= s.omega_max && omega_try >= s.omega_min;
        match (&outcome, bisect.as_mut()) {
            (Ok((rep, fl)), Some((lo, hi, best))) if inside => {
                *lo = ds_try;
                *best = Some((un.clone(), tn.clone(), *rep, *fl));
                if *hi - *lo >= s.step_min {
                    continue;
                }
            }
            (Err(_), Some((lo, hi, _))) => {
                trace.rejected += 1;
                *hi = ds_try;
                if *hi - *lo >= s.step_min {
                    continue;
                }
            }
            _ => {}
        }
        if let Some((_, hi, best)) = bisect.take() {
            if outcome.is_err() || hi - ds_try < s.step_min {
                // The boundary is located: the best valid candidate is the last point.
                if let Some((ub, tb, rep_b, fl_b)) = best {
                    if (t[n] > 0.0) != (tb[n] > 0.0) {
                        trace.brackets.push(trace.points.len() - 1);
                    }
                    let len = scaled_distance(&ub, &u, &ctx.scales);
                    let p = ctx.make_point(&ub, &fl_b, tb[n], arclength + len, rep_b.iterations);
                    trace.points.push(p);
                    trace.us.extend_from_slice(&ub);
                    trace.ts.extend_from_slice(&tb);
                }
                let last = trace.points.last().expect("the branch has its start point");
                trace.end = BranchEnd::ContactLoss {
                    omega: last.omega,
                    z_min: last.z_min,
                };
                return Ok(trace);
            }
        }
        let (rep, fl) = match outcome {
            Ok(x) => x,
            Err(why) => {
                trace.rejected += 1;
                // At the contact-loss boundary: the Taylor model is undefined beyond it; the full
                // model's residual is not differentiable there (see the crate documentation).
                let boundary = matches!(
                    why,
                    Rejection::Undefined
                        | Rejection::Step(StepRejection::Newton(
                            NewtonFailure::Eval(EvalFailure::Undefined { .. }),
                            _
                        ))
                ) || ctx.sys.s.separated;
                if boundary {
                    bisect = Some((0.0, ds_try, None));
                    continue;
                }
                ds *= 0.5;
                if ds < s.step_min {
                    let last = trace.points.last().expect("the branch has its start point");
                    let (iterations, residual) = match why {
                        Rejection::Step(StepRejection::Newton(_, r)) => (r.iterations, r.residual),
                        _ => (0, 0.0),
                    };
                    return Err(DynamicsError::HarmonicBalance {
                        reason: HbFailure::StepBelowFloor,
                        omega: last.omega,
                        force: ctx.force(),
                        iterations,
                        residual,
                        step: ds,
                        last_good: Some(Box::new(last.clone())),
                    });
                }
                continue;
            }
        };
        let omega = un[n];
        if omega > s.omega_max || omega < s.omega_min {
            // The end point exactly at the bound, from the chord between u and un.
            let bound = if omega > s.omega_max {
                s.omega_max
            } else {
                s.omega_min
            };
            let lambda = (bound - u[n]) / (omega - u[n]);
            let mut ub: Vec<f64> = (0..dim).map(|i| u[i] + lambda * (un[i] - u[i])).collect();
            ub[n] = bound;
            let last = trace
                .points
                .last()
                .expect("the branch has its start point")
                .clone();
            let rep_b = ctx
                .solve_fixed(&mut ub)
                .map_err(|(f, r)| ctx.failure(f, bound, r, ds, Some(&last)))?;
            let mut tb = vec![0.0; dim];
            if !ctx.tangent_after_fixed(&mut tb) {
                tb.copy_from_slice(&tn);
            }
            let dot: f64 = (0..dim).map(|i| tb[i] * t[i]).sum();
            if dot < 0.0 {
                tb.iter_mut().for_each(|x| *x = -*x);
            }
            let flb = match ctx.contact_floquet_at(&ub) {
                Ok(f) => f,
                Err(EvalFailure::Undefined { .. }) => {
                    trace.end = BranchEnd::ContactLoss {
                        omega: last.omega,
                        z_min: last.z_min,
                    };
                    return Ok(trace);
                }
                Err(e) => {
                    return Err(ctx.failure(NewtonFailure::Eval(e), bound, rep_b, ds, Some(&last)));
                }
            };
            let len_b = scaled_distance(&ub, &u, &ctx.scales);
            if (t[n] > 0.0) != (tb[n] > 0.0) {
                trace.brackets.push(trace.points.len() - 1);
            }
            let p = ctx.make_point(&ub, &flb, tb[n], arclength + len_b, rep_b.iterations);
            trace.points.push(p);
            trace.us.extend_from_slice(&ub);
            trace.ts.extend_from_slice(&tb);
            trace.end = if omega > s.omega_max {
                BranchEnd::OmegaMax
            } else {
                BranchEnd::OmegaMin
            };
            return Ok(trace);
        }
        arclength += scaled_distance(&un, &u, &ctx.scales);
        trace.step_range = (trace.step_range.0.min(ds), trace.step_range.1.max(ds));
        if (t[n] > 0.0) != (tn[n] > 0.0) {
            trace.brackets.push(trace.points.len() - 1);
        }
        let p = ctx.make_point(&un, &fl, tn[n], arclength, rep.iterations);
        trace.points.push(p);
        trace.us.extend_from_slice(&un);
        trace.ts.extend_from_slice(&tn);
        u.copy_from_slice(&un);
        t.copy_from_slice(&tn);
        if rep.iterations <= 3 {
            ds = (ds * s.step_grow).min(s.step_max);
        }
    }
}

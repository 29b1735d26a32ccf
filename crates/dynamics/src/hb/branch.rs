//! Single points and pseudo-arclength continuation of the harmonic-balance branch in `Ω`.

use wheelrail_validate::{finite, positive};

use crate::error::{DynamicsError, Result};
use crate::model::Oscillator;

use super::SecondDerivatives;
use super::aft::EvalFailure;
use super::continuation::{StepRejection, Stepper, scaled_distance};
use super::floquet::{Floquet, FloquetResult};
use super::fold::locate_folds;
use super::newton::{Constraint, Newton, NewtonControl, NewtonFailure, NewtonReport};
use super::system::HbSystem;
use super::{BranchEnd, BranchSegment, FoldKind, HbBranch, HbDiagnostics, HbSettings};
use crate::types::{Direction, HbFailure, HbPoint};

/// Force stages tried, in turn, when Newton from the linear solution fails at the start.
const FORCE_RAMPS: [u32; 3] = [4, 16, 64];

/// Everything one branch computation needs, allocated once.
pub(crate) struct Context<'a, M> {
    pub(crate) settings: HbSettings,
    pub(crate) sys: HbSystem<'a, M>,
    pub(crate) newton: Newton,
    pub(crate) floquet: Floquet,
    /// Scales of `u = [x, Ω]` in the metric.
    pub(crate) scales: Vec<f64>,
    /// `2H + 1`.
    pub(crate) n: usize,
    /// `H`.
    pub(crate) h: usize,
    /// Amplitude scale `A`.
    pub(crate) amplitude_scale: f64,
    /// `Ω_max − Ω_min`.
    pub(crate) window: f64,
    /// Newton iterations so far.
    pub(crate) iterations: u32,
    /// Largest `|det ratio − 1|` of the monodromy matrices.
    pub(crate) liouville_defect: f64,
    z: Vec<f64>,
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

/// `S_k` and `φ_k` of the harmonic `k` of `x`.
pub(crate) fn harmonic(x: &[f64], k: usize) -> (f64, f64) {
    if 2 * k > x.len() {
        return (0.0, 0.0);
    }
    let (a, b) = (x[2 * k - 1], x[2 * k]);
    (a.hypot(b), (-b).atan2(a))
}

impl<'a, M: Oscillator> Context<'a, M> {
    pub(crate) fn new(model: &'a M, force: f64, settings: &HbSettings) -> Self {
        let h = settings.harmonics as usize;
        let n = 2 * h + 1;
        let m = settings.samples();
        let window = settings.omega_max - settings.omega_min;
        let amplitude_scale = settings
            .amplitude_scale
            .unwrap_or_else(|| auto_amplitude_scale(model, force, settings));
        let mut scales = vec![amplitude_scale; n + 1];
        scales[n] = window;
        Self {
            settings: *settings,
            sys: HbSystem::new(model, force, h, m),
            newton: Newton::new(2 * n + 2),
            floquet: Floquet::new(h, settings.floquet_steps as usize),
            scales,
            n,
            h,
            amplitude_scale,
            window,
            iterations: 0,
            liouville_defect: 0.0,
            z: vec![0.0; n + 1],
        }
    }

    pub(crate) fn force(&self) -> f64 {
        self.sys.force
    }

    pub(crate) fn standalone(&self) -> NewtonControl {
        NewtonControl {
            tolerance: self.settings.newton_tolerance,
            max_iterations: self.settings.newton_max_iterations,
            max_step: 1e3,
        }
    }

    pub(crate) fn corrector(&self, ds: f64) -> NewtonControl {
        NewtonControl {
            tolerance: self.settings.newton_tolerance,
            max_iterations: self.settings.corrector_max_iterations,
            max_step: 4.0 * ds + 1e-9,
        }
    }

    /// The response of the system linearized at rest, `u = [x, Ω]`.
    fn linear_guess(&self, omega: f64, force: f64) -> Vec<f64> {
        let mut u = vec![0.0; self.n + 1];
        let (g0, p0, q0) = self.sys.model.g_and_jacobian(0.0, 0.0);
        if p0.is_finite() && g0.is_finite() && p0.abs() > 0.0 {
            u[0] = -g0 / p0;
        }
        let (re, im) = (p0 - omega * omega, omega * q0);
        let den = re * re + im * im;
        if den > 0.0 && den.is_finite() {
            // a − i b = F/(re + i im)
            u[1] = force * re / den;
            u[2] = force * im / den;
        }
        u[self.n] = omega;
        u
    }

    /// Newton at fixed `Ω = u[n]` from `u`.
    pub(crate) fn solve_fixed(
        &mut self,
        u: &mut [f64],
    ) -> std::result::Result<NewtonReport, (NewtonFailure, NewtonReport)> {
        let control = self.standalone();
        let omega = u[self.n];
        let r = self.newton.solve(
            &mut self.sys,
            u,
            Constraint::Fix {
                index: self.n,
                value: omega,
            },
            &self.scales,
            control,
        );
        self.iterations += match &r {
            Ok(rep) | Err((_, rep)) => rep.iterations,
        };
        r
    }

    /// A solution at `Ω` from the linear response, ramping the force in stages if Newton fails.
    fn start_at(&mut self, omega: f64) -> Result<(Vec<f64>, u32)> {
        let force = self.force();
        let mut u = self.linear_guess(omega, force);
        let mut last = match self.solve_fixed(&mut u) {
            Ok(_) => return Ok((u, 1)),
            Err(e) => e,
        };
        for stages in FORCE_RAMPS {
            let mut v = self.linear_guess(omega, force / f64::from(stages));
            let mut ok = true;
            for k in 1..=stages {
                self.sys.force = force * f64::from(k) / f64::from(stages);
                if let Err(e) = self.solve_fixed(&mut v) {
                    last = e;
                    ok = false;
                    break;
                }
            }
            self.sys.force = force;
            if ok {
                return Ok((v, stages));
            }
        }
        let (failure, rep) = last;
        Err(self.failure(failure, omega, rep, 0.0, None))
    }

    /// The error for a failed solve.
    pub(crate) fn failure(
        &self,
        failure: NewtonFailure,
        omega: f64,
        rep: NewtonReport,
        step: f64,
        last_good: Option<&HbPoint>,
    ) -> DynamicsError {
        let reason = match failure {
            NewtonFailure::Eval(EvalFailure::Undefined { .. }) if last_good.is_none() => {
                HbFailure::ContactLoss
            }
            _ => HbFailure::NewtonFailed,
        };
        DynamicsError::HarmonicBalance {
            reason,
            omega: last_good.map_or(omega, |p| p.omega),
            force: self.force(),
            iterations: rep.iterations,
            residual: rep.residual,
            step,
            last_good: last_good.map(|p| Box::new(p.clone())),
        }
    }

    /// Floquet analysis of `u = [x, Ω]`.
    pub(crate) fn floquet_at(
        &mut self,
        u: &[f64],
    ) -> std::result::Result<FloquetResult, EvalFailure> {
        let r = self
            .floquet
            .compute(self.sys.model, &u[..self.n], u[self.n])?;
        self.liouville_defect = self.liouville_defect.max((r.det_ratio - 1.0).abs());
        Ok(r)
    }

    /// [`Context::floquet_at`] for an orbit that must stay in contact: an orbit with a sample in
    /// [`crate::Regime::Separated`] is reported as [`EvalFailure::Undefined`] (the branch ends at the
    /// contact-loss boundary; see the crate documentation).
    pub(crate) fn contact_floquet_at(
        &mut self,
        u: &[f64],
    ) -> std::result::Result<FloquetResult, EvalFailure> {
        let r = self.floquet_at(u)?;
        if r.separated {
            return Err(EvalFailure::Undefined { z: r.z_min });
        }
        Ok(r)
    }

    /// The point `u` with its Floquet result.
    pub(crate) fn make_point(
        &mut self,
        u: &[f64],
        fl: &FloquetResult,
        d_omega_ds: f64,
        arclength: f64,
        newton_iterations: u32,
    ) -> HbPoint {
        let n = self.n;
        let x = &u[..n];
        let omega = u[n];
        let residual = self.sys.residual_norm(x, omega).unwrap_or(f64::INFINITY);
        let (s1, phase1) = harmonic(x, 1);
        let (s2, phase2) = harmonic(x, 2);
        let mu = fl.multipliers;
        HbPoint {
            omega,
            force: self.force(),
            s0: x[0],
            s1,
            s2,
            phase1,
            phase2,
            stable: fl.max_abs < 1.0,
            floquet_max_abs: fl.max_abs,
            floquet_multipliers: [[mu[0].re, mu[0].im], [mu[1].re, mu[1].im]],
            z_min: fl.z_min,
            z_max: fl.z_max,
            contact_loss: fl.separated,
            d_omega_ds,
            arclength,
            newton_iterations,
            residual,
            coefficients: x.to_vec(),
        }
    }

    /// The unit tangent (scaled) at `u` after a fixed-`Ω` solve (its factorization is current):
    /// oriented to increasing `Ω`.
    fn tangent_after_fixed(&mut self, t_hat: &mut [f64]) -> bool {
        let dim = self.n + 1;
        self.newton.tangent(dim, &mut self.z);
        scaled_unit(&self.z, &self.scales, t_hat)
    }

    /// A point at fixed `Ω`, from a guess `u` (solved in place), with its tangent and stability.
    pub(crate) fn point_at_fixed(
        &mut self,
        u: &mut [f64],
    ) -> std::result::Result<HbPoint, (NewtonFailure, NewtonReport)> {
        let rep = self.solve_fixed(u)?;
        let mut t_hat = vec![0.0; self.n + 1];
        let d_omega_ds = if self.tangent_after_fixed(&mut t_hat) {
            t_hat[self.n]
        } else {
            0.0
        };
        let fl = self
            .floquet_at(u)
            .map_err(|e| (NewtonFailure::Eval(e), rep))?;
        Ok(self.make_point(u, &fl, d_omega_ds, 0.0, rep.iterations))
    }
}

/// `F / min_Ω |p0 − Ω² + iΩ q0|` over the window, capped at `max(1, F)`.
fn auto_amplitude_scale<M: Oscillator>(model: &M, force: f64, settings: &HbSettings) -> f64 {
    let (_, p0, q0) = model.g_and_jacobian(0.0, 0.0);
    let den = |w: f64| (p0 - w * w).hypot(w * q0);
    let (lo, hi) = (settings.omega_min, settings.omega_max);
    let mut d = den(lo).min(den(hi));
    if p0 > 0.0 {
        let w0 = p0.sqrt();
        if w0 > lo && w0 < hi {
            d = d.min(den(w0));
        }
    }
    for i in 1..200 {
        d = d.min(den(lo + (hi - lo) * f64::from(i) / 200.0));
    }
    let a = (force / d).min(force.max(1.0));
    if a.is_finite() && a > 0.0 { a } else { force }
}

/// The input checks shared by the public functions.
fn check(force: f64, settings: &HbSettings) -> Result<()> {
    positive("force", force)?;
    settings.validate()
}

/// The coefficient vector `guess` resized to `n` (zero-padded or truncated).
fn resized(guess: &[f64], n: usize) -> Vec<f64> {
    let mut x = vec![0.0; n];
    for (d, s) in x.iter_mut().zip(guess) {
        *d = *s;
    }
    x
}

/// One periodic solution at `Ω`, with its Floquet stability.
///
/// Newton at fixed `Ω` starts from `guess` (harmonic coefficients `[c0, a1, b1, …]` of any
/// length: zero-padded or truncated to `2H + 1`, so a solution at another `H` is a good guess) or,
/// when `None`, from the response of the system linearized at rest, ramping the force in stages if
/// that fails. Which solution it finds where several coexist depends on the guess.
///
/// # Errors
/// [`DynamicsError::InvalidInput`] for `force` not finite and > 0, `omega` not finite and > 0, a
/// non-finite guess or invalid settings (`omega_min`/`omega_max` are not used here but are
/// validated); [`DynamicsError::HarmonicBalance`] when Newton fails (reason
/// [`HbFailure::NewtonFailed`], or [`HbFailure::ContactLoss`] when the orbit leaves the model's
/// domain).
pub fn hb_solve<M: Oscillator>(
    model: &M,
    force: f64,
    omega: f64,
    guess: Option<&[f64]>,
    settings: &HbSettings,
) -> Result<HbPoint> {
    check(force, settings)?;
    positive("omega", omega)?;
    let mut ctx = Context::new(model, force, settings);
    let n = ctx.n;
    let mut u = match guess {
        Some(g) => {
            for &c in g {
                finite("guess", c)?;
            }
            let mut u = resized(g, n + 1);
            u[n] = omega;
            u
        }
        None => ctx.start_at(omega)?.0,
    };
    ctx.point_at_fixed(&mut u)
        .map_err(|(f, rep)| ctx.failure(f, omega, rep, 0.0, None))
}

/// Every solution of `branch` at `Ω`: each pair of neighbouring points (within a segment) whose
/// frequencies bracket `Ω` gives a guess (linear interpolation of its end points) for [`hb_solve`]; solutions closer than 1e-8 (in
/// the scaled metric) to one already found are dropped. Sorted by increasing `S1`. Use it to put
/// harmonic-balance points on a sweep's frequency grid.
///
/// # Errors
/// As [`hb_solve`]; [`DynamicsError::InvalidInput`] when `branch` was computed with a different
/// number of harmonics (its coefficient vectors have another length).
pub fn hb_solutions_at<M: Oscillator>(
    model: &M,
    force: f64,
    branch: &HbBranch,
    omega: f64,
    settings: &HbSettings,
) -> Result<Vec<HbPoint>> {
    check(force, settings)?;
    positive("omega", omega)?;
    let mut ctx = Context::new(model, force, settings);
    let n = ctx.n;
    let mut found: Vec<HbPoint> = Vec::new();
    let pairs = branch
        .segments
        .iter()
        .flat_map(|seg| branch.points[seg.start..seg.start + seg.len].windows(2));
    for pair in pairs {
        let (a, b) = (&pair[0], &pair[1]);
        if a.coefficients.len() != n || b.coefficients.len() != n {
            return Err(DynamicsError::InvalidInput {
                field: "branch",
                value: a.coefficients.len() as f64,
                reason: "coefficient vectors must have length 2H + 1 of these settings",
            });
        }
        let (lo, hi) = (a.omega.min(b.omega), a.omega.max(b.omega));
        if omega < lo || omega > hi {
            continue;
        }
        let span = b.omega - a.omega;
        let lambda = if span.abs() > 0.0 {
            (omega - a.omega) / span
        } else {
            0.0
        };
        let mut u: Vec<f64> = a
            .coefficients
            .iter()
            .zip(&b.coefficients)
            .map(|(ca, cb)| ca + lambda * (cb - ca))
            .collect();
        u.push(omega);
        let p = ctx
            .point_at_fixed(&mut u)
            .map_err(|(f, rep)| ctx.failure(f, omega, rep, 0.0, Some(a)))?;
        let duplicate = found.iter().any(|q| {
            q.coefficients
                .iter()
                .zip(&p.coefficients)
                .map(|(x, y)| ((x - y) / ctx.amplitude_scale).abs())
                .fold(0.0_f64, f64::max)
                < 1e-8
        });
        if !duplicate {
            found.push(p);
        }
    }
    found.sort_by(|a, b| a.s1.total_cmp(&b.s1));
    Ok(found)
}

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

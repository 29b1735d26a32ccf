//! Semi-smooth Newton on the discrete Reynolds system with the complementarity P ≥ 0.
//!
//! The cavitation condition is the complementarity P_i ≥ 0, −r_i ≥ 0, P_i r_i = 0, written as
//! φ_i = min(c P_i, −r_i/σ) = 0 with σ the flux scale of the problem and c large; each iteration uses the
//! generalised Jacobian of φ (row P_i = 0 where c P_i < −r_i/σ, the Reynolds row elsewhere), a
//! backtracking line search on |φ|² and a projection onto P ≥ 0. After each factorisation, chord
//! steps reuse it for as long as every full step halves max |φ|. With a two-grid solver
//! ([`crate::twogrid`]) each iteration instead solves for its direction by preconditioned GMRES
//! to a relative tolerance (an inexact Newton step), with the same line search and test.

use serde::{Deserialize, Serialize};

use crate::linalg::DenseLu;
use crate::system::{Fields, Squeeze, System};
use crate::twogrid::TwoGrid;

/// Settings of one Newton solve.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NewtonSettings {
    /// Converged when max |φ_i| (the Reynolds rows as a fraction of the flux scale σ; or its
    /// round-off floor 100 ε_mach max(ρ̄H)/σ, if larger) and the relative load residual are at
    /// most this, and the last step changed P by at most `100 × tolerance` (max norm).
    pub tolerance: f64,
    /// Iteration cap of one solve.
    pub max_iterations: u32,
    /// Smallest line-search factor before a step is taken undamped-regardless.
    pub min_damping: f64,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 40,
            min_damping: 1.0 / 256.0,
        }
    }
}

/// What closes the system besides the Reynolds rows.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Closure {
    /// H00 is an unknown and ∫P dX = target.
    Load { target: f64 },
    /// H00 is given.
    FixedH00,
}

/// The discrete unknowns: nodal pressures (ends included, both 0), H00 and the cavitated set.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct State {
    pub(crate) p: Vec<f64>,
    pub(crate) h00: f64,
    pub(crate) cav: Vec<bool>,
}

/// Iterations and residuals of a Newton solve.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, serde::Deserialize)]
pub struct NewtonReport {
    /// Damped Newton steps from a fresh linearisation: each a Jacobian factorisation, or a
    /// GMRES solve on the two-grid path.
    pub iterations: u32,
    /// Chord steps: full steps that reused the last factorisation.
    pub chord_steps: u32,
    /// max |φ_i|: the Reynolds rows over the flux scale σ (cavitated rows: P_i).
    pub reynolds_residual: f64,
    /// |ΔX Σ P − F|/F (0 when H00 is imposed).
    pub load_residual: f64,
    /// max |ΔP_i| of the last step.
    pub step: f64,
    /// GMRES iterations over all steps (0 on the dense path).
    #[serde(default)]
    pub krylov_iterations: u32,
    /// The largest final GMRES residual of a step relative to its right-hand side (0 on the
    /// dense path).
    #[serde(default)]
    pub krylov_residual: f64,
}

/// Buffers of the Newton solver for one grid.
pub(crate) struct Workspace {
    pub(crate) lu: DenseLu,
    /// Whether `lu` holds a successful factorisation (of the last full Newton step).
    pub(crate) factored: bool,
    pub(crate) fields: Fields,
    trial: Fields,
    trial_p: Vec<f64>,
    delta: Vec<f64>,
}

impl Workspace {
    pub(crate) fn new(nodes: usize) -> Self {
        Self {
            lu: DenseLu::new(nodes - 1),
            factored: false,
            fields: Fields::new(nodes),
            trial: Fields::new(nodes),
            trial_p: vec![0.0; nodes],
            delta: vec![0.0; nodes - 1],
        }
    }
}

/// The flux scale σ: c_e H_min plus the flux the squeeze term carries over the domain.
fn flux_scale(sys: &System, f: &Fields, squeeze: Option<Squeeze<'_>>) -> f64 {
    let n = sys.nodes();
    let mut s = sys.entrainment * f.min_film().abs();
    if let Some(q) = squeeze {
        let len = sys.grid.outlet() - sys.grid.x0;
        let mut smax = 0.0_f64;
        for i in 1..n - 1 {
            smax = smax.max((q.coef * f.g[i + 1] + q.history[i]).abs());
        }
        s += len * smax;
    }
    s.max(1e-300)
}

/// The round-off floor of max |φ|: the Couette differences of g = ρ̄H cancel to about
/// ε_mach · max g, which at high M (σ ≪ max g) is far above any relative tolerance.
fn roundoff_floor(f: &Fields, sigma: f64) -> f64 {
    let gmax = f.g.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
    ROUNDOFF_FACTOR * f64::EPSILON * gmax / sigma
}

/// Relative pressure (to max P) below which a node counts as unpressurised.
const PRESSURE_FLOOR: f64 = 1e-14;

/// Safety factor on the round-off floor (the rows sum a few dozen terms of size max g).
const ROUNDOFF_FACTOR: f64 = 100.0;

/// A chord step (the last factorisation reused) is kept only if it cuts the merit |φ|² + load²
/// to this fraction (max |φ| by about half): on 1001 nodes a factorisation costs as much as
/// a dozen chord steps, so slower contraction pays for a new one.
const CHORD_MERIT_RATIO: f64 = 0.25;

/// Chord steps after one factorisation, at most.
const MAX_CHORD_STEPS: u32 = 30;

/// max |φ|, the load residual and the merit |φ|² + load² at an evaluated state; updates the
/// cavitated set to the NCP's choice when `update` is set.
fn measure(
    sys: &System,
    p: &[f64],
    f: &Fields,
    sigma: f64,
    closure: Closure,
    cav: &mut [bool],
    update: bool,
) -> (f64, f64, f64) {
    let n = sys.nodes();
    let mut worst = 0.0_f64;
    let mut merit = 0.0;
    // pressures below this count as zero for the cavitation switch (a node left at 1e-28 by
    // the last step otherwise makes the active set cycle between two states)
    let floor = PRESSURE_FLOOR * p.iter().fold(0.0_f64, |a, &b| a.max(b));
    for i in 1..n - 1 {
        let rs = -f.res[i - 1] / sigma;
        let cp = if p[i] > floor { f64::INFINITY } else { 0.0 };
        if update {
            cav[i] = cp < rs;
        }
        let phi = cp.min(rs);
        worst = worst.max(phi.abs());
        merit += phi * phi;
    }
    let load = match closure {
        Closure::Load { target } => (sys.load_integral(p) - target) / target,
        Closure::FixedH00 => 0.0,
    };
    (worst, load.abs(), merit + load * load)
}

/// Solves the system from `state` (updated in place, also on failure). `Err` carries the report
/// of the failed run.
pub(crate) fn solve(
    sys: &System,
    state: &mut State,
    closure: Closure,
    squeeze: Option<Squeeze<'_>>,
    settings: &NewtonSettings,
    ws: &mut Workspace,
    mut krylov: Option<&mut TwoGrid<'_>>,
) -> Result<NewtonReport, NewtonReport> {
    let n = sys.nodes();
    let m = n - 2;
    let with_h00 = matches!(closure, Closure::Load { .. });
    let dim = if with_h00 { m + 1 } else { m };
    let sq_coef = squeeze.map_or(0.0, |q| q.coef);
    let mut report = NewtonReport {
        step: f64::INFINITY,
        ..NewtonReport::default()
    };
    sys.evaluate(&state.p, state.h00, squeeze, &mut ws.fields);
    if !ws.fields.min_film().is_finite() || ws.fields.min_film() <= 0.0 {
        report.reynolds_residual = f64::INFINITY;
        return Err(report);
    }
    let (mut worst, mut load_res, mut merit, mut floor) =
        remeasure(sys, state, closure, squeeze, ws, &mut report);
    let converged = |worst: f64, load_res: f64, step: f64, floor: f64| {
        worst <= settings.tolerance.max(floor)
            && load_res <= settings.tolerance
            && step <= 100.0 * settings.tolerance
    };
    for _ in 0..settings.max_iterations {
        if converged(worst, load_res, report.step, floor) {
            return Ok(report);
        }
        report.iterations += 1;
        let load_w = match closure {
            Closure::Load { target } => Some(sys.grid.dx / target),
            Closure::FixedH00 => None,
        };
        if let Some(tg) = krylov.as_deref_mut() {
            let Some(w) = load_w else {
                return Err(report);
            };
            newton_rhs(sys, state, closure, ws);
            let sigma = flux_scale(sys, &ws.fields, squeeze);
            let fields = &ws.fields;
            let solved = tg.direction(
                sys,
                &state.p,
                fields,
                &state.cav,
                sigma,
                w,
                &mut ws.delta[..dim],
            );
            match solved {
                Ok((its, rel)) => {
                    report.krylov_iterations += its;
                    report.krylov_residual = report.krylov_residual.max(rel);
                }
                Err(e) => {
                    report.krylov_iterations += e.iterations;
                    report.krylov_residual = f64::INFINITY;
                    return Err(report);
                }
            }
        } else {
            sys.jacobian(
                &state.p,
                &ws.fields,
                sq_coef,
                &state.cav,
                load_w,
                ws.lu.matrix(dim),
            );
            ws.factored = ws.lu.factor().is_ok();
            if !ws.factored {
                return Err(report);
            }
            newton_direction(sys, state, closure, ws, dim);
        }
        if ws.delta[..dim].iter().any(|d| !d.is_finite()) {
            return Err(report);
        }
        let mut theta = 1.0;
        loop {
            let (h00, trial) = trial_step(sys, state, closure, squeeze, ws, theta, with_h00);
            let ok = trial.is_some();
            let trial_merit = trial.unwrap_or(f64::INFINITY);
            if ok
                && trial_merit.is_finite()
                && (trial_merit <= (1.0 - 1e-4 * theta) * merit || theta <= settings.min_damping)
            {
                report.step = accept(state, ws, h00);
                break;
            }
            theta *= 0.5;
            if theta < settings.min_damping * 0.5 {
                // no admissible step (the film closes for every damping): give up
                return Err(report);
            }
        }
        (worst, load_res, merit, floor) = remeasure(sys, state, closure, squeeze, ws, &mut report);
        // chord steps: reuse the factorisation while each full step contracts fast (a change
        // of the cavitated set makes the reused rows inexact, which the contraction test
        // catches); otherwise factor afresh
        let mut chords = 0;
        while krylov.is_none()
            && chords < MAX_CHORD_STEPS
            && !converged(worst, load_res, report.step, floor)
        {
            newton_direction(sys, state, closure, ws, dim);
            if ws.delta[..dim].iter().any(|d| !d.is_finite()) {
                break;
            }
            let (h00, trial) = trial_step(sys, state, closure, squeeze, ws, 1.0, with_h00);
            // (a NaN merit fails this too)
            match trial {
                Some(tm) if tm <= CHORD_MERIT_RATIO * merit => {}
                _ => break,
            }
            report.step = accept(state, ws, h00);
            (worst, load_res, merit, floor) =
                remeasure(sys, state, closure, squeeze, ws, &mut report);
            report.chord_steps += 1;
            chords += 1;
        }
    }
    if converged(worst, load_res, report.step, floor) {
        return Ok(report);
    }
    Err(report)
}

/// Factors the Jacobian at `state` (whose fields `ws.fields` holds) into `ws.lu`, for use as
/// the coarse grid of the next finer level; records the outcome in `ws.factored`.
pub(crate) fn factor_at(sys: &System, state: &State, closure: Closure, ws: &mut Workspace) {
    let m = sys.nodes() - 2;
    let (load_w, dim) = match closure {
        Closure::Load { target } => (Some(sys.grid.dx / target), m + 1),
        Closure::FixedH00 => (None, m),
    };
    sys.jacobian(
        &state.p,
        &ws.fields,
        0.0,
        &state.cav,
        load_w,
        ws.lu.matrix(dim),
    );
    ws.factored = ws.lu.factor().is_ok();
}

/// Evaluates the trial state P + θΔ (projected onto P ≥ 0) and H00 + θΔ_H into `ws.trial`:
/// its H00 and its merit, `None` where the film closes or the merit is not finite.
fn trial_step(
    sys: &System,
    state: &mut State,
    closure: Closure,
    squeeze: Option<Squeeze<'_>>,
    ws: &mut Workspace,
    theta: f64,
    with_h00: bool,
) -> (f64, Option<f64>) {
    let n = sys.nodes();
    ws.trial_p[0] = 0.0;
    ws.trial_p[n - 1] = 0.0;
    for i in 1..n - 1 {
        ws.trial_p[i] = (state.p[i] + theta * ws.delta[i - 1]).max(0.0);
    }
    let h00 = if with_h00 {
        state.h00 + theta * ws.delta[n - 2]
    } else {
        state.h00
    };
    sys.evaluate(&ws.trial_p, h00, squeeze, &mut ws.trial);
    let hmin = ws.trial.min_film();
    if !(hmin.is_finite() && hmin > 0.0) {
        return (h00, None);
    }
    let s = flux_scale(sys, &ws.trial, squeeze);
    let (_, _, merit) = measure(
        sys,
        &ws.trial_p,
        &ws.trial,
        s,
        closure,
        &mut state.cav,
        false,
    );
    (h00, merit.is_finite().then_some(merit))
}

/// Makes the trial the state; returns max |ΔP| of the step.
fn accept(state: &mut State, ws: &mut Workspace, h00: f64) -> f64 {
    let n = state.p.len();
    let step = (1..n - 1)
        .map(|i| (ws.trial_p[i] - state.p[i]).abs())
        .fold(0.0, f64::max);
    state.p.copy_from_slice(&ws.trial_p);
    state.h00 = h00;
    std::mem::swap(&mut ws.fields, &mut ws.trial);
    step
}

/// max |φ|, the load residual, the merit and the round-off floor at the accepted state (the
/// cavitated set updated), recorded in `report`.
fn remeasure(
    sys: &System,
    state: &mut State,
    closure: Closure,
    squeeze: Option<Squeeze<'_>>,
    ws: &Workspace,
    report: &mut NewtonReport,
) -> (f64, f64, f64, f64) {
    let sigma = flux_scale(sys, &ws.fields, squeeze);
    let (worst, load, merit) = measure(
        sys,
        &state.p,
        &ws.fields,
        sigma,
        closure,
        &mut state.cav,
        true,
    );
    report.reynolds_residual = worst;
    report.load_residual = load;
    (worst, load, merit, roundoff_floor(&ws.fields, sigma))
}

/// The Newton direction at `state` with the current factorisation, into `ws.delta[..dim]`.
fn newton_direction(sys: &System, state: &State, closure: Closure, ws: &mut Workspace, dim: usize) {
    newton_rhs(sys, state, closure, ws);
    ws.lu.solve(&mut ws.delta[..dim]);
}

/// The right-hand side of the Newton step into `ws.delta`: −φ on the Reynolds rows (−P on the
/// cavitated ones) and the load row.
fn newton_rhs(sys: &System, state: &State, closure: Closure, ws: &mut Workspace) {
    let n = sys.nodes();
    for i in 1..n - 1 {
        ws.delta[i - 1] = if state.cav[i] {
            -state.p[i]
        } else {
            -ws.fields.res[i - 1]
        };
    }
    if let Closure::Load { target } = closure {
        ws.delta[n - 2] = -(sys.load_integral(&state.p) - target) / target;
    }
}

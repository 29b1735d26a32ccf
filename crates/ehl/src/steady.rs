//! The steady solver: nested grids, semi-smooth Newton on (P, H00), continuation in ᾱ.

use serde::{Deserialize, Serialize};
use wheelrail_validate::{at_least, positive};

use crate::error::EhlError;
use crate::grid::{Grid, GridSettings};
use crate::model::Problem;
use crate::newton::{self, Closure, NewtonReport, NewtonSettings, State, Workspace};
use crate::system::{Fields, System};
use crate::twogrid::{LinearSolver, TwoGrid};

/// The continuation path used where Newton fails directly: from the easy problem
/// (min(M, `start_m`), L = 0) to the target along log M and L linearly in a path parameter
/// t ∈ [0, 1], with an adaptive step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContinuationSettings {
    /// M at the start of the path (where Newton from the Hertz pressure is reliable).
    pub start_m: f64,
    /// First step in t.
    pub initial_step: f64,
    /// Smallest step before giving up.
    pub min_step: f64,
    /// Cap on continuation solves per grid level.
    pub max_steps: u32,
}

impl Default for ContinuationSettings {
    fn default() -> Self {
        Self {
            start_m: 5.0,
            initial_step: 0.25,
            min_step: 1.0 / 512.0,
            max_steps: 200,
        }
    }
}

/// Settings of the steady solver.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SteadySettings {
    /// The finest grid (the one the solution is given on).
    pub grid: GridSettings,
    /// Newton's settings on every level.
    pub newton: NewtonSettings,
    /// The ᾱ continuation used where Newton fails directly.
    pub continuation: ContinuationSettings,
    /// Coarser levels halve the interval count while they keep at least this many nodes (and
    /// the count stays whole); the coarsest is solved first and interpolated upwards.
    pub coarsest_nodes: usize,
    /// How the Newton steps solve for their directions.
    #[serde(default)]
    pub linear: LinearSolver,
}

impl Default for SteadySettings {
    fn default() -> Self {
        Self {
            grid: GridSettings::default(),
            newton: NewtonSettings::default(),
            continuation: ContinuationSettings::default(),
            coarsest_nodes: 121,
            linear: LinearSolver::default(),
        }
    }
}

/// A sharp pressure maximum downstream of the centre (the EHL pressure spike; see
/// [`SPIKE_WINDOW`] and [`SPIKE_PROMINENCE`] for the definition).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct PressureSpike {
    /// Location X of the spike.
    pub x: f64,
    /// Its pressure P.
    pub pressure: f64,
    /// Its height above the lowest pressure within [`SPIKE_WINDOW`] upstream.
    pub prominence: f64,
}

/// The Newton work of one grid level.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct LevelReport {
    /// Grid nodes.
    pub nodes: usize,
    /// The final Newton solve at full ᾱ.
    pub newton: NewtonReport,
    /// Continuation solves (0 when Newton converged directly).
    pub continuation_steps: u32,
    /// Newton iterations including those of the continuation.
    pub iterations: u32,
    /// Whether the two-grid Newton–Krylov solve failed and the level was solved densely.
    #[serde(default)]
    pub krylov_fallback: bool,
}

/// Diagnostics of a steady solve.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct SteadyDiagnostics {
    /// Coarsest level first.
    pub levels: Vec<LevelReport>,
    /// Newton iterations over all levels and continuation steps.
    pub iterations: u32,
    /// Final max |φ| on the finest grid.
    pub reynolds_residual: f64,
    /// Final relative load residual.
    pub load_residual: f64,
}

/// A steady solution on the finest grid, in the reference scaling of its problem.
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct SteadySolution {
    /// The problem solved.
    pub problem: Problem,
    /// The settings used.
    pub settings: SteadySettings,
    /// Load as a fraction of the reference load, (2/π)∫P dX.
    pub load_ratio: f64,
    /// The domain actually used: inlet X.
    pub domain_inlet: f64,
    /// Outlet X.
    pub domain_outlet: f64,
    /// Node coordinates X_i.
    pub x: Vec<f64>,
    /// Pressure P_i = p/p_h.
    pub pressure: Vec<f64>,
    /// Film H_i = h R/b².
    pub film: Vec<f64>,
    /// The rigid-body approach constant H00 (elastic reference: see the crate docs).
    pub h00: f64,
    /// ∫ P dX (π/2 at the reference load).
    pub load_integral: f64,
    /// H_c = H(X = 0).
    pub central_film: f64,
    /// H_c in Moes' units, (8M/π) H_c.
    pub central_film_moes: f64,
    /// Moes' formula for the same (M, L) at this load, in Moes' units (for comparison).
    pub moes_formula_central_film: f64,
    /// Minimum film H_min.
    pub minimum_film: f64,
    /// H_min in Moes' units.
    pub minimum_film_moes: f64,
    /// Location of H_min.
    pub minimum_film_x: f64,
    /// Maximum pressure.
    pub peak_pressure: f64,
    /// Its location.
    pub peak_pressure_x: f64,
    /// The pressure spike, when there is one.
    pub spike: Option<PressureSpike>,
    /// The first cavitated node downstream of the pressure peak.
    pub cavitation_x: f64,
    /// Iterations and residuals.
    pub diagnostics: SteadyDiagnostics,
    #[serde(skip)]
    pub(crate) cavitated: Vec<bool>,
}

/// Solves the steady problem at the reference load (∫P dX = π/2).
///
/// # Errors
/// As [`solve_steady_at_load`].
pub fn solve_steady(
    problem: &Problem,
    settings: &SteadySettings,
) -> Result<SteadySolution, EhlError> {
    solve_steady_at_load(problem, 1.0, settings)
}

/// The domain ends for this problem (see [`crate::grid::Domain`]), from the film of the
/// reference load: every load of one problem is solved on the same grid, so that steady
/// solutions at different loads (and their finite differences) share one discretisation.
pub(crate) fn domain_ends(problem: &Problem, grid: &GridSettings) -> (f64, f64) {
    grid.ends(estimated_film(problem, 1.0))
}

/// Moes' central film at this load, in H units of the reference scaling.
fn estimated_film(problem: &Problem, load_ratio: f64) -> f64 {
    let moes = crate::model::moes_central_film(problem.m() * load_ratio, problem.l());
    moes / problem.moes_factor()
}

/// Solves the steady problem with ∫P dX = (π/2)·`load_ratio` in the reference scaling of
/// `problem` (b, p_h and the elastic reference of the reference load).
///
/// # Errors
/// [`EhlError::InvalidValue`]/[`EhlError::InvalidCount`] for invalid settings,
/// [`EhlError::NoPressure`] without entrainment (no steady film carries a load),
/// [`EhlError::NotConverged`] when Newton and the continuation fail.
pub fn solve_steady_at_load(
    problem: &Problem,
    load_ratio: f64,
    settings: &SteadySettings,
) -> Result<SteadySolution, EhlError> {
    solve_levels(problem, load_ratio, settings).map(|(fine, _)| fine)
}

/// [`solve_steady`], and the solution of the second-finest grid level (half the intervals),
/// when the nested grids have one and it converged: the same discrete solution that
/// [`solve_steady`] gives with that node count (the same levels, solved the same way).
pub(crate) fn solve_steady_with_coarse(
    problem: &Problem,
    settings: &SteadySettings,
) -> Result<(SteadySolution, Option<SteadySolution>), EhlError> {
    solve_levels(problem, 1.0, settings)
}

fn solve_levels(
    problem: &Problem,
    load_ratio: f64,
    settings: &SteadySettings,
) -> Result<(SteadySolution, Option<SteadySolution>), EhlError> {
    positive("load_ratio", load_ratio)?;
    settings.grid.validate()?;
    at_least(
        "coarsest_nodes",
        settings.coarsest_nodes as u64,
        9,
        "at least 9 nodes",
    )?;
    positive("newton.tolerance", settings.newton.tolerance)?;
    positive("continuation.min_step", settings.continuation.min_step)?;
    positive("continuation.start_m", settings.continuation.start_m)?;
    positive(
        "continuation.initial_step",
        settings.continuation.initial_step,
    )?;
    if let LinearSolver::TwoGrid(tg) = settings.linear {
        positive("linear.tolerance", tg.tolerance)?;
        at_least("linear.block", tg.block as u64, 1, "at least one row")?;
        at_least(
            "linear.max_iterations",
            u64::from(tg.max_iterations),
            1,
            "at least one GMRES iteration",
        )?;
    }
    if problem.options().entrainment <= 0.0 {
        return Err(EhlError::NoPressure { load_integral: 0.0 });
    }
    let (inlet, outlet) = domain_ends(problem, &settings.grid);

    let mut sizes = vec![settings.grid.nodes];
    while {
        let n = *sizes.last().expect("non-empty");
        (n - 1) % 2 == 0 && (n - 1) / 2 + 1 >= settings.coarsest_nodes
    } {
        let n = *sizes.last().expect("non-empty");
        sizes.push((n - 1) / 2 + 1);
    }
    sizes.reverse();

    let mut levels: Vec<LevelReport> = Vec::with_capacity(sizes.len());
    let mut total = 0;
    let mut state: Option<State> = None;
    let mut last: Option<(System, Workspace)> = None;
    let mut coarse = None;
    for (index, &nodes) in sizes.iter().enumerate() {
        let grid = Grid::new(nodes, inlet, outlet);
        let sys = System::new(problem, grid, settings.grid.elastic_reference);
        let start = match &state {
            None => initial_state(&sys, problem, load_ratio),
            Some(coarse) => prolong(coarse, nodes),
        };
        let mut ws = Workspace::new(nodes);
        // the previous level's factorisation is the coarse grid of this one
        let coarse_lu = match (&state, &mut last) {
            (Some(_), Some((prev, prev_ws))) if prev_ws.factored => {
                Some((&mut prev_ws.lu, prev.nodes()))
            }
            _ => None,
        };
        let finer_follows = index + 1 < sizes.len();
        match solve_level(
            &sys,
            problem,
            start,
            load_ratio,
            settings,
            &mut ws,
            coarse_lu,
            finer_follows,
        ) {
            Ok((st, level)) => {
                total += level.iterations;
                levels.push(level);
                if index + 2 == sizes.len() {
                    let coarse_settings = SteadySettings {
                        grid: GridSettings {
                            nodes,
                            ..settings.grid
                        },
                        ..*settings
                    };
                    coarse = Some(extract(
                        problem,
                        &coarse_settings,
                        load_ratio,
                        &sys,
                        &st,
                        &ws.fields,
                        SteadyDiagnostics {
                            levels: levels.clone(),
                            iterations: total,
                            reynolds_residual: level.newton.reynolds_residual,
                            load_residual: level.newton.load_residual,
                        },
                    ));
                }
                state = Some(st);
                last = Some((sys, ws));
            }
            // a grid too coarse for a thin film has no usable discrete solution: start afresh
            // on the next finer level
            Err(EhlError::NotConverged { iterations, .. }) if index + 1 < sizes.len() => {
                total += iterations;
                state = None;
                coarse = None;
            }
            Err(e) => return Err(e),
        }
    }
    let st = state.expect("at least one level");
    let (sys, ws) = last.expect("at least one level");
    let fine = levels.last().expect("at least one level").newton;
    let solution = extract(
        problem,
        settings,
        load_ratio,
        &sys,
        &st,
        &ws.fields,
        SteadyDiagnostics {
            levels,
            iterations: total,
            reynolds_residual: fine.reynolds_residual,
            load_residual: fine.load_residual,
        },
    );
    Ok((solution, coarse))
}

/// The Hertz pressure of this load (half-width and peak √w in the reference scaling; wider for
/// thick films) and the
/// H00 that puts Moes' film at X = 0.
fn initial_state(sys: &System, problem: &Problem, load_ratio: f64) -> State {
    let n = sys.nodes();
    // a thick film spreads its pressure over the width (2 H_est)^{1/2} of its inlet, wider
    // than the Hertz zone (M ≲ 2): a Hertz-like start of that width and the same load
    let width = (2.0 * estimated_film(problem, load_ratio)).sqrt();
    let a = load_ratio.sqrt().max(width);
    let peak = load_ratio / a;
    let mut p: Vec<f64> = (0..n)
        .map(|i| {
            let x = sys.grid.x(i as isize) / a;
            peak * (1.0 - x * x).max(0.0).sqrt()
        })
        .collect();
    p[0] = 0.0;
    p[n - 1] = 0.0;
    let mut def = vec![0.0; n + 1];
    sys.deformation(&p, &mut def);
    let centre: f64 = sys
        .grid
        .weights_at(0.0)
        .iter()
        .map(|&(k, w)| w * (0.5 * sys.grid.x(k as isize).powi(2) + def[k + 1]))
        .sum();
    State {
        p,
        h00: estimated_film(problem, load_ratio) - centre,
        cav: vec![false; n],
    }
}

/// Linear interpolation of a state from a grid with half as many intervals.
fn prolong(coarse: &State, nodes: usize) -> State {
    let mut p = vec![0.0; nodes];
    for (i, v) in p.iter_mut().enumerate() {
        *v = if i % 2 == 0 {
            coarse.p[i / 2]
        } else {
            0.5 * (coarse.p[i / 2] + coarse.p[i / 2 + 1])
        };
    }
    State {
        p,
        h00: coarse.h00,
        cav: vec![false; nodes],
    }
}

/// Newton on the target (two-grid Newton–Krylov where the settings and a factorised coarse
/// level allow, the dense Newton if that fails); if it fails, continuation from the easy
/// problem (see [`ContinuationSettings`]), restarted from the Hertz pressure. With
/// `finer_follows`, the level ends with a factorisation at its solution (`ws.factored`).
#[allow(clippy::too_many_arguments)]
fn solve_level(
    sys: &System,
    problem: &Problem,
    start: State,
    load_ratio: f64,
    settings: &SteadySettings,
    ws: &mut Workspace,
    coarse: Option<(&mut crate::linalg::DenseLu, usize)>,
    finer_follows: bool,
) -> Result<(State, LevelReport), EhlError> {
    let closure = Closure::Load {
        target: 0.5 * std::f64::consts::PI * load_ratio,
    };
    let nodes = sys.nodes();
    let mut iterations = 0;
    let mut krylov_fallback = false;
    if let (LinearSolver::TwoGrid(tg), Some((lu, coarse_nodes))) = (settings.linear, coarse)
        && nodes > tg.dense_nodes
    {
        let mut st = start.clone();
        let mut krylov = TwoGrid::new(sys, lu, coarse_nodes, tg);
        let r = newton::solve(
            sys,
            &mut st,
            closure,
            None,
            &settings.newton,
            ws,
            Some(&mut krylov),
        );
        match r {
            Ok(r) => {
                if finer_follows {
                    newton::factor_at(sys, &st, closure, ws);
                }
                return Ok((
                    st,
                    LevelReport {
                        nodes,
                        newton: r,
                        continuation_steps: 0,
                        iterations: r.iterations,
                        krylov_fallback,
                    },
                ));
            }
            Err(r) => {
                iterations += r.iterations;
                krylov_fallback = true;
            }
        }
    }
    let mut st = start;
    match newton::solve(sys, &mut st, closure, None, &settings.newton, ws, None) {
        Ok(r) => {
            return Ok((
                st,
                LevelReport {
                    nodes,
                    newton: r,
                    continuation_steps: 0,
                    iterations: iterations + r.iterations,
                    krylov_fallback,
                },
            ));
        }
        Err(r) => iterations += r.iterations,
    }
    let fail = |r: NewtonReport, iterations: u32| EhlError::NotConverged {
        stage: "steady solve (continuation in M and L)",
        m: problem.m(),
        l: problem.l(),
        nodes,
        iterations,
        reynolds_residual: r.reynolds_residual,
        load_residual: r.load_residual,
        step: r.step,
    };
    let c = &settings.continuation;
    let m0 = problem.m().min(c.start_m);
    let at = |t: f64| -> Result<Problem, EhlError> {
        let m = (m0.ln() * (1.0 - t) + problem.m().ln() * t).exp();
        Problem::new(m, problem.l() * t, *problem.options())
    };
    let p0 = at(0.0)?;
    let sys0 = sys.with_problem(&p0);
    let mut st = initial_state(&sys0, &p0, load_ratio);
    let mut steps = 1;
    let mut last = match newton::solve(&sys0, &mut st, closure, None, &settings.newton, ws, None) {
        Ok(r) => {
            iterations += r.iterations;
            r
        }
        Err(r) => return Err(fail(r, iterations + r.iterations)),
    };
    let (mut t, mut dt) = (0.0_f64, c.initial_step);
    while t < 1.0 {
        if steps >= c.max_steps || dt < c.min_step {
            return Err(fail(last, iterations));
        }
        let t_try = (t + dt).min(1.0);
        let p_try = at(t_try)?;
        let sys_t = sys.with_problem(&p_try);
        let mut trial = st.clone();
        steps += 1;
        let r = newton::solve(
            &sys_t,
            &mut trial,
            closure,
            None,
            &settings.newton,
            ws,
            None,
        );
        match r {
            Ok(r) => {
                iterations += r.iterations;
                last = r;
                st = trial;
                t = t_try;
                dt *= 1.5;
            }
            Err(r) => {
                iterations += r.iterations;
                last = r;
                dt *= 0.5;
            }
        }
    }
    // leave the workspace fields at the target's solution
    sys.evaluate(&st.p, st.h00, None, &mut ws.fields);
    Ok((
        st,
        LevelReport {
            nodes,
            newton: last,
            continuation_steps: steps,
            iterations,
            krylov_fallback,
        },
    ))
}

/// Vertex of the parabola through (−1, a), (0, b), (1, c): (offset, value).
fn parabola_vertex(a: f64, b: f64, c: f64) -> (f64, f64) {
    let den = a - 2.0 * b + c;
    if den.abs() < 1e-300 {
        return (0.0, b);
    }
    let t = (0.5 * (a - c) / den).clamp(-1.0, 1.0);
    (t, b + 0.25 * (c - a) * t)
}

/// The pressure spike: the most downstream local maximum of P at X > 0 that stands at least
/// [`SPIKE_PROMINENCE`] × its own height above the lowest pressure within
/// [`SPIKE_WINDOW`] half-widths upstream of it (a sharp secondary peak, or a dip before it).
fn find_spike(x: &[f64], p: &[f64]) -> Option<PressureSpike> {
    let n = p.len();
    let last = (1..n - 1)
        .rev()
        .find(|&i| p[i] > p[i - 1] && p[i] >= p[i + 1] && p[i] > 0.0)?;
    if x[last] <= 0.0 {
        return None;
    }
    let (t, v) = parabola_vertex(p[last - 1], p[last], p[last + 1]);
    let base = (0..last)
        .rev()
        .take_while(|&i| x[i] >= x[last] - SPIKE_WINDOW)
        .map(|i| p[i])
        .fold(f64::INFINITY, f64::min);
    let prominence = v - base;
    (prominence >= SPIKE_PROMINENCE * v).then(|| PressureSpike {
        x: x[last] + t * (x[1] - x[0]),
        pressure: v,
        prominence,
    })
}

/// Window upstream of a candidate spike (units of b) in which its base is sought.
pub const SPIKE_WINDOW: f64 = 0.25;
/// Relative height above its base that makes a downstream maximum a spike.
pub const SPIKE_PROMINENCE: f64 = 0.05;

fn extract(
    problem: &Problem,
    settings: &SteadySettings,
    load_ratio: f64,
    sys: &System,
    st: &State,
    f: &Fields,
    diagnostics: SteadyDiagnostics,
) -> SteadySolution {
    let n = sys.nodes();
    let x: Vec<f64> = (0..n).map(|i| sys.grid.x(i as isize)).collect();
    let film: Vec<f64> = (0..n).map(|i| f.film(i as isize)).collect();
    let central: f64 = sys
        .grid
        .weights_at(0.0)
        .iter()
        .map(|&(k, w)| w * film[k])
        .sum();
    let dx = sys.grid.dx;
    let imin = (0..n)
        .min_by(|&a, &b| film[a].total_cmp(&film[b]))
        .expect("non-empty");
    let (tmin, hmin) = if imin > 0 && imin < n - 1 {
        parabola_vertex(film[imin - 1], film[imin], film[imin + 1])
    } else {
        (0.0, film[imin])
    };
    let ipk = (0..n)
        .max_by(|&a, &b| st.p[a].total_cmp(&st.p[b]))
        .expect("non-empty");
    let (tpk, ppk) = if ipk > 0 && ipk < n - 1 {
        parabola_vertex(st.p[ipk - 1], st.p[ipk], st.p[ipk + 1])
    } else {
        (0.0, st.p[ipk])
    };
    let cav_node = (ipk..n - 1).find(|&i| st.cav[i]).unwrap_or(n - 1);
    let factor = problem.moes_factor();
    SteadySolution {
        problem: *problem,
        settings: *settings,
        load_ratio,
        domain_inlet: sys.grid.x0,
        domain_outlet: sys.grid.outlet(),
        spike: find_spike(&x, &st.p),
        x,
        pressure: st.p.clone(),
        h00: st.h00,
        load_integral: sys.load_integral(&st.p),
        central_film: central,
        central_film_moes: central * factor,
        moes_formula_central_film: crate::model::moes_central_film(
            problem.m() * load_ratio,
            problem.l(),
        ),
        minimum_film: hmin,
        minimum_film_moes: hmin * factor,
        minimum_film_x: sys.grid.x(imin as isize) + tmin * dx,
        peak_pressure: ppk,
        peak_pressure_x: sys.grid.x(ipk as isize) + tpk * dx,
        cavitation_x: sys.grid.x(cav_node as isize),
        film,
        diagnostics,
        cavitated: st.cav.clone(),
    }
}

impl SteadySolution {
    /// The discrete state and operator of this solution (for linearisation and transients).
    pub(crate) fn system(&self) -> System {
        let grid = Grid::new(self.x.len(), self.domain_inlet, self.domain_outlet);
        System::new(&self.problem, grid, self.settings.grid.elastic_reference)
    }

    pub(crate) fn state(&self) -> State {
        State {
            p: self.pressure.clone(),
            h00: self.h00,
            cav: self.cavitated.clone(),
        }
    }
}

//! Time-accurate transient solution: BDF2 (a BDF1 first step) with semi-smooth Newton per step,
//! driven by an imposed approach Δ(T) (H00 = H00_ref − Δ) or an imposed load.

use serde::{Deserialize, Serialize};
use wheelrail_validate::positive;

use crate::error::EhlError;
use crate::grid::{Grid, GridSettings};
use crate::model::Problem;
use crate::newton::{self, Closure, NewtonReport, NewtonSettings, State, Workspace};
use crate::steady::{SteadySolution, domain_ends};
use crate::system::{Squeeze, System};

/// Settings of a transient run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransientSettings {
    /// Time step ΔT (units of b/u_m).
    pub time_step: f64,
    /// Newton's settings for each step.
    pub newton: NewtonSettings,
}

impl Default for TransientSettings {
    fn default() -> Self {
        Self {
            time_step: 0.01,
            newton: NewtonSettings::default(),
        }
    }
}

/// The state after one time step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct TransientSample {
    /// Time T at the end of the step.
    pub time: f64,
    /// H00(T).
    pub h00: f64,
    /// Mutual approach Δ = H00_ref − H00 (positive: the bodies come closer).
    pub approach: f64,
    /// ∫ P dX.
    pub load_integral: f64,
    /// H(X = 0).
    pub central_film: f64,
    /// min H over the grid nodes.
    pub minimum_film: f64,
    /// Newton's report of the step.
    pub newton: NewtonReport,
}

/// A transient solution advanced one step at a time.
pub struct Transient {
    problem: Problem,
    sys: System,
    state: State,
    ws: Workspace,
    settings: TransientSettings,
    /// g = ρ̄H at the current and the previous time level, node by node.
    g_now: Vec<f64>,
    g_prev: Option<Vec<f64>>,
    history: Vec<f64>,
    h00_ref: f64,
    time: f64,
    centre: Vec<(usize, f64)>,
}

impl Transient {
    /// Starts from a steady solution (T = 0), with Δ measured from its H00.
    ///
    /// # Errors
    /// [`EhlError::InvalidValue`] for a non-positive time step.
    pub fn from_steady(
        solution: &SteadySolution,
        settings: TransientSettings,
    ) -> Result<Self, EhlError> {
        let sys = solution.system();
        Self::start(solution.problem, sys, solution.state(), settings)
    }

    /// Starts from rest, P = 0 and the given H00 (e.g. for a squeeze film), on the domain of
    /// `grid` (as the steady solver would choose it).
    ///
    /// # Errors
    /// [`EhlError::InvalidValue`] for invalid settings or a non-positive initial film.
    pub fn at_rest(
        problem: &Problem,
        grid: &GridSettings,
        h00: f64,
        settings: TransientSettings,
    ) -> Result<Self, EhlError> {
        grid.validate()?;
        let (inlet, outlet) = domain_ends(problem, grid);
        let g = Grid::new(grid.nodes, inlet, outlet);
        let sys = System::new(problem, g, grid.elastic_reference);
        let n = grid.nodes;
        let state = State {
            p: vec![0.0; n],
            h00,
            cav: vec![false; n],
        };
        Self::start(*problem, sys, state, settings)
    }

    fn start(
        problem: Problem,
        sys: System,
        state: State,
        settings: TransientSettings,
    ) -> Result<Self, EhlError> {
        positive("time_step", settings.time_step)?;
        positive("newton.tolerance", settings.newton.tolerance)?;
        let n = sys.nodes();
        let mut ws = Workspace::new(n);
        sys.evaluate(&state.p, state.h00, None, &mut ws.fields);
        let hmin = ws.fields.min_film();
        if hmin.is_nan() || hmin <= 0.0 {
            return Err(EhlError::FilmCollapse {
                time: 0.0,
                min_film: hmin,
            });
        }
        let g_now = ws.fields.g[1..].to_vec();
        let centre = sys.grid.weights_at(0.0);
        Ok(Self {
            problem,
            h00_ref: state.h00,
            sys,
            state,
            ws,
            settings,
            g_now,
            g_prev: None,
            history: vec![0.0; n],
            time: 0.0,
            centre,
        })
    }

    /// The current time T.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The current nodal pressures.
    pub fn pressure(&self) -> &[f64] {
        &self.state.p
    }

    /// The current nodal film.
    pub fn film(&self) -> Vec<f64> {
        self.ws.fields.h[1..].to_vec()
    }

    /// Node coordinates.
    pub fn x(&self) -> Vec<f64> {
        (0..self.sys.nodes())
            .map(|i| self.sys.grid.x(i as isize))
            .collect()
    }

    /// Advances one step with the approach Δ imposed at the new time.
    ///
    /// # Errors
    /// [`EhlError::NotConverged`] when Newton fails, [`EhlError::FilmCollapse`] when the
    /// imposed approach closes the film.
    pub fn step_approach(&mut self, approach: f64) -> Result<TransientSample, EhlError> {
        let h00 = self.h00_ref - approach;
        self.state.h00 = h00;
        self.advance(Closure::FixedH00)
    }

    /// Advances one step with the load ratio (2/π)∫P dX imposed at the new time.
    ///
    /// # Errors
    /// As [`Transient::step_approach`].
    pub fn step_load(&mut self, load_ratio: f64) -> Result<TransientSample, EhlError> {
        positive("load_ratio", load_ratio)?;
        self.advance(Closure::Load {
            target: 0.5 * std::f64::consts::PI * load_ratio,
        })
    }

    fn advance(&mut self, closure: Closure) -> Result<TransientSample, EhlError> {
        let dt = self.settings.time_step;
        // BDF1 on the first step, BDF2 after: S = (a0 g^{n+1} + a1 g^n + a2 g^{n−1})/ΔT
        let coef = match &self.g_prev {
            None => {
                for (h, &g) in self.history.iter_mut().zip(&self.g_now) {
                    *h = -g / dt;
                }
                1.0 / dt
            }
            Some(prev) => {
                for ((h, &g), &gp) in self.history.iter_mut().zip(&self.g_now).zip(prev) {
                    *h = (-4.0 * g + gp) / (2.0 * dt);
                }
                1.5 / dt
            }
        };
        let squeeze = Squeeze {
            coef,
            history: &self.history,
        };
        let time = self.time + dt;
        let saved = self.state.clone();
        let result = newton::solve(
            &self.sys,
            &mut self.state,
            closure,
            Some(squeeze),
            &self.settings.newton,
            &mut self.ws,
            None,
        );
        let report = match result {
            Ok(r) => r,
            Err(r) => {
                let hmin = self.ws.fields.min_film();
                self.state = saved;
                if hmin.is_nan() || hmin <= 0.0 || r.reynolds_residual.is_infinite() {
                    return Err(EhlError::FilmCollapse {
                        time,
                        min_film: hmin,
                    });
                }
                return Err(EhlError::NotConverged {
                    stage: "transient step",
                    m: self.problem.m(),
                    l: self.problem.l(),
                    nodes: self.sys.nodes(),
                    iterations: r.iterations,
                    reynolds_residual: r.reynolds_residual,
                    load_residual: r.load_residual,
                    step: r.step,
                });
            }
        };
        let g_new = self.ws.fields.g[1..].to_vec();
        self.g_prev = Some(std::mem::replace(&mut self.g_now, g_new));
        self.time = time;
        let f = &self.ws.fields;
        Ok(TransientSample {
            time,
            h00: self.state.h00,
            approach: self.h00_ref - self.state.h00,
            load_integral: self.sys.load_integral(&self.state.p),
            central_film: self
                .centre
                .iter()
                .map(|&(k, w)| w * f.film(k as isize))
                .sum(),
            minimum_film: f.min_film(),
            newton: report,
        })
    }
}

/// Runs `steps` steps from a steady solution with the approach Δ(T) imposed.
///
/// # Errors
/// As [`Transient::step_approach`].
pub fn run_with_approach(
    solution: &SteadySolution,
    settings: TransientSettings,
    steps: usize,
    approach: impl Fn(f64) -> f64,
) -> Result<Vec<TransientSample>, EhlError> {
    let mut t = Transient::from_steady(solution, settings)?;
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        let next = t.time() + settings.time_step;
        out.push(t.step_approach(approach(next))?);
    }
    Ok(out)
}

/// Runs `steps` steps from a steady solution with the load ratio w(T) imposed.
///
/// # Errors
/// As [`Transient::step_load`].
pub fn run_with_load(
    solution: &SteadySolution,
    settings: TransientSettings,
    steps: usize,
    load_ratio: impl Fn(f64) -> f64,
) -> Result<Vec<TransientSample>, EhlError> {
    let mut t = Transient::from_steady(solution, settings)?;
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        let next = t.time() + settings.time_step;
        out.push(t.step_load(load_ratio(next))?);
    }
    Ok(out)
}

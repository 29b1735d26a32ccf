//! Dynamics of a forced single-degree-of-freedom oscillator with power-law stiffness and damping
//! (MODEL.md §5; the paper's §4). The crate is generic: it knows nothing about wheels or rails and takes
//! only dimensionless parameters.
//!
//! # Equations and conventions
//!
//! Every model is `Z'' + g(Z, Z') = F cos(Ωτ)`: primes are `d/dτ`, `τ = ω_s t`, `Z = z/δ` (positive
//! `Z` compresses the contact; `1 + Z ≤ 0` is contact loss), `Ω = ω/ω_s`. The [`Oscillator`] trait
//! gives `g`, `∂g/∂Z`, `∂g/∂Z'` (for harmonic balance and Floquet analysis) and the [`Regime`] of a
//! state; implementing it for a test model takes three one-line methods (see the Duffing example on
//! the trait). The parameters ([`PowerLawParams`], validated) are α (stiffness index), n (damping
//! index), ζ1, ζ2, β_n ∈ [0, 1] and, for the full model, ζ_s, the suspension-only part of ζ1
//! (default **0**: the paper's ζ1 lumps the suspension `c1` with the fitted `b`; with MODEL.md's
//! `c1 = 1e4 N s/m` it would be about 1.7e-4). The excitation amplitude `F ≥ 0` and frequency `Ω > 0`
//! are arguments of the solvers, so one model serves every forcing.
//!
//! * [`TaylorModel`], the paper's Eq. 22:
//!   `g = 2ζ1 Z' + 2ζ2 (1+Z)^n Z' + Z + β_n[(α−1)/2 Z² + (α−1)(α−2)/6 Z³]`.
//!   `(1+Z)^n` is undefined for `1 + Z ≤ 0`: such a state is [`Regime::Undefined`] and a run that reaches
//!   it (at any Runge–Kutta stage) stops with a contact-loss outcome, never a NaN.
//! * [`FullModel`], the un-truncated power law: in contact
//!   `g = 2ζ1 Z' + 2ζ2 (1+Z)^n Z' + (1−β_n) Z + (β_n/α)[(1+Z)^α − 1]`; after contact loss
//!   ([`Regime::Separated`]) the contact force and all contact damping vanish,
//!   `g = 2ζ_s Z' + (1−β_n) Z − β_n/α` (the weight pulls the mass back), and the run continues.
//! * [`PowerLawModel`] picks either at run time ([`ModelKind`]: `taylor | full`).
//!
//! `(1+Z)^n` and `(1+Z)^α − 1` come from a per-model table of `s_i^n` on a log-uniform grid and a
//! five-term binomial series (within 1e-15 of `powf`, exactly 1 for `n = 0`), because `powf` in the RK4
//! hot loop limited it to 6.6 million steps per second.
//!
//! # Natural frequency
//!
//! [`omega0_mms`] is Eq. 36, `Ω0 = 1 + [3(α−1)(α−2) − 5(α−1)²]/48 · [1 + (α−1)Z0/6]² Z0²`
//! ([`omega0_mms_beta`] with `β_n`). [`free_vibration`] integrates the conservative system from
//! `Z(0) = Z0, Z'(0) = 0` with RK4 (2000 steps per period by default) and takes the period as the time
//! from the start, a turning point, to the next turning point of the same kind (the second sign change
//! of `Z'`), each `Z' = 0` crossing located to 1e-15 by regula falsi (Illinois) on the length of a single
//! RK4 step; `Ω0 = 2π/T`. It agrees with an mpmath quadrature of the exact period to 1e-12.
//! Orbits that lose contact (Taylor), escape over the rim of the potential well, or do not return within
//! a period cap are typed outcomes ([`FreeVibrationOutcome`]). (The Taylor restoring force
//! `Z(1 + a2 Z + a3 Z²)` has no second zero, so its well has no rim, when `a2² < 4 a3`, i.e.
//! `β_n(α−1)/4 < 2(α−2)/3`: `α > 2.6` at `β_n = 1`, all the paper's cases; there large orbits end in
//! contact loss at `Z = −1`, while for `α < 2` they can escape.) [`taylor_backbone`] tabulates both on a
//! grid of `Z0`.
//!
//! Eq. 36 reproduces the exact backbone through the `Z0³` term, so its error vanishes like `Z0⁴`
//! (tested: slope 4 ± 0.25; at `α = 4.076` the error is 1.2e-9 at `Z0 = 0.01`, 7e-6 at 0.08, 6e-3 at
//! 0.3 and 0.14 at 0.5).
//!
//! # Integrators
//!
//! [`Integrator::Rk4`] (default, the paper's method): classical RK4 with a whole number `N` of steps per
//! forcing period (default 128), the displacement stages in the equivalent Runge–Kutta–Nyström form for a
//! short dependency chain, the forcing at the stage times from a per-point table of `cos(πm/N)`.
//! [`Integrator::Adaptive`]: ode_solvers' `Dop853` (Dormand–Prince 8(5,3), rtol 1e-10, atol 1e-12),
//! sampled by its dense output on the same grid, with two defects of ode_solvers 0.6.2 worked around
//! (the nodes `c12 = c13 = 0` that corrupt non-autonomous systems — the system is made autonomous with
//! `τ` as a state — and an extrapolated last dense-output point). Both report accepted steps, the
//! adaptive one also rejected steps.
//!
//! **Full model through contact loss: use the adaptive integrator.** There the damping jumps (its `b`
//! and `ζ2` parts vanish) and, for `n < 0`, `(1+Z)^n` is singular at `Z = −1`, so fixed-step RK4 is
//! only first order at the switch: such points often do not settle with RK4 and differ from DOP853 by
//! up to 3e-3 in `S1` on the paper's σ = 0.5 µm case (and by whole branches for u = 100 km/h, where
//! RK4 jumps down at Ω = 0.62 and DOP853 stays on the large branch). While in contact the two agree to
//! 3.3e-7 on all seven cases. (Splitting the RK4 step at the switch was tried and did not help: the
//! singular damping limits the order, not the switch alone.) The Taylor model never integrates past
//! contact loss, so none of this applies to it.
//!
//! # Steady state and harmonics
//!
//! [`steady_state`] integrates blocks of whole periods (default 10) from a given state at forcing
//! phase 0 and fits `Z ≈ S0 + S1 cos(Ωτ + φ1) + S2 cos(2Ωτ + φ2)` to each block; over whole periods of a
//! uniform sampling this least-squares fit is exactly the discrete Fourier projection ([`Harmonics`]).
//! **Settle rule:** stop when `S0`, `S1`, `S2` each change by at most
//! `tol = settle_atol + settle_rtol·(|S0| + S1 + S2)` (defaults 1e-10, 1e-6) from one block to the next
//! *and* the state at the last two period ends (the Poincaré map) differs by at most `tol`; give up after
//! `max_periods` (default 3000) with `settled = false`. The second condition catches transients whose
//! beat with the forcing lasts about one block, which the first alone misses. [`spectrum`] is the
//! one-sided FFT amplitude spectrum (rustfft) of a steady-state series against dimensionless frequency
//! (the paper's Fig. 8); [`steady_state_spectrum`] does both.
//!
//! # Sweeps and jumps
//!
//! [`sweep`] runs the up sweep (Ω increasing over `points` points of `[omega_min, omega_max]`, default
//! 0.6, 1.2, 121) and the down sweep in parallel (rayon), each sequential: each point starts from the
//! previous point's final state, which is at the end of a whole number of that point's periods, so the
//! forcing phase is continuous (every point starts at phase 0). A point that stopped (Taylor contact
//! loss, divergence, adaptive failure) has no harmonics (`None`) and the next point restarts from rest.
//! **Jump rule** (MODEL.md §5.4): a change of `S1` between neighbouring points larger than a quarter
//! (`jump_fraction`) of that sweep's largest `S1`; the jump is reported at the first point after it.
//! The jump-up frequency is the first such rise on the up sweep, the jump-down frequency the first such
//! fall on the down sweep ([`SweepResult::jumps`] lists all, e.g. the opposite ones of a hardening
//! system); optional bisection in `Ω` reruns from the last pre-jump state. The rule needs a grid fine
//! enough that neighbouring points of one branch differ by less than a quarter of the peak. Results
//! are bitwise independent of the thread count.
//!
//! # Accuracy and speed (measured; see the tests and benchmarks)
//!
//! On all seven of the paper's cases (121 points, both sweeps), RK4 and the adaptive integrator agree on
//! `S1` to 1.3e-6 at every point and find the same jumps; the default settle tolerance is within 3e-6 of
//! a 10⁴ times stricter one. RK4 runs at about 17 million steps per second on one core; a 121-point
//! up-and-down sweep of the σ = 0.4 µm case takes about a quarter of a second on two cores.
//!
//! # Examples
//!
//! ```
//! use wheelrail_dynamics::*;
//! // The paper's σ = 0.4 µm, 200 km/h case (Tables 2–3 via MODEL.md §5.1), β_n = 1.
//! let params = PowerLawParams::new(4.076, -0.2204, -0.03766, 0.04312, 1.0)?;
//! let force = 0.00703;
//!
//! // Backbone: Eq. 36 beside the numerical natural frequency, Z0 = 0, 0.1, …, 0.5.
//! let backbone = taylor_backbone(params.alpha(), params.beta_n(), 0.5, 6, &BackboneSettings::default())?;
//! assert!(backbone[5].omega0_numerical.unwrap() < 1.0);
//! assert!((omega0_mms(4.076, 0.0)? - 1.0).abs() < 1e-15);
//!
//! // One steady state and its spectrum (the paper's Fig. 8 at Ω = 0.88).
//! let model = PowerLawModel::new(ModelKind::Taylor, params);
//! let settings = SteadyStateSettings::default();
//! let ss = steady_state(&model, force, 0.88, State::REST, &settings)?;
//! assert!(ss.settled && ss.harmonics.is_some());
//! let (_, spec) = steady_state_spectrum(&model, force, 0.88, State::REST, 16, &settings)?;
//! assert!((spec.frequency[16] - 0.88).abs() < 1e-12);
//!
//! // A (coarse) up-and-down sweep with the full model and the adaptive integrator.
//! let full = PowerLawModel::new(ModelKind::Full, params);
//! let sweep_settings = SweepSettings {
//!     points: 7,
//!     steady: SteadyStateSettings { integrator: Integrator::Adaptive, ..SteadyStateSettings::default() },
//!     ..SweepSettings::default()
//! };
//! let result = sweep(&full, force, &sweep_settings)?;
//! assert_eq!(result.up.len(), 7);
//! # Ok::<(), wheelrail_dynamics::DynamicsError>(())
//! ```
#![warn(missing_docs)]

mod backbone;
mod error;
mod fastmath;
mod harmonics;
mod hb;
mod integrate;
mod model;
mod steady;
mod sweep;

pub use backbone::{
    BackbonePoint, BackboneSettings, FreeVibration, FreeVibrationOutcome, free_vibration,
    omega0_mms, omega0_mms_beta, taylor_backbone,
};
pub use error::{DynamicsError, Result};
pub use harmonics::{Harmonics, Spectrum, spectrum};
pub use hb::{
    BranchEnd, BranchSegment, Cusp, CuspDiagnostics, CuspSettings, Fold, FoldCurve, FoldCurveEnd,
    FoldCurvePoint, FoldKind, HbBranch, HbDiagnostics, HbFailure, HbPoint, HbSettings,
    SecondDerivatives, hb_branch, hb_cusp, hb_solutions_at, hb_solve,
};
pub use integrate::{FailureReason, Integrator, State, Stop};
pub use model::{
    FullModel, ModelKind, Oscillator, PowerLawModel, PowerLawParams, Regime, TaylorModel,
};
pub use steady::{
    PointStatus, SteadyState, SteadyStateSettings, TimeSeries, integrate_periods, steady_state,
    steady_state_spectrum,
};
pub use sweep::{Direction, Jump, JumpKind, SweepPoint, SweepResult, SweepSettings, sweep};

//! Dynamics of a forced single-degree-of-freedom oscillator with power-law stiffness and damping
//! (MODEL.md §5; the paper's §4). The crate is generic: it knows nothing about wheels or rails and takes
//! only dimensionless parameters.
//!
//! # Equations
//!
//! Every model is `Z'' + g(Z, Z') = F cos(Ωτ)` (primes are `d/dτ`, `τ = ω_s t`, `Z = z/δ`), described by
//! the [`Oscillator`] trait (`g`, `∂g/∂Z`, `∂g/∂Z'`, and the [`Regime`] of a state). The parameters
//! ([`PowerLawParams`]) are α (stiffness index), n (damping index), ζ1, ζ2, β_n and, for the full
//! model, ζ_s (the suspension-only part of ζ1, default 0); the excitation amplitude `F` and frequency
//! `Ω` are arguments of the solvers.
//!
//! * [`TaylorModel`], the paper's Eq. 22:
//!   `g = 2ζ1 Z' + 2ζ2 (1+Z)^n Z' + Z + β_n[(α−1)/2 Z² + (α−1)(α−2)/6 Z³]`.
//!   `(1+Z)^n` is undefined for `1 + Z ≤ 0`: that state is [`Regime::Undefined`], and a run that reaches
//!   it stops with a contact-loss outcome (never a NaN).
//! * [`FullModel`], the un-truncated power law: in contact
//!   `g = 2ζ1 Z' + 2ζ2 (1+Z)^n Z' + (1−β_n) Z + (β_n/α)[(1+Z)^α − 1]`; after contact loss
//!   (`1 + Z ≤ 0`, [`Regime::Separated`]) the contact force and all contact damping vanish,
//!   `g = 2ζ_s Z' + (1−β_n) Z − β_n/α`, and the integration continues.
//!
//! # Natural frequency
//!
//! [`omega0_mms`] is Eq. 36, `Ω0 = 1 + [3(α−1)(α−2) − 5(α−1)²]/48 · [1 + (α−1)Z0/6]² Z0²`.
//! [`free_vibration`] integrates the conservative system from `Z(0) = Z0, Z'(0) = 0` with RK4 and takes
//! the period as the time to the next turning point of the same kind, each `Z' = 0` crossing located to
//! 1e-15 by regula falsi (Illinois) on the length of one RK4 step; `Ω0 = 2π/T`. Orbits that lose contact
//! (Taylor), escape over the rim of the potential well, or do not return are typed outcomes
//! ([`FreeVibrationOutcome`]). Eq. 36 reproduces the exact backbone through the `Z0³` term; its
//! error is `O(Z0⁴)` (the tests measure the slope; see `tests/backbone.rs`).
//!
//! # Integrators
//!
//! [`Integrator::Rk4`]: classical RK4 with a whole number `N` of steps per forcing period (default 128;
//! the forcing at the stage times comes from a per-point table, so no `cos` in the hot loop).
//! [`Integrator::Adaptive`]: ode_solvers' `Dop853` (Dormand–Prince 8(5,3), rtol 1e-10, atol 1e-12 by
//! default), sampled by its dense output on the same grid of `N` points per period. Both report
//! accepted (and rejected) steps.
//!
//! # Steady state and harmonics
//!
//! [`steady_state`] integrates blocks of whole periods (default 10) from a given state at forcing
//! phase 0 and fits `Z ≈ S0 + S1 cos(Ωτ + φ1) + S2 cos(2Ωτ + φ2)` to each block. Over whole periods
//! of a uniform sampling this least-squares fit is the discrete Fourier projection
//! ([`Harmonics`]). **Settle rule:** stop when `S0`, `S1` and `S2` each change by at most
//! `settle_atol + settle_rtol·(|S0| + S1 + S2)` (defaults 1e-10 and 1e-6) from one block to the next;
//! give up after `max_periods` (default 3000) and report `settled = false`. [`spectrum`] is the
//! one-sided FFT amplitude spectrum (rustfft) of a steady-state series against dimensionless frequency
//! (the paper's Fig. 8); [`steady_state_spectrum`] does both.
//!
//! # Sweeps and jumps
//!
//! [`sweep`] runs the up sweep (Ω increasing) and the down sweep in parallel (rayon), each sequential:
//! each point starts from the previous point's final state, which is at the end of a whole number of
//! that point's periods, so the forcing phase is continuous (every point starts at phase 0). A point that
//! stopped (Taylor contact loss, divergence, adaptive failure) has no harmonics and the next point
//! restarts from rest. **Jump rule** (MODEL.md §5.4): a change of `S1` between neighbouring points
//! larger than a quarter (`jump_fraction`) of that sweep's largest `S1`; the jump is reported at the
//! first point after it. The jump-up frequency is the first such rise on the up sweep, the jump-down
//! frequency the first such fall on the down sweep; optional bisection in `Ω` reruns from the last
//! pre-jump state. Results are bitwise independent of the thread count.
//!
//! # Example
//!
//! ```
//! use wheelrail_dynamics::{PowerLawParams, TaylorModel, SteadyStateSettings, State, steady_state};
//! // The paper's σ = 0.4 µm, 200 km/h case (Tables 2–3 via MODEL.md §5.1), β_n = 1.
//! let params = PowerLawParams::new(4.076, -0.2204, -0.03766, 0.04312, 1.0)?;
//! let model = TaylorModel::new(params);
//! let ss = steady_state(&model, 0.00703, 0.6, State::REST, &SteadyStateSettings::default())?;
//! let s1 = ss.harmonics.expect("no contact loss far below resonance").s1;
//! assert!(s1 > 0.0 && s1 < 0.1);
//! # Ok::<(), wheelrail_dynamics::DynamicsError>(())
//! ```
#![warn(missing_docs)]

mod backbone;
mod error;
mod fastmath;
mod harmonics;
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
pub use integrate::{FailureReason, Integrator, State, Stop};
pub use model::{
    FullModel, ModelKind, Oscillator, PowerLawModel, PowerLawParams, Regime, TaylorModel,
};
pub use steady::{
    PointStatus, SteadyState, SteadyStateSettings, TimeSeries, integrate_periods, steady_state,
    steady_state_spectrum,
};
pub use sweep::{Direction, Jump, JumpKind, SweepPoint, SweepResult, SweepSettings, sweep};

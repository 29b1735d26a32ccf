//! A transient elastohydrodynamic (EHL) line-contact solver and its small-oscillation dynamic
//! stiffness, with a tabulated fast model.
//!
//! # Model
//!
//! Two elastic bodies (reduced radius R, equivalent modulus E' with 2/E' = (1 − ν1²)/E1 +
//! (1 − ν2²)/E2, so E' = E/(1 − ν²) for identical bodies) carry a load w per unit length
//! through a lubricant film (inlet viscosity η0, pressure–viscosity coefficient κ) entrained at
//! the mean surface speed u_m = (u1 + u2)/2. Lengths scale with the Hertz half-width
//! b = R (8W/π)^{1/2}, pressures with p_h = E' (W/(2π))^{1/2}, W = w/(E'R):
//! X = x/b, P = p/p_h, H = h R/b², T = t u_m/b. The transient Reynolds equation
//!
//! ∂/∂X(ε ∂P/∂X) − c_e ∂(ρ̄H)/∂X − ∂(ρ̄H)/∂T = 0,   ε = ρ̄H³/(η̄ λ̄),   λ̄ = 12 u_m η0 R²/(b³ p_h),
//!
//! holds with P = 0 at the inlet and the outlet and the cavitation condition P ≥ 0 as a
//! complementarity (Swift–Stieber / Reynolds condition). c_e = 1 is rolling; c_e = 0 a pure
//! squeeze film (then u_m is only the reference speed of λ̄ and of the time unit). The film is
//!
//! H(X, T) = H00(T) + X²/2 − (1/π) ∫ ln(|X − X'|/ℓ) P(X', T) dX'
//!
//! (half-space elasticity; `ModelOptions::elastic = false` drops the integral). The load is
//! ∫P dX = (π/2) w(T)/w_ref; a steady solve imposes it, a transient imposes it or H00(T).
//! Viscosity: Barus η̄ = exp(ᾱP), ᾱ = κ p_h (default) or Roelands
//! ln η̄ = (ᾱ p0/(z p_h))[(1 + P p_h/p0)^z − 1] (z = 0.6, p0 = 1.96e8 Pa); density: incompressible
//! (default) or Dowson–Higginson ρ̄ = (5.9e8 + 1.34 p)/(5.9e8 + p). The laws that are not
//! scale-free carry p_h (Pa).
//!
//! With Moes' groups U = η0 u_m/(E'R), G = κE', M = W (2U)^{−1/2}, L = G (2U)^{1/4} the problem
//! depends on (M, L) only: λ̄ = 3π²/(8M²) and ᾱ = L (M/(2π))^{1/2}, and Moes' film is
//! h/(R (2U)^{1/2}) = (8M/π) H. [`moes_central_film`] is Moes' formula (MODEL.md §3.2 at γ1 = 1).
//!
//! # The two displacements and the elastic reference
//!
//! The mutual approach of two 2-D half-spaces is defined only relative to a reference length:
//! the kernel ln(|X − X'|/ℓ) measures the elastic displacements from surface points at distance
//! ℓ (in units of the reference b; [`GridSettings::elastic_reference`], default 1) from the load.
//! The **mutual approach** Δ = H00_ref − H00 is what an attached mass moves through (film plus
//! elastic deformation) with that reference; K*_approach = ΔF/Δ̂ with F = ∫P dX. A longer
//! reference ℓ' adds the half-spaces' compliance in series: 1/K(ℓ') = 1/K(ℓ) + ln(ℓ'/ℓ)/π,
//! exactly ([`shift_elastic_reference`]). The **central film** displacement is −ΔH_c;
//! K*_film = ΔF/(−ΔĤ_c) does not depend on ℓ. In SI, K = L_contact p_h R/b · K̄ (N/m),
//! c = K″/ω (N·s/m) with ω = Ω u_m/b ([`PhysicalContact`]).
//!
//! # Numerics
//!
//! * **Discretisation** (uniform grid, [`GridSettings`]): second-order central Poiseuille
//!   term with ε at the half-nodes, second-order upwind Couette term (a ghost node outside the
//!   inlet), piecewise-linear pressure in the elastic integral (influence coefficients exact for
//!   it, `grid`), trapezoidal load. The domain scales with the estimated film
//!   ([`Domain::FilmScaled`]): a short inlet for thin films (more nodes where the film forms),
//!   a long one for thick films, whose pressure tail decays only like |X|⁻³.
//! * **Steady** ([`solve_steady`]): semi-smooth Newton on (P_i, H00) with the dense Jacobian
//!   (elastic coupling) factored by faer's partial-pivoting LU, the complementarity
//!   min(cP_i, −r_i) with a projected backtracking line search; nested grids (coarsest first,
//!   interpolated upwards); where Newton fails from the Hertz pressure, continuation from
//!   (min(M, 5), L = 0) along log M and L. Iterations and residuals are reported; failure is a
//!   typed [`EhlError`].
//! * **Transient** ([`Transient`]): BDF2 in T (BDF1 first step), Newton each step, with an
//!   imposed approach or an imposed load.
//! * **Frequency domain** ([`Linearisation`]): (J + iΩB)[ΔP; ΔH00] = −e with J the steady
//!   Jacobian and B the squeeze matrix, the cavitation boundary held fixed; all frequencies from
//!   one real LU of J by multi-shift GMRES (`krylov`), a direct complex LU as fallback and
//!   reference. [`Linearisation::at_bdf2`] uses the BDF2 symbol instead of iΩ and reproduces
//!   the time-stepper exactly.
//! * **Fast model** ([`Table`]): K*_approach over (M, L, Ω), C¹ Hermite interpolation of ln K′
//!   and asinh(η/τ) in (ln M, L, ln Ω); below the grid in M the rigid-isoviscous similarity.
//!
//! # Validity
//!
//! Validated for M ∈ [5, 300], L ∈ [0, 20] against Moes' formula (within 6.5 % with the default
//! 1001 nodes; the largest gaps are at high M and small L, where the grid error is a few per
//! cent, and at small M and large L), for small M against Martin's rigid solution, and in the
//! squeeze limit against the closed forms. Smooth surfaces, Newtonian isothermal lubricant,
//! fully flooded inlet, no inertia.
//!
//! # Example
//!
//! ```
//! use wheelrail_ehl::{GridSettings, Linearisation, ModelOptions, Problem, SteadySettings, solve_steady};
//!
//! let problem = Problem::new(20.0, 5.0, ModelOptions::default())?;
//! let settings = SteadySettings {
//!     grid: GridSettings { nodes: 201, ..GridSettings::default() },
//!     ..SteadySettings::default()
//! };
//! let steady = solve_steady(&problem, &settings)?;
//! assert!((steady.central_film_moes / steady.moes_formula_central_film - 1.0).abs() < 0.1);
//! let response = Linearisation::new(&steady)?.response(&[0.1, 1.0])?;
//! let k = response.points[1].approach;
//! assert!(k.storage > 0.0 && k.loss > 0.0);
//! # Ok::<(), wheelrail_ehl::EhlError>(())
//! ```
//!
//! # Architecture invariants
//!
//! The crate knows nothing of any application: no I/O (the committed table is compiled in),
//! no printing (generation progress goes through [`TableObserver`]).
#![warn(missing_docs)]

pub mod error;
pub mod frequency;
pub mod grid;
mod interp;
mod krylov;
mod linalg;
pub mod model;
pub mod newton;
pub mod physical;
pub mod steady;
mod system;
pub mod table;
pub mod transient;

pub use error::EhlError;
pub use frequency::{
    Complex, DynamicPoint, DynamicStiffness, FrequencyResponse, Linearisation, frequency_response,
    shift_elastic_reference,
};
pub use grid::{Domain, GridSettings};
pub use model::{Density, ModelOptions, Problem, Viscosity, moes_central_film};
pub use newton::{NewtonReport, NewtonSettings};
pub use physical::{PhysicalContact, PhysicalInputs, SiDynamicCoefficients};
pub use steady::{SteadySettings, SteadySolution, solve_steady, solve_steady_at_load};
pub use table::{
    TABLE_ELASTIC_REFERENCE, Table, TableGrid, TableObserver, TableSettings, TableValue,
    generate_table, generate_table_with,
};
pub use transient::{
    Transient, TransientSample, TransientSettings, run_with_approach, run_with_load,
};

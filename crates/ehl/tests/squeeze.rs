//! Closed-form limits: squeeze films (constant viscosity, no entrainment) and Martin's rigid
//! rolling cylinder, each checked by our own quadrature of the Reynolds equation first.

use std::f64::consts::PI;

use wheelrail_ehl::{
    Domain, GridSettings, ModelOptions, PhysicalContact, PhysicalInputs, Problem, SteadySettings,
    Transient, TransientSettings, solve_steady,
};

use crate::common::{rel, simpson};

/// dp/dx = −12 μ V x/h³ for an approach speed V (h³ p' = −12 μ V x, symmetric), p(±∞) = 0:
/// p(x) = ∫_x^∞ 12 μ V s/h(s)³ ds and F/L = ∫ p dx, both by Simpson in the substitution
/// x = ℓ tan t (ℓ = (2 R h0)^{1/2}), which maps the real line to (−π/2, π/2).
fn cylinder_force_by_quadrature(mu: f64, v: f64, r: f64, h0: f64) -> f64 {
    let ell = (2.0 * r * h0).sqrt();
    let h = |x: f64| h0 + x * x / (2.0 * r);
    // p(x) = 12 μ V ∫_x^∞ s/h³ ds; with s = ℓ tan u: ds = ℓ sec²u du
    let p = |x: f64| {
        let t0 = (x / ell).atan();
        12.0 * mu
            * v
            * simpson(
                |u| {
                    let s = ell * u.tan();
                    s / h(s).powi(3) * ell / u.cos().powi(2)
                },
                t0,
                0.5 * PI - 1e-9,
                2000,
            )
    };
    simpson(
        |t| p(ell * t.tan()) * ell / t.cos().powi(2),
        -0.5 * PI + 1e-6,
        0.5 * PI - 1e-6,
        400,
    )
}

#[test]
fn cylinder_and_strip_squeeze_formulas_agree_with_quadrature() {
    let (mu, v, r, h0): (f64, f64, f64, f64) = (0.1, 1e-3, 0.02, 1e-5);
    // F/L = 3√2 π μ V (R/h0)^{3/2}: integrating h³p' = −12μVx twice gives p = 6μVR/h²,
    // and ∫ dx/(1 + x²/(2Rh0))² = (π/2)(2Rh0)^{1/2}
    let closed = 3.0 * 2f64.sqrt() * PI * mu * v * (r / h0).powf(1.5);
    let quad = cylinder_force_by_quadrature(mu, v, r, h0);
    assert!(rel(quad, closed) < 1e-6, "{quad} vs {closed}");
    // parallel strip of half-width b: p = 6μV(b² − x²)/h³, F/L = 8μb³V/h³
    let (b, h): (f64, f64) = (1e-3, 2e-5);
    let p = |x: f64| simpson(|s| 12.0 * mu * v * s / h.powi(3), x, b, 200);
    let quad = simpson(p, -b, b, 200);
    let closed = 8.0 * mu * b.powi(3) * v / h.powi(3);
    assert!(rel(quad, closed) < 1e-10, "{quad} vs {closed}");
}

/// The rigid, isoviscous, entrainment-free solver against 3√2 π μ V (R/h0)^{3/2}, in SI through
/// the crate's scaling, on three grids: the error must fall (second order).
#[test]
fn solver_squeeze_film_converges_to_the_cylinder_formula() {
    let contact = PhysicalContact::new(PhysicalInputs {
        load_n: 1000.0,
        contact_length_m: 0.01,
        radius_m: 0.02,
        modulus_pa: 2.26e11,
        viscosity_pa_s: 0.1,
        pressure_viscosity_per_pa: 0.0,
        mean_speed_m_per_s: 1.0, // the reference speed: sets λ̄ and the time unit b/u
    })
    .expect("valid inputs");
    let options = ModelOptions {
        elastic: false,
        entrainment: 0.0,
        ..ModelOptions::default()
    };
    let problem = contact.problem(options).expect("valid");
    let (b, r, u) = (contact.half_width_m(), 0.02, 1.0);
    let (h0, v) = (1e-6, 1e-4); // film (m) and approach speed (m/s)
    let h0_bar = h0 * r / (b * b);
    // dH/dT = (R/b²)(dh/dt)(b/u)
    let v_bar = v * r / (b * u);
    let closed = 3.0 * 2f64.sqrt() * PI * 0.1 * v * (r / h0).powf(1.5);
    // the solver's domain is ±ξ_e widths (2H0)^{1/2} with P = 0 at the ends: the exact force
    // there is P = (λ̄V̄/2)(1/H² − 1/H_e²) integrated, i.e. the closed form times
    // [ξ_e/(1 + ξ_e²) + atan ξ_e − 2ξ_e/(1 + ξ_e²)²]/(π/2) (1 − 1.4e-3 at ξ_e = 12)
    let xi_e: f64 = 12.0;
    let finite = closed
        * (xi_e / (1.0 + xi_e * xi_e) + xi_e.atan() - 2.0 * xi_e / (1.0 + xi_e * xi_e).powi(2))
        / (0.5 * PI);
    assert!(rel(finite, closed) < 2e-3);
    let half = xi_e * (2.0 * h0_bar).sqrt();
    let dt = 1e-3;
    let mut errors = Vec::new();
    for nodes in [201, 401, 801] {
        let grid = GridSettings {
            nodes,
            domain: Domain::Fixed {
                inlet: -half,
                outlet: half,
            },
            ..GridSettings::default()
        };
        // start at H0 + V̄ΔT, one BDF1 step to H0: (g¹ − g⁰)/ΔT = −V̄ exactly (rigid)
        let mut t = Transient::at_rest(
            &problem,
            &grid,
            h0_bar + v_bar * dt,
            TransientSettings {
                time_step: dt,
                ..TransientSettings::default()
            },
        )
        .expect("valid");
        let s = t.step_approach(v_bar * dt).expect("converges");
        let force = contact.hertz_pressure_pa() * b * s.load_integral;
        errors.push(rel(force, finite));
    }
    assert!(errors[2] < 2e-3, "errors {errors:?}");
    eprintln!("squeeze errors against the closed form on ±{xi_e} widths: {errors:?}");
    for w in errors.windows(2) {
        assert!(
            w[1] < w[0] / 3.0,
            "error does not fall like ΔX²: {errors:?}"
        );
    }
}

/// Martin's rigid cylinder rolling on a flat (Reynolds exit condition): w h0/(η0 u_m R) = C with
/// C = 24 ∫ p, p' = (ξ² − ξ_c²)/(1 + ξ²)³, p = 0 at the inlet ξ_in and at ξ_c (our quadrature,
/// for the solver's own inlet, so the reference has the same finite inlet).
fn martin_constant(xi_in: f64) -> f64 {
    let t0 = xi_in.atan();
    let dp = |t: f64, c: f64| (t.tan().powi(2) - c * c) * t.cos().powi(4);
    let end = |c: f64| simpson(|t| dp(t, c), t0, c.atan(), 4000);
    let (mut lo, mut hi) = (0.01, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if end(mid) < 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let c = 0.5 * (lo + hi);
    let tc = c.atan();
    let p = |t: f64| simpson(|s| dp(s, c), t0, t, 400);
    24.0 * simpson(|t| p(t) / t.cos().powi(2), t0, tc, 400)
}

#[test]
fn rigid_isoviscous_rolling_matches_martin() {
    // infinite inlet: C = 4.895 (Martin 1916; Hamrock, Fundamentals of Fluid Film
    // Lubrication, eq. for the rigid-isoviscous line contact: w' = 4.9 η0 u R/h_min)
    assert!((martin_constant(-1e4) - 4.895).abs() < 2e-3);
    let options = ModelOptions {
        elastic: false,
        ..ModelOptions::default()
    };
    let problem = Problem::new(2.0, 0.0, options).expect("valid");
    let settings = SteadySettings {
        grid: GridSettings {
            nodes: 801,
            ..GridSettings::default()
        },
        ..SteadySettings::default()
    };
    let s = solve_steady(&problem, &settings).expect("converges");
    // H00 = C λ̄/(6π): h0 = C η0 u_m R/w with w = p_h b π/2 and η0 u_m = λ̄ b³ p_h/(12 R²)
    let xi_in = s.domain_inlet / (2.0 * s.h00).sqrt();
    let c = martin_constant(xi_in);
    let want = c * problem.lambda() / (6.0 * PI);
    // the grid error of this smooth problem is far below 0.1 %
    assert!(
        rel(s.h00, want) < 1e-3,
        "H00 {} vs {want} (inlet {xi_in} widths)",
        s.h00
    );
}

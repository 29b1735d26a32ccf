//! Property tests of the invariants (fixed seed from PROPTEST_RNG_SEED, modest case counts).

use std::f64::consts::PI;

use proptest::prelude::*;
use wheelrail_ehl::{PhysicalContact, PhysicalInputs, solve_steady_at_load};

use crate::common::{problem, rel, settings};

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, ..ProptestConfig::default() })]

    /// The discrete load balance holds to the solver tolerance at any load.
    #[test]
    fn steady_solutions_carry_their_load(m in 5.0..60.0_f64, l in 0.0..10.0_f64, w in 0.5..1.5_f64) {
        let s = solve_steady_at_load(&problem(m, l), w, &settings(201)).expect("converges");
        prop_assert!(rel(s.load_integral, 0.5 * PI * w) < 1e-9);
        prop_assert!(s.pressure.iter().all(|&p| p >= 0.0));
        prop_assert!(s.film.iter().all(|&h| h > 0.0));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// The SI conversions are consistent with Moes' scaling: λ̄ = 12 u_m η0 R²/(b³ p_h) = 3π²/(8M²),
    /// ᾱ = κ p_h = L (M/2π)^{1/2}, the Hertz load L_c p_h b π/2 = F, and a film H in b²/R units is
    /// (8M/π) H in Moes' units h/(R (2U)^{1/2}).
    #[test]
    fn si_conversions_follow_moes_scaling(
        load in 1e3..1e6_f64, length in 1e-3..0.1_f64, radius in 1e-3..1.0_f64,
        modulus in 1e9..5e11_f64, eta in 1e-4..1.0_f64, kappa in 0.0..3e-8_f64,
        speed in 0.1..100.0_f64, h in 1e-4..10.0_f64,
    ) {
        let c = PhysicalContact::new(PhysicalInputs {
            load_n: load, contact_length_m: length, radius_m: radius, modulus_pa: modulus,
            viscosity_pa_s: eta, pressure_viscosity_per_pa: kappa, mean_speed_m_per_s: speed,
        }).expect("valid");
        let (b, ph) = (c.half_width_m(), c.hertz_pressure_pa());
        let lambda = 12.0 * speed * eta * radius * radius / (b.powi(3) * ph);
        let p = c.problem(Default::default()).expect("valid");
        prop_assert!(rel(lambda, p.lambda()) < 1e-12);
        prop_assert!((kappa * ph - p.alpha_bar()).abs() <= 1e-12 * (1.0 + p.alpha_bar()));
        prop_assert!(rel(length * ph * b * PI / 2.0, load) < 1e-12);
        let moes = c.film_m(h) / (radius * (2.0 * c.speed_group()).sqrt());
        prop_assert!(rel(moes, p.moes_factor() * h) < 1e-12);
        // K (N/m) = L_c p_h R/b K̄: the load F = L_c p_h b F̄ over the approach δ = (b²/R) Δ
        let k = c.stiffness_scale_n_per_m();
        prop_assert!(rel(k, (length * ph * b) / (b * b / radius)) < 1e-12);
        prop_assert!(rel(c.omega(c.rad_per_s(2.5)), 2.5) < 1e-12);
    }
}

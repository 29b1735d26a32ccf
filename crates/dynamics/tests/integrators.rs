//! The integrators, the harmonic fit and the spectrum against closed forms.

use crate::common::{SIGMA04, log_log_slope};
use nalgebra::{DMatrix, DVector};
use wheelrail_dynamics::{
    Harmonics, Integrator, PowerLawParams, State, SteadyStateSettings, TaylorModel,
    integrate_periods, spectrum, steady_state,
};

fn linear(zeta: f64) -> TaylorModel {
    // α = 1, n = 0: Z'' + 2ζZ' + Z = F cos(Ωτ) (ζ1 + ζ2 = ζ).
    TaylorModel::new(PowerLawParams::new(1.0, 0.0, 0.6 * zeta, 0.4 * zeta, 1.0).unwrap())
}

/// The linear oscillator's steady state `S1 cos(Ωτ + φ)`: `S1 = F/√((1−Ω²)² + (2ζΩ)²)`,
/// `φ = −atan2(2ζΩ, 1 − Ω²)`.
fn linear_steady(zeta: f64, force: f64, omega: f64) -> (f64, f64) {
    let re = 1.0 - omega * omega;
    let im = 2.0 * zeta * omega;
    (force / re.hypot(im), -im.atan2(re))
}

fn settings(integrator: Integrator, steps: u32) -> SteadyStateSettings {
    SteadyStateSettings {
        integrator,
        steps_per_period: steps,
        ..SteadyStateSettings::default()
    }
}

#[test]
fn rk4_energy_of_the_harmonic_oscillator_is_the_closed_form() {
    // RK4 on Z'' + Z = 0 multiplies (Z, Z') by a rotation scaled by |R(ih)|, with
    // R(ih) = 1 − h²/2 + h⁴/24 + i(h − h³/6), so E_K = E_0 |R(ih)|^(2K) after K steps.
    let model = linear(0.0);
    for n in [16u32, 64, 256] {
        let s = settings(Integrator::Rk4, n);
        let run = integrate_periods(&model, 0.0, 1.0, State { z: 0.3, v: 0.0 }, 10, &s).unwrap();
        let h = std::f64::consts::TAU / f64::from(n);
        let r2 = (1.0 - h * h / 2.0 + h.powi(4) / 24.0).powi(2) + (h - h.powi(3) / 6.0).powi(2);
        let expected = 0.5 * 0.3 * 0.3 * r2.powi(10 * n as i32);
        let f = run.final_state;
        let e = 0.5 * (f.z * f.z + f.v * f.v);
        assert!(
            ((e - expected) / expected).abs() < 1e-12,
            "N = {n}: {e} vs {expected}"
        );
        assert_eq!(run.steps, 10 * u64::from(n));
    }
}

#[test]
fn rk4_energy_drift_is_bounded_and_vanishes_with_the_step() {
    // Undamped, unforced Taylor model (α = 4.076) from Z0 = 0.3, 20 linear periods. RK4's energy error
    // decays at least like h⁴ (its order); for this oscillator the measured order is 5, as for the
    // harmonic oscillator, where |R(ih)|² = 1 − h⁶/72 + … loses O(h⁶) per step, O(h⁵) per unit time.
    // Assert the fitted slope is in [4, 5.3] and the drift bounded (< 1e-5 of E at N = 128).
    let model = TaylorModel::new(PowerLawParams::new(4.076, 0.0, 0.0, 0.0, 1.0).unwrap());
    let energy = |s: State| 0.5 * s.v * s.v + model.potential(s.z);
    let start = State { z: 0.3, v: 0.0 };
    let e0 = energy(start);
    let ns = [32u32, 64, 128, 256];
    let mut drift = Vec::new();
    for &n in &ns {
        let s = settings(Integrator::Rk4, n);
        let run = integrate_periods(&model, 0.0, 1.0, start, 20, &s).unwrap();
        drift.push(((energy(run.final_state) - e0) / e0).abs());
    }
    let steps: Vec<f64> = ns
        .iter()
        .map(|&n| std::f64::consts::TAU / f64::from(n))
        .collect();
    let slope = log_log_slope(&steps, &drift);
    assert!(
        (4.0..=5.3).contains(&slope),
        "slope {slope}, drifts {drift:?}"
    );
    assert!(drift[2] < 1e-5, "{drift:?}");
}

#[test]
fn both_integrators_reproduce_the_forced_linear_steady_state() {
    // Start exactly on the steady state, so there is no transient: after 5 periods the harmonics are the
    // closed form and the state has returned to the start. This also guards the work-around for the
    // non-autonomous defect of ode_solvers' DOP853 (it misplaced two stage times: errors ~1e-2).
    let (zeta, force, omega) = (0.05, 0.01, 0.9);
    let model = linear(zeta);
    let (s1, phi) = linear_steady(zeta, force, omega);
    let start = State {
        z: s1 * phi.cos(),
        v: -s1 * omega * phi.sin(),
    };
    for (integrator, tol) in [
        // RK4, N = 128: the amplitude and phase error are O((2π/128)⁴/120) ≈ 5e-8 times the resonance
        // amplification 1/(2ζ) = 10; allow 1e-6.
        (Integrator::Rk4, 1e-6),
        // DOP853 at rtol 1e-10: allow 1e-8.
        (Integrator::Adaptive, 1e-8),
    ] {
        let s = settings(integrator, 128);
        let run = integrate_periods(&model, force, omega, start, 5, &s).unwrap();
        let h = Harmonics::from_samples(&run.z, 128).unwrap();
        assert!(
            ((h.s1 - s1) / s1).abs() < tol,
            "{integrator:?}: S1 {} vs {s1}",
            h.s1
        );
        assert!(
            (h.phase1 - phi).abs() < tol,
            "{integrator:?}: φ1 {} vs {phi}",
            h.phase1
        );
        assert!(
            h.s0.abs() < tol * s1 && h.s2 < tol * s1,
            "{integrator:?}: {h:?}"
        );
        let end = run.final_state;
        assert!((end.z - start.z).abs() < tol * s1 && (end.v - start.v).abs() < tol * s1);
        if integrator == Integrator::Adaptive {
            assert!(run.steps > 0);
        }
    }
}

#[test]
fn harmonic_fit_is_the_least_squares_solution() {
    // Over whole periods of a uniform grid the projection equals the least-squares fit of
    // [1, cos θ, sin θ, cos 2θ, sin 2θ]: compare with the normal equations solved by nalgebra on a signal
    // that also holds harmonics 3 and 7 (orthogonal to the basis on this grid) and a non-periodic drift
    // (which is not, so the two agree only if the projection is the least-squares solution).
    let (n, periods) = (24usize, 3usize);
    let len = n * periods;
    let z: Vec<f64> = (0..len)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            0.3 + 0.7 * (t + 0.4).cos()
                + 0.2 * (2.0 * t - 1.1).cos()
                + 0.05 * (3.0 * t).sin()
                + 0.01 * (7.0 * t + 0.2).cos()
        })
        .collect();
    let h = Harmonics::from_samples(&z, n).unwrap();
    assert!((h.s0 - 0.3).abs() < 1e-14);
    assert!((h.s1 - 0.7).abs() < 1e-14 && (h.phase1 - 0.4).abs() < 1e-13);
    assert!((h.s2 - 0.2).abs() < 1e-14 && (h.phase2 + 1.1).abs() < 1e-13);

    let with_drift: Vec<f64> = z
        .iter()
        .enumerate()
        .map(|(k, v)| v + 1e-3 * k as f64)
        .collect();
    let a = DMatrix::from_fn(len, 5, |k, j| {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        match j {
            0 => 1.0,
            1 => t.cos(),
            2 => t.sin(),
            3 => (2.0 * t).cos(),
            _ => (2.0 * t).sin(),
        }
    });
    let b = DVector::from_vec(with_drift.clone());
    let x = (a.transpose() * &a)
        .lu()
        .solve(&(a.transpose() * b))
        .unwrap();
    let h = Harmonics::from_samples(&with_drift, n).unwrap();
    assert!((h.s0 - x[0]).abs() < 1e-13);
    assert!((h.s1 - x[1].hypot(x[2])).abs() < 1e-13);
    assert!((h.s2 - x[3].hypot(x[4])).abs() < 1e-13);
    assert!((h.phase1 - (-x[2]).atan2(x[1])).abs() < 1e-12);
}

#[test]
fn spectrum_puts_each_harmonic_on_its_bin() {
    // 0.1 + 0.5 cos(Ωτ) + 0.2 cos(2Ωτ + 1) + 0.03 sin(3Ωτ) over 8 periods at Ω = 0.88 (the paper's Fig. 8
    // frequency): bins 8k are at kΩ with the amplitudes; everything else is rounding.
    let (n, periods, omega) = (64usize, 8usize, 0.88);
    let z: Vec<f64> = (0..n * periods)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            0.1 + 0.5 * t.cos() + 0.2 * (2.0 * t + 1.0).cos() + 0.03 * (3.0 * t).sin()
        })
        .collect();
    let s = spectrum(&z, omega, n).unwrap();
    assert_eq!(s.amplitude.len(), n * periods / 2 + 1);
    for (bin, amp) in [(0, 0.1), (8, 0.5), (16, 0.2), (24, 0.03)] {
        assert!(
            (s.amplitude[bin] - amp).abs() < 1e-13,
            "bin {bin}: {}",
            s.amplitude[bin]
        );
        assert!((s.frequency[bin] - omega * bin as f64 / 8.0).abs() < 1e-15);
    }
    let others = s
        .amplitude
        .iter()
        .enumerate()
        .filter(|(k, _)| ![0, 8, 16, 24].contains(k))
        .map(|(_, a)| *a)
        .fold(0.0_f64, f64::max);
    assert!(others < 1e-14);
}

#[test]
fn rk4_and_adaptive_agree_on_a_nonlinear_steady_state() {
    // The paper's σ = 0.4 µm case below resonance (Ω = 0.8, from rest): both settle to the same orbit.
    let case = SIGMA04;
    let model = TaylorModel::new(case.params());
    let r = steady_state(
        &model,
        case.force,
        0.8,
        State::REST,
        &settings(Integrator::Rk4, 128),
    )
    .unwrap();
    let a = steady_state(
        &model,
        case.force,
        0.8,
        State::REST,
        &settings(Integrator::Adaptive, 128),
    )
    .unwrap();
    let (hr, ha) = (r.harmonics.unwrap(), a.harmonics.unwrap());
    assert!(r.settled && a.settled);
    assert!(((hr.s1 - ha.s1) / ha.s1).abs() < 1e-5, "{hr:?} vs {ha:?}");
    assert!((hr.s0 - ha.s0).abs() < 1e-5 * ha.s1 && (hr.s2 - ha.s2).abs() < 1e-5 * ha.s1);
    assert!(a.rejected_steps < a.steps);
}

#[test]
fn steady_state_spectrum_of_the_fig8_case() {
    // The paper's Fig. 8 (σ/R = 9.3e-7, i.e. σ = 0.4 µm; Ω = 0.88): first and second harmonics. The FFT
    // amplitudes at Ω and 2Ω over 16 whole periods equal S1 and S2 of the settled state to the settle
    // tolerance, and the mean bin is S0.
    let case = SIGMA04;
    let model = TaylorModel::new(case.params());
    let s = SteadyStateSettings::default();
    let (ss, spec) =
        wheelrail_dynamics::steady_state_spectrum(&model, case.force, 0.88, State::REST, 16, &s)
            .unwrap();
    let h = ss.harmonics.unwrap();
    assert!(ss.settled);
    assert_eq!(spec.periods, 16);
    let tol = 1e-5 * h.s1;
    assert!(
        (spec.amplitude[16] - h.s1).abs() < tol,
        "{} vs {}",
        spec.amplitude[16],
        h.s1
    );
    assert!((spec.amplitude[32] - h.s2).abs() < tol);
    assert!((spec.amplitude[0] - h.s0.abs()).abs() < tol);
    assert!((spec.frequency[16] - 0.88).abs() < 1e-15 && (spec.frequency[32] - 1.76).abs() < 1e-14);
    // Both harmonics are clearly present (the paper's observation), the third is smaller still.
    assert!(h.s2 > 1e-3 * h.s1 && spec.amplitude[48] < h.s2);
}

//! Linearisation in the frequency domain against the steady and the transient solvers.

use std::f64::consts::PI;

use wheelrail_ehl::{
    Complex, GridSettings, Linearisation, SteadySettings, SteadySolution, TransientSample,
    TransientSettings, run_with_approach, run_with_load, shift_elastic_reference, solve_steady,
    solve_steady_at_load,
};

use crate::common::{problem, rel, settings};

fn leaf(nodes: usize) -> (SteadySettings, SteadySolution) {
    let s = settings(nodes);
    let sol = solve_steady(&problem(16.0, 6.0), &s).expect("converges");
    (s, sol)
}

/// Fourier coefficient Σ x(T_k) e^{−iΩT_k} over the samples (whole periods).
fn project(
    samples: &[TransientSample],
    omega: f64,
    value: impl Fn(&TransientSample) -> f64,
) -> (f64, f64) {
    samples.iter().fold((0.0, 0.0), |(re, im), s| {
        let (c, sn) = ((omega * s.time).cos(), (omega * s.time).sin());
        (re + value(s) * c, im - value(s) * sn)
    })
}

fn ratio(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

/// K′(Ω → 0) is the slope of the steady solutions, on both displacements: central differences
/// of two steady solves at ∫P dX = (π/2)(1 ± ε) in the fixed reference scaling (error O(ε²);
/// the cavitation node may move between the two solves, which is not in the linearisation).
#[test]
fn static_limit_is_the_steady_slope() {
    let (s, sol) = leaf(401);
    let lin = Linearisation::new(&sol).expect("linearises");
    let r = lin.response(&[1e-6]).expect("solves");
    let p = problem(16.0, 6.0);
    let eps = 1e-4;
    let up = solve_steady_at_load(&p, 1.0 + eps, &s).expect("converges");
    let down = solve_steady_at_load(&p, 1.0 - eps, &s).expect("converges");
    let df = up.load_integral - down.load_integral;
    let k_approach = df / -(up.h00 - down.h00);
    let k_film = df / -(up.central_film - down.central_film);
    assert!(rel(r.static_limit.approach.storage, k_approach) < 1e-5);
    assert!(rel(r.static_limit.film.storage, k_film) < 1e-5);
    // and Ω → 0 is continuous
    assert!(rel(r.points[0].approach.storage, k_approach) < 1e-5);
    assert!(r.points[0].approach.loss.abs() < 1e-4 * k_approach);
}

/// A small sinusoidal approach in the BDF2 transient, Fourier-projected over the last two whole
/// periods, gives the K* of the frequency domain. With the BDF2 symbol in place of iΩ the two
/// are the same discrete operator, so they agree to the amplitude nonlinearity (amplitude
/// 1e-4 H_min: relative 1e-5 allowed); with iΩ they differ by O((ΩΔT)²).
#[test]
fn transient_sinusoidal_approach_matches_the_frequency_domain() {
    let (_, sol) = leaf(201);
    let lin = Linearisation::new(&sol).expect("linearises");
    let omega = 1.0;
    let per_period = 64;
    let dt = 2.0 * PI / omega / per_period as f64;
    let a = 1e-4 * sol.minimum_film;
    let ts = TransientSettings {
        time_step: dt,
        ..TransientSettings::default()
    };
    let out = run_with_approach(&sol, ts, 8 * per_period, |t| a * (omega * t).sin())
        .expect("transient runs");
    let tail = &out[out.len() - 2 * per_period..];
    let f0 = sol.load_integral;
    let k = ratio(
        project(tail, omega, |s| s.load_integral - f0),
        project(tail, omega, |s| s.approach),
    );
    let bdf = lin.at_bdf2(omega, dt).expect("solves");
    let cont = lin.at(omega).expect("solves");
    let mag = bdf.approach.storage.hypot(bdf.approach.loss);
    assert!(
        (k.0 - bdf.approach.storage).abs() < 1e-5 * mag,
        "{k:?} vs {bdf:?}"
    );
    assert!(
        (k.1 - bdf.approach.loss).abs() < 1e-5 * mag,
        "{k:?} vs {bdf:?}"
    );
    let d = (k.0 - cont.approach.storage).hypot(k.1 - cont.approach.loss);
    assert!(d < 2.0 * (omega * dt).powi(2) * mag, "BDF2 vs iΩ: {d}");
}

/// The frequency-domain response predicts the transient's load for a two-harmonic approach,
/// and, the other way round, the approach the transient needs to carry an imposed
/// sinusoidal load.
#[test]
fn frequency_response_predicts_the_transient_both_ways() {
    let (_, sol) = leaf(201);
    let lin = Linearisation::new(&sol).expect("linearises");
    let (w1, w2) = (0.5, 1.5);
    let per_period = 96; // of the slow harmonic
    let dt = 2.0 * PI / w1 / per_period as f64;
    let a = 1e-4 * sol.minimum_film;
    let ts = TransientSettings {
        time_step: dt,
        ..TransientSettings::default()
    };
    let drive = |t: f64| a * (w1 * t).sin() + 0.5 * a * (w2 * t + 0.3).sin();
    let out = run_with_approach(&sol, ts, 6 * per_period, drive).expect("runs");
    let k1 = lin.at_bdf2(w1, dt).expect("solves").approach;
    let k2 = lin.at_bdf2(w2, dt).expect("solves").approach;
    // a sin(ωt + φ) = Im(a e^{i(ωt+φ)}) → ΔF = Im(K a e^{i(ωt+φ)})
    let predict = |t: f64| {
        let part = |k: &wheelrail_ehl::DynamicStiffness, amp: f64, ph: f64| {
            amp * (k.storage * ph.sin() + k.loss * ph.cos())
        };
        part(&k1, a, w1 * t) + part(&k2, 0.5 * a, w2 * t + 0.3)
    };
    let scale = a * k1.storage;
    let worst = out[4 * per_period..]
        .iter()
        .map(|s| (s.load_integral - sol.load_integral - predict(s.time)).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-4 * scale,
        "worst load error {worst:e} of {scale:e}"
    );

    // imposed load w = 1 + ε sin Ωt: the approach responds with ε(π/2)/K*
    let omega = 1.0;
    let per = 64;
    let dt = 2.0 * PI / omega / per as f64;
    let eps = 1e-5;
    let ts = TransientSettings {
        time_step: dt,
        ..TransientSettings::default()
    };
    let out = run_with_load(&sol, ts, 8 * per, |t| 1.0 + eps * (omega * t).sin()).expect("runs");
    let tail = &out[out.len() - 2 * per..];
    let k = ratio(
        project(tail, omega, |s| s.load_integral - sol.load_integral),
        project(tail, omega, |s| s.approach),
    );
    let want = lin.at_bdf2(omega, dt).expect("solves").approach;
    let mag = want.storage.hypot(want.loss);
    assert!((k.0 - want.storage).abs() < 1e-4 * mag, "{k:?} vs {want:?}");
    assert!((k.1 - want.loss).abs() < 1e-4 * mag, "{k:?} vs {want:?}");
}

/// The multi-shift Krylov path against one complex LU per frequency.
#[test]
fn krylov_response_matches_direct_solves() {
    let (_, sol) = leaf(301);
    let lin = Linearisation::new(&sol).expect("linearises");
    let omegas = [0.01, 0.1, 1.0, 3.0, 10.0];
    let a = lin.response(&omegas).expect("solves");
    let b = lin.response_direct(&omegas).expect("solves");
    for (p, q) in a.points.iter().zip(&b.points) {
        for (x, y) in [
            (p.approach.storage, q.approach.storage),
            (p.approach.loss, q.approach.loss),
            (p.film.storage, q.film.storage),
        ] {
            assert!(
                (x - y).abs() < 1e-7 * q.approach.storage.abs().max(y.abs()),
                "{x} vs {y}"
            );
        }
    }
}

/// The approach stiffness depends on the elastic reference exactly as
/// 1/K(ℓ) = 1/K(b) + ln(ℓ)/π (the kernel changes by a constant).
#[test]
fn elastic_reference_shifts_the_compliance_by_ln_l_over_pi() {
    let (_, sol) = leaf(201);
    let far = SteadySettings {
        grid: GridSettings {
            nodes: 201,
            elastic_reference: 25.0,
            ..GridSettings::default()
        },
        ..SteadySettings::default()
    };
    let sol_far = solve_steady(&problem(16.0, 6.0), &far).expect("converges");
    // the film does not see the reference, H00 shifts by (ln ℓ/π) ∫P dX
    assert!(rel(sol_far.central_film, sol.central_film) < 1e-8);
    let shift = 25f64.ln() / PI * sol.load_integral;
    assert!((sol_far.h00 - (sol.h00 - shift)).abs() < 1e-8);
    let k1 = Linearisation::new(&sol)
        .expect("ok")
        .at(2.0)
        .expect("ok")
        .approach;
    let k25 = Linearisation::new(&sol_far)
        .expect("ok")
        .at(2.0)
        .expect("ok")
        .approach;
    let moved = shift_elastic_reference(
        Complex {
            re: k1.storage,
            im: k1.loss,
        },
        1.0,
        25.0,
    );
    assert!(rel(moved.re, k25.storage) < 1e-7);
    assert!(rel(moved.im, k25.loss) < 1e-6);
}

/// The quasi-static coefficients are the exact Ω → 0 limit: K′(0) is the static limit and
/// c̄0 = K″/Ω at a small Ω to O(Ω²), on both displacements; moving c̄0 to another elastic
/// reference agrees with the complex shift at that Ω.
#[test]
fn quasi_static_coefficients_are_the_small_omega_limit() {
    let (_, sol) = leaf(401);
    let lin = Linearisation::new(&sol).expect("linearises");
    let omega = 1e-3;
    let r = lin.response(&[omega]).expect("solves");
    let q = lin.quasi_static().expect("solves");
    assert_eq!(q, r.quasi_static);
    assert!(rel(q.approach.stiffness, r.static_limit.approach.storage) < 1e-10);
    assert!(rel(q.film.stiffness, r.static_limit.film.storage) < 1e-10);
    let p = r.points[0];
    assert!(rel(p.approach.loss / omega, q.approach.damping) < 1e-5);
    assert!(rel(p.film.loss / omega, q.film.damping) < 1e-5);
    assert!(q.approach.damping > 0.0 && q.film.damping > 0.0);
    let moved = shift_elastic_reference(p.approach.complex(), 1.0, 25.0);
    let qm = q.approach.with_reference(1.0, 25.0);
    assert!(rel(moved.re, qm.stiffness) < 1e-5);
    assert!(rel(moved.im / omega, qm.damping) < 1e-5);
}

/// The settings of the non-passive checks: 501 nodes on the table's domain rule and
/// reference (coarse, for test time; the sign and the size of the effect hold to 4001 nodes
/// and a 2× longer inlet, see the crate docs).
fn transition_settings() -> SteadySettings {
    let t = wheelrail_ehl::TableSettings::default().steady;
    SteadySettings {
        grid: GridSettings {
            nodes: 501,
            ..t.grid
        },
        ..t
    }
}

/// In the rigid–piezoviscous transition (M = 1, L = 15) the quasi-static damping is negative,
/// and it is a property of the transient model, not of the linearisation: an imposed
/// sinusoidal approach at Ω = 0.1 of 2 % of the film gives the same negative K″ in the
/// nonlinear BDF2 transient (which solves the complementarity, with its free cavitation
/// boundary, at every step) within 3 % (the amplitude nonlinearity; on 1001 nodes with an
/// 8-width inlet an amplitude of 1.1 % of the film moves the cavitation boundary by a node and
/// changes K″ by 2.3 %: crate docs). The load-controlled steady state is nevertheless stable:
/// a load impulse decays.
#[test]
fn negative_quasi_static_damping_is_in_the_transient_model() {
    let s = transition_settings();
    let sol = solve_steady(&problem(1.0, 15.0), &s).expect("converges");
    let lin = Linearisation::new(&sol).expect("linearises");
    let q = lin.quasi_static().expect("solves").approach;
    assert!(q.damping < 0.0, "c0 = {}", q.damping);
    let omega = 0.1;
    let per_period = 100;
    let dt = 2.0 * PI / omega / per_period as f64;
    let a = 0.02 * sol.minimum_film;
    let ts = TransientSettings {
        time_step: dt,
        ..TransientSettings::default()
    };
    let out = run_with_approach(&sol, ts, 3 * per_period, |t| a * (omega * t).sin())
        .expect("transient runs");
    let tail = &out[out.len() - 2 * per_period..];
    let k = ratio(
        project(tail, omega, |s| s.load_integral - sol.load_integral),
        project(tail, omega, |s| s.approach),
    );
    let want = lin.at_bdf2(omega, dt).expect("solves").approach;
    assert!(want.loss < 0.0 && k.1 < 0.0, "{k:?} vs {want:?}");
    assert!(rel(k.1, want.loss) < 0.03, "{k:?} vs {want:?}");
    // an impulse in the load decays under load control
    let impulse = TransientSettings {
        time_step: 0.05,
        ..ts
    };
    let out =
        run_with_load(&sol, impulse, 300, |t| if t <= 0.5 { 1.01 } else { 1.0 }).expect("runs");
    let early = out[20].approach.abs();
    let late = out[299].approach.abs();
    assert!(late < 1e-3 * early, "impulse {early:e} → {late:e}");
}

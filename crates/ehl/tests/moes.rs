//! The steady solver against Moes' film formula (MODEL.md §3.1–3.2 at γ1 = 1) and the known
//! features of EHL line contacts.

use wheelrail_ehl::{SteadySolution, moes_central_film, solve_steady};

use crate::common::{problem, rel, settings};

/// Moes' formula is a curve fit to numerical solutions, stated by Moes (1992) and Venner &
/// Lubrecht (2000, ch. 9) to reproduce them to a few per cent; our 1001-node solutions differ
/// from it by at most 6.4 % over M ∈ [5, 300], L ∈ [0, 20] (table in the crate report), so a
/// disagreement beyond this bound is a solver error.
const MOES_TOLERANCE: f64 = 0.065;

fn solve(m: f64, l: f64, nodes: usize) -> SteadySolution {
    solve_steady(&problem(m, l), &settings(nodes)).expect("converges")
}

#[test]
fn formula_matches_the_project_reference_values() {
    // MODEL.md §3.2 at γ1 = 1, evaluated by hand: M = 10, L = 10 → H_RI = 0.3,
    // H_EI = 2.621·10^{−0.2} = 1.6537, s = (7 + 8 e^{−11.02})/5 ≈ 1.4
    let h_ri: f64 = 0.3;
    let h_ei = 2.621 * 10f64.powf(-0.2);
    let h_rp = 1.287 * 10f64.powf(2.0 / 3.0);
    let h_ep = 1.311 * 10f64.powf(-0.125) * 10f64.powf(0.75);
    let s = (7.0 + 8.0 * (-2.0 * h_ei / h_ri).exp()) / 5.0;
    let want = ((h_ri.powf(7.0 / 3.0) + h_ei.powf(7.0 / 3.0)).powf(3.0 * s / 7.0)
        + (h_rp.powf(-3.5) + h_ep.powf(-3.5)).powf(-2.0 * s / 7.0))
    .powf(1.0 / s);
    assert!(rel(moes_central_film(10.0, 10.0), want) < 1e-14);
    // L = 0: the piezoviscous term vanishes
    assert!(rel(moes_central_film(50.0, 0.0), 2.621 * 50f64.powf(-0.2)) < 1e-3);
}

#[test]
fn central_film_agrees_with_moes_over_the_regimes() {
    for (m, l) in [
        (10.0, 0.0),
        (20.0, 5.0),
        (11.0, 15.0),
        (100.0, 10.0),
        (300.0, 20.0),
    ] {
        let s = solve(m, l, 1001);
        let d = rel(s.central_film_moes, moes_central_film(m, l));
        assert!(
            d < MOES_TOLERANCE,
            "M = {m}, L = {l}: {} vs {}",
            s.central_film_moes,
            moes_central_film(m, l)
        );
        // the solver reports the formula it is compared with
        assert!(rel(s.moes_formula_central_film, moes_central_film(m, l)) < 1e-14);
        // residuals are reported and small
        assert!(s.diagnostics.reynolds_residual < 1e-8);
        assert!(s.diagnostics.load_residual < 1e-9);
        assert!(rel(s.load_integral, 0.5 * std::f64::consts::PI) < 1e-9);
    }
}

#[test]
fn elastic_piezoviscous_films_have_the_known_shape() {
    // Moes/Venner: H_min/H_c ≈ 0.75–0.8 in the elastic-piezoviscous regime, a pressure spike
    // near the outlet at high L, none without piezoviscosity.
    let ep = solve(50.0, 10.0, 801);
    let ratio = ep.minimum_film / ep.central_film;
    assert!((0.70..0.82).contains(&ratio), "H_min/H_c = {ratio}");
    assert!(ep.minimum_film_x > 0.8 && ep.minimum_film_x < 1.0);
    let spike = ep.spike.expect("a spike at L = 10");
    assert!(spike.x > 0.8 && spike.x < ep.minimum_film_x);
    assert!(
        (ep.peak_pressure - 1.0).abs() < 0.05,
        "Hertz-like peak {}",
        ep.peak_pressure
    );
    let iso = solve(50.0, 0.0, 801);
    assert!(iso.spike.is_none());
    assert!(iso.cavitation_x > 0.9 && iso.cavitation_x < 1.25);
}

/// Grid convergence 401 → 801 → 1601 (the report gives the full study): the observed order
/// of H_c must be the design order two (second-order Poiseuille and Couette differences,
/// piecewise-linear elastic quadrature) within ±0.3.
#[test]
fn central_film_converges_at_second_order() {
    let h: Vec<f64> = [401, 801, 1601]
        .iter()
        .map(|&n| solve(20.0, 5.0, n).central_film)
        .collect();
    let order = ((h[1] - h[0]) / (h[2] - h[1])).abs().log2();
    assert!(
        (order - 2.0).abs() < 0.3,
        "observed order {order} from {h:?}"
    );
}

/// A 1.5× longer inlet (same ΔX) moves H_c by less than 0.5 %: the default domain rule does not
/// starve the film.
#[test]
fn central_film_is_insensitive_to_the_inlet_length() {
    use wheelrail_ehl::{Domain, GridSettings, SteadySettings};
    let long = SteadySettings {
        grid: GridSettings {
            nodes: 1501,
            domain: Domain::FilmScaled {
                inlet_widths: 12.0,
                outlet_widths: 1.0,
                min_inlet: 3.0,
                min_outlet: 1.25,
            },
            ..GridSettings::default()
        },
        ..SteadySettings::default()
    };
    let p = problem(20.0, 5.0);
    let a = solve(20.0, 5.0, 1001);
    let b = solve_steady(&p, &long).expect("converges");
    assert!(b.domain_inlet < 1.3 * a.domain_inlet);
    assert!(rel(a.central_film, b.central_film) < 5e-3);
}

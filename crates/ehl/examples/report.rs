//! Prints the validation and results tables of the crate report:
//! `cargo run --release -p wheelrail-ehl --example report [section]`, section one of `moes`,
//! `grid`, `inlet`, `dynamics`, `physical` (all by default). Takes a few minutes.
use std::time::Instant;

use wheelrail_ehl::{
    Domain, GridSettings, Linearisation, ModelOptions, PhysicalContact, PhysicalInputs, Problem,
    SteadySettings, solve_steady, solve_steady_at_load,
};

fn settings(nodes: usize) -> SteadySettings {
    SteadySettings {
        grid: GridSettings {
            nodes,
            ..GridSettings::default()
        },
        ..SteadySettings::default()
    }
}

fn problem(m: f64, l: f64) -> Problem {
    Problem::new(m, l, ModelOptions::default()).expect("valid")
}

fn moes() {
    println!("## Moes comparison (1001 nodes, default domain rule)");
    println!("| M | L | H_c solver | H_c Moes | diff | H_min/H_c | spike | iterations | ms |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for m in [5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 300.0] {
        for l in [0.0, 5.0, 10.0, 15.0, 20.0] {
            let t = Instant::now();
            match solve_steady(&problem(m, l), &settings(1001)) {
                Ok(s) => println!(
                    "| {m} | {l} | {:.4} | {:.4} | {:+.2} % | {:.3} | {} | {} | {:.0} |",
                    s.central_film_moes,
                    s.moes_formula_central_film,
                    100.0 * (s.central_film_moes / s.moes_formula_central_film - 1.0),
                    s.minimum_film / s.central_film,
                    s.spike.map_or("no".to_string(), |p| format!(
                        "X={:.3}, P={:.3}",
                        p.x, p.pressure
                    )),
                    s.diagnostics.iterations,
                    t.elapsed().as_secs_f64() * 1e3
                ),
                Err(e) => println!("| {m} | {l} | failed: {e} |"),
            }
        }
    }
    println!("\nSmall M (rigid-isoviscous side): H_c·M against Martin's 2.4475 (infinite inlet)");
    for m in [0.1, 0.3, 1.0, 2.0] {
        let s = solve_steady(&problem(m, 0.0), &settings(1001)).expect("solves");
        println!(
            "M = {m}: H_c = {:.4}, H_c·M = {:.4}, Moes {:.4} (Moes·M = {:.4}), inlet {:.1}",
            s.central_film_moes,
            s.central_film_moes * m,
            s.moes_formula_central_film,
            s.moes_formula_central_film * m,
            s.domain_inlet
        );
    }
}

fn grid() {
    println!("## Grid convergence of H_c (Moes units)");
    for (m, l) in [(20.0, 5.0), (100.0, 0.0), (11.0, 15.0), (300.0, 20.0)] {
        let h: Vec<f64> = [401, 801, 1601, 3201]
            .iter()
            .map(|&n| {
                solve_steady(&problem(m, l), &settings(n))
                    .expect("solves")
                    .central_film_moes
            })
            .collect();
        let o1 = ((h[1] - h[0]) / (h[2] - h[1])).abs().log2();
        let o2 = ((h[2] - h[1]) / (h[3] - h[2])).abs().log2();
        let rich = h[3] + (h[3] - h[2]) / (2f64.powf(o2) - 1.0);
        println!(
            "M = {m}, L = {l}: 401 {:.5}, 801 {:.5}, 1601 {:.5}, 3201 {:.5}; observed order {o1:.2}, {o2:.2}; Richardson {rich:.5}",
            h[0], h[1], h[2], h[3]
        );
    }
}

fn inlet() {
    println!("## Inlet length (1001 nodes; inlet_widths w and min_inlet)");
    for (m, l) in [(5.0, 10.0), (20.0, 5.0), (100.0, 0.0), (11.0, 15.0)] {
        let mut line = format!("M = {m}, L = {l}:");
        for (w, min) in [(8.0, 2.0), (12.0, 3.0), (16.0, 4.0)] {
            let s = SteadySettings {
                grid: GridSettings {
                    nodes: ((1001.0 * (w / 8.0)) as usize) | 1,
                    domain: Domain::FilmScaled {
                        inlet_widths: w,
                        outlet_widths: 1.0,
                        min_inlet: min,
                        min_outlet: 1.25,
                    },
                    ..GridSettings::default()
                },
                ..SteadySettings::default()
            };
            let r = solve_steady(&problem(m, l), &s).expect("solves");
            line += &format!(
                "  [{w} widths, min {min}: X_in = {:.2}, {} nodes: H_c {:.5}]",
                r.domain_inlet, s.grid.nodes, r.central_film_moes
            );
        }
        println!("{line}");
    }
}

/// The geometry of the physical case: R = 0.43 m, E' = 2.26374e11 Pa, 0.015 m, 141.39 kN.
fn physical_case(eta: f64, kappa: f64) -> PhysicalContact {
    PhysicalContact::new(PhysicalInputs {
        load_n: 141_390.0,
        contact_length_m: 0.015,
        radius_m: 0.43,
        modulus_pa: 2.26374e11,
        viscosity_pa_s: eta,
        pressure_viscosity_per_pa: kappa,
        mean_speed_m_per_s: 55.6,
    })
    .expect("valid")
}

fn dynamics() {
    let geometry = physical_case(0.08, 2.2e-8);
    let scale = geometry.stiffness_scale_n_per_m();
    println!(
        "## Dynamic coefficients (1001 nodes, elastic reference b); c = K''/omega on the geometry of the physical case (b = {:.4e} m, p_h = {:.4e} Pa, L p_h R/b = {:.4e} N/m, u_m = 55.6 m/s)",
        geometry.half_width_m(),
        geometry.hertz_pressure_pa(),
        scale
    );
    for (name, m, l) in [
        ("water", 100.0, 0.05),
        ("leaf", 16.0, 6.0),
        ("oil", 11.0, 15.0),
    ] {
        let s = solve_steady(&problem(m, l), &settings(1001)).expect("solves");
        let lin = Linearisation::new(&s).expect("linearises");
        let r = lin.response(&[0.1, 1.0, 3.0, 6.0, 10.0]).expect("solves");
        let eps = 1e-4;
        let st = settings(1001);
        let up = solve_steady_at_load(&problem(m, l), 1.0 + eps, &st).expect("solves");
        let dn = solve_steady_at_load(&problem(m, l), 1.0 - eps, &st).expect("solves");
        let df = up.load_integral - dn.load_integral;
        println!(
            "### {name} (M = {m}, L = {l}), H_c = {:.4}: K'(0) approach {:.6} (steady slope {:.6}), film {:.5} (slope {:.5})",
            s.central_film_moes,
            r.static_limit.approach.storage,
            df / -(up.h00 - dn.h00),
            r.static_limit.film.storage,
            df / -(up.central_film - dn.central_film)
        );
        println!(
            "| Omega | K' app | K'' app | eta app | c app (N s/m) | K' film | K'' film | eta film | c film (N s/m) |"
        );
        println!("|---|---|---|---|---|---|---|---|---|");
        for p in &r.points {
            let w = p.omega * 55.6 / geometry.half_width_m();
            println!(
                "| {} | {:.4} | {:.4e} | {:.4e} | {:.3e} | {:.4} | {:.4} | {:.3} | {:.3e} |",
                p.omega,
                p.approach.storage,
                p.approach.loss,
                p.approach.loss_factor,
                scale * p.approach.loss / w,
                p.film.storage,
                p.film.loss,
                p.film.loss_factor,
                scale * p.film.loss / w
            );
        }
    }
}

fn physical() {
    println!("## Physical case: R = 0.43 m, E' = 2.26374e11 Pa, 0.015 m, 141.39 kN, 55.6 m/s");
    for (name, eta, kappa) in [("oil", 0.08, 2.2e-8), ("water", 1.03e-3, 1e-10)] {
        let c = physical_case(eta, kappa);
        let p = c.problem(ModelOptions::default()).expect("valid");
        let s = solve_steady(&p, &settings(1001)).expect("solves");
        let lin = Linearisation::new(&s).expect("linearises");
        println!(
            "### {name}: M = {:.3}, L = {:.3}, b = {:.4e} m, p_h = {:.4e} Pa, h_c = {:.4e} m (Moes {:.4e} m)",
            c.m(),
            c.l(),
            c.half_width_m(),
            c.hertz_pressure_pa(),
            c.film_m(s.central_film),
            c.film_m(s.moes_formula_central_film / p.moes_factor())
        );
        println!(
            "| f (Hz) | Omega | K app (N/m) | c app (N s/m) | eta app | K app, ref R (N/m) | c app, ref R (N s/m) |"
        );
        println!("|---|---|---|---|---|---|---|");
        let reference = 0.43 / c.half_width_m();
        for f in [10.0, 50.0, 100.0, 500.0, 1000.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let pt = lin.at(c.omega(w)).expect("solves");
            let si = c.si_coefficients(&pt);
            let far = wheelrail_ehl::shift_elastic_reference(pt.approach.complex(), 1.0, reference);
            let k = c.stiffness_scale_n_per_m();
            println!(
                "| {f} | {:.4} | {:.4e} | {:.4e} | {:.4e} | {:.4e} | {:.4e} |",
                pt.omega,
                si.approach_stiffness_n_per_m,
                si.approach_damping_n_s_per_m,
                si.approach_loss_factor,
                k * far.re,
                k * far.im / w
            );
        }
    }
}

fn main() {
    let which = std::env::args().nth(1);
    let run = |s: &str| which.as_deref().is_none_or(|w| w == s);
    if run("moes") {
        moes();
    }
    if run("grid") {
        grid();
    }
    if run("inlet") {
        inlet();
    }
    if run("dynamics") {
        dynamics();
    }
    if run("physical") {
        physical();
    }
}

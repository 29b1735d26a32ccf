//! `wheelrail characterize`.

use clap::Args;

use crate::args::{CharacteristicArgs, ScenarioArgs};
use crate::output::{Failure, print_json};

/// The interface characteristics: force–deflection and damping curves, their power laws, and the
/// dimensionless parameters of the equation of motion.
#[derive(Args, Debug)]
pub struct CharacterizeArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    characteristic: CharacteristicArgs,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &CharacterizeArgs) -> Result<(), Failure> {
    let mut scenario = a.scenario.scenario();
    a.characteristic.apply(&mut scenario);
    let r = wheelrail_sweep::characterize(&scenario)?;
    if a.json {
        return print_json(&r);
    }
    let s = &r.scenario;
    println!(
        "Interface characteristics (MODEL.md §4): sigma = {} um, u = {} km/h, {}, damping model {}",
        s.sigma_um, s.speed_kmh, s.medium, r.damping_model
    );
    let first = r.curve.first();
    let last = r.curve.last();
    if let (Some(a), Some(b)) = (first, last) {
        println!(
            "  curve: {} loads {:.2}..{:.2} kN, deflection z_a {:.4}..{:.4} um, z0 = {:.4} um",
            r.curve.len(),
            a.force_n / 1e3,
            b.force_n / 1e3,
            a.deflection_m * 1e6,
            b.deflection_m * 1e6,
            r.z0_m * 1e6
        );
    }
    let k = &r.stiffness_fit;
    println!(
        "  stiffness  F_k = k z_a^alpha:  k = {:.4e} N/m^alpha, alpha = {:.4} (+- {:.4}), R2(ln F) = {:.5}, max rel. error {:.1} %",
        k.k,
        k.alpha,
        k.std_errors.get("alpha").copied().unwrap_or(0.0),
        k.r_squared,
        100.0 * k.max_relative_error
    );
    match (&r.damping_fit, &r.damping_fit_error) {
        (Some(d), _) => match d.r_squared {
            Some(r2) => println!(
                "  damping    C_t = c z_a^n + b:  c = {:.4e}, n = {:.4}, b = {:.4e} N s/m, R2(rel.) = {:.5}, max rel. error {:.2} %",
                d.c,
                d.n,
                d.b,
                r2,
                100.0 * d.max_relative_error.unwrap_or(0.0)
            ),
            None => println!(
                "  damping    C_t = c z_a^n + b:  c = {:.4e}, n = {:.4}, b = {:.4e} N s/m (given)",
                d.c, d.n, d.b
            ),
        },
        (None, Some(e)) => {
            println!("  damping    not fitted: {e} (try --damping solid-only or --damping given)")
        }
        (None, None) => {}
    }
    println!(
        "  static equilibrium: delta = {:.4} um, k(delta) = {:.4e} N/m, omega_s = {:.4e} rad/s, beta_n = {:.8}",
        r.static_deflection_m * 1e6,
        r.total_stiffness_n_per_m,
        r.natural_frequency_rad_s,
        r.beta_n
    );
    let z = |v: Option<f64>| v.map_or("n/a".to_owned(), |x| format!("{x:.5}"));
    println!(
        "  dimensionless: zeta1 = {}, zeta2 = {}, F = {:.5} (F_n = {})",
        z(r.zeta1),
        z(r.zeta2),
        r.force_amplitude,
        r.excitation_ratio
    );
    Ok(())
}

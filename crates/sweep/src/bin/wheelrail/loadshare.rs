//! `wheelrail loadshare`.

use clap::Args;

use crate::args::ScenarioArgs;
use crate::output::{Failure, print_json};

/// Load sharing at one load.
#[derive(Args, Debug)]
pub struct LoadshareArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &LoadshareArgs) -> Result<(), Failure> {
    let scenario = a.scenario.scenario();
    let r = wheelrail_sweep::load_share(&scenario)?;
    if a.json {
        return print_json(&r);
    }
    let s = &r.share;
    let surface = scenario.contact()?.field().surface().to_owned();
    println!(
        "Load sharing (MODEL.md §3): sigma = {} um (sigma/R = {:.3e}), u = {} km/h, {}, F = {:.3} kN",
        r.scenario.sigma_um,
        r.scenario.sigma_over_radius,
        r.scenario.speed_kmh,
        r.scenario.medium,
        r.load_kn
    );
    println!(
        "  liquid load ratio      1/gamma1  {:.6}",
        s.fluid_load_ratio
    );
    println!(
        "  asperity load ratio    1/gamma2  {:.6}",
        s.asperity_load_ratio
    );
    println!("  gamma1                           {:.6}", s.gamma1);
    match s.gamma2 {
        Some(g) => println!("  gamma2                           {g:.6}"),
        None => println!("  gamma2                           infinite (full film)"),
    }
    println!(
        "  film thickness h                 {:.4} um  (t = (h - y_s)/sigma_s = {:.4})",
        s.film_thickness_m * 1e6,
        s.separation
    );
    println!(
        "  summit statistics                sigma_s = {:.4} um, y_s = {:.4} um",
        surface.summit_std_m() * 1e6,
        surface.summit_offset_m() * 1e6
    );
    println!(
        "  Hertz pressure p_H               {:.2} MPa",
        s.hertz_pressure_pa * 1e-6
    );
    if s.full_film {
        println!("  solve: full-film limit (the liquid carries the whole load)");
    } else {
        println!(
            "  solve: Brent in ln(gamma1 - 1), {} iterations, residual {:.1e} p_H",
            s.iterations, s.residual
        );
    }
    Ok(())
}

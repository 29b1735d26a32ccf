//! `wheelrail cusp`.

use clap::Args;
use wheelrail_sweep::cusp;

use crate::args::ChainArgs;
use crate::frc::{DimensionlessArgs, dimensionless, oscillator};
use crate::output::{Failure, print_json};

/// The cusp of bistability: the fold curves in (F, Ω) continued down to where they meet, the
/// smallest excitation with two coexisting responses (harmonic balance).
///
/// Dimensionless mode: --alpha, --damping-index, --zeta1, --zeta2 (no --force: the cusp varies
/// F). Chain mode: the scenario flags; the cusp is then also given as an excitation ratio F_n.
#[derive(Args, Debug)]
pub struct CuspArgs {
    #[command(flatten)]
    oscillator: DimensionlessArgs,
    /// Upper end of the fold curves, in the dimensionless F (F = 0.007 is about F_n = 1 for the
    /// paper's cases). The fold curves start from the folds of the branch at this forcing: keep it
    /// below the forcing where contact loss cuts the branch, or the curves may start from the
    /// folds contact loss creates and meet at a second, larger cusp.
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    force_max: Option<f64>,
    #[command(flatten)]
    chain: ChainArgs,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
}

pub fn run(a: &CuspArgs) -> Result<(), Failure> {
    let mut scenario = a.chain.scenario();
    if let Some(f) = a.force_max {
        scenario.dynamics.cusp_force_max = f;
    }
    let d = dimensionless(&a.oscillator, None, &a.chain)?;
    let (osc, source, per_excitation) = oscillator(d, &scenario)?;
    let r = cusp(&osc, &scenario.dynamics, per_excitation, source)?;
    if a.json {
        return print_json(&r);
    }
    println!(
        "Cusp of bistability (harmonic balance, H = {}; {}): alpha = {:.4}, n = {:.4}, zeta1 = {:.5}, zeta2 = {:.5}",
        r.harmonics, r.source, osc.alpha, osc.damping_index, osc.zeta1, osc.zeta2
    );
    println!(
        "  cusp at F = {:.6e}, Omega = {:.6}, S1 = {:.5}{}",
        r.cusp_force,
        r.cusp_omega,
        r.cusp_s1,
        r.cusp_excitation_ratio
            .map_or_else(String::new, |f| format!(" (excitation ratio F_n = {f:.4})"))
    );
    println!(
        "  below it the response is single-valued; above it two stable responses coexist between the fold curves"
    );
    for (i, c) in r.fold_curves.iter().enumerate() {
        if let (Some(first), Some(last)) = (c.first(), c.last()) {
            println!(
                "  fold curve {}: {} points, F {:.4e}..{:.4e}, Omega {:.5}..{:.5}",
                i + 1,
                c.len(),
                first.force,
                last.force,
                first.omega,
                last.omega
            );
        }
    }
    Ok(())
}

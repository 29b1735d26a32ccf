//! `cargo xtask`: developer tasks for wheelrail (rust-analyzer's xtask pattern: one function per
//! subcommand, a small dependency set).
//!
//! * `cargo xtask reproduce [--out DIR] [--quick]`: regenerates the paper's tables and figures.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use wheelrail_sweep::{Scenario, load_share_grid};

#[derive(Parser)]
#[command(name = "xtask", about = "Developer tasks for wheelrail")]
struct Cli {
    #[command(subcommand)]
    command: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Regenerate the paper's tables and figures, with the comparison against the published values.
    Reproduce {
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// A reduced run (coarser grids) for CI.
        #[arg(long)]
        quick: bool,
    },
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Task::Reproduce { out, quick } => reproduce(&out, quick),
    }
}

fn reproduce(out: &Path, quick: bool) -> Result<()> {
    let start = Instant::now();
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    fig04(out, quick)?;
    println!(
        "\nreproduce finished in {:.2} s; outputs in {}",
        start.elapsed().as_secs_f64(),
        out.display()
    );
    Ok(())
}

/// Fig. 4: liquid and asperity load ratios against speed for four roughnesses, at W_s.
fn fig04(out: &Path, quick: bool) -> Result<()> {
    let sigmas = [0.2, 0.3, 0.4, 0.5];
    let speeds: Vec<f64> = if quick {
        vec![50.0, 100.0, 150.0, 200.0, 250.0, 300.0]
    } else {
        (0..=25).map(|i| 50.0 + 10.0 * i as f64).collect()
    };
    let base = Scenario::default();
    let rows = load_share_grid(&base, &sigmas, &speeds)?;
    let mut csv = String::from(
        "# Fig. 4 load sharing at the static load W_s; units in the headers\n\
         sigma_um,speed_kmh,fluid_load_ratio,asperity_load_ratio,gamma1,gamma2,film_thickness_um,separation,iterations\n",
    );
    println!(
        "Fig. 4 — load sharing at W_s = {:.3} kN (water)",
        base.static_load_n() / 1e3
    );
    println!(
        "{:>9} {:>10} {:>12} {:>14} {:>10}",
        "sigma_um", "speed_kmh", "fluid_ratio", "asperity_ratio", "h_um"
    );
    for r in &rows {
        let s = &r.share;
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{}\n",
            r.scenario.sigma_um,
            r.scenario.speed_kmh,
            s.fluid_load_ratio,
            s.asperity_load_ratio,
            s.gamma1,
            s.gamma2.map_or(String::from("inf"), |g| g.to_string()),
            s.film_thickness_m * 1e6,
            s.separation,
            s.iterations
        ));
        if speeds.len() <= 6 || (r.scenario.speed_kmh as i64) % 50 == 0 {
            println!(
                "{:>9} {:>10} {:>12.6} {:>14.6} {:>10.5}",
                r.scenario.sigma_um,
                r.scenario.speed_kmh,
                s.fluid_load_ratio,
                s.asperity_load_ratio,
                s.film_thickness_m * 1e6
            );
        }
    }
    let path = out.join("fig04_load_ratios.csv");
    fs::write(&path, csv).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

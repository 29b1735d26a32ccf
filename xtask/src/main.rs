//! `cargo xtask`: developer tasks for wheelrail (rust-analyzer's xtask pattern: one function per
//! subcommand, a small dependency set).
//!
//! * `cargo xtask reproduce [--out DIR] [--quick]`: regenerates the paper's tables and figures.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use serde_json::Value;
use wheelrail_sweep::{DampingName, Scenario, characterize, load_share_grid};

/// The paper's tables and stated values, transcribed (data/paper/published_values.json).
const PUBLISHED: &str = include_str!("../../data/paper/published_values.json");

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

fn main() -> std::process::ExitCode {
    let result = match Cli::parse().command {
        Task::Reproduce { out, quick } => reproduce(&out, quick),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn reproduce(out: &Path, quick: bool) -> Result<()> {
    let start = Instant::now();
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let published: Value =
        serde_json::from_str(PUBLISHED).context("parsing published_values.json")?;
    fig04(out, quick)?;
    tables_2_3(out, &published)?;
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

/// Tables 2 and 3: our fits beside the paper's, for the seven (speed, roughness) cases.
fn tables_2_3(out: &Path, published: &Value) -> Result<()> {
    let t2 = published["table2_stiffness_fit"]["rows"]
        .as_array()
        .context("table 2 rows")?;
    let t3 = published["table3_damping_fit"]["rows"]
        .as_array()
        .context("table 3 rows")?;
    let num = |v: &Value, k: &str| v[k].as_f64().with_context(|| format!("field {k}"));
    let mut csv2 = String::from(
        "# Table 2, F_k = k z_a^alpha (z_a in m, F_k in N): ours (default z0 rule and window) beside the paper's\n\
         speed_kmh,sigma_um,k_ours,k_paper,k_ratio,alpha_ours,alpha_paper,alpha_diff,r_squared_ours,max_rel_error_ours\n",
    );
    let mut csv3 = String::from(
        "# Table 3, C_t = c z_a^n + b (z_a in m, C_t in N s/m): ours (solid-only; the printed paper model cannot be fitted) beside the paper's\n\
         speed_kmh,sigma_um,c_ours,c_paper,n_ours,n_paper,b_ours_n_s_per_m,b_paper_n_s_per_m,r_squared_ours,paper_model_fit\n",
    );
    println!("\nTables 2 and 3 — fitted laws, ours beside the paper's");
    println!(
        "{:>5} {:>5} | {:>11} {:>11} {:>9} | {:>7} {:>7} {:>7} | {:>11} {:>10} {:>8} {:>8} {:>11} {:>11}",
        "u",
        "sigma",
        "k ours",
        "k paper",
        "ratio",
        "a ours",
        "a paper",
        "diff",
        "c ours",
        "c paper",
        "n ours",
        "n paper",
        "b ours",
        "b paper"
    );
    for (r2, r3) in t2.iter().zip(t3) {
        let (u, sigma) = (num(r2, "speed_kmh")?, num(r2, "sigma_um")?);
        let mut s = Scenario::default();
        s.operation.speed_kmh = u;
        s.surface.sigma_um = sigma;
        let paper_model = characterize(&s)?;
        s.characteristic.damping = DampingName::SolidOnly;
        let solid = characterize(&s)?;
        let k = &solid.stiffness_fit;
        let d = solid.damping_fit.as_ref();
        let (kp, ap) = (num(r2, "k")?, num(r2, "alpha")?);
        let (cp, np, bp) = (num(r3, "c")?, num(r3, "n")?, num(r3, "b")?);
        let paper_fit = paper_model
            .damping_fit_error
            .as_deref()
            .map_or_else(|| "fitted".to_owned(), |e| format!("\"not fitted: {e}\""));
        csv2.push_str(&format!(
            "{u},{sigma},{},{kp},{},{},{ap},{},{},{}\n",
            k.k,
            k.k / kp,
            k.alpha,
            k.alpha - ap,
            k.r_squared,
            k.max_relative_error
        ));
        let field = |f: fn(&wheelrail_sweep::DampingFitReport) -> f64| {
            d.map_or_else(|| "".to_owned(), |d| format!("{:.4e}", f(d)))
        };
        let (c_o, n_o, b_o) = (field(|d| d.c), field(|d| d.n), field(|d| d.b));
        let r2_o = d
            .and_then(|d| d.r_squared)
            .map_or_else(String::new, |r| r.to_string());
        let solid_note = solid
            .damping_fit_error
            .as_deref()
            .map_or_else(String::new, |e| format!(" (solid-only not fitted: {e})"));
        csv3.push_str(&format!(
            "{u},{sigma},{c_o},{cp},{n_o},{np},{b_o},{bp},{r2_o},{paper_fit}\n"
        ));
        println!(
            "{u:>5} {sigma:>5} | {:>11.4e} {kp:>11.4e} {:>9.2e} | {:>7.3} {ap:>7.3} {:>+7.3} | {c_o:>11} {cp:>10.4e} {n_o:>8} {np:>8.4} {b_o:>11} {bp:>11.4e}{solid_note}",
            k.k,
            k.k / kp,
            k.alpha,
            k.alpha - ap
        );
    }
    fs::write(out.join("table2_stiffness.csv"), csv2)?;
    fs::write(out.join("table3_damping.csv"), csv3)?;
    Ok(())
}

//! `cargo xtask`: developer tasks for wheelrail (rust-analyzer's xtask pattern: one function per
//! subcommand, a small dependency set).
//!
//! * `cargo xtask reproduce [--out DIR] [--quick]`: regenerates every table and figure of the
//!   paper into DIR (default `out/`), with the comparison report; the full run also rewrites
//!   `docs/reproduction.md`.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use wheelrail_sweep::outputs::write_figure;
use wheelrail_sweep::paper::{self, ReproduceSettings};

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
        /// A reduced run (coarser grids, fewer cases) for CI; does not touch docs/.
        #[arg(long)]
        quick: bool,
    },
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Task::Reproduce { out, quick } => reproduce(&out, quick),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (xtask lives one level below it).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

fn command_output(cmd: &str, args: &[&str]) -> String {
    Command::new(cmd)
        .args(args)
        .current_dir(root())
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map_or_else(
            || "unknown".to_owned(),
            |o| String::from_utf8_lossy(&o.stdout).trim().to_owned(),
        )
}

fn provenance(quick: bool, seconds: f64) -> BTreeMap<&'static str, String> {
    let dirty = !command_output("git", &["status", "--porcelain"]).is_empty();
    let mut p = BTreeMap::new();
    p.insert("program", wheelrail_sweep::outputs::PROGRAM.to_owned());
    p.insert(
        "git revision",
        format!(
            "{}{}",
            command_output("git", &["rev-parse", "--short=12", "HEAD"]),
            if dirty {
                " (with uncommitted changes)"
            } else {
                ""
            }
        ),
    );
    p.insert("rustc", command_output("rustc", &["--version"]));
    p.insert(
        "mode",
        if quick {
            "quick".to_owned()
        } else {
            "full".to_owned()
        },
    );
    p.insert(
        "base scenario hash",
        wheelrail_sweep::Scenario::default().hash(),
    );
    p.insert(
        "generator fingerprint",
        paper::generator_fingerprint(&root()),
    );
    p.insert("compute time", format!("{seconds:.1} s"));
    p
}

fn reproduce(out: &Path, quick: bool) -> Result<()> {
    let start = Instant::now();
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    eprintln!(
        "computing the paper's tables and figures ({} run)...",
        if quick { "quick" } else { "full" }
    );
    let r = paper::reproduce(ReproduceSettings { quick })?;
    let compute = start.elapsed().as_secs_f64();
    eprintln!("computed in {compute:.1} s; drawing figures...");
    let figures = paper::figures(&r);
    let mut files = Vec::new();
    for (stem, figure) in &figures {
        files.extend(write_figure(out, stem, figure)?);
    }
    files.extend(paper::write_tables(out, &r)?);
    let report = paper::report_markdown(&r, &provenance(quick, compute));
    let md = out.join("reproduction.md");
    fs::write(&md, &report).with_context(|| format!("writing {}", md.display()))?;
    files.push(md);
    if !quick {
        let doc = root().join("docs").join("reproduction.md");
        fs::write(&doc, &report).with_context(|| format!("writing {}", doc.display()))?;
        files.push(doc);
    }
    print!("{}", paper::summary_text(&r));
    println!(
        "\nreproduce finished in {:.1} s ({} files in {}); the comparison is in {}",
        start.elapsed().as_secs_f64(),
        files.len(),
        out.display(),
        if quick {
            out.join("reproduction.md").display().to_string()
        } else {
            "docs/reproduction.md".to_owned()
        }
    );
    Ok(())
}

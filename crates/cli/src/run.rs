//! `wheelrail run`.

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use wheelrail_results::{OutputDir, Program};

use crate::tables::write_run_tables;
use wheelrail_sweep::{Method, Observer, Scenario, run_grid};

use crate::output::{Failure, emit, warn};
use crate::say;

/// Runs a scenario file (or its grid) through the whole chain and writes results.json, CSV tables
/// and SVG/PNG plots into a results folder, with a manifest written last.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// The scenario file (TOML; every key optional, MODEL.md §1 defaults; see docs/usage.md).
    scenario: PathBuf,
    /// Output directory [default: out/ and the scenario file's stem].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Replace the results of a previous run in a non-empty --out (only the files its
    /// manifest lists are removed).
    #[arg(long)]
    force: bool,
    /// No progress bar and no size estimate.
    #[arg(long)]
    quiet: bool,
}

/// A progress bar on stderr.
struct Bar(ProgressBar);

impl Observer for Bar {
    fn started(&self, total: usize) {
        self.0.set_length(total as u64);
    }
    fn finished_one(&self, label: &str) {
        self.0.set_message(label.to_owned());
        self.0.inc(1);
    }
    fn finished(&self) {
        self.0.finish_and_clear();
    }
}

/// The program that writes results folders.
pub fn program() -> Program {
    Program::new(env!("WHEELRAIL_GIT_REVISION"))
}

/// One line on the size of a run, before it starts.
fn estimate(s: &Scenario, grid: usize) -> String {
    let d = &s.dynamics;
    let dynamics = match d.method {
        Method::Sweep => format!("up and down sweeps of {} points each", d.points),
        Method::Hb => format!(
            "a harmonic-balance branch with H = {}{}",
            d.harmonics,
            if d.cusp { " and the cusp" } else { "" }
        ),
    };
    format!(
        "running {grid} scenario(s), each: a {}-load characteristic, a {}-point backbone, {dynamics}",
        s.characteristic.curve_points, d.backbone_points
    )
}

pub fn run(a: &RunArgs) -> Result<(), Failure> {
    let file = a.scenario.display().to_string();
    let scenario = Scenario::load(&a.scenario).map_err(|e| Failure::Input(e.to_string()))?;
    let grid = scenario
        .expand()
        .map_err(|e| Failure::Input(format!("{file}: {e}")))?
        .len();
    let out = a.out.clone().unwrap_or_else(|| {
        let stem = a
            .scenario
            .file_stem()
            .map_or_else(|| "run".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from("out").join(stem)
    });
    let mut dir = OutputDir::create(&out, a.force, program(), &scenario.hash())
        .map_err(|e| Failure::Input(e.to_string()))?;
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        warn(&estimate(&scenario, grid));
        ProgressBar::new(0).with_style(
            ProgressStyle::with_template("{bar:30} {pos}/{len} scenarios  {elapsed}  {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        )
    };
    let runs =
        run_grid(&scenario, &Bar(bar)).map_err(|e| Failure::Input(format!("{file}: {e}")))?;
    let compute = |e: &dyn std::fmt::Display| Failure::Compute(e.to_string());
    write_run_tables(&mut dir, &file, &scenario, &runs).map_err(|e| compute(&e))?;
    wheelrail_figures::write_run_figures(&mut dir, &runs).map_err(|e| compute(&e))?;
    let written = dir.finish().map_err(|e| compute(&e))?;
    let labels: Vec<String> = scenario
        .expand()
        .map_or_else(|_| Vec::new(), |s| s.iter().map(Scenario::label).collect());
    let mut text = String::new();
    let mut failed = Vec::new();
    for (r, label) in runs.iter().zip(&labels) {
        match r {
            Ok(r) => {
                let j = |v: Option<f64>| v.map_or("none".to_owned(), |x| format!("{x:.4}"));
                let (up, down) = match (&r.frc, &r.hb) {
                    (Some(f), _) => (f.sweep.jump_up_omega, f.sweep.jump_down_omega),
                    (None, Some(h)) => (h.jump_up_omega, h.jump_down_omega),
                    (None, None) => (None, None),
                };
                say!(
                    text,
                    "{}: alpha = {:.4}, damping {}, jump up {}, jump down {}{}",
                    r.label,
                    r.chain
                        .characteristic
                        .characteristic
                        .stiffness_fit
                        .alpha
                        .value,
                    r.chain.damping_used(),
                    j(up),
                    j(down),
                    if r.chain.notes.is_empty() {
                        String::new()
                    } else {
                        format!(" ({})", r.chain.notes.join("; "))
                    }
                );
            }
            Err(e) => {
                say!(text, "{label}: failed: {e}");
                failed.push(format!("{label}: {e}"));
            }
        }
    }
    say!(text, "wrote {} files to {}", written.len(), out.display());
    emit(&text)?;
    if !failed.is_empty() {
        return Err(Failure::Compute(format!(
            "{} of {} scenarios failed: {}",
            failed.len(),
            runs.len(),
            failed.join("; ")
        )));
    }
    Ok(())
}

//! `wheelrail run`.

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use wheelrail_sweep::{Observer, Scenario, outputs::write_run_outputs, run_grid};

use crate::output::Failure;

/// Runs a scenario file (or its grid) through the whole chain and writes results.json, CSV tables
/// and SVG/PNG plots.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// The scenario file (TOML; every key optional, MODEL.md §1 defaults; see docs/usage.md).
    scenario: PathBuf,
    /// Output directory (default: out/ and the scenario file stem).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// No progress bar.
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

pub fn run(a: &RunArgs) -> Result<(), Failure> {
    let scenario = Scenario::load(&a.scenario).map_err(|e| Failure::Input(e.to_string()))?;
    let file = a.scenario.display().to_string();
    let out = a.out.clone().unwrap_or_else(|| {
        let stem = a
            .scenario
            .file_stem()
            .map_or_else(|| "run".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from("out").join(stem)
    });
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(0).with_style(
            ProgressStyle::with_template("{bar:30} {pos}/{len} scenarios  {elapsed}  {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        )
    };
    let runs =
        run_grid(&scenario, &Bar(bar)).map_err(|e| Failure::Input(format!("{file}: {e}")))?;
    let written = write_run_outputs(&out, &file, &scenario, &runs)
        .map_err(|e| Failure::Compute(e.to_string()))?;
    let failed = runs.iter().filter(|r| r.is_err()).count();
    for r in runs.iter() {
        match r {
            Ok(r) => {
                let frc = r.frc.as_ref();
                let j = |v: Option<f64>| v.map_or("none".to_owned(), |x| format!("{x:.4}"));
                println!(
                    "{}: alpha = {:.4}, damping {}, jump up {}, jump down {}{}",
                    r.label,
                    r.characteristic.stiffness_fit.alpha,
                    r.damping_used.name(),
                    j(frc.and_then(|f| f.sweep.jump_up_omega)),
                    j(frc.and_then(|f| f.sweep.jump_down_omega)),
                    if r.notes.is_empty() {
                        String::new()
                    } else {
                        format!(" ({})", r.notes.join("; "))
                    }
                );
            }
            Err(e) => println!("failed: {e}"),
        }
    }
    println!("wrote {} files to {}", written.len(), out.display());
    if failed > 0 {
        return Err(Failure::Compute(format!(
            "{failed} of {} scenarios failed (see results.json)",
            runs.len()
        )));
    }
    Ok(())
}

//! A results folder in the system's temporary directory: two files written atomically, the
//! manifest written last, read back and verified; then the refusal to overwrite it silently.
//!
//! `cargo run --release -p wheelrail-results --example folder`
//!
//! Exits with an error when a step does not behave as documented. The folder is removed at the
//! end.

use std::process::ExitCode;

use serde::Serialize;
use wheelrail_results::{OutputDir, OutputError, Program, csv_text, read_manifest};

#[derive(Serialize)]
struct Row {
    omega: f64,
    amplitude: f64,
}

fn run(dir: &std::path::Path) -> Result<Vec<String>, OutputError> {
    let mut failures = Vec::new();
    let program = Program::new("example");
    let hash = "0123456789abcdef";
    let rows = (0..5).map(|i| {
        let omega = 0.8 + 0.1 * f64::from(i);
        Row {
            omega,
            amplitude: 1.0 / (1.0 - omega * omega).abs().max(0.05),
        }
    });
    let csv = csv_text("response.csv", &program, hash, "dimensionless", rows)?;
    let mut out = OutputDir::create(dir, false, program.clone(), hash)?;
    out.write("response.csv", &csv)?;
    out.write("notes.txt", b"a two-file results folder\n")?;
    let written = out.finish()?;
    println!("wrote {} files into {}", written.len(), dir.display());
    println!("response.csv:\n{}", String::from_utf8_lossy(&csv));

    let manifest = read_manifest(dir)?;
    for f in &manifest.files {
        println!("manifest: {} {} bytes sha256 {}", f.name, f.bytes, f.sha256);
    }
    if manifest.files.len() != 2 || manifest.scenario_hash != hash {
        failures.push("the manifest does not list the two files".to_owned());
    }
    // A second run into the same folder without `force` is refused.
    match OutputDir::create(dir, false, program.clone(), hash) {
        Err(OutputError::NotEmpty { .. }) => println!("a second run without force: refused"),
        Err(e) => failures.push(format!("second run: unexpected error {e}")),
        Ok(_) => failures.push("a second run overwrote the folder silently".to_owned()),
    }
    // With `force`, exactly the listed files are removed and the folder is rewritten.
    let out = OutputDir::create(dir, true, program, hash)?;
    out.finish()?;
    let after = read_manifest(dir)?;
    println!(
        "with force: the folder now lists {} files",
        after.files.len()
    );
    if !after.files.is_empty() {
        failures.push("force did not start an empty run".to_owned());
    }
    Ok(failures)
}

fn main() -> ExitCode {
    let dir =
        std::env::temp_dir().join(format!("wheelrail-results-example-{}", std::process::id()));
    let result = run(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    match result {
        Ok(f) if f.is_empty() => {
            println!("\nall checks passed");
            ExitCode::SUCCESS
        }
        Ok(f) => {
            for f in &f {
                eprintln!("FAILED: {f}");
            }
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

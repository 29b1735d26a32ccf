//! Power-law fits with intervals on synthetic data: the recovered parameters and their 95 %
//! intervals, and how often those intervals cover the truth.
//!
//! `cargo run --release -p wheelrail-fitting --example power_law`
//!
//! * `y = k x^α` with multiplicative log-normal noise, `ln y = ln k + α ln x + ε`, `ε ~ N(0, s²)`:
//!   the log–log fit is ordinary least squares under exactly the assumptions its t intervals are
//!   exact for, so over many seeded data sets the 95 % intervals of α and ln k must cover the true
//!   values about 95 % of the time (checked: within the binomial band of 400 trials).
//! * `y = c x^n + b` with relative Gaussian noise: the variable-projection fit and its
//!   (first-order) intervals.
//!
//! The noise comes from a seeded SplitMix64 generator and Box–Muller, so every run prints the same
//! numbers. The process exits with an error when a check fails.

use std::process::ExitCode;

use wheelrail_fitting::{
    FitError, OffsetPowerLawSettings, PowerLawSettings, fit_offset_power_law, fit_power_law,
};

/// SplitMix64 with Box–Muller normals: a seeded generator with no dependency.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        // in (0, 1]: the logarithm below stays finite
        (((z ^ (z >> 31)) >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// Force–deflection-like data: 40 deflections from 0.05 to 2 µm, `y = k x^α e^ε`.
fn power_law_data(k: f64, alpha: f64, noise: f64, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let x: Vec<f64> = (0..40)
        .map(|i| 0.05e-6 * 40f64.powf(f64::from(i) / 39.0))
        .collect();
    let y = x
        .iter()
        .map(|&x| k * x.powf(alpha) * (noise * rng.normal()).exp())
        .collect();
    (x, y)
}

fn main() -> ExitCode {
    match run() {
        Ok(failures) if failures.is_empty() => {
            println!("\nall checks passed");
            ExitCode::SUCCESS
        }
        Ok(failures) => {
            for f in &failures {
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

fn run() -> Result<Vec<String>, FitError> {
    let mut failures = Vec::new();
    let (k, alpha, noise) = (2.5e30_f64, 4.0, 0.02);

    // One data set, shown in full.
    let mut rng = Rng(7);
    let (x, y) = power_law_data(k, alpha, noise, &mut rng);
    let fit = fit_power_law(&x, &y, &PowerLawSettings::default())?;
    println!(
        "y = k x^α, 40 points, 2 % log-normal noise (seed 7), {}",
        fit.diagnostics.solver
    );
    println!("  parameter  true         fitted       std. error   95 % interval");
    for (name, truth, e) in [
        ("α", alpha, &fit.alpha),
        ("ln k", k.ln(), &fit.ln_k),
        ("k", k, &fit.k),
    ] {
        let inside = e.ci95_low <= truth && truth <= e.ci95_high;
        println!(
            "  {name:<9}  {truth:<11.5e}  {:<11.5e}  {:<11.3e}  [{:.5e}, {:.5e}] {}",
            e.value,
            e.std_error,
            e.ci95_low,
            e.ci95_high,
            if inside {
                "contains the truth"
            } else {
                "misses the truth"
            }
        );
    }
    println!(
        "  R² = {:.6}, RMS log residual {:.4} (noise 0.02), max relative error {:.3}",
        fit.quality.r_squared, fit.quality.rms, fit.quality.max_relative_error
    );

    // Coverage over many seeds: the intervals are exact here, so 95 % of them contain the truth.
    let trials = 400;
    let (mut cover_alpha, mut cover_ln_k) = (0, 0);
    for seed in 0..trials {
        let mut rng = Rng(1000 + seed);
        let (x, y) = power_law_data(k, alpha, noise, &mut rng);
        let f = fit_power_law(&x, &y, &PowerLawSettings::default())?;
        cover_alpha += u32::from(f.alpha.ci95_low <= alpha && alpha <= f.alpha.ci95_high);
        cover_ln_k += u32::from(f.ln_k.ci95_low <= k.ln() && k.ln() <= f.ln_k.ci95_high);
    }
    // Binomial(400, 0.95): mean 380, standard deviation 4.4; accept ±4 standard deviations.
    let band = 362..=398;
    println!(
        "\ncoverage of the 95 % intervals over {trials} seeded data sets: α {cover_alpha}, ln k \
         {cover_ln_k} (expected 380 ± 4.4; accepted {}–{})",
        band.start(),
        band.end()
    );
    for (name, c) in [("α", cover_alpha), ("ln k", cover_ln_k)] {
        if !band.contains(&c) {
            failures.push(format!("coverage of {name}: {c} of {trials}"));
        }
    }

    // The offset power law, a damping-like curve C = c z^n + b with 1 % relative noise.
    let (c, n, b) = (3.0e4_f64, -0.8, 2.0e4);
    let mut rng = Rng(11);
    let z: Vec<f64> = (0..40)
        .map(|i| 0.05e-6 * 40f64.powf(f64::from(i) / 39.0) / 1e-6)
        .collect();
    let damping: Vec<f64> = z
        .iter()
        .map(|&z| (c * z.powf(n) + b) * (1.0 + 0.01 * rng.normal()))
        .collect();
    let fit = fit_offset_power_law(&z, &damping, &OffsetPowerLawSettings::default())?;
    println!("\ny = c x^n + b, 40 points (x in µm), 1 % relative noise (seed 11)");
    println!("  parameter  true         fitted       std. error   95 % interval (first order)");
    for (name, truth, e) in [("c", c, &fit.c), ("n", n, &fit.n), ("b", b, &fit.b)] {
        let inside = e.ci95_low <= truth && truth <= e.ci95_high;
        println!(
            "  {name:<9}  {truth:<11.5e}  {:<11.5e}  {:<11.3e}  [{:.5e}, {:.5e}] {}",
            e.value,
            e.std_error,
            e.ci95_low,
            e.ci95_high,
            if inside {
                "contains the truth"
            } else {
                "misses the truth"
            }
        );
        // A first-order interval at this noise level is tight; a miss by more than two interval
        // half-widths would mean a wrong fit, not bad luck.
        let half = 0.5 * (e.ci95_high - e.ci95_low);
        if (e.value - truth).abs() > 2.0 * half {
            failures.push(format!("offset power law: {name} = {} vs {truth}", e.value));
        }
    }
    println!(
        "  R² = {:.6}, max relative error {:.4}, profile minimum by {} in {} iterations",
        fit.quality.r_squared,
        fit.quality.max_relative_error,
        fit.diagnostics.solver.solver,
        fit.diagnostics.solver.iterations
    );
    Ok(failures)
}

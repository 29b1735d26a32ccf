//! `wheelrail surface`: surface statistics of a measured profile or scan, or a seeded synthetic
//! profile.

use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};
use serde::Serialize;
use wheelrail_contact::topography::{
    Amplitudes, LadderRung, Moments, Spectrum, synthesize_profile,
};
use wheelrail_surface_io::{Loaded, ReadOptions, SurfaceReport, Unit, analyse, settings};

use crate::output::{Failure, emit, print_json};
use crate::say;

/// µm → m.
const UM_TO_M: f64 = 1e-6;

/// Surface statistics of a measured profile or areal scan (CSV or ISO 25178-72 .x3p): form
/// removal, an optional ISO 16610-21 Gaussian filter, the height distribution, the PSD, the
/// spectral moments m0, m2, m4 (periodogram and finite differences), the bandwidth and the
/// Greenwood–Williamson parameters η, β, σ_s, y_s (Nayak, McCool), a direct summit count and a
/// ladder of cutoffs. Or, with --synthesize, a seeded synthetic Gaussian profile as x_m,z_m CSV.
#[derive(Args, Debug)]
pub struct SurfaceArgs {
    /// The measurement: profile CSV (x_m,z_m or x_um,z_nm ..., or z with --dx-um), areal CSV
    /// matrix, or .x3p.
    #[arg(value_name = "FILE", required_unless_present = "synthesize")]
    file: Option<PathBuf>,
    /// Print exactly one JSON object on stdout instead of the report.
    #[arg(long)]
    json: bool,
    /// Also write surface.json and the figure (PSD with the cutoffs, height and summit-height
    /// histograms; SVG, PNG) into this results folder; with --synthesize, the CSV file to write
    /// (stdout without it).
    #[arg(long, value_name = "PATH")]
    out: Option<PathBuf>,
    /// Replace a previous run's files in a non-empty --out folder.
    #[arg(long)]
    force: bool,
    /// Gaussian filter cutoff λc (µm) [default: no filter].
    #[arg(long, value_name = "UM", allow_hyphen_values = true)]
    cutoff_um: Option<f64>,
    /// The cutoffs of the scale-dependence ladder (µm, comma-separated) [default: the ISO 4288
    /// cutoffs 80, 250, 800, 2500, 8000 that fit the record].
    #[arg(long, value_name = "UMS", value_delimiter = ',')]
    ladder_um: Vec<f64>,
    /// Form removed: mean, line, plane or poly:N (N = 1 to 5) [default: line for a profile,
    /// plane for a scan].
    #[arg(long, value_name = "FORM")]
    form: Option<String>,
    /// Periodogram window: hann, or none for a periodic record [default: hann].
    #[arg(long, value_name = "WINDOW")]
    window: Option<String>,
    /// Sampling interval along x (µm): needed for a z-only profile; checked against an x column.
    #[arg(long, value_name = "UM", allow_hyphen_values = true)]
    dx_um: Option<f64>,
    /// Sampling interval along y (µm) of an areal CSV [default: dx].
    #[arg(long, value_name = "UM", allow_hyphen_values = true)]
    dy_um: Option<f64>,
    /// Unit of the x column, overriding the header (m, mm, um, nm).
    #[arg(long, value_name = "UNIT")]
    x_unit: Option<String>,
    /// Unit of the heights, overriding the header (m, mm, um, nm).
    #[arg(long, value_name = "UNIT")]
    z_unit: Option<String>,
    /// Write a synthetic profile instead: gaussian (correlation exp(−τ²/ℓ²)) or power-law.
    #[arg(long, value_name = "SPECTRUM", conflicts_with = "file")]
    synthesize: Option<SpectrumKind>,
    /// Synthetic RMS height σ (µm).
    #[arg(
        long,
        value_name = "UM",
        allow_hyphen_values = true,
        default_value_t = 0.4
    )]
    sigma_um: f64,
    /// Synthetic correlation length ℓ (µm; gaussian) or roll-off wavelength (µm; power-law).
    #[arg(
        long,
        value_name = "UM",
        allow_hyphen_values = true,
        default_value_t = 20.0
    )]
    correlation_length_um: f64,
    /// Synthetic Hurst exponent H (power-law).
    #[arg(
        long,
        value_name = "H",
        allow_hyphen_values = true,
        default_value_t = 0.8
    )]
    hurst: f64,
    /// Synthetic short-wavelength cutoff (µm; power-law) [default: 4 sampling intervals].
    #[arg(long, value_name = "UM", allow_hyphen_values = true)]
    short_cutoff_um: Option<f64>,
    /// Synthetic record length (mm).
    #[arg(
        long,
        value_name = "MM",
        allow_hyphen_values = true,
        default_value_t = 10.0
    )]
    length_mm: f64,
    /// Synthetic sampling interval (µm) [default: ℓ/10].
    #[arg(long, value_name = "UM", allow_hyphen_values = true)]
    spacing_um: Option<f64>,
    /// Synthetic seed.
    #[arg(long, value_name = "N", default_value_t = 1)]
    seed: u64,
    /// Synthetic amplitudes: gaussian (filtered white noise) or exact (random phases only).
    #[arg(long, value_name = "KIND", default_value = "gaussian")]
    amplitudes: AmplitudeKind,
}

/// A synthetic spectrum.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SpectrumKind {
    /// Gaussian autocorrelation.
    Gaussian,
    /// Self-affine power law with a roll-off.
    PowerLaw,
}

/// Synthetic amplitudes.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum AmplitudeKind {
    /// Filtered white noise.
    Gaussian,
    /// Fixed moduli, random phases.
    Exact,
}

/// The largest synthetic profile the command line writes (points).
const MAX_SYNTHETIC_POINTS: f64 = 1_048_576.0;

/// `wheelrail surface --synthesize ... --out FILE --json`.
#[derive(Serialize)]
struct SynthReport {
    file: String,
    points: usize,
    spacing_m: f64,
    spectrum: Spectrum,
    closed_form: Moments,
    expected: Moments,
    relative_sampling_std: Moments,
    hann_variance_factor: f64,
}

fn unit(flag: &str, v: &Option<String>) -> Result<Option<Unit>, Failure> {
    v.as_deref()
        .map(|t| {
            Unit::parse("the flag", t)
                .map_err(|_| Failure::Input(format!("--{flag} {t}: expected m, mm, um or nm")))
        })
        .transpose()
}

fn positive_um(flag: &str, v: Option<f64>) -> Result<Option<f64>, Failure> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(Failure::Input(format!(
            "--{flag} {}: must be finite and > 0",
            crate::output::short(x)
        ))),
        other => Ok(other.map(|x| x * UM_TO_M)),
    }
}

/// Reads and parses a measurement file.
pub fn load(path: &Path, options: &ReadOptions) -> Result<Loaded, Failure> {
    let bytes = std::fs::read(path)
        .map_err(|e| Failure::Input(format!("{}: cannot read: {e}", path.display())))?;
    wheelrail_surface_io::read(&bytes, options)
        .map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
}

pub fn run(a: &SurfaceArgs) -> Result<(), Failure> {
    if let Some(kind) = a.synthesize {
        return synthesize(a, kind);
    }
    let Some(file) = &a.file else {
        return Err(Failure::Input("give a FILE or --synthesize".to_owned()));
    };
    let options = ReadOptions {
        dx_m: positive_um("dx-um", a.dx_um)?,
        dy_m: positive_um("dy-um", a.dy_um)?,
        x_unit: unit("x-unit", &a.x_unit)?,
        z_unit: unit("z-unit", &a.z_unit)?,
    };
    let cutoff_m = positive_um("cutoff-um", a.cutoff_um)?;
    let mut s = settings(a.form.as_deref(), cutoff_m, a.window.as_deref())
        .map_err(|e| Failure::Input(format!("--{e}")))?;
    if !a.ladder_um.is_empty() {
        s.ladder_cutoffs_m = Vec::with_capacity(a.ladder_um.len());
        for &c in &a.ladder_um {
            s.ladder_cutoffs_m
                .push(positive_um("ladder-um", Some(c))?.unwrap_or(c));
        }
    }
    let loaded = load(file, &options)?;
    let analysis =
        analyse(&loaded, &s).map_err(|e| Failure::Input(format!("{}: {e}", file.display())))?;
    let report = SurfaceReport::new(file.display().to_string(), &loaded, analysis);
    if let Some(dir) = &a.out {
        write(dir, a.force, &report)?;
    }
    if a.json {
        return print_json(&report);
    }
    emit(&text(&report))
}

fn write(dir: &Path, force: bool, r: &SurfaceReport) -> Result<(), Failure> {
    let compute = |e: &dyn std::fmt::Display| Failure::Compute(e.to_string());
    let hash = format!("surface-{}", &r.sha256[..16.min(r.sha256.len())]);
    let mut out = wheelrail_results::OutputDir::create(dir, force, crate::run::program(), &hash)
        .map_err(|e| Failure::Input(e.to_string()))?;
    let json = serde_json::to_string_pretty(r).map_err(|e| compute(&e))? + "\n";
    out.write("surface.json", json.as_bytes())
        .map_err(|e| compute(&e))?;
    wheelrail_figures::write_figure(
        &mut out,
        "surface",
        &wheelrail_figures::surface_figure(&r.analysis),
    )
    .map_err(|e| compute(&e))?;
    out.finish().map_err(|e| compute(&e))?;
    Ok(())
}

fn text(r: &SurfaceReport) -> String {
    let a = &r.analysis;
    let mut out = String::new();
    say!(
        out,
        "{} ({:?}, {} points, dx = {:.4} um, length {:.4} mm, sha256 {}); {} holes filled ({})",
        r.file,
        r.format,
        a.points,
        a.dx_m * 1e6,
        a.length_m * 1e3,
        &r.sha256[..12.min(r.sha256.len())],
        r.holes.filled,
        r.holes.policy
    );
    say!(
        out,
        "  heights: Rq = {:.4} um, skewness {:.3}, kurtosis {:.3}",
        a.heights.rq_m * 1e6,
        a.heights.skewness,
        a.heights.kurtosis
    );
    say!(
        out,
        "  moments (spectral):          m0 = {:.4e} m2, m2 = {:.4e}, m4 = {:.4e} 1/m2, bandwidth {:.3}",
        r.m0,
        r.m2,
        r.m4,
        r.bandwidth
    );
    let f = &a.finite_difference;
    say!(
        out,
        "  moments (finite difference): m0 = {:.4e} m2, m2 = {:.4e}, m4 = {:.4e} 1/m2",
        f.m0,
        f.m2,
        f.m4
    );
    say!(
        out,
        "  GW: eta = {:.4e} per m2, beta = {:.4} um, sigma = {:.4} um, sigma_s = {:.4} um, y_s = {:.4} um",
        r.asperity_density_per_m2,
        r.asperity_radius_m * 1e6,
        r.sigma_m * 1e6,
        r.summit_sigma_m * 1e6,
        r.summit_offset_m * 1e6
    );
    say!(
        out,
        "  summits counted: {} ({:.4e} per m2 implied, spectral {:.4e})",
        a.summits.counted.count,
        a.summits.counted_density_per_m2,
        a.summits.spectral_density_per_m2
    );
    if !a.ladder.is_empty() {
        say!(out, "  cutoff ladder:");
        for LadderRung { cutoff_m, gw, .. } in &a.ladder {
            say!(
                out,
                "    lambda_c = {:8.1} um: sigma {:.4} um, eta {:.4e} per m2, beta {:.4} um",
                cutoff_m * 1e6,
                gw.sigma_m * 1e6,
                gw.asperity_density_per_m2,
                gw.asperity_radius_m * 1e6
            );
        }
    }
    for w in &r.warning_text {
        say!(out, "  warning: {w}");
    }
    say!(out, "  note: {}", r.note);
    out
}

fn synthesize(a: &SurfaceArgs, kind: SpectrumKind) -> Result<(), Failure> {
    let bad = |e: &dyn std::fmt::Display| Failure::Input(e.to_string());
    let sigma = positive_um("sigma-um", Some(a.sigma_um))?.unwrap_or(0.0);
    let ell = positive_um("correlation-length-um", Some(a.correlation_length_um))?.unwrap_or(0.0);
    let dx = positive_um("spacing-um", a.spacing_um)?.unwrap_or(ell / 10.0);
    let length = match a.length_mm {
        l if l.is_finite() && l > 0.0 => l * 1e-3,
        l => {
            return Err(Failure::Input(format!(
                "--length-mm {}: must be finite and > 0",
                crate::output::short(l)
            )));
        }
    };
    let spectrum = match kind {
        SpectrumKind::Gaussian => Spectrum::gaussian(sigma, ell),
        SpectrumKind::PowerLaw => {
            let short = positive_um("short-cutoff-um", a.short_cutoff_um)?.unwrap_or(4.0 * dx);
            Spectrum::power_law(sigma, a.hurst, ell, short)
        }
    }
    .map_err(|e| bad(&e))?;
    let points = (length / dx).round();
    if !(16.0..=MAX_SYNTHETIC_POINTS).contains(&points) {
        return Err(Failure::Input(format!(
            "--length-mm / --spacing-um give {points} points: between 16 and 2^20 needed"
        )));
    }
    if a.json && a.out.is_none() {
        return Err(Failure::Input(
            "--json with --synthesize needs --out FILE (without it the CSV goes to stdout)"
                .to_owned(),
        ));
    }
    let amplitudes = match a.amplitudes {
        AmplitudeKind::Gaussian => Amplitudes::Gaussian,
        AmplitudeKind::Exact => Amplitudes::Exact,
    };
    let p = synthesize_profile(&spectrum, points as usize, dx, a.seed, amplitudes)
        .map_err(|e| bad(&e))?;
    let mut csv = String::with_capacity(p.heights_m().len() * 32);
    csv.push_str("x_m,z_m\n");
    for (i, z) in p.heights_m().iter().enumerate() {
        use std::fmt::Write as _;
        let _ = writeln!(csv, "{:e},{z:e}", i as f64 * dx);
    }
    match &a.out {
        Some(path) => {
            std::fs::write(path, csv)
                .map_err(|e| Failure::Compute(format!("{}: cannot write: {e}", path.display())))?;
            let m = spectrum.profile_moments();
            let s = spectrum.profile_sampling(points as usize, dx);
            let hann = wheelrail_contact::topography::HANN_VARIANCE_FACTOR.sqrt();
            if a.json {
                return print_json(&SynthReport {
                    file: path.display().to_string(),
                    points: points as usize,
                    spacing_m: dx,
                    spectrum,
                    closed_form: m,
                    expected: s.expected,
                    relative_sampling_std: s.relative_std,
                    hann_variance_factor: wheelrail_contact::topography::HANN_VARIANCE_FACTOR,
                });
            }
            emit(&format!(
                "wrote {} points to {}: closed form m0 = {:.4e} m2, m2 = {:.4e}, m4 = {:.4e} 1/m2; relative sampling std {:.3}, {:.3}, {:.3} (periodic record), {:.3}, {:.3}, {:.3} with the default Hann window\n",
                points,
                path.display(),
                m.m0,
                m.m2,
                m.m4,
                s.relative_std.m0,
                s.relative_std.m2,
                s.relative_std.m4,
                s.relative_std.m0 * hann,
                s.relative_std.m2 * hann,
                s.relative_std.m4 * hann
            ))
        }
        None => emit(&csv),
    }
}

/// Resolves a scenario's `[surface] profile` (relative to the scenario file at `scenario_path`):
/// reads and analyses it with the scenario's `cutoff_um` and `form`, replaces σ, η and β with
/// the measured values and records them, with the file's checksum, in `surface.measured`.
///
/// # Errors
/// A usage failure naming the scenario file for an unreadable or malformed profile or a bad
/// setting.
pub fn resolve_profile(
    scenario: &mut wheelrail_sweep::Scenario,
    scenario_path: &Path,
) -> Result<(), Failure> {
    let Some(rel) = scenario.surface.profile.clone() else {
        return Ok(());
    };
    let origin = scenario_path.display();
    let path = scenario_path
        .parent()
        .unwrap_or_else(|| Path::new("."))
        .join(&rel);
    let bytes = std::fs::read(&path).map_err(|e| {
        Failure::Input(format!(
            "{origin}: surface.profile: {}: cannot read: {e}",
            path.display()
        ))
    })?;
    let cutoff_m = scenario.surface.cutoff_um.map(|c| c * UM_TO_M);
    let (sha256, gw) =
        wheelrail_surface_io::measure(&bytes, cutoff_m, scenario.surface.form.as_deref())
            .map_err(|(key, m)| Failure::Input(format!("{origin}: surface.{key} {rel}: {m}")))?;
    scenario.surface.use_measured(rel, sha256, &gw);
    Ok(())
}

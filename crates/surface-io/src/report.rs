//! What a read measurement gives: the processing settings named like the command-line flags
//! and the scenario keys, and the `wheelrail surface --json` object with its headline numbers at
//! the top level. The command line and the Python package build both here, so their keys,
//! defaults and messages are written once.

use serde::Serialize;
use wheelrail_contact::topography::{
    AnalysisSettings, Form, GwParameters, Moments, SurfaceAnalysis, Window, analyse_areal,
    analyse_profile,
};

use crate::{Format, Holes, Loaded, Measurement};

/// The scale-dependence caveat, printed with every result.
pub const SCALE_NOTE: &str = "m2 and m4, and so eta and beta, depend on the sampling interval and \
                              the cutoff: see the ladder, not one number";

/// The form named by `--form` or `surface.form`: `mean`, `line`, `plane` or `poly:N` (N = 1
/// to 5).
///
/// # Errors
/// The text and what was expected, in one line.
pub fn parse_form(text: &str) -> Result<Form, String> {
    match text.trim() {
        "mean" => Ok(Form::Mean),
        "line" => Ok(Form::Line),
        "plane" => Ok(Form::Plane),
        t => t
            .strip_prefix("poly:")
            .and_then(|d| d.parse::<u8>().ok())
            .filter(|d| (1..=5).contains(d))
            .map(Form::Polynomial)
            .ok_or_else(|| format!("{t}: expected mean, line, plane or poly:N with N from 1 to 5")),
    }
}

/// The processing settings of a form, a Gaussian cutoff (m) and a window (`hann` or `none`),
/// each `None` for its default.
///
/// # Errors
/// `form …` or `window …` with the reason (the caller prefixes the flag or key's section).
pub fn settings(
    form: Option<&str>,
    cutoff_m: Option<f64>,
    window: Option<&str>,
) -> Result<AnalysisSettings, String> {
    let mut s = AnalysisSettings::default();
    if let Some(f) = form {
        s.form = parse_form(f).map_err(|e| format!("form {e}"))?;
    }
    s.cutoff_m = cutoff_m;
    match window {
        None | Some("hann") => {}
        Some("none") => s.window = Window::None,
        Some(w) => return Err(format!("window {w}: expected hann or none")),
    }
    Ok(s)
}

/// Analyses a read measurement, a profile or a scan.
///
/// # Errors
/// The analysis' error, as one line.
pub fn analyse(loaded: &Loaded, s: &AnalysisSettings) -> Result<SurfaceAnalysis, String> {
    match &loaded.measurement {
        Measurement::Profile(p) => analyse_profile(p, s),
        Measurement::Areal(a) => analyse_areal(a, s),
    }
    .map_err(|e| e.to_string())
}

/// `wheelrail surface --json`: the headline numbers at the top level, then everything.
#[derive(Clone, Debug, Serialize)]
pub struct SurfaceReport {
    /// The file, as given.
    pub file: String,
    /// SHA-256 of its bytes.
    pub sha256: String,
    /// The format read.
    pub format: Format,
    /// Missing heights filled.
    pub holes: Holes,
    /// m0 = σ² (m²), spectral, default processing.
    pub m0: f64,
    /// m2 (mean-square slope), spectral.
    pub m2: f64,
    /// m4 (m⁻²), spectral.
    pub m4: f64,
    /// α_B = m0 m4/m2².
    pub bandwidth: f64,
    /// η (m⁻²).
    pub asperity_density_per_m2: f64,
    /// β (m).
    pub asperity_radius_m: f64,
    /// σ = √m0 (m).
    pub sigma_m: f64,
    /// σ_s (m).
    pub summit_sigma_m: f64,
    /// y_s (m).
    pub summit_offset_m: f64,
    /// The finite-difference moments.
    pub finite_difference: Moments,
    /// Every statistic.
    pub analysis: SurfaceAnalysis,
    /// The caveats, as sentences.
    pub warning_text: Vec<String>,
    /// The scale-dependence caveat.
    pub note: &'static str,
}

impl SurfaceReport {
    /// The report of `analysis`, made of the measurement `loaded` read from `file`.
    pub fn new(file: String, loaded: &Loaded, analysis: SurfaceAnalysis) -> Self {
        SurfaceReport {
            file,
            sha256: loaded.sha256.clone(),
            format: loaded.format,
            holes: loaded.holes,
            m0: analysis.spectral.m0,
            m2: analysis.spectral.m2,
            m4: analysis.spectral.m4,
            bandwidth: analysis.gw.bandwidth,
            asperity_density_per_m2: analysis.gw.asperity_density_per_m2,
            asperity_radius_m: analysis.gw.asperity_radius_m,
            sigma_m: analysis.gw.sigma_m,
            summit_sigma_m: analysis.gw.summit_sigma_m,
            summit_offset_m: analysis.gw.summit_offset_m,
            finite_difference: analysis.finite_difference,
            warning_text: analysis.warnings.iter().map(ToString::to_string).collect(),
            analysis,
            note: SCALE_NOTE,
        }
    }
}

/// A scenario's measured surface (`[surface] profile`): reads the file's `bytes` as it names
/// its own units, removes `form` (default: a line, or a plane for a scan), filters at
/// `cutoff_m` if given, and returns the bytes' SHA-256 and the Greenwood–Williamson parameters.
///
/// # Errors
/// The scenario key at fault (`profile` or `form`) and the reason, in one line.
pub fn measure(
    bytes: &[u8],
    cutoff_m: Option<f64>,
    form: Option<&str>,
) -> Result<(String, GwParameters), (&'static str, String)> {
    let loaded = crate::read(bytes, &crate::ReadOptions::default())
        .map_err(|e| ("profile", e.to_string()))?;
    let s = settings(form, cutoff_m, None).map_err(|e| ("form", e))?;
    let a = analyse(&loaded, &s).map_err(|e| ("profile", e))?;
    Ok((loaded.sha256, a.gw))
}

//! Writing a run's results: `results.json`, CSV tables with a provenance comment line, and plots.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::SweepError;
use crate::figures::{
    CharacteristicCase, backbone_panel, damping_panel, force_deflection_panel, frc_panel,
};
use crate::pipeline::RunResult;
use crate::plot::{Figure, PlotError, render_png, render_svg};
use crate::scenario::Scenario;

/// The program and version that wrote an output.
pub const PROGRAM: &str = concat!("wheelrail ", env!("CARGO_PKG_VERSION"));

/// Why outputs could not be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A file or directory could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A CSV record could not be written.
    #[error("{path}: {message}")]
    Csv {
        /// The path.
        path: String,
        /// The CSV error.
        message: String,
    },
    /// A figure could not be drawn.
    #[error("{path}: {source}")]
    Plot {
        /// The path.
        path: String,
        /// The plotting error.
        source: PlotError,
    },
    /// The results could not be serialised.
    #[error("serialising {what}: {message}")]
    Serialise {
        /// What.
        what: &'static str,
        /// The serialiser's message.
        message: String,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// A run as written to `results.json`: the results, or the error, per grid point.
#[derive(Serialize)]
struct ResultsFile<'a> {
    program: &'static str,
    scenario_file: &'a str,
    scenario_hash: String,
    runs: Vec<RunEntry<'a>>,
}

#[derive(Serialize)]
#[serde(untagged)]
enum RunEntry<'a> {
    Ok(&'a RunResult),
    Err { label: String, error: String },
}

/// The first line of every CSV file: program, scenario hash and the units of the columns.
pub fn csv_header_comment(scenario_hash: &str, units: &str) -> String {
    format!("# {PROGRAM}; scenario hash {scenario_hash}; {units}\n")
}

/// Writes a CSV file: the comment line, the header and the rows.
///
/// # Errors
/// [`OutputError`] when the file cannot be written.
pub fn write_csv(
    path: &Path,
    comment: &str,
    header: &[&str],
    rows: impl IntoIterator<Item = Vec<String>>,
) -> Result<(), OutputError> {
    let mut file = fs::File::create(path).map_err(io_err(path))?;
    file.write_all(comment.as_bytes()).map_err(io_err(path))?;
    let mut w = csv::Writer::from_writer(file);
    let csv_err = |e: csv::Error| OutputError::Csv {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    w.write_record(header).map_err(csv_err)?;
    for row in rows {
        w.write_record(&row).map_err(csv_err)?;
    }
    w.flush().map_err(io_err(path))
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:e}")
    } else {
        String::new()
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, num)
}

/// Renders `figure` to `<stem>.svg` and `<stem>.png` in `dir`; returns the paths.
///
/// # Errors
/// [`OutputError::Plot`] when the figure is invalid or a file cannot be written.
pub fn write_figure(dir: &Path, stem: &str, figure: &Figure) -> Result<Vec<PathBuf>, OutputError> {
    let mut out = Vec::new();
    for (ext, render) in [
        (
            "svg",
            render_svg as fn(&Figure, &Path) -> Result<_, PlotError>,
        ),
        ("png", render_png),
    ] {
        let path = dir.join(format!("{stem}.{ext}"));
        render(figure, &path).map_err(|source| OutputError::Plot {
            path: path.display().to_string(),
            source,
        })?;
        out.push(path);
    }
    Ok(out)
}

/// Writes every output of a run of `scenario` (from `scenario_file`) into `dir`: `results.json`,
/// `summary.csv`, `characteristic.csv`, `frc.csv`, `backbone.csv`, and the figures
/// `force_deflection`, `damping`, `backbone` and `frc` as SVG and PNG. Returns the paths written.
///
/// # Errors
/// [`OutputError`] for the first file that cannot be written.
pub fn write_run_outputs(
    dir: &Path,
    scenario_file: &str,
    scenario: &Scenario,
    runs: &[Result<RunResult, SweepError>],
) -> Result<Vec<PathBuf>, OutputError> {
    fs::create_dir_all(dir).map_err(io_err(dir))?;
    let hash = scenario.hash();
    let mut written = Vec::new();
    let labels: Vec<String> = match scenario.expand() {
        Ok(s) => s.iter().map(Scenario::label).collect(),
        Err(_) => vec![scenario.label()],
    };
    let results = ResultsFile {
        program: PROGRAM,
        scenario_file,
        scenario_hash: hash.clone(),
        runs: runs
            .iter()
            .zip(labels.iter().chain(std::iter::repeat(&String::new())))
            .map(|(r, label)| match r {
                Ok(r) => RunEntry::Ok(r),
                Err(e) => RunEntry::Err {
                    label: label.clone(),
                    error: e.to_string(),
                },
            })
            .collect(),
    };
    let path = dir.join("results.json");
    let text = serde_json::to_string_pretty(&results).map_err(|e| OutputError::Serialise {
        what: "results.json",
        message: e.to_string(),
    })?;
    fs::write(&path, text + "\n").map_err(io_err(&path))?;
    written.push(path);

    let ok: Vec<&RunResult> = runs.iter().filter_map(|r| r.as_ref().ok()).collect();

    let path = dir.join("summary.csv");
    write_csv(
        &path,
        &csv_header_comment(
            &hash,
            "units: sigma um, speed km/h, k N/m^alpha, c N s/m^(n+1), b N s/m, delta m, omega_s rad/s; zeta, F, Omega, S1 dimensionless",
        ),
        &[
            "label",
            "scenario_hash",
            "sigma_um",
            "speed_kmh",
            "medium",
            "excitation_ratio",
            "damping_used",
            "k",
            "alpha",
            "stiffness_r_squared",
            "c",
            "n",
            "b",
            "static_deflection_m",
            "natural_frequency_rad_s",
            "beta_n",
            "zeta1",
            "zeta2",
            "force_amplitude",
            "jump_up_omega",
            "jump_down_omega",
            "peak_s1_up",
            "peak_s1_down",
            "notes",
        ],
        ok.iter().map(|r| {
            let ch = &r.characteristic;
            let d = ch.damping_fit.as_ref();
            let frc = r.frc.as_ref();
            vec![
                r.label.clone(),
                r.scenario_hash.clone(),
                num(r.scenario.surface.sigma_um),
                num(r.scenario.operation.speed_kmh),
                r.scenario.operation.medium.label().to_owned(),
                num(r.scenario.excitation.excitation_ratio),
                r.damping_used.name().to_owned(),
                num(ch.stiffness_fit.k),
                num(ch.stiffness_fit.alpha),
                num(ch.stiffness_fit.r_squared),
                opt(d.map(|d| d.c)),
                opt(d.map(|d| d.n)),
                opt(d.map(|d| d.b)),
                num(ch.static_deflection_m),
                num(ch.natural_frequency_rad_s),
                num(ch.beta_n),
                opt(ch.zeta1),
                opt(ch.zeta2),
                num(ch.force_amplitude),
                opt(frc.and_then(|f| f.sweep.jump_up_omega)),
                opt(frc.and_then(|f| f.sweep.jump_down_omega)),
                opt(frc.and_then(|f| f.peak_up.map(|p| p.s1))),
                opt(frc.and_then(|f| f.peak_down.map(|p| p.s1))),
                r.notes.join("; "),
            ]
        }),
    )?;
    written.push(path);

    let path = dir.join("characteristic.csv");
    write_csv(
        &path,
        &csv_header_comment(&hash, "units in the column names"),
        &[
            "scenario_hash",
            "label",
            "damping_model",
            "deflection_m",
            "force_n",
            "film_thickness_m",
            "fluid_load_ratio",
            "asperity_stiffness_n_per_m",
            "solid_damping_n_s_per_m",
            "liquid_damping_n_s_per_m",
            "damping_n_s_per_m",
        ],
        ok.iter().flat_map(|r| {
            std::iter::once(&r.characteristic)
                .chain(r.scenario_damping_characteristic.as_ref())
                .flat_map(move |ch| {
                    ch.curve.iter().map(move |p| {
                        vec![
                            r.scenario_hash.clone(),
                            r.label.clone(),
                            ch.damping_model.to_owned(),
                            num(p.deflection_m),
                            num(p.force_n),
                            num(p.film_thickness_m),
                            num(p.fluid_load_ratio),
                            num(p.asperity_stiffness_n_per_m),
                            num(p.solid_damping_n_s_per_m),
                            num(p.liquid_damping_n_s_per_m),
                            num(p.damping_n_s_per_m),
                        ]
                    })
                })
        }),
    )?;
    written.push(path);

    let path = dir.join("frc.csv");
    write_csv(
        &path,
        &csv_header_comment(
            &hash,
            "Omega, S0, S1, S2 dimensionless (Omega = omega/omega_s, S = z/delta)",
        ),
        &[
            "scenario_hash",
            "label",
            "sweep",
            "omega",
            "s0",
            "s1",
            "s2",
            "contact_loss",
            "settled",
            "periods",
        ],
        ok.iter().flat_map(|r| {
            r.frc.iter().flat_map(move |f| {
                [("up", &f.sweep.up), ("down", &f.sweep.down)]
                    .into_iter()
                    .flat_map(move |(dir, pts)| {
                        pts.iter().map(move |p| {
                            vec![
                                r.scenario_hash.clone(),
                                r.label.clone(),
                                dir.to_owned(),
                                num(p.omega),
                                opt(p.s0),
                                opt(p.s1),
                                opt(p.s2),
                                p.contact_loss.to_string(),
                                p.settled.to_string(),
                                p.periods.to_string(),
                            ]
                        })
                    })
            })
        }),
    )?;
    written.push(path);

    let path = dir.join("backbone.csv");
    write_csv(
        &path,
        &csv_header_comment(&hash, "Z0 and Omega0 dimensionless"),
        &[
            "scenario_hash",
            "label",
            "alpha",
            "beta_n",
            "z0",
            "omega0_mms",
            "omega0_numerical",
            "outcome",
        ],
        ok.iter().flat_map(|r| {
            r.backbone.iter().flat_map(move |b| {
                b.points.iter().map(move |p| {
                    vec![
                        r.scenario_hash.clone(),
                        r.label.clone(),
                        num(b.alpha),
                        num(b.beta_n),
                        num(p.z0),
                        num(p.omega0_mms),
                        opt(p.omega0_numerical),
                        p.outcome.to_owned(),
                    ]
                })
            })
        }),
    )?;
    written.push(path);

    // figures
    let with_notes = |mut panel: crate::plot::Panel| {
        for r in &ok {
            for n in &r.notes {
                panel = panel.with_note(format!("{}: {n}", r.label));
            }
        }
        panel
    };
    let own: Vec<CharacteristicCase<'_>> = ok
        .iter()
        .map(|r| CharacteristicCase {
            label: &r.label,
            report: &r.characteristic,
            published: None,
        })
        .collect();
    let fd = Figure::single(
        "Force against deflection, F_k = k z_a^α",
        force_deflection_panel("computed points and the fitted law", &own),
    )
    .with_size(1000, 700);
    written.extend(write_figure(dir, "force_deflection", &fd)?);
    let used: Vec<CharacteristicCase<'_>> = ok
        .iter()
        .flat_map(|r| {
            std::iter::once(&r.characteristic)
                .chain(r.scenario_damping_characteristic.as_ref())
                .map(|ch| CharacteristicCase {
                    label: &r.label,
                    report: ch,
                    published: None,
                })
        })
        .collect();
    let dm = Figure::single(
        "Total damping against deflection, C_t = c z_a^n + b",
        damping_panel("computed points and the fitted law", &used),
    )
    .with_size(1300, 700);
    written.extend(write_figure(dir, "damping", &dm)?);
    let bb: Vec<(&str, &crate::response::BackboneReport)> = ok
        .iter()
        .filter_map(|r| r.backbone.as_ref().map(|b| (r.label.as_str(), b)))
        .collect();
    if !bb.is_empty() {
        let f = Figure::single(
            "Natural frequency against initial displacement",
            backbone_panel("Eq. 36 (lines) and the numerical backbone (points)", &bb),
        )
        .with_size(1000, 700);
        written.extend(write_figure(dir, "backbone", &f)?);
    }
    let frcs: Vec<(&str, &crate::response::FrcReport)> = ok
        .iter()
        .filter_map(|r| r.frc.as_ref().map(|f| (r.label.as_str(), f)))
        .collect();
    if !frcs.is_empty() {
        let f = Figure::single(
            "Frequency response, up and down sweeps",
            with_notes(frc_panel("first-harmonic amplitude", &frcs)),
        )
        .with_size(1300, 750);
        written.extend(write_figure(dir, "frc", &f)?);
    }
    Ok(written)
}

//! A run's results folder: every file written atomically, a manifest written last, one run at a
//! time; and the run's tables (`results.json` and the CSV files).
//!
//! * Each file is written to a temporary name in the folder and renamed into place, so a reader
//!   never sees half a file, and a symlink in the folder is replaced, never followed.
//! * `manifest.json` is written last. It lists every file with its size and SHA-256, the scenario
//!   hash, the program and its git revision, and the start and end times. A folder without a
//!   manifest, or whose files disagree with it, is incomplete: [`read_manifest`] refuses it.
//! * An advisory lock (`.wheelrail.lock`) keeps a second run out while one writes.
//! * A folder that already holds files is refused unless `force` is set; then the files the
//!   previous manifest lists are removed first, and nothing else.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::error::SweepError;
use crate::pipeline::RunResult;
use crate::scenario::Scenario;

/// The name of the manifest in a results folder.
pub const MANIFEST: &str = "manifest.json";
/// The name of the lock file in a results folder.
pub const LOCK: &str = ".wheelrail.lock";

/// The program that writes a folder: name and version, and the git revision it was built from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Program {
    /// `wheelrail 0.1.0`.
    pub name: String,
    /// The git revision of the build (`unknown` outside a checkout).
    pub git_revision: String,
}

impl Program {
    /// This library's name and version, with the given revision.
    pub fn new(git_revision: impl Into<String>) -> Self {
        Program {
            name: concat!("wheelrail ", env!("CARGO_PKG_VERSION")).to_owned(),
            git_revision: git_revision.into(),
        }
    }
}

/// Why outputs could not be written or read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A file or directory could not be written or read.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Another run holds the folder's lock.
    #[error("{path}: another run is writing into this folder (its lock {LOCK} is held)")]
    Locked {
        /// The folder.
        path: String,
    },
    /// The folder holds files and `force` was not given.
    #[error(
        "{path}: the folder is not empty ({entry} and {others} more); give --force to replace the \
         previous run's files, or choose another --out"
    )]
    NotEmpty {
        /// The folder.
        path: String,
        /// One of its entries.
        entry: String,
        /// How many more.
        others: usize,
    },
    /// A file name is not a plain name inside the folder.
    #[error("{name}: not a plain file name (no separators, no leading dot)")]
    BadName {
        /// The name.
        name: String,
    },
    /// A CSV record could not be written.
    #[error("{path}: {message}")]
    Csv {
        /// The path.
        path: String,
        /// The CSV error.
        message: String,
    },
    /// A value could not be serialised.
    #[error("serialising {what}: {message}")]
    Serialise {
        /// What.
        what: String,
        /// The serialiser's message.
        message: String,
    },
    /// The folder is incomplete or was altered: no manifest, or a file that disagrees with it.
    #[error("{path}: incomplete or altered results folder: {reason}")]
    Incomplete {
        /// The folder.
        path: String,
        /// What is missing or wrong.
        reason: String,
    },
    /// A file of the folder could not be produced by its writer (a plot, …).
    #[error("{path}: {message}")]
    Writer {
        /// The file.
        path: String,
        /// The writer's message.
        message: String,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// One file of a results folder as the manifest lists it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ManifestEntry {
    /// The file name, relative to the folder.
    pub name: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// Its SHA-256, in hex.
    pub sha256: String,
}

/// `manifest.json`: what a complete results folder holds.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Manifest {
    /// The program that wrote it.
    pub program: Program,
    /// The scenario hash ([`Scenario::hash`]).
    pub scenario_hash: String,
    /// When writing started (UTC, RFC 3339).
    pub started_utc: String,
    /// When the manifest was written (UTC, RFC 3339).
    pub finished_utc: String,
    /// The files, in the order written.
    pub files: Vec<ManifestEntry>,
}

/// A results folder being written: locked, every file atomic, the manifest last.
#[derive(Debug)]
pub struct OutputDir {
    path: PathBuf,
    program: Program,
    scenario_hash: String,
    started_utc: String,
    files: Vec<ManifestEntry>,
    // held until the manifest is written (the advisory lock lives as long as the handle)
    _lock: fs::File,
}

impl OutputDir {
    /// Opens `path` for a run of the scenario with hash `scenario_hash`, creating it if needed.
    ///
    /// # Errors
    /// [`OutputError::Locked`] when another run writes there; [`OutputError::NotEmpty`] when it
    /// holds files and `force` is false; [`OutputError::Io`] otherwise.
    pub fn create(
        path: &Path,
        force: bool,
        program: Program,
        scenario_hash: &str,
    ) -> Result<Self, OutputError> {
        fs::create_dir_all(path).map_err(io_err(path))?;
        let lock_path = path.join(LOCK);
        let lock = fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(io_err(&lock_path))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                return Err(OutputError::Locked {
                    path: path.display().to_string(),
                });
            }
            Err(fs::TryLockError::Error(e)) => return Err(io_err(&lock_path)(e)),
        }
        let entries: Vec<String> = fs::read_dir(path)
            .map_err(io_err(path))?
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n != LOCK)
            .collect();
        if let Some(first) = entries.first() {
            if !force {
                return Err(OutputError::NotEmpty {
                    path: path.display().to_string(),
                    entry: first.clone(),
                    others: entries.len() - 1,
                });
            }
            remove_previous_run(path)?;
        }
        Ok(OutputDir {
            path: path.to_owned(),
            program,
            scenario_hash: scenario_hash.to_owned(),
            started_utc: utc_now(),
            files: Vec::new(),
            _lock: lock,
        })
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The scenario hash the folder is written for.
    pub fn scenario_hash(&self) -> &str {
        &self.scenario_hash
    }

    /// Writes `bytes` to `name` in the folder, atomically; returns the final path.
    ///
    /// # Errors
    /// [`OutputError::BadName`] for a name that is not a plain file name; [`OutputError::Io`].
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<PathBuf, OutputError> {
        self.write_with(name, |tmp| {
            let mut f = fs::File::create_new(tmp).map_err(io_err(tmp))?;
            f.write_all(bytes).map_err(io_err(tmp))?;
            f.sync_all().map_err(io_err(tmp))
        })
    }

    /// Lets `writer` write the file at a temporary path in the folder, then renames it to `name`
    /// (for writers that take a path, like the PNG renderer).
    ///
    /// # Errors
    /// The writer's error; [`OutputError::BadName`]; [`OutputError::Io`].
    pub fn write_with(
        &mut self,
        name: &str,
        writer: impl FnOnce(&Path) -> Result<(), OutputError>,
    ) -> Result<PathBuf, OutputError> {
        check_name(name)?;
        let tmp = self
            .path
            .join(format!(".tmp-{}.{name}", std::process::id()));
        let _ = fs::remove_file(&tmp);
        let written = writer(&tmp).and_then(|()| {
            let bytes = fs::read(&tmp).map_err(io_err(&tmp))?;
            let target = self.path.join(name);
            // rename replaces a symlink at `target` instead of writing through it
            fs::rename(&tmp, &target).map_err(io_err(&target))?;
            Ok((target, bytes))
        });
        let (target, bytes) = match written {
            Ok(x) => x,
            Err(e) => {
                let _ = fs::remove_file(&tmp);
                return Err(e);
            }
        };
        self.files.retain(|f| f.name != name);
        self.files.push(ManifestEntry {
            name: name.to_owned(),
            bytes: bytes.len() as u64,
            sha256: sha256_hex(&bytes),
        });
        Ok(target)
    }

    /// Writes the manifest, which marks the folder complete, and releases the lock; returns the
    /// paths of every file, the manifest last.
    ///
    /// # Errors
    /// [`OutputError::Io`] or [`OutputError::Serialise`].
    pub fn finish(mut self) -> Result<Vec<PathBuf>, OutputError> {
        let manifest = Manifest {
            program: self.program.clone(),
            scenario_hash: self.scenario_hash.clone(),
            started_utc: self.started_utc.clone(),
            finished_utc: utc_now(),
            files: self.files.clone(),
        };
        let text = serde_json::to_string_pretty(&manifest).map_err(|e| OutputError::Serialise {
            what: MANIFEST.to_owned(),
            message: e.to_string(),
        })? + "\n";
        let mut paths: Vec<PathBuf> = self.files.iter().map(|f| self.path.join(&f.name)).collect();
        let tmp = self
            .path
            .join(format!(".tmp-{}.{MANIFEST}", std::process::id()));
        let mut f = fs::File::create(&tmp).map_err(io_err(&tmp))?;
        f.write_all(text.as_bytes()).map_err(io_err(&tmp))?;
        f.sync_all().map_err(io_err(&tmp))?;
        let target = self.path.join(MANIFEST);
        fs::rename(&tmp, &target).map_err(io_err(&target))?;
        self.files.clear();
        paths.push(target);
        Ok(paths)
    }
}

fn check_name(name: &str) -> Result<(), OutputError> {
    let plain = !name.is_empty()
        && !name.starts_with('.')
        && !name.contains(['/', '\\'])
        && name != MANIFEST;
    if plain {
        Ok(())
    } else {
        Err(OutputError::BadName {
            name: name.to_owned(),
        })
    }
}

/// Removes the files the previous run's manifest lists, plain files only, and the manifest; a
/// folder without a manifest loses nothing (its files are overwritten by name, or stay).
fn remove_previous_run(path: &Path) -> Result<(), OutputError> {
    let manifest_path = path.join(MANIFEST);
    let Ok(text) = fs::read_to_string(&manifest_path) else {
        return Ok(());
    };
    if let Ok(m) = serde_json::from_str::<Manifest>(&text) {
        for f in &m.files {
            if check_name(&f.name).is_err() {
                continue;
            }
            let p = path.join(&f.name);
            if fs::symlink_metadata(&p).is_ok_and(|md| md.is_file()) {
                fs::remove_file(&p).map_err(io_err(&p))?;
            }
        }
    }
    fs::remove_file(&manifest_path).map_err(io_err(&manifest_path))
}

/// Reads the manifest of a complete results folder and checks every file it lists (present, a
/// plain file, of its size and checksum).
///
/// # Errors
/// [`OutputError::Incomplete`] for a missing or unreadable manifest or a file that disagrees.
pub fn read_manifest(path: &Path) -> Result<Manifest, OutputError> {
    let incomplete = |reason: String| OutputError::Incomplete {
        path: path.display().to_string(),
        reason,
    };
    let text = fs::read_to_string(path.join(MANIFEST))
        .map_err(|e| incomplete(format!("no readable {MANIFEST} ({e})")))?;
    let m: Manifest = serde_json::from_str(&text)
        .map_err(|e| incomplete(format!("{MANIFEST} is not a manifest ({e})")))?;
    for f in &m.files {
        let p = path.join(&f.name);
        let md = fs::symlink_metadata(&p)
            .map_err(|e| incomplete(format!("{} is missing ({e})", f.name)))?;
        if !md.is_file() {
            return Err(incomplete(format!("{} is not a plain file", f.name)));
        }
        let bytes = fs::read(&p).map_err(|e| incomplete(format!("{}: {e}", f.name)))?;
        if bytes.len() as u64 != f.bytes || sha256_hex(&bytes) != f.sha256 {
            return Err(incomplete(format!(
                "{} differs from the manifest ({} bytes, expected {})",
                f.name,
                bytes.len(),
                f.bytes
            )));
        }
    }
    Ok(m)
}

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The current UTC time as RFC 3339 (seconds).
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, rem) = (secs / 86_400, secs % 86_400);
    // civil date from days since 1970-01-01 (Howard Hinnant's algorithm)
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// A run as written to `results.json`: the results, or the error, per grid point.
#[derive(Serialize)]
struct ResultsFile<'a> {
    program: &'a Program,
    scenario_file: &'a str,
    scenario_hash: &'a str,
    runs: Vec<RunEntry<'a>>,
}

#[derive(Serialize)]
#[serde(untagged)]
enum RunEntry<'a> {
    Ok(&'a RunResult),
    Err { label: String, error: String },
}

/// The CSV text of `rows` under a provenance comment line (program, scenario hash, units), the
/// header from the row type's field names.
///
/// # Errors
/// [`OutputError::Csv`] when a row cannot be serialised.
pub fn csv_text<R: Serialize>(
    name: &str,
    program: &Program,
    scenario_hash: &str,
    units: &str,
    rows: impl IntoIterator<Item = R>,
) -> Result<Vec<u8>, OutputError> {
    let comment = format!(
        "# {} ({}); scenario hash {scenario_hash}; {units}\n",
        program.name, program.git_revision
    );
    let mut w = csv::Writer::from_writer(comment.into_bytes());
    let csv_err = |e: csv::Error| OutputError::Csv {
        path: name.to_owned(),
        message: e.to_string(),
    };
    for row in rows {
        w.serialize(row).map_err(csv_err)?;
    }
    w.into_inner().map_err(|e| OutputError::Csv {
        path: name.to_owned(),
        message: e.to_string(),
    })
}

#[derive(Serialize)]
struct SummaryRow<'a> {
    label: &'a str,
    scenario_hash: &'a str,
    sigma_um: f64,
    speed_kmh: f64,
    medium: &'a str,
    excitation_ratio: f64,
    damping_used: &'a str,
    k_n_per_m_pow_alpha: f64,
    alpha: f64,
    stiffness_r_squared: f64,
    c_n_s_per_m_pow_n_plus_1: Option<f64>,
    n: Option<f64>,
    b_n_s_per_m: Option<f64>,
    static_deflection_m: f64,
    natural_frequency_rad_s: f64,
    beta_n: f64,
    zeta1: Option<f64>,
    zeta2: Option<f64>,
    force_amplitude: f64,
    jump_up_omega: Option<f64>,
    jump_down_omega: Option<f64>,
    peak_s1_up: Option<f64>,
    peak_s1_down: Option<f64>,
    notes: String,
}

#[derive(Serialize)]
struct CurveRow<'a> {
    scenario_hash: &'a str,
    label: &'a str,
    damping_model: &'a str,
    deflection_m: f64,
    force_n: f64,
    film_thickness_m: f64,
    fluid_load_ratio: f64,
    asperity_stiffness_n_per_m: f64,
    solid_damping_n_s_per_m: f64,
    liquid_damping_n_s_per_m: f64,
    damping_n_s_per_m: f64,
}

#[derive(Serialize)]
struct FrcRow<'a> {
    scenario_hash: &'a str,
    label: &'a str,
    sweep: &'a str,
    omega: f64,
    s0: Option<f64>,
    s1: Option<f64>,
    s2: Option<f64>,
    contact_loss: bool,
    settled: bool,
    periods: u32,
}

#[derive(Serialize)]
struct HbRow<'a> {
    scenario_hash: &'a str,
    label: &'a str,
    segment: usize,
    omega: f64,
    s0: f64,
    s1: f64,
    s2: f64,
    stable: bool,
    floquet_max_abs: f64,
}

#[derive(Serialize)]
struct FoldRow<'a> {
    scenario_hash: &'a str,
    label: &'a str,
    omega: f64,
    s1: f64,
    kind: wheelrail_dynamics::FoldKind,
}

#[derive(Serialize)]
struct BackboneRow<'a> {
    scenario_hash: &'a str,
    label: &'a str,
    alpha: f64,
    beta_n: f64,
    z0: f64,
    omega0_mms: Option<f64>,
    omega0_numerical: Option<f64>,
    outcome: &'a str,
}

/// Writes the tables of a run of `scenario` (from `scenario_file`) into `dir`: `results.json`,
/// `summary.csv`, `characteristic.csv`, `backbone.csv`, and `frc.csv` (method `sweep`) or
/// `hb_branch.csv` and `hb_folds.csv` (method `hb`).
///
/// # Errors
/// [`OutputError`] for the first file that cannot be written.
pub fn write_run_tables(
    dir: &mut OutputDir,
    scenario_file: &str,
    scenario: &Scenario,
    runs: &[Result<RunResult, SweepError>],
) -> Result<(), OutputError> {
    let hash = dir.scenario_hash.clone();
    let program = dir.program.clone();
    let labels: Vec<String> = match scenario.expand() {
        Ok(s) => s.iter().map(Scenario::label).collect(),
        Err(_) => vec![scenario.label()],
    };
    let results = ResultsFile {
        program: &program,
        scenario_file,
        scenario_hash: &hash,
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
    let text = serde_json::to_string_pretty(&results).map_err(|e| OutputError::Serialise {
        what: "results.json".to_owned(),
        message: e.to_string(),
    })?;
    dir.write("results.json", (text + "\n").as_bytes())?;

    let ok: Vec<&RunResult> = runs.iter().filter_map(|r| r.as_ref().ok()).collect();
    let summary = csv_text(
        "summary.csv",
        &program,
        &hash,
        "units in the column names; zeta, F, Omega, S1 dimensionless",
        ok.iter().map(|r| {
            let ch = &r.chain.characteristic;
            let fit = &ch.characteristic.stiffness_fit;
            let law = r.chain.damping.curve.law.as_ref().ok();
            let eq = &ch.equilibrium;
            let frc = r.frc.as_ref();
            let hb = r.hb.as_ref();
            SummaryRow {
                label: &r.label,
                scenario_hash: &r.scenario_hash,
                sigma_um: r.scenario.surface.sigma_um,
                speed_kmh: r.scenario.operation.speed_kmh,
                medium: r.scenario.operation.medium.label(),
                excitation_ratio: r.scenario.excitation.excitation_ratio,
                damping_used: r.chain.damping_used(),
                k_n_per_m_pow_alpha: fit.k.value,
                alpha: fit.alpha.value,
                stiffness_r_squared: fit.quality.r_squared,
                c_n_s_per_m_pow_n_plus_1: law.map(|d| d.c),
                n: law.map(|d| d.n),
                b_n_s_per_m: law.map(|d| d.b),
                static_deflection_m: eq.static_deflection_m,
                natural_frequency_rad_s: eq.natural_frequency_rad_s,
                beta_n: eq.beta_n,
                zeta1: r.chain.damping.zeta1,
                zeta2: r.chain.damping.zeta2,
                force_amplitude: eq.force_amplitude,
                jump_up_omega: frc
                    .and_then(|f| f.sweep.jump_up_omega)
                    .or(hb.and_then(|h| h.jump_up_omega)),
                jump_down_omega: frc
                    .and_then(|f| f.sweep.jump_down_omega)
                    .or(hb.and_then(|h| h.jump_down_omega)),
                peak_s1_up: frc.and_then(|f| f.peak_up.map(|p| p.s1)),
                peak_s1_down: frc.and_then(|f| f.peak_down.map(|p| p.s1)),
                notes: r.chain.notes.join("; "),
            }
        }),
    )?;
    dir.write("summary.csv", &summary)?;

    let rows = ok.iter().flat_map(|r| {
        std::iter::once(&r.chain.damping)
            .chain(r.chain.scenario_damping.as_ref())
            .flat_map(move |d| {
                r.chain
                    .characteristic
                    .characteristic
                    .curve
                    .iter()
                    .zip(&d.curve.points)
                    .map(move |(p, q)| CurveRow {
                        scenario_hash: &r.scenario_hash,
                        label: &r.label,
                        damping_model: d.model_name(),
                        deflection_m: p.deflection_m,
                        force_n: p.force_n,
                        film_thickness_m: p.film_thickness_m,
                        fluid_load_ratio: p.fluid_load_ratio,
                        asperity_stiffness_n_per_m: p.asperity_stiffness_n_per_m,
                        solid_damping_n_s_per_m: q.solid_damping_n_s_per_m,
                        liquid_damping_n_s_per_m: q.liquid_damping_n_s_per_m,
                        damping_n_s_per_m: q.damping_n_s_per_m,
                    })
            })
    });
    let text = csv_text(
        "characteristic.csv",
        &program,
        &hash,
        "units in the column names",
        rows,
    )?;
    dir.write("characteristic.csv", &text)?;

    if ok.iter().any(|r| r.frc.is_some()) {
        let rows = ok.iter().flat_map(|r| {
            r.frc.iter().flat_map(move |f| {
                [("up", &f.sweep.up), ("down", &f.sweep.down)]
                    .into_iter()
                    .flat_map(move |(sweep, pts)| {
                        pts.iter().map(move |p| FrcRow {
                            scenario_hash: &r.scenario_hash,
                            label: &r.label,
                            sweep,
                            omega: p.omega,
                            s0: p.s0,
                            s1: p.s1,
                            s2: p.s2,
                            contact_loss: p.contact_loss,
                            settled: p.settled,
                            periods: p.periods,
                        })
                    })
            })
        });
        let text = csv_text(
            "frc.csv",
            &program,
            &hash,
            "Omega, S0, S1, S2 dimensionless (Omega = omega/omega_s, S = z/delta)",
            rows,
        )?;
        dir.write("frc.csv", &text)?;
    }

    if ok.iter().any(|r| r.hb.is_some()) {
        let rows = ok.iter().flat_map(|r| {
            r.hb.iter().flat_map(move |h| {
                h.branch.iter().map(move |p| HbRow {
                    scenario_hash: &r.scenario_hash,
                    label: &r.label,
                    segment: p.segment,
                    omega: p.omega,
                    s0: p.s0,
                    s1: p.s1,
                    s2: p.s2,
                    stable: p.stable,
                    floquet_max_abs: p.floquet_max_abs,
                })
            })
        });
        let text = csv_text(
            "hb_branch.csv",
            &program,
            &hash,
            "Omega, S0, S1, S2 and the Floquet multiplier modulus dimensionless",
            rows,
        )?;
        dir.write("hb_branch.csv", &text)?;
        let rows = ok.iter().flat_map(|r| {
            r.hb.iter().flat_map(move |h| {
                h.folds.iter().map(move |f| FoldRow {
                    scenario_hash: &r.scenario_hash,
                    label: &r.label,
                    omega: f.omega,
                    s1: f.s1,
                    kind: f.kind,
                })
            })
        });
        let text = csv_text(
            "hb_folds.csv",
            &program,
            &hash,
            "Omega and S1 dimensionless",
            rows,
        )?;
        dir.write("hb_folds.csv", &text)?;
    }

    let rows = ok.iter().flat_map(|r| {
        r.backbone.iter().flat_map(move |b| {
            b.points.iter().map(move |p| BackboneRow {
                scenario_hash: &r.scenario_hash,
                label: &r.label,
                alpha: b.alpha,
                beta_n: b.beta_n,
                z0: p.z0,
                omega0_mms: p.omega0_mms,
                omega0_numerical: p.omega0_numerical,
                outcome: p.outcome,
            })
        })
    });
    let text = csv_text(
        "backbone.csv",
        &program,
        &hash,
        "Z0 and Omega0 dimensionless",
        rows,
    )?;
    dir.write("backbone.csv", &text)?;
    Ok(())
}

//! Readers of measured surface topography: bytes in, a validated
//! [`Profile`] or
//! [`Areal`] scan out, in SI units (both of `wheelrail_contact::topography`).
//!
//! | format | what | units |
//! |---|---|---|
//! | profile CSV | columns `x,z`, or `z` alone with a stated spacing | header `x_um,z_nm` (m, mm, um/µm, nm), or SI; flags override |
//! | areal CSV | a matrix of heights, a row per y, a column per x | comment lines `# dx_um = 0.5`, `# dy_um = 0.5`, `# z_unit = nm`, or flags |
//! | ISO 25178-72 `.x3p` | a zip of `main.xml` and `bindata/data.bin` | metres, as the standard says |
//!
//! Missing heights (NaN, empty fields, `.x3p` invalid points) are filled by linear interpolation
//! along x (a row), the ends by the nearest valid height; [`Holes`] says how many. Non-uniform x,
//! text in a number column, ragged rows, unknown or contradictory units and a broken `.x3p` are
//! each a [`ReadError`] of one line. The crate reads no file: the caller hands it the bytes
//! (the command line reads them).
//!
//! ```
//! use wheelrail_surface_io::{ReadOptions, read_profile_csv};
//!
//! let mut text = String::from("x_um,z_nm\n");
//! for i in 0..64 {
//!     text += &format!("{},{}\n", i as f64 * 0.5, 100.0 * (i as f64 * 0.7).sin());
//! }
//! let m = read_profile_csv(&text, &ReadOptions::default()).unwrap();
//! let p = m.profile().unwrap();
//! assert!((p.spacing_m() - 0.5e-6).abs() < 1e-18);
//! assert_eq!(m.holes.filled, 0);
//! ```
#![deny(missing_docs)]

// The README's examples, compiled and run as doc-tests (not part of the documentation).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

mod error;
mod report;
mod units;
mod x3p;

use serde::Serialize;
use sha2::{Digest, Sha256};
use wheelrail_contact::topography::{Areal, Profile};

pub use error::ReadError;
pub use report::{SCALE_NOTE, SurfaceReport, analyse, measure, parse_form, settings};
pub use units::Unit;
pub use x3p::{read_x3p, write_x3p};

/// Relative tolerance on the uniformity of an x column (printed coordinates are rounded).
pub const UNIFORM_X_TOLERANCE: f64 = 1e-3;

/// Statements that override the file's own (the command-line flags).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadOptions {
    /// Sampling interval along x (m).
    pub dx_m: Option<f64>,
    /// Sampling interval along y (m), areal scans.
    pub dy_m: Option<f64>,
    /// Unit of the x column, overriding the header.
    pub x_unit: Option<Unit>,
    /// Unit of the heights, overriding the header.
    pub z_unit: Option<Unit>,
}

/// A measured surface.
#[derive(Clone, Debug, PartialEq)]
pub enum Measurement {
    /// A profile.
    Profile(Profile),
    /// An areal scan.
    Areal(Areal),
}

/// The file format read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// Profile CSV.
    ProfileCsv,
    /// Areal CSV matrix.
    ArealCsv,
    /// ISO 25178-72 `.x3p`.
    X3p,
}

/// What was done with missing heights.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Holes {
    /// Heights missing in the file and filled.
    pub filled: usize,
    /// How: linear interpolation along x, the ends by the nearest valid height.
    pub policy: &'static str,
}

/// The policy text of [`Holes`].
pub const HOLE_POLICY: &str = "linear interpolation along x; ends take the nearest valid height";

/// A read measurement with its provenance.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The surface, in metres.
    pub measurement: Measurement,
    /// The format.
    pub format: Format,
    /// Missing heights filled.
    pub holes: Holes,
    /// SHA-256 of the bytes read, lowercase hex.
    pub sha256: String,
}

impl Loaded {
    /// The profile, when the measurement is one.
    pub fn profile(&self) -> Option<&Profile> {
        match &self.measurement {
            Measurement::Profile(p) => Some(p),
            Measurement::Areal(_) => None,
        }
    }

    /// The scan, when the measurement is one.
    pub fn areal(&self) -> Option<&Areal> {
        match &self.measurement {
            Measurement::Areal(a) => Some(a),
            Measurement::Profile(_) => None,
        }
    }
}

/// Lowercase hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Reads `bytes` by their content: a zip (`PK` magic) as `.x3p`, otherwise CSV text, a profile
/// when it has one or two columns and an areal matrix when it has more.
///
/// # Errors
/// As the reader chosen; [`ReadError::BadHeader`] for text that is not UTF-8.
pub fn read(bytes: &[u8], options: &ReadOptions) -> Result<Loaded, ReadError> {
    if bytes.starts_with(b"PK") {
        return read_x3p(bytes, options);
    }
    let text = std::str::from_utf8(bytes).map_err(|e| ReadError::BadHeader {
        header: String::new(),
        reason: format!("the file is not UTF-8 text (byte {})", e.valid_up_to()),
    })?;
    let columns = data_lines(text)
        .find(|(_, l)| !is_header(l))
        .map_or(0, |(_, l)| fields(l).len());
    if columns > 2 {
        read_areal_csv(text, options)
    } else {
        read_profile_csv(text, options)
    }
}

/// The non-blank, non-comment lines with their 1-based numbers.
fn data_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}

fn fields(line: &str) -> Vec<&str> {
    let sep: &[char] = if line.contains(',') {
        &[',']
    } else if line.contains(';') {
        &[';']
    } else {
        &[' ', '\t']
    };
    line.split(sep)
        .map(str::trim)
        .filter(|f| !(sep.contains(&' ') && f.is_empty()))
        .collect()
}

/// A field as a number; empty and `nan` fields are holes (NaN).
fn number(line: usize, column: usize, text: &str) -> Result<f64, ReadError> {
    let t = text.trim().trim_matches('"');
    if t.is_empty() || t.eq_ignore_ascii_case("nan") {
        return Ok(f64::NAN);
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(ReadError::NotANumber {
            line,
            column,
            text: t.to_owned(),
        }),
    }
}

fn is_header(line: &str) -> bool {
    fields(line).iter().any(|f| {
        let t = f.trim().trim_matches('"');
        !t.is_empty() && !t.eq_ignore_ascii_case("nan") && t.parse::<f64>().is_err()
    })
}

/// A header column `name_unit` → the unit, checking the name.
fn column_unit(header: &str, field: &str, name: char) -> Result<Unit, ReadError> {
    let f = field.trim().trim_matches('"').to_ascii_lowercase();
    let bad = |reason: String| ReadError::BadHeader {
        header: header.to_owned(),
        reason,
    };
    let (n, unit) = f.split_once('_').ok_or_else(|| {
        bad(format!(
            "column {f:?} has no unit: name it {name}_m, {name}_mm, {name}_um or {name}_nm"
        ))
    })?;
    if !n.starts_with(name) {
        return Err(bad(format!("expected a column {name}_<unit>, found {f:?}")));
    }
    let what = if name == 'x' {
        "the x column"
    } else {
        "the heights"
    };
    Unit::parse(what, unit)
}

/// Fills NaN holes of a line in place by linear interpolation; the ends take the nearest valid
/// height. Returns the count filled.
fn fill_line(z: &mut [f64], what: impl Fn() -> String) -> Result<usize, ReadError> {
    let valid: Vec<usize> = (0..z.len()).filter(|&i| z[i].is_finite()).collect();
    let holes = z.len() - valid.len();
    if holes == 0 {
        return Ok(0);
    }
    let (Some(&first), Some(&last)) = (valid.first(), valid.last()) else {
        return Err(ReadError::Holes {
            what: what(),
            reason: "no valid height to fill from",
        });
    };
    if valid.len() * 2 < z.len() {
        return Err(ReadError::Holes {
            what: what(),
            reason: "more than half the heights are missing",
        });
    }
    let (zf, zl) = (z[first], z[last]);
    for v in &mut z[..first] {
        *v = zf;
    }
    for v in &mut z[last + 1..] {
        *v = zl;
    }
    for w in valid.windows(2) {
        let (a, b) = (w[0], w[1]);
        for i in a + 1..b {
            let t = (i - a) as f64 / (b - a) as f64;
            z[i] = z[a] + t * (z[b] - z[a]);
        }
    }
    Ok(holes)
}

/// Reads a profile CSV: columns `x,z` or a single column `z`, with an optional header naming
/// the units (`x_um,z_nm`; none means SI), comment lines starting with `#`.
///
/// # Errors
/// [`ReadError`] for an empty file, a non-number, ragged rows, a header without units, an
/// unknown unit, a missing or contradictory spacing, non-uniform x, or too many holes.
pub fn read_profile_csv(text: &str, options: &ReadOptions) -> Result<Loaded, ReadError> {
    let mut lines = data_lines(text).peekable();
    let header = match lines.peek() {
        Some((_, l)) if is_header(l) => lines.next().map(|(_, l)| l.to_owned()),
        _ => None,
    };
    let rows: Vec<(usize, Vec<&str>)> = lines.map(|(n, l)| (n, fields(l))).collect();
    let Some((_, first)) = rows.first() else {
        return Err(ReadError::Empty);
    };
    let width = first.len();
    if !(1..=2).contains(&width) {
        return Err(ReadError::BadHeader {
            header: header.unwrap_or_default(),
            reason: format!("a profile has one column (z) or two (x, z), found {width}"),
        });
    }
    let (mut x_unit, mut z_unit) = (Unit::M, Unit::M);
    if let Some(h) = &header {
        let hf = fields(h);
        if hf.len() != width {
            return Err(ReadError::BadHeader {
                header: h.clone(),
                reason: format!("{} names for {width} columns", hf.len()),
            });
        }
        if width == 2 {
            x_unit = column_unit(h, hf[0], 'x')?;
        }
        z_unit = column_unit(h, hf[width - 1], 'z')?;
    }
    x_unit = options.x_unit.unwrap_or(x_unit);
    z_unit = options.z_unit.unwrap_or(z_unit);
    let mut x = Vec::with_capacity(rows.len());
    let mut z = Vec::with_capacity(rows.len());
    for (line, f) in &rows {
        if f.len() != width {
            return Err(ReadError::RaggedRow {
                line: *line,
                found: f.len(),
                expected: width,
            });
        }
        if width == 2 {
            let xv = number(*line, 1, f[0])?;
            if !xv.is_finite() {
                return Err(ReadError::Holes {
                    what: format!("line {line}"),
                    reason: "an x coordinate is missing",
                });
            }
            x.push(xv * x_unit.to_m());
        }
        z.push(number(*line, width, f[width - 1])? * z_unit.to_m());
    }
    let dx = if width == 2 {
        let spacing = uniform_spacing(&x)?;
        if let Some(flag) = options.dx_m
            && (flag - spacing).abs() > UNIFORM_X_TOLERANCE * spacing
        {
            return Err(ReadError::UnitMismatch {
                what: "the sampling interval",
                reason: format!(
                    "the x column gives {spacing:e} m (in {x_unit:?}), the flag {flag:e} m"
                ),
            });
        }
        spacing
    } else {
        options.dx_m.ok_or(ReadError::MissingSpacing {
            what: "the sampling interval of a z-only profile",
            hint: "give --dx-um, or add an x column",
        })?
    };
    let filled = fill_line(&mut z, || "the profile".to_owned())?;
    Ok(Loaded {
        measurement: Measurement::Profile(Profile::new(z, dx)?),
        format: Format::ProfileCsv,
        holes: Holes {
            filled,
            policy: HOLE_POLICY,
        },
        sha256: sha256_hex(text.as_bytes()),
    })
}

/// The spacing of an x column, checked uniform within [`UNIFORM_X_TOLERANCE`].
fn uniform_spacing(x: &[f64]) -> Result<f64, ReadError> {
    if x.len() < 2 {
        return Err(ReadError::Empty);
    }
    let mean = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
    if mean.is_nan() || mean <= 0.0 {
        return Err(ReadError::NonUniform {
            index: 1,
            step_m: x[1] - x[0],
            mean_m: mean,
        });
    }
    for (i, w) in x.windows(2).enumerate() {
        let step = w[1] - w[0];
        if (step - mean).abs() > UNIFORM_X_TOLERANCE * mean {
            return Err(ReadError::NonUniform {
                index: i + 1,
                step_m: step,
                mean_m: mean,
            });
        }
    }
    Ok(mean)
}

/// `# key = value` comment lines of an areal CSV.
fn comment_settings(text: &str) -> Vec<(usize, String, String)> {
    text.lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let body = l.trim().strip_prefix('#')?;
            let (k, v) = body.split_once('=')?;
            Some((i + 1, k.trim().to_ascii_lowercase(), v.trim().to_owned()))
        })
        .collect()
}

/// Reads an areal CSV matrix: a row of heights per y, a column per x, comment lines
/// `# dx_<unit> = value`, `# dy_<unit> = value`, `# z_unit = <unit>` (flags override them);
/// heights in metres unless a unit is stated.
///
/// # Errors
/// As [`read_profile_csv`]; [`ReadError::MissingSpacing`] without dx.
pub fn read_areal_csv(text: &str, options: &ReadOptions) -> Result<Loaded, ReadError> {
    let (mut dx, mut dy, mut z_unit) = (None, None, Unit::M);
    for (line, key, value) in comment_settings(text) {
        let parse = |v: &str| {
            v.parse::<f64>().map_err(|_| ReadError::NotANumber {
                line,
                column: 1,
                text: v.to_owned(),
            })
        };
        if key == "z_unit" {
            z_unit = Unit::parse("the heights", &value)?;
        } else if let Some(u) = key.strip_prefix("dx_") {
            dx = Some(parse(&value)? * Unit::parse("dx", u)?.to_m());
        } else if let Some(u) = key.strip_prefix("dy_") {
            dy = Some(parse(&value)? * Unit::parse("dy", u)?.to_m());
        }
    }
    let z_unit = options.z_unit.unwrap_or(z_unit);
    let dx = options.dx_m.or(dx).ok_or(ReadError::MissingSpacing {
        what: "dx of an areal CSV",
        hint: "give --dx-um or a comment line `# dx_um = ...`",
    })?;
    let dy = options.dy_m.or(dy).unwrap_or(dx);
    let mut z = Vec::new();
    let mut nx = 0;
    let mut ny = 0;
    for (line, l) in data_lines(text) {
        let f = fields(l);
        if ny == 0 {
            if is_header(l) {
                return Err(ReadError::BadHeader {
                    header: l.to_owned(),
                    reason: "an areal CSV is a bare matrix of heights: put units in comment \
                             lines (# z_unit = nm)"
                        .to_owned(),
                });
            }
            nx = f.len();
        } else if f.len() != nx {
            return Err(ReadError::RaggedRow {
                line,
                found: f.len(),
                expected: nx,
            });
        }
        for (c, v) in f.iter().enumerate() {
            z.push(number(line, c + 1, v)? * z_unit.to_m());
        }
        ny += 1;
    }
    if ny == 0 {
        return Err(ReadError::Empty);
    }
    let filled = fill_rows(&mut z, nx)?;
    Ok(Loaded {
        measurement: Measurement::Areal(Areal::new(z, nx, ny, dx, dy)?),
        format: Format::ArealCsv,
        holes: Holes {
            filled,
            policy: HOLE_POLICY,
        },
        sha256: sha256_hex(text.as_bytes()),
    })
}

/// Fills the holes of every row of a row-major matrix.
pub(crate) fn fill_rows(z: &mut [f64], nx: usize) -> Result<usize, ReadError> {
    let mut filled = 0;
    for (iy, row) in z.chunks_mut(nx.max(1)).enumerate() {
        filled += fill_line(row, || format!("row {}", iy + 1))?;
    }
    Ok(filled)
}

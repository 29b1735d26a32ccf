//! A tabulated fast model of the mutual-approach coefficients over (M, L, Ω).
//!
//! The table holds K′ and K″ of K*_approach (F = ∫P dX per unit approach, the elastic
//! reference of its settings) on a tensor grid in (M, L, Ω). [`Table::evaluate`] interpolates
//! ln K′ and asinh(η/τ) (η = K″/K′ the loss factor, τ = [`LOSS_FACTOR_SCALE`]: logarithmic
//! for |η| ≫ τ, linear through zero, since at low Ω the damping of some thick piezoviscous films
//! is zero within the discretisation error and may come out slightly negative) with C¹
//! piecewise-cubic Hermite polynomials in (ln M, L, ln Ω) (module `interp`): smooth enough that
//! a power law fitted through a characteristic does not see kinks, and exact at the grid
//! points.
//!
//! **Below the grid in M** (M < M_0, the smallest tabulated M) the film is thick and nearly
//! rigid and isoviscous, and the rigid-isoviscous similarity (H ∝ λ̄ ∝ M⁻², X ∝ H^{1/2},
//! P ∝ λ̄ H^{−3/2}) gives K*(M, L, Ω) = (M/M_0)² K*(M_0, L, Ω M_0/M). Beyond the last
//! tabulated Ω the log-coefficients continue linearly in ln Ω with their end slope (the
//! pure-squeeze limit is a power law, K″ ∝ Ω). The damping c ∝ K″/Ω then falls like M as the
//! film thickens. The L-dependence is taken at M_0, where ᾱ P is already small.

use serde::{Deserialize, Serialize};
use wheelrail_validate::finite;

use crate::error::EhlError;
use crate::frequency::{Complex, Linearisation, shift_elastic_reference};
use crate::interp::weights;
use crate::model::{ModelOptions, Problem};
use crate::steady::{SteadySettings, solve_steady};

/// The elastic reference (units of b) of the default table: long enough that K′ and K″ stay
/// positive over the grid (with ℓ = b the thick films of small M, whose pressure spreads over
/// many b, give a negative elastic compliance in series and K′ < 0 at high Ω).
pub const TABLE_ELASTIC_REFERENCE: f64 = 10.0;

/// Settings of a table generation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableSettings {
    /// The steady solver's settings (their elastic reference is the table's).
    pub steady: SteadySettings,
}

impl Default for TableSettings {
    fn default() -> Self {
        let base = SteadySettings::default();
        Self {
            steady: SteadySettings {
                grid: crate::grid::GridSettings {
                    elastic_reference: TABLE_ELASTIC_REFERENCE,
                    ..base.grid
                },
                ..base
            },
        }
    }
}

/// The loss-factor scale τ of the interpolation variable asinh(η/τ).
pub const LOSS_FACTOR_SCALE: f64 = 1e-4;

/// The version of the table format.
pub const TABLE_FORMAT: u32 = 1;

/// The tabulated grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableGrid {
    /// Moes' M, increasing, positive.
    pub m: Vec<f64>,
    /// Moes' L, increasing, non-negative.
    pub l: Vec<f64>,
    /// Ω = ω b/u_m, increasing, positive.
    pub omega: Vec<f64>,
}

impl Default for TableGrid {
    fn default() -> Self {
        Self {
            m: vec![
                0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 300.0,
            ],
            l: vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.5, 15.0, 17.5, 20.0],
            omega: vec![
                0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0,
            ],
        }
    }
}

impl TableGrid {
    fn validate(&self) -> Result<(), EhlError> {
        for (name, v, min) in [
            ("table M", &self.m, 1e-300),
            ("table L", &self.l, 0.0),
            ("table Omega", &self.omega, 1e-300),
        ] {
            if v.is_empty() {
                return Err(EhlError::InconsistentTable {
                    reason: "empty grid axis",
                    expected: 1,
                    found: 0,
                });
            }
            for (k, &x) in v.iter().enumerate() {
                finite(name, x)?;
                if x < min || (k > 0 && x <= v[k - 1]) {
                    return Err(EhlError::InconsistentTable {
                        reason: "grid axis not increasing within its range",
                        expected: k,
                        found: k,
                    });
                }
            }
        }
        Ok(())
    }

    fn len(&self) -> usize {
        self.m.len() * self.l.len() * self.omega.len()
    }
}

/// The interpolated mutual-approach coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TableValue {
    /// K′.
    pub storage: f64,
    /// K″.
    pub loss: f64,
    /// K″/K′.
    pub loss_factor: f64,
    /// Whether the small-M similarity rule was used.
    pub below_grid: bool,
}

/// The dimensionless mutual-approach coefficients over (M, L, Ω).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Table {
    /// [`TABLE_FORMAT`].
    pub format: u32,
    /// The crate version that generated it.
    pub crate_version: String,
    /// What the numbers are.
    pub description: String,
    /// The grid.
    pub grid: TableGrid,
    /// The solver settings used.
    pub settings: TableSettings,
    /// K′_approach, index (i_m · n_L + i_L) · n_Ω + i_Ω.
    pub approach_storage: Vec<f64>,
    /// K″_approach, same index.
    pub approach_loss: Vec<f64>,
    /// The static stiffness K′(Ω = 0), index i_m · n_L + i_L.
    pub static_stiffness: Vec<f64>,
    /// The solver's central film in Moes' units, index i_m · n_L + i_L.
    pub central_film_moes: Vec<f64>,
}

/// Progress of a table generation (no-op by default).
pub trait TableObserver {
    /// Called after each (M, L) point.
    fn point_done(&mut self, _done: usize, _total: usize, _m: f64, _l: f64) {}
}

impl TableObserver for () {}

/// The coefficients of one (M, L) point: (K′(Ω) for each Ω, K″(Ω), K′(0), H_c Moes).
///
/// # Errors
/// As the steady solver and the linearisation; [`EhlError::InconsistentTable`] for a
/// non-positive K′ (the log interpolation needs K′ > 0) or a non-finite K″.
pub fn table_point(
    m: f64,
    l: f64,
    omega: &[f64],
    settings: &SteadySettings,
) -> Result<(Vec<f64>, Vec<f64>, f64, f64), EhlError> {
    let problem = Problem::new(m, l, ModelOptions::default())?;
    let sol = solve_steady(&problem, settings)?;
    let r = Linearisation::new(&sol)?.response(omega)?;
    let storage: Vec<f64> = r.points.iter().map(|p| p.approach.storage).collect();
    let loss: Vec<f64> = r.points.iter().map(|p| p.approach.loss).collect();
    check_coefficients(&storage, &loss)?;
    Ok((
        storage,
        loss,
        r.static_limit.approach.storage,
        sol.central_film_moes,
    ))
}

fn check_coefficients(storage: &[f64], loss: &[f64]) -> Result<(), EhlError> {
    if let Some(k) = storage.iter().position(|&v| !(v > 0.0 && v.is_finite())) {
        return Err(EhlError::InconsistentTable {
            reason: "non-positive storage stiffness K' (log interpolation impossible)",
            expected: 0,
            found: k,
        });
    }
    if let Some(k) = loss.iter().position(|v| !v.is_finite()) {
        return Err(EhlError::InconsistentTable {
            reason: "non-finite loss stiffness K''",
            expected: 0,
            found: k,
        });
    }
    Ok(())
}

/// Generates the table (Barus, incompressible, elastic: the default model) on `grid`.
///
/// # Errors
/// As [`table_point`], and [`EhlError::InconsistentTable`] for an invalid grid.
pub fn generate_table(grid: &TableGrid, settings: &TableSettings) -> Result<Table, EhlError> {
    generate_table_with(grid, settings, &mut ())
}

/// [`generate_table`] with a progress observer.
///
/// # Errors
/// As [`generate_table`].
pub fn generate_table_with(
    grid: &TableGrid,
    settings: &TableSettings,
    observer: &mut impl TableObserver,
) -> Result<Table, EhlError> {
    grid.validate()?;
    let n = grid.len();
    let mut storage = Vec::with_capacity(n);
    let mut loss = Vec::with_capacity(n);
    let mut stat = Vec::new();
    let mut film = Vec::new();
    let total = grid.m.len() * grid.l.len();
    for &m in &grid.m {
        for &l in &grid.l {
            let (s, c, k0, h) = table_point(m, l, &grid.omega, &settings.steady)?;
            storage.extend(s);
            loss.extend(c);
            stat.push(k0);
            film.push(h);
            observer.point_done(stat.len(), total, m, l);
        }
    }
    Ok(Table {
        format: TABLE_FORMAT,
        crate_version: env!("CARGO_PKG_VERSION").to_string(),
        description: "wheelrail-ehl mutual-approach dynamic stiffness K* = K' + iK'' = \
                      d(int P dX)/d(approach) of a transient EHL line contact (Barus, \
                      incompressible, elastic), dimensionless (Venner-Lubrecht scaling, \
                      elastic reference = settings.steady.grid.elastic_reference b); SI: \
                      K = L_contact p_h R/b K-bar, c = K''/omega, omega = Omega u_m/b"
            .to_string(),
        grid: grid.clone(),
        settings: *settings,
        approach_storage: storage,
        approach_loss: loss,
        static_stiffness: stat,
        central_film_moes: film,
    })
}

/// The committed default table (`data/approach_table.json`).
const BUILTIN: &str = include_str!("../data/approach_table.json");

impl Table {
    /// The committed default table.
    ///
    /// # Errors
    /// [`EhlError::Json`]/[`EhlError::InconsistentTable`] if the file is damaged.
    pub fn builtin() -> Result<Self, EhlError> {
        Self::from_json(BUILTIN)
    }

    /// Reads and checks a table.
    ///
    /// # Errors
    /// [`EhlError::Json`] for invalid JSON, [`EhlError::InconsistentTable`] for data that do
    /// not match the grid or are not positive.
    pub fn from_json(text: &str) -> Result<Self, EhlError> {
        let t: Self = serde_json::from_str(text)?;
        t.grid.validate()?;
        let n = t.grid.len();
        let nml = t.grid.m.len() * t.grid.l.len();
        for (reason, len, want) in [
            ("approach_storage length", t.approach_storage.len(), n),
            ("approach_loss length", t.approach_loss.len(), n),
            ("static_stiffness length", t.static_stiffness.len(), nml),
            ("central_film_moes length", t.central_film_moes.len(), nml),
        ] {
            if len != want {
                return Err(EhlError::InconsistentTable {
                    reason,
                    expected: want,
                    found: len,
                });
            }
        }
        check_coefficients(&t.approach_storage, &t.approach_loss)?;
        Ok(t)
    }

    /// The table as pretty JSON.
    ///
    /// # Errors
    /// [`EhlError::Json`].
    pub fn to_json(&self) -> Result<String, EhlError> {
        Ok(serde_json::to_string_pretty(self)?)
    }

    /// The mutual-approach coefficients at (M, L, Ω) with the elastic reference of an arbitrary
    /// length `reference` (units of b), by the exact shift of [`shift_elastic_reference`].
    ///
    /// # Errors
    /// As [`Table::evaluate`]; [`EhlError::InvalidValue`] for a non-positive reference.
    pub fn evaluate_with_reference(
        &self,
        m: f64,
        l: f64,
        omega: f64,
        reference: f64,
    ) -> Result<TableValue, EhlError> {
        wheelrail_validate::positive("reference", reference)?;
        let v = self.evaluate(m, l, omega)?;
        let k = shift_elastic_reference(
            Complex {
                re: v.storage,
                im: v.loss,
            },
            self.settings.steady.grid.elastic_reference,
            reference,
        );
        Ok(TableValue {
            storage: k.re,
            loss: k.im,
            loss_factor: k.im / k.re,
            below_grid: v.below_grid,
        })
    }

    /// The mutual-approach coefficients at (M, L, Ω) at the table's elastic reference
    /// (`settings.steady.grid.elastic_reference`); see the module docs for the rule below the
    /// grid in M.
    ///
    /// # Errors
    /// [`EhlError::OutsideTable`] for L or Ω outside the grid or M above it;
    /// [`EhlError::InvalidValue`] for non-finite or non-positive M or Ω.
    pub fn evaluate(&self, m: f64, l: f64, omega: f64) -> Result<TableValue, EhlError> {
        wheelrail_validate::positive("moes_m", m)?;
        finite("moes_l", l)?;
        wheelrail_validate::positive("omega", omega)?;
        let g = &self.grid;
        let out = |coordinate, value, axis: &[f64]| EhlError::OutsideTable {
            coordinate,
            value,
            low: axis[0],
            high: axis[axis.len() - 1],
        };
        let (m_lo, m_hi) = (g.m[0], g.m[g.m.len() - 1]);
        if m > m_hi {
            return Err(out("M", m, &g.m));
        }
        if l < g.l[0] || l > g.l[g.l.len() - 1] {
            return Err(out("L", l, &g.l));
        }
        let (o_lo, o_hi) = (g.omega[0], g.omega[g.omega.len() - 1]);
        if omega < o_lo || omega > o_hi {
            return Err(out("Omega", omega, &g.omega));
        }
        let below = m < m_lo;
        let (m_eval, omega_eval, factor) = if below {
            (m_lo, omega * m_lo / m, (m / m_lo).powi(2))
        } else {
            (m, omega, 1.0)
        };
        let lm: Vec<f64> = g.m.iter().map(|v| v.ln()).collect();
        let lo: Vec<f64> = g.omega.iter().map(|v| v.ln()).collect();
        let wm = weights(&lm, m_eval.ln());
        let wl = weights(&g.l, l);
        let wo = weights(&lo, omega_eval.ln());
        let (nl, no) = (g.l.len(), g.omega.len());
        let (mut ls, mut lc) = (0.0, 0.0);
        for &(i, a) in &wm {
            for &(j, b) in &wl {
                let ab = a * b;
                let base = (i * nl + j) * no;
                for &(k, c) in &wo {
                    let w = ab * c;
                    let (ks, kl) = (
                        self.approach_storage[base + k],
                        self.approach_loss[base + k],
                    );
                    ls += w * ks.ln();
                    lc += w * (kl / ks / LOSS_FACTOR_SCALE).asinh();
                }
            }
        }
        let storage = factor * ls.exp();
        let loss_factor = LOSS_FACTOR_SCALE * lc.sinh();
        Ok(TableValue {
            storage,
            loss: storage * loss_factor,
            loss_factor,
            below_grid: below,
        })
    }
}

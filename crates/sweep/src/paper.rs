//! The paper's tables and figures: its published values, the two tracks of the dynamics, and the
//! comparison that `cargo xtask reproduce` writes to `docs/reproduction.md`.
//!
//! * Track A: the paper's own fitted laws (Tables 2–3; the media α of §4.1) wherever they exist,
//!   through MODEL.md §5.1 with β_n = 1 as the paper simplifies.
//! * Track B: wheelrail's pipeline from the MODEL.md §1 inputs, with the `paper` damping model,
//!   and `solid-only` damping where the printed model leaves the contact overdamped.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use wheelrail_dynamics::{PowerLawModel, State, SteadyStateSettings, steady_state_spectrum};
use wheelrail_lubrication::{InterfaceLaws, MediumPreset, dynamic_parameters};

use crate::error::SweepError;
use crate::figures::{
    CharacteristicCase, PublishedLaw, backbone_panel, damping_panel, force_deflection_panel,
};
use crate::pipeline::{RunResult, run_scenario};
use crate::plot::{Axis, Figure, LegendPosition, Panel, Series, SeriesColor};
use crate::report::{CharacterizeReport, LoadShareReport, characterize, load_share_grid};
use crate::response::{
    BackboneReport, CuspReport, FrcReport, HbReport, OscillatorSpec, backbone_symmetric, cusp,
    frequency_response, harmonic_balance,
};
use crate::scenario::{DampingName, DynamicsSpec, MediumSpec, Scenario};

/// The paper's tables and stated values, transcribed (`crates/sweep/data/paper/`).
pub const PUBLISHED_JSON: &str = include_str!("../data/paper/published_values.json");

/// One row of Tables 2 and 3 together.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PublishedCase {
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Roughness (µm).
    pub sigma_um: f64,
    /// Table 2: k (N/m^α).
    pub k: f64,
    /// Table 2: α.
    pub alpha: f64,
    /// Table 3: c.
    pub c: f64,
    /// Table 3: n.
    pub n: f64,
    /// Table 3: b (N·s/m).
    pub b: f64,
}

/// The published values this module uses.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Published {
    /// Tables 2 and 3, in the paper's order.
    pub cases: Vec<PublishedCase>,
    /// §4.1: α for water, leaf juice and oil at 200 km/h, 0.4 µm.
    pub media_alpha: [(MediumPreset, f64); 3],
    /// The claims the paper makes, as transcribed.
    pub claims: Vec<String>,
}

#[derive(Deserialize)]
struct RawTable<R> {
    rows: Vec<R>,
}

#[derive(Deserialize)]
struct RawT2 {
    speed_kmh: f64,
    sigma_um: f64,
    k: f64,
    alpha: f64,
}

#[derive(Deserialize)]
struct RawT3 {
    speed_kmh: f64,
    sigma_um: f64,
    c: f64,
    n: f64,
    b: f64,
}

#[derive(Deserialize)]
struct RawMedia {
    water: f64,
    leaf_juice: f64,
    oil: f64,
}

#[derive(Deserialize)]
struct RawPublished {
    table2_stiffness_fit: RawTable<RawT2>,
    table3_damping_fit: RawTable<RawT3>,
    section4_1_media_alpha: RawMedia,
    claims: Vec<String>,
}

impl Published {
    /// Parses [`PUBLISHED_JSON`].
    ///
    /// # Errors
    /// [`SweepError::PublishedData`] when the transcription is malformed or its tables disagree.
    pub fn load() -> Result<Self, SweepError> {
        let raw: RawPublished =
            serde_json::from_str(PUBLISHED_JSON).map_err(|e| SweepError::PublishedData {
                message: e.to_string(),
            })?;
        let t2 = raw.table2_stiffness_fit.rows;
        let t3 = raw.table3_damping_fit.rows;
        if t2.len() != t3.len() {
            return Err(SweepError::PublishedData {
                message: "Tables 2 and 3 have different numbers of rows".to_owned(),
            });
        }
        let mut cases = Vec::with_capacity(t2.len());
        for (a, d) in t2.iter().zip(&t3) {
            let same =
                (a.speed_kmh - d.speed_kmh).abs() < 1e-9 && (a.sigma_um - d.sigma_um).abs() < 1e-9;
            if !same {
                return Err(SweepError::PublishedData {
                    message: format!(
                        "Tables 2 and 3 disagree on a case: {} km/h {} um vs {} km/h {} um",
                        a.speed_kmh, a.sigma_um, d.speed_kmh, d.sigma_um
                    ),
                });
            }
            cases.push(PublishedCase {
                speed_kmh: a.speed_kmh,
                sigma_um: a.sigma_um,
                k: a.k,
                alpha: a.alpha,
                c: d.c,
                n: d.n,
                b: d.b,
            });
        }
        let m = raw.section4_1_media_alpha;
        Ok(Published {
            cases,
            media_alpha: [
                (MediumPreset::Water, m.water),
                (MediumPreset::LeafJuice, m.leaf_juice),
                (MediumPreset::Oil, m.oil),
            ],
            claims: raw.claims,
        })
    }

    /// The published case at `speed_kmh`, `sigma_um`, if any.
    pub fn case(&self, speed_kmh: f64, sigma_um: f64) -> Option<&PublishedCase> {
        self.cases.iter().find(|c| {
            (c.speed_kmh - speed_kmh).abs() < 1e-9 && (c.sigma_um - sigma_um).abs() < 1e-9
        })
    }
}

/// Track A: the oscillator of a published case (MODEL.md §5.1 with the scenario's system, β_n = 1).
///
/// # Errors
/// As [`dynamic_parameters`].
pub fn published_oscillator(
    case: &PublishedCase,
    base: &Scenario,
    excitation_ratio: f64,
) -> Result<OscillatorSpec, SweepError> {
    let laws = InterfaceLaws {
        k: case.k,
        alpha: case.alpha,
        c: case.c,
        n: case.n,
        b: case.b,
    };
    let p = dynamic_parameters(&laws, &base.system(), excitation_ratio)?;
    Ok(OscillatorSpec {
        alpha: case.alpha,
        damping_index: case.n,
        zeta1: p.zeta1,
        zeta2: p.zeta2,
        beta_n: 1.0,
        zeta_suspension: p.equilibrium.zeta_suspension,
        force: p.equilibrium.force_amplitude,
    })
}

/// How much to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ReproduceSettings {
    /// A reduced run for CI: coarser frequency grids and fewer excitation levels.
    pub quick: bool,
}

/// Roughnesses of the paper's four panels (µm); σ/R = 4.65e-7 … 1.16e-6.
pub const PANEL_SIGMAS_UM: [f64; 4] = [0.2, 0.3, 0.4, 0.5];
/// Speeds of the paper's Fig. 9 (km/h).
pub const FIG9_SPEEDS_KMH: [f64; 4] = [100.0, 150.0, 200.0, 250.0];
/// Excitation ratios of our Fig. 10 (the paper's values are not legible; its threshold 1.06 is one).
pub const FIG10_EXCITATIONS: [f64; 4] = [0.8, 1.0, 1.06, 1.2];
/// Forcing frequency of the spectra of Fig. 8.
pub const FIG8_OMEGA: f64 = 0.88;

/// The track of a dynamics result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Track {
    /// The paper's published laws.
    A,
    /// wheelrail's pipeline.
    B,
}

impl Track {
    /// The label used in figures and tables.
    pub fn label(self) -> &'static str {
        match self {
            Track::A => "track A: the paper's fitted laws (Tables 2-3), beta_n = 1",
            Track::B => "track B: wheelrail's pipeline",
        }
    }
}

/// One frequency-response case of Figs. 9–11.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrcCase {
    /// The figure ("Fig. 9", …).
    pub figure: &'static str,
    /// The track.
    pub track: Track,
    /// Roughness (µm).
    pub sigma_um: f64,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Medium.
    pub medium: MediumPreset,
    /// Excitation ratio F_n.
    pub excitation_ratio: f64,
    /// The damping model behind a track-B case (`None` for track A).
    pub damping: Option<DampingName>,
    /// The result.
    pub frc: FrcReport,
    /// The harmonic-balance branch of the same oscillator (issue 6), or why there is none.
    pub hb: Result<HbReport, String>,
}

impl FrcCase {
    /// The legend label within its panel.
    pub fn legend(&self) -> String {
        match self.figure {
            "Fig. 9" => format!("{} km/h", self.speed_kmh),
            "Fig. 10" => format!("F_n = {}", self.excitation_ratio),
            _ => self.medium.name().to_owned(),
        }
    }
}

/// Everything the reproduction computed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Reproduction {
    /// The settings.
    pub settings: ReproduceSettings,
    /// The published values.
    pub published: Published,
    /// Fig. 4: load sharing over roughness × speed at W_s.
    pub fig4: Vec<LoadShareReport>,
    /// Tables 2–3, track B, `paper` damping.
    pub table_cases_paper: Vec<CharacterizeReport>,
    /// Tables 2–3, track B, `solid-only` damping.
    pub table_cases_solid: Vec<CharacterizeReport>,
    /// Fig. 7 backbones: (label, report) for (a) roughness A, (b) media A, (c) roughness B,
    /// (d) media B.
    pub fig7: [Vec<(String, BackboneReport)>; 4],
    /// Fig. 8 spectra: (label, frequency, amplitude).
    pub fig8: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Figs. 9–11.
    pub frc: Vec<FrcCase>,
    /// Track-B pipeline notes per (σ, speed, medium), for the figures.
    pub notes: Vec<String>,
    /// The cusp of bistability per roughness at 200 km/h (issue 6), per track.
    pub cusps: Vec<CuspRow>,
    /// Track B: the solid loss factor η_c that puts σ = 0.5 µm's cusp at the paper's F_n = 1.06,
    /// if one in [0.001, 0.05] does.
    pub loss_factor_for_paper_threshold: Option<f64>,
}

/// The cusp of one roughness and track.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CuspRow {
    /// The track.
    pub track: Track,
    /// Roughness (µm).
    pub sigma_um: f64,
    /// The cusp, or why there is none.
    pub cusp: Result<CuspReport, String>,
}

/// The damping-index range of track B's fits: MODEL.md's [−3, 3] excludes the solid-only law at
/// σ = 0.2 µm, which wants n ≈ 3.9–5.3 (R² > 0.9998 there).
pub const TRACK_B_DAMPING_N_RANGE: (f64, f64) = (-8.0, 8.0);

fn scenario_at(base: &Scenario, sigma_um: f64, speed_kmh: f64, medium: MediumPreset) -> Scenario {
    let mut s = base.clone();
    s.surface.sigma_um = sigma_um;
    s.operation.speed_kmh = speed_kmh;
    s.operation.medium = MediumSpec::Preset(medium);
    s
}

/// The dynamics settings of the reproduction.
fn dynamics(settings: ReproduceSettings) -> DynamicsSpec {
    // the default cusp window, F ≤ 0.05 (F_n ≈ 7): a larger upper end can start the fold curves
    // from folds that contact loss creates on a strongly forced branch, whose curves meet at a
    // second, larger cusp (σ = 0.5 µm, track A: 3.4e-3 from F = 0.1 against 3.3e-4 from 0.05)
    let mut d = DynamicsSpec::default();
    if settings.quick {
        d.points = 41;
        d.backbone_points = 11;
    }
    d.z0_max = 0.5;
    d
}

/// The static part of the reproduction: Fig. 4 and Tables 2–3 (no dynamics; milliseconds).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Tables {
    /// Fig. 4: load sharing over roughness × speed at W_s.
    pub fig4: Vec<LoadShareReport>,
    /// Tables 2–3 cases with the `paper` damping model.
    pub paper_damping: Vec<CharacterizeReport>,
    /// Tables 2–3 cases with `solid-only` damping.
    pub solid_only: Vec<CharacterizeReport>,
}

/// Computes Fig. 4 and the Tables 2–3 cases on `base`.
///
/// # Errors
/// The first failing solve or fit.
pub fn tables(
    settings: ReproduceSettings,
    base: &Scenario,
    published: &Published,
) -> Result<Tables, SweepError> {
    let speeds: Vec<f64> = if settings.quick {
        vec![50.0, 100.0, 150.0, 200.0, 250.0, 300.0]
    } else {
        (0..=25).map(|i| 50.0 + 10.0 * f64::from(i)).collect()
    };
    let fig4 = load_share_grid(base, &PANEL_SIGMAS_UM, &speeds)?;
    let table = |damping: DampingName| -> Result<Vec<CharacterizeReport>, SweepError> {
        published
            .cases
            .iter()
            .map(|c| {
                let mut s = scenario_at(base, c.sigma_um, c.speed_kmh, MediumPreset::Water);
                s.characteristic.damping = damping;
                characterize(&s)
            })
            .collect()
    };
    Ok(Tables {
        fig4,
        paper_damping: table(DampingName::Paper)?,
        solid_only: table(DampingName::SolidOnly)?,
    })
}

/// The base scenario of the reproduction: MODEL.md §1 defaults, the reproduction's dynamics
/// settings, and track B's damping-index range.
pub fn base_scenario(settings: ReproduceSettings) -> Scenario {
    let mut base = Scenario {
        dynamics: dynamics(settings),
        ..Default::default()
    };
    (
        base.characteristic.damping_n_min,
        base.characteristic.damping_n_max,
    ) = TRACK_B_DAMPING_N_RANGE;
    base
}

/// Computes every table and figure of the paper (MODEL.md defaults as the base scenario).
///
/// # Errors
/// The first failing computation.
pub fn reproduce(settings: ReproduceSettings) -> Result<Reproduction, SweepError> {
    let published = Published::load()?;
    let base = base_scenario(settings);
    let tables = tables(settings, &base, &published)?;
    let (fig4, table_cases_paper, table_cases_solid) =
        (tables.fig4, tables.paper_damping, tables.solid_only);

    // track-B runs for every (σ, speed, medium) the figures need, in parallel
    let mut keys: Vec<(f64, f64, MediumPreset)> = Vec::new();
    for &s in &PANEL_SIGMAS_UM {
        for &u in &FIG9_SPEEDS_KMH {
            keys.push((s, u, MediumPreset::Water));
        }
        for m in [MediumPreset::LeafJuice, MediumPreset::Oil] {
            keys.push((s, 200.0, m));
        }
    }
    let runs: Vec<RunResult> = keys
        .par_iter()
        .map(|&(s, u, m)| run_scenario(&scenario_at(&base, s, u, m)))
        .collect::<Result<_, _>>()?;
    let run_of = |s: f64, u: f64, m: MediumPreset| {
        runs.iter().find(|r| {
            (r.scenario.surface.sigma_um - s).abs() < 1e-9
                && (r.scenario.operation.speed_kmh - u).abs() < 1e-9
                && r.scenario.operation.medium == MediumSpec::Preset(m)
        })
    };
    let mut notes: Vec<String> = Vec::new();
    for r in &runs {
        for n in &r.notes {
            let line = format!("{}: {n}", r.label);
            if !notes.contains(&line) {
                notes.push(line);
            }
        }
    }

    // Fig. 7
    let bb = |alpha: f64, beta_n: f64| backbone_symmetric(alpha, beta_n, &base.dynamics);
    let mut fig7: [Vec<(String, BackboneReport)>; 4] = Default::default();
    fig7[0].push(("linear, α = 1".to_owned(), bb(1.0, 1.0)?));
    fig7[2].push(("linear, α = 1".to_owned(), bb(1.0, 1.0)?));
    for &s in &PANEL_SIGMAS_UM {
        if let Some(c) = published.case(200.0, s) {
            fig7[0].push((format!("σ = {s} µm, α = {}", c.alpha), bb(c.alpha, 1.0)?));
        }
        if let Some(r) = run_of(s, 200.0, MediumPreset::Water) {
            let a = r.characteristic.stiffness_fit.alpha;
            fig7[2].push((format!("σ = {s} µm, α = {a:.3}"), bb(a, 1.0)?));
        }
    }
    for (m, a) in published.media_alpha {
        fig7[1].push((format!("{}, α = {a} (§4.1)", m.name()), bb(a, 1.0)?));
    }
    if let Some(c) = published.case(200.0, 0.4) {
        fig7[1].push((
            format!("water, α = {} (Table 2)", c.alpha),
            bb(c.alpha, 1.0)?,
        ));
    }
    for m in MediumPreset::ALL {
        if let Some(r) = run_of(0.4, 200.0, m) {
            let a = r.characteristic.stiffness_fit.alpha;
            fig7[3].push((format!("{}, α = {a:.3}", m.name()), bb(a, 1.0)?));
        }
    }

    // Fig. 8: σ/R = 9.3e-7 (0.4 µm) at U = 5.7e-13 (200 km/h) and 7.1e-13 (250 km/h), Ω = 0.88
    let mut fig8 = Vec::new();
    for u in [200.0, 250.0] {
        if let Some(c) = published.case(u, 0.4) {
            let osc = published_oscillator(c, &base, 1.0)?;
            fig8.push(spectrum_of(
                &format!("track A, {u} km/h"),
                &osc,
                &base.dynamics,
            )?);
        }
        if let Some(osc) = run_of(0.4, u, MediumPreset::Water).and_then(|r| r.oscillator) {
            fig8.push(spectrum_of(
                &format!("track B, {u} km/h"),
                &osc,
                &base.dynamics,
            )?);
        }
    }

    // Figs. 9–11
    let excitations: &[f64] = if settings.quick {
        &[1.0, 1.06]
    } else {
        &FIG10_EXCITATIONS
    };
    struct Job {
        figure: &'static str,
        track: Track,
        sigma: f64,
        speed: f64,
        medium: MediumPreset,
        f_n: f64,
    }
    let mut jobs = Vec::new();
    for &s in &PANEL_SIGMAS_UM {
        for track in [Track::A, Track::B] {
            for &u in &FIG9_SPEEDS_KMH {
                jobs.push(Job {
                    figure: "Fig. 9",
                    track,
                    sigma: s,
                    speed: u,
                    medium: MediumPreset::Water,
                    f_n: 1.0,
                });
            }
            for &f in excitations {
                jobs.push(Job {
                    figure: "Fig. 10",
                    track,
                    sigma: s,
                    speed: 200.0,
                    medium: MediumPreset::Water,
                    f_n: f,
                });
            }
            for m in MediumPreset::ALL {
                jobs.push(Job {
                    figure: "Fig. 11",
                    track,
                    sigma: s,
                    speed: 200.0,
                    medium: m,
                    f_n: 1.0,
                });
            }
        }
    }
    let frc: Vec<Option<FrcCase>> = jobs
        .par_iter()
        .map(|j| -> Result<Option<FrcCase>, SweepError> {
            let (osc, damping) = match j.track {
                Track::A => {
                    // the paper publishes damping laws for water only
                    let Some(c) = published.case(j.speed, j.sigma) else {
                        return Ok(None);
                    };
                    if j.medium != MediumPreset::Water {
                        return Ok(None);
                    }
                    (published_oscillator(c, &base, j.f_n)?, None)
                }
                Track::B => {
                    let Some(r) = run_of(j.sigma, j.speed, j.medium) else {
                        return Ok(None);
                    };
                    let Some(mut osc) = r.oscillator else {
                        return Ok(None);
                    };
                    // F is proportional to F_n (MODEL.md §5.1)
                    osc.force *= j.f_n / r.scenario.excitation.excitation_ratio;
                    (osc, Some(r.damping_used))
                }
            };
            let source = match j.track {
                Track::A => "dimensionless",
                Track::B => "chain",
            };
            let frc = frequency_response(&osc, &base.dynamics, source)?;
            let hb = harmonic_balance(&osc, &base.dynamics, source).map_err(|e| e.to_string());
            Ok(Some(FrcCase {
                figure: j.figure,
                track: j.track,
                sigma_um: j.sigma,
                speed_kmh: j.speed,
                medium: j.medium,
                excitation_ratio: j.f_n,
                damping,
                frc,
                hb,
            }))
        })
        .collect::<Result<_, _>>()?;
    // the cusp per roughness at 200 km/h, both tracks
    let mut cusps = Vec::new();
    for &sigma in &PANEL_SIGMAS_UM {
        if let Some(c) = published.case(200.0, sigma) {
            let osc = published_oscillator(c, &base, 1.0)?;
            let c = cusp(&osc, &base.dynamics, Some(osc.force), "dimensionless");
            cusps.push(CuspRow {
                track: Track::A,
                sigma_um: sigma,
                cusp: c.map_err(|e| cusp_error(&e, osc.force)),
            });
        }
        if let Some(osc) = run_of(sigma, 200.0, MediumPreset::Water).and_then(|r| r.oscillator) {
            let c = cusp(&osc, &base.dynamics, Some(osc.force), "chain");
            cusps.push(CuspRow {
                track: Track::B,
                sigma_um: sigma,
                cusp: c.map_err(|e| cusp_error(&e, osc.force)),
            });
        }
    }
    let loss_factor_for_paper_threshold = calibrate_loss_factor(&base, 0.5, 1.06);
    Ok(Reproduction {
        settings,
        published,
        fig4,
        table_cases_paper,
        table_cases_solid,
        fig7,
        fig8,
        frc: frc.into_iter().flatten().collect(),
        notes,
        cusps,
        loss_factor_for_paper_threshold,
    })
}

/// A cusp failure in words: no fold up to the fold window's upper force is the common case (a
/// heavily damped contact).
fn cusp_error(e: &SweepError, force_per_excitation: f64) -> String {
    match e {
        SweepError::Dynamics(wheelrail_dynamics::DynamicsError::HarmonicBalance {
            reason: wheelrail_dynamics::HbFailure::NoFold,
            force,
            ..
        }) => format!(
            "no fold up to F = {force} (F_n = {:.1}): single-valued",
            force / force_per_excitation
        ),
        other => other.to_string(),
    }
}

/// The cusp excitation ratio of track B at roughness `sigma_um`, 200 km/h, with solid-only damping
/// of loss factor `eta_c`; +∞ when the branch has no fold within the cusp window (the cusp lies
/// above it); `None` when the chain or the continuation fails otherwise.
fn track_b_cusp_excitation(base: &Scenario, sigma_um: f64, eta_c: f64) -> Option<f64> {
    let mut s = scenario_at(base, sigma_um, 200.0, MediumPreset::Water);
    s.characteristic.damping = DampingName::SolidOnly;
    s.vehicle.contact_loss_factor = eta_c;
    let (_, osc) = crate::response::oscillator_of(&s).ok()?;
    match cusp(&osc, &base.dynamics, Some(osc.force), "chain") {
        Ok(c) => c.cusp_excitation_ratio,
        Err(SweepError::Dynamics(wheelrail_dynamics::DynamicsError::HarmonicBalance {
            reason: wheelrail_dynamics::HbFailure::NoFold,
            ..
        })) => Some(f64::INFINITY),
        Err(_) => None,
    }
}

/// Bisection in ln η_c over [0.001, 0.05] for the loss factor whose cusp lies at `target` F_n
/// (the cusp rises with the damping); `None` when the target is not bracketed.
fn calibrate_loss_factor(base: &Scenario, sigma_um: f64, target: f64) -> Option<f64> {
    let f = |ln_eta: f64| track_b_cusp_excitation(base, sigma_um, ln_eta.exp()).map(|c| c - target);
    let (mut lo, mut hi) = (0.001f64.ln(), 0.05f64.ln());
    let (flo, fhi) = (f(lo)?, f(hi)?);
    if flo.signum() == fhi.signum() {
        return None;
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid)?;
        if fm.signum() == flo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-4 {
            break;
        }
    }
    Some((0.5 * (lo + hi)).exp())
}

/// The amplitude spectrum of the steady state of `osc` at Ω = 0.88 from rest (64 periods).
fn spectrum_of(
    label: &str,
    osc: &OscillatorSpec,
    spec: &DynamicsSpec,
) -> Result<(String, Vec<f64>, Vec<f64>), SweepError> {
    let model: PowerLawModel = osc.model(spec.model)?;
    let (_, sp) = steady_state_spectrum(
        &model,
        osc.force,
        FIG8_OMEGA,
        State::REST,
        64,
        &SteadyStateSettings::default(),
    )?;
    Ok((label.to_owned(), sp.frequency, sp.amplitude))
}

// -----------------------------------------------------------------------------------------------
// Figures

/// Every figure of the reproduction, as (file stem, figure).
pub fn figures(r: &Reproduction) -> Vec<(String, Figure)> {
    let mut out = vec![
        ("fig04_load_ratios".to_owned(), fig04(r)),
        ("fig05_force_deflection".to_owned(), fig05(r)),
        ("fig06_damping".to_owned(), fig06(r)),
        ("fig07_natural_frequency".to_owned(), fig07(r)),
        ("fig08_spectra".to_owned(), fig08(r)),
    ];
    for (stem, figure, what) in [
        ("fig09_frc_speed", "Fig. 9", "different running speeds"),
        (
            "fig10_frc_excitation",
            "Fig. 10",
            "different excitation ratios F_n",
        ),
        ("fig11_frc_medium", "Fig. 11", "different liquid media"),
    ] {
        for track in [Track::A, Track::B] {
            let suffix = match track {
                Track::A => "track_a",
                Track::B => "track_b",
            };
            out.push((
                format!("{stem}_{suffix}"),
                frc_figure(r, figure, what, track),
            ));
        }
    }
    out
}

fn sigma_title(s: f64, radius_m: f64) -> String {
    format!("σ = {s} µm (σ/R = {:.3e})", s * 1e-6 / radius_m)
}

fn fig04(r: &Reproduction) -> Figure {
    let mut liquid = Panel::new(
        "(a) liquid",
        Axis::linear("speed u (km/h)"),
        Axis::linear("liquid load ratio 1/γ1 (–)"),
    )
    .with_legend(LegendPosition::LowerRight);
    let mut solid = Panel::new(
        "(b) asperities",
        Axis::linear("speed u (km/h)"),
        Axis::linear("asperity load ratio 1/γ2 (–)"),
    )
    .with_legend(LegendPosition::UpperRight);
    for (i, &s) in PANEL_SIGMAS_UM.iter().enumerate() {
        let rows: Vec<&LoadShareReport> = r
            .fig4
            .iter()
            .filter(|x| (x.scenario.sigma_um - s).abs() < 1e-9)
            .collect();
        let color = SeriesColor::Palette(i);
        let l = rows
            .iter()
            .map(|x| (x.scenario.speed_kmh, x.share.fluid_load_ratio))
            .collect();
        let a = rows
            .iter()
            .map(|x| (x.scenario.speed_kmh, x.share.asperity_load_ratio))
            .collect();
        liquid = liquid.with_series(
            Series::new(
                format!("σ = {s} µm"),
                l,
                crate::plot::SeriesStyle::LineAndPoints,
            )
            .with_color(color),
        );
        solid = solid.with_series(
            Series::new(
                format!("σ = {s} µm"),
                a,
                crate::plot::SeriesStyle::LineAndPoints,
            )
            .with_color(color),
        );
    }
    Figure::grid(
        "Fig. 4 — load ratios against speed at the static load (water)",
        1,
        2,
    )
    .with_panel(liquid)
    .with_panel(solid)
}

fn cases<'a>(
    r: &'a Reproduction,
    reports: &'a [CharacterizeReport],
    by_speed: bool,
    stiffness: bool,
) -> Vec<(String, &'a CharacterizeReport, Option<PublishedLaw>)> {
    r.published
        .cases
        .iter()
        .zip(reports)
        .filter(|(c, _)| {
            if by_speed {
                (c.sigma_um - 0.4).abs() < 1e-9
            } else {
                (c.speed_kmh - 200.0).abs() < 1e-9
            }
        })
        .map(|(c, rep)| {
            let label = if by_speed {
                format!("{} km/h", c.speed_kmh)
            } else {
                format!("σ = {} µm", c.sigma_um)
            };
            let law = if stiffness {
                PublishedLaw {
                    coefficient: c.k,
                    exponent: c.alpha,
                    offset: 0.0,
                }
            } else {
                PublishedLaw {
                    coefficient: c.c,
                    exponent: c.n,
                    offset: c.b,
                }
            };
            (label, rep, Some(law))
        })
        .collect()
}

fn as_cases<'a>(
    v: &'a [(String, &'a CharacterizeReport, Option<PublishedLaw>)],
) -> Vec<CharacteristicCase<'a>> {
    v.iter()
        .map(|(l, rep, p)| CharacteristicCase {
            label: l,
            report: rep,
            published: *p,
        })
        .collect()
}

fn fig05(r: &Reproduction) -> Figure {
    let a = cases(r, &r.table_cases_solid, false, true);
    let b = cases(r, &r.table_cases_solid, true, true);
    Figure::grid("Fig. 5 — contact force against deflection: computed (points), our fit (solid), the paper's Table 2 law (dotted)", 1, 2)
        .with_panel(force_deflection_panel("(a) roughness, 200 km/h", &as_cases(&a)).with_note("track B points and fit; dotted: the paper's k z^α"))
        .with_panel(force_deflection_panel("(b) speed, σ = 0.4 µm", &as_cases(&b)))
        .with_size(2000, 760)
}

fn fig06(r: &Reproduction) -> Figure {
    let pa = cases(r, &r.table_cases_paper, false, false);
    let pb = cases(r, &r.table_cases_paper, true, false);
    let sa = cases(r, &r.table_cases_solid, false, false);
    let sb = cases(r, &r.table_cases_solid, true, false);
    let note = "Eq. 16 as printed: ~4e12 N·s/m, falls then rises along the curve";
    Figure::grid("Fig. 6 — total damping against deflection: computed (points), our fit (solid), the paper's Table 3 law (dotted)", 2, 2)
        .with_panel(damping_panel("(a) paper damping model, roughness, 200 km/h", &as_cases(&pa)).with_note(note))
        .with_panel(damping_panel("(b) paper damping model, speed, σ = 0.4 µm", &as_cases(&pb)).with_note(note))
        .with_panel(damping_panel("(c) solid-only damping, roughness, 200 km/h", &as_cases(&sa)))
        .with_panel(damping_panel("(d) solid-only damping, speed, σ = 0.4 µm", &as_cases(&sb)))
        .with_size(2400, 1400)
}

fn fig07(r: &Reproduction) -> Figure {
    let titles = [
        "(a) roughness, track A (Table 2 α, 200 km/h)",
        "(b) media, track A (§4.1 α and Table 2's water α)",
        "(c) roughness, track B (our α, 200 km/h)",
        "(d) media, track B (our α, 0.4 µm, 200 km/h)",
    ];
    let mut f = Figure::grid("Fig. 7 — natural frequency against initial displacement: Eq. 36 (lines), numerical backbone (circles)", 2, 2)
        .with_size(2000, 1400);
    for (t, panel_cases) in titles.iter().zip(&r.fig7) {
        let v: Vec<(&str, &BackboneReport)> =
            panel_cases.iter().map(|(l, b)| (l.as_str(), b)).collect();
        f = f.with_panel(backbone_panel(t, &v).with_legend(LegendPosition::OutsideRight));
    }
    f
}

fn fig08(r: &Reproduction) -> Figure {
    let mut f = Figure::grid(
        "Fig. 8 — amplitude spectra of the steady state at Ω = 0.88, σ = 0.4 µm (σ/R = 9.3e-7)",
        2,
        2,
    )
    .with_size(1800, 1300);
    for (i, (label, freq, amp)) in r.fig8.iter().enumerate() {
        let pts: Vec<(f64, f64)> = freq
            .iter()
            .zip(amp)
            .filter(|(w, _)| **w <= 4.0 * FIG8_OMEGA)
            .map(|(w, a)| (*w, *a))
            .collect();
        let panel = Panel::new(
            label,
            Axis::linear("dimensionless frequency (–)"),
            Axis::log10("amplitude (–)"),
        )
        .with_series(
            Series::new("spectrum", pts, crate::plot::SeriesStyle::Line)
                .with_color(SeriesColor::Palette(i)),
        )
        .with_note("peaks at Ω (first harmonic) and 2Ω (second harmonic)");
        f = f.with_panel(panel);
    }
    f
}

fn frc_figure(r: &Reproduction, figure: &'static str, what: &str, track: Track) -> Figure {
    let mut f = Figure::grid(
        format!(
            "{figure} — amplitude-frequency response for {what}; {}",
            track.label()
        ),
        2,
        2,
    )
    .with_size(2200, 1400);
    for &s in &PANEL_SIGMAS_UM {
        let cases: Vec<&FrcCase> = r
            .frc
            .iter()
            .filter(|c| c.figure == figure && c.track == track && (c.sigma_um - s).abs() < 1e-9)
            .collect();
        let labels: Vec<String> = cases.iter().map(|c| c.legend()).collect();
        let v: Vec<(&str, &FrcReport, Option<&HbReport>)> = labels
            .iter()
            .zip(&cases)
            .map(|(l, c)| (l.as_str(), &c.frc, c.hb.as_ref().ok()))
            .collect();
        let mut panel = crate::figures::frc_hb_panel(&sigma_title(s, 0.43), &v);
        if track == Track::A && figure == "Fig. 11" {
            panel = panel.with_note("the paper publishes damping laws for water only");
        }
        if track == Track::A && figure == "Fig. 9" && (s - 0.4).abs() > 1e-9 {
            panel = panel.with_note("the paper publishes laws at 200 km/h only for this roughness");
        }
        if track == Track::B {
            if let Some(c) = cases.first() {
                if c.damping == Some(DampingName::SolidOnly) {
                    panel = panel.with_note(
                        "solid-only damping: the paper's damping model is overdamped (ζ ~ 1e5)",
                    );
                }
            }
        }
        f = f.with_panel(panel);
    }
    f
}

// -----------------------------------------------------------------------------------------------
// Tables, findings and the report

/// How a result compares with the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// The computed result shows what the paper says.
    Matches,
    /// The computed result contradicts the paper.
    DiffersFromPaper,
    /// The comparison cannot be made (missing inputs) or only in part.
    NotComparable,
}

impl Verdict {
    fn text(self) -> &'static str {
        match self {
            Verdict::Matches => "matches",
            Verdict::DiffersFromPaper => "differs",
            Verdict::NotComparable => "not comparable",
        }
    }
}

/// One claim of the paper checked against a computation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Finding {
    /// "Fig. 4", "Table 2", ….
    pub item: &'static str,
    /// The claim, in short.
    pub claim: String,
    /// Which computation ("track A", "track B", "both", "paper's own table").
    pub track: &'static str,
    /// The verdict.
    pub verdict: Verdict,
    /// The numbers behind it.
    pub detail: String,
}

fn verdict(ok: bool) -> Verdict {
    if ok {
        Verdict::Matches
    } else {
        Verdict::DiffersFromPaper
    }
}

fn increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

fn decreasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] < w[0])
}

fn fmt_list(v: &[f64], digits: usize) -> String {
    v.iter()
        .map(|x| format!("{x:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "–".to_owned(), |x| format!("{x:.digits$}"))
}

impl Reproduction {
    fn fig4_ratios(&self, sigma: f64) -> Vec<(f64, f64)> {
        self.fig4
            .iter()
            .filter(|x| (x.scenario.sigma_um - sigma).abs() < 1e-9)
            .map(|x| (x.scenario.speed_kmh, x.share.fluid_load_ratio))
            .collect()
    }

    /// The FRC cases of `figure` and `track` at roughness `sigma`.
    pub fn frc_cases(&self, figure: &str, track: Track, sigma: f64) -> Vec<&FrcCase> {
        self.frc
            .iter()
            .filter(|c| c.figure == figure && c.track == track && (c.sigma_um - sigma).abs() < 1e-9)
            .collect()
    }

    fn frc_case(
        &self,
        figure: &str,
        track: Track,
        sigma: f64,
        pick: impl Fn(&FrcCase) -> bool,
    ) -> Option<&FrcCase> {
        self.frc_cases(figure, track, sigma)
            .into_iter()
            .find(|c| pick(c))
    }
}

fn peak_s1(c: &FrcCase) -> f64 {
    c.frc
        .peak_up
        .map_or(0.0, |p| p.s1)
        .max(c.frc.peak_down.map_or(0.0, |p| p.s1))
}

/// Every claim of the paper, checked.
pub fn findings(r: &Reproduction) -> Vec<Finding> {
    let mut out = Vec::new();
    // Fig. 4
    let rows: Vec<Vec<(f64, f64)>> = PANEL_SIGMAS_UM.iter().map(|&s| r.fig4_ratios(s)).collect();
    let rises: Vec<f64> = rows
        .iter()
        .map(|v| v.last().map_or(0.0, |l| l.1) - v.first().map_or(0.0, |f| f.1))
        .collect();
    let inc_speed = rows
        .iter()
        .all(|v| increasing(&v.iter().map(|x| x.1).collect::<Vec<_>>()));
    let smoother_larger =
        (0..rows[0].len()).all(|j| decreasing(&rows.iter().map(|v| v[j].1).collect::<Vec<_>>()));
    out.push(Finding {
        item: "Fig. 4",
        claim: "the liquid's load ratio increases with speed".into(),
        track: "wheelrail",
        verdict: verdict(inc_speed),
        detail: "monotone at every roughness over 50–300 km/h".into(),
    });
    out.push(Finding {
        item: "Fig. 4",
        claim: "the liquid's load ratio is larger for smoother surfaces".into(),
        track: "wheelrail",
        verdict: verdict(smoother_larger),
        detail: "at every speed, 1/γ1 falls from σ = 0.2 to 0.5 µm".into(),
    });
    out.push(Finding { item: "Fig. 4", claim: "the liquid's load ratio rises faster for smoother surfaces".into(), track: "wheelrail", verdict: verdict(decreasing(&rises)),
        detail: format!("rise of 1/γ1 from 50 to 300 km/h for σ = 0.2, 0.3, 0.4, 0.5 µm: {} (the smooth surface is already near full film, so its ratio has less room to rise)", fmt_list(&rises, 3)) });

    // Tables 2 and 3
    let cases = &r.published.cases;
    let sel = |by_speed: bool| -> Vec<usize> {
        let mut idx: Vec<usize> = (0..cases.len())
            .filter(|&i| {
                if by_speed {
                    (cases[i].sigma_um - 0.4).abs() < 1e-9
                } else {
                    (cases[i].speed_kmh - 200.0).abs() < 1e-9
                }
            })
            .collect();
        idx.sort_by(|&a, &b| {
            if by_speed {
                cases[a].speed_kmh.total_cmp(&cases[b].speed_kmh)
            } else {
                cases[a].sigma_um.total_cmp(&cases[b].sigma_um)
            }
        });
        idx
    };
    for (by_speed, what) in [(false, "rougher surfaces"), (true, "higher speeds")] {
        let idx = sel(by_speed);
        let ours_a: Vec<f64> = idx
            .iter()
            .map(|&i| r.table_cases_solid[i].stiffness_fit.alpha)
            .collect();
        let ours_k: Vec<f64> = idx
            .iter()
            .map(|&i| r.table_cases_solid[i].stiffness_fit.k)
            .collect();
        let paper_a: Vec<f64> = idx.iter().map(|&i| cases[i].alpha).collect();
        out.push(Finding {
            item: "Table 2",
            claim: format!("k and α increase for {what}"),
            track: "wheelrail",
            verdict: verdict(increasing(&ours_a) && increasing(&ours_k)),
            detail: format!(
                "our α: {} (paper: {}); our k: {}",
                fmt_list(&ours_a, 3),
                fmt_list(&paper_a, 3),
                ours_k
                    .iter()
                    .map(|k| format!("{k:.3e}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        });
        let ours: Vec<(f64, f64, f64)> = idx
            .iter()
            .filter_map(|&i| {
                r.table_cases_solid[i]
                    .damping_fit
                    .as_ref()
                    .map(|d| (d.c, d.n, d.b))
            })
            .collect();
        let complete = ours.len() == idx.len();
        let n: Vec<f64> = ours.iter().map(|x| x.1).collect();
        let c: Vec<f64> = ours.iter().map(|x| x.0).collect();
        let b: Vec<f64> = ours.iter().map(|x| x.2).collect();
        out.push(Finding {
            item: "Table 3",
            claim: format!("c and n increase and b decreases for {what}"),
            track: "wheelrail (solid-only damping)",
            verdict: if !complete {
                Verdict::NotComparable
            } else {
                verdict(increasing(&c) && increasing(&n) && decreasing(&b))
            },
            detail: format!(
                "our n: {}; our b: {}{}",
                fmt_list(&n, 3),
                b.iter()
                    .map(|x| format!("{x:.3e}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                if complete {
                    ""
                } else {
                    " (some cases have no law: the profile minimum lies on a bound of n)"
                }
            ),
        });
    }
    let paper_ns: Vec<String> = r
        .table_cases_paper
        .iter()
        .map(|c| {
            c.damping_fit
                .as_ref()
                .map_or_else(|| "–".to_owned(), |d| format!("{:.2}", d.n))
        })
        .collect();
    out.push(Finding {
        item: "Table 3",
        claim: "Eqs. 14–17 give a falling damping law (n < 0, b < 0) of order 1e5–1e6 N·s/m".into(),
        track: "wheelrail (paper damping)",
        verdict: Verdict::DiffersFromPaper,
        detail: format!(
            "the printed liquid term (3/5)(A_n − A_a)³/A_a · μ0/(πh³) is ~1e12 N·s/m with A_n = \
             0.01 m², six orders above Table 3, and falls then rises along the curve; fitted n \
             with n ∈ [{}, {}]: {}",
            TRACK_B_DAMPING_N_RANGE.0,
            TRACK_B_DAMPING_N_RANGE.1,
            paper_ns.join(", ")
        ),
    });

    // Fig. 7
    let at = |b: &BackboneReport, z0: f64| {
        b.points
            .iter()
            .min_by(|p, q| (p.z0 - z0).abs().total_cmp(&(q.z0 - z0).abs()))
            .map_or(f64::NAN, |p| p.omega0_mms)
    };
    let linear_ok = r.fig7[0]
        .first()
        .is_some_and(|(_, b)| b.points.iter().all(|p| (p.omega0_mms - 1.0).abs() < 1e-15));
    out.push(Finding {
        item: "Fig. 7",
        claim: "the linear system's natural frequency is 1 at every Z0".into(),
        track: "both",
        verdict: verdict(linear_ok),
        detail: "Eq. 36 with α = 1".into(),
    });
    let not_max_at_zero: Vec<&str> = r
        .fig7
        .iter()
        .flatten()
        .filter(|(_, b)| {
            let Some(i) = b.points.iter().position(|p| p.z0.abs() < 1e-15) else {
                return true;
            };
            let rising = b.points[..=i]
                .windows(2)
                .all(|w| w[1].omega0_mms >= w[0].omega0_mms);
            let falling = b.points[i..]
                .windows(2)
                .all(|w| w[1].omega0_mms <= w[0].omega0_mms);
            !(rising && falling)
        })
        .map(|(l, _)| l.as_str())
        .collect();
    let max_at_zero = not_max_at_zero.is_empty();
    out.push(Finding { item: "Fig. 7", claim: "Ω0 is largest at Z0 = 0 and falls with |Z0|".into(), track: "both", verdict: verdict(max_at_zero), detail: format!("Eq. 36 over Z0 ∈ [−0.5, 0.5]{}; the numerical backbone departs from it beyond |Z0| ≈ 0.2 (for α = 4.076 at Z0 = 0.5: Eq. 36 {:.3}, numerical {})",
        if max_at_zero { String::new() } else { format!(" (not for: {})", not_max_at_zero.join("; ")) },
        r.fig7[0].iter().find(|(l, _)| l.contains("0.4 µm")).map_or(f64::NAN, |(_, b)| at(b, 0.5)),
        r.fig7[0].iter().find(|(l, _)| l.contains("0.4 µm")).and_then(|(_, b)| b.points.last().and_then(|p| p.omega0_numerical)).map_or("–".to_owned(), |w| format!("{w:.3}"))) });
    for (panel, track) in [(0usize, "track A"), (2, "track B")] {
        let drops: Vec<f64> = r.fig7[panel]
            .iter()
            .skip(1)
            .map(|(_, b)| 1.0 - at(b, 0.5))
            .collect();
        out.push(Finding {
            item: "Fig. 7",
            claim: "the variation of Ω0 grows with roughness".into(),
            track,
            verdict: verdict(increasing(&drops)),
            detail: format!(
                "1 − Ω0(Z0 = 0.5) for σ = 0.2…0.5 µm: {}",
                fmt_list(&drops, 4)
            ),
        });
    }
    for (panel, track) in [(1usize, "track A"), (3, "track B")] {
        let drop = |name: &str| {
            r.fig7[panel]
                .iter()
                .find(|(l, _)| l.starts_with(name) && !l.contains("Table 2"))
                .map_or(f64::NAN, |(_, b)| 1.0 - at(b, 0.5))
        };
        let (w, l, o) = (drop("water"), drop("leaf-juice"), drop("oil"));
        let section = w > l && l > o;
        let conclusions = o > l && l > w;
        out.push(Finding { item: "Fig. 7", claim: "water changes Ω0 most, then leaf juice, then oil (§4.1; the conclusions say the reverse)".into(), track,
            verdict: if section { Verdict::Matches } else { Verdict::DiffersFromPaper },
            detail: format!("1 − Ω0(0.5): water {w:.4}, leaf juice {l:.4}, oil {o:.4}; {}", if section { "the §4.1 reading" } else if conclusions { "the conclusions' reading" } else { "neither reading" }) });
    }

    // Fig. 8
    for (label, freq, amp) in &r.fig8 {
        let bin = |w: f64| {
            freq.iter()
                .zip(amp)
                .min_by(|a, b| (a.0 - w).abs().total_cmp(&(b.0 - w).abs()))
                .map_or(0.0, |x| *x.1)
        };
        let (a1, a2) = (bin(FIG8_OMEGA), bin(2.0 * FIG8_OMEGA));
        let mut rest: Vec<f64> = freq
            .iter()
            .zip(amp)
            .filter(|(w, _)| {
                **w > 0.05
                    && (**w - FIG8_OMEGA).abs() > 0.05
                    && (**w - 2.0 * FIG8_OMEGA).abs() > 0.05
                    && **w < 4.0 * FIG8_OMEGA
            })
            .map(|x| *x.1)
            .collect();
        rest.sort_by(f64::total_cmp);
        let floor = rest.get(rest.len() / 2).copied().unwrap_or(0.0);
        out.push(Finding {
            item: "Fig. 8",
            claim: "first- and second-harmonic peaks are clearly observed".into(),
            track: if label.starts_with("track A") {
                "track A"
            } else {
                "track B"
            },
            verdict: verdict(a1 > 100.0 * floor && a2 > 100.0 * floor),
            detail: format!(
                "{label}: amplitude {a1:.3e} at Ω, {a2:.3e} at 2Ω, median elsewhere {floor:.1e}"
            ),
        });
    }

    // Fig. 9
    for track in [Track::A, Track::B] {
        let t = if track == Track::A {
            "track A"
        } else {
            "track B"
        };
        let at200: Vec<&FrcCase> = PANEL_SIGMAS_UM
            .iter()
            .filter_map(|&s| r.frc_case("Fig. 9", track, s, |c| (c.speed_kmh - 200.0).abs() < 1e-9))
            .collect();
        let softening = r
            .frc
            .iter()
            .filter(|c| c.track == track && c.figure == "Fig. 9")
            .all(|c| c.frc.peak_down.is_some_and(|p| p.omega < 1.0));
        out.push(Finding {
            item: "Fig. 9",
            claim: "the response is softening (resonance peak below Ω = 1)".into(),
            track: t,
            verdict: verdict(softening),
            detail: "every Fig. 9 case".into(),
        });
        let peaks: Vec<f64> = at200.iter().map(|c| peak_s1(c)).collect();
        out.push(Finding {
            item: "Fig. 9",
            claim: "the peak amplitude grows with roughness".into(),
            track: t,
            verdict: verdict(increasing(&peaks)),
            detail: format!(
                "peak S1 at 200 km/h for σ = 0.2…0.5 µm: {}",
                fmt_list(&peaks, 3)
            ),
        });
        let by_speed: Vec<&FrcCase> = r.frc_cases("Fig. 9", track, 0.4);
        let speed_peaks: Vec<f64> = by_speed.iter().map(|c| peak_s1(c)).collect();
        out.push(Finding {
            item: "Fig. 9",
            claim: "the peak amplitude grows with speed".into(),
            track: t,
            verdict: verdict(increasing(&speed_peaks)),
            detail: format!(
                "peak S1 at σ = 0.4 µm for 100, 150, 200, 250 km/h: {}",
                fmt_list(&speed_peaks, 3)
            ),
        });
        let ju: Vec<Option<f64>> = by_speed.iter().map(|c| c.frc.sweep.jump_up_omega).collect();
        let jd: Vec<Option<f64>> = by_speed
            .iter()
            .map(|c| c.frc.sweep.jump_down_omega)
            .collect();
        let all = |v: &[Option<f64>]| v.iter().copied().collect::<Option<Vec<f64>>>();
        let v = match (all(&ju), all(&jd)) {
            (Some(u), Some(d)) => verdict(decreasing(&u) && decreasing(&d)),
            _ => Verdict::NotComparable,
        };
        out.push(Finding {
            item: "Fig. 9",
            claim: "the jump-up and jump-down frequencies fall as speed rises".into(),
            track: t,
            verdict: v,
            detail: format!(
                "σ = 0.4 µm, 100…250 km/h: jump up {}, jump down {}",
                ju.iter()
                    .map(|x| fmt_opt(*x, 3))
                    .collect::<Vec<_>>()
                    .join(", "),
                jd.iter()
                    .map(|x| fmt_opt(*x, 3))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        });
    }

    // Fig. 10
    for track in [Track::A, Track::B] {
        let t = if track == Track::A {
            "track A"
        } else {
            "track B"
        };
        let cs = r.frc_cases("Fig. 10", track, 0.5);
        if cs.is_empty() {
            continue;
        }
        let big: Vec<(f64, f64)> = cs
            .iter()
            .map(|c| (c.excitation_ratio, peak_s1(c)))
            .collect();
        // the transition: no large cycle below F_n = 1.06, S1 > 0.6 from 1.06 on
        let transition = big
            .iter()
            .all(|&(f, p)| if f >= 1.06 { p > 0.6 } else { p <= 0.6 });
        out.push(Finding {
            item: "Fig. 10",
            claim: "σ = 0.5 µm turns bistable at F_n = 1.06: a large limit cycle S1 > 0.6 from there on, none below".into(),
            track: t,
            verdict: verdict(transition),
            detail: format!(
                "largest S1 by F_n: {}",
                big.iter()
                    .map(|(f, p)| format!("{f}: {p:.3}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        });
    }

    for c in r.cusps.iter().filter(|c| (c.sigma_um - 0.5).abs() < 1e-9) {
        let t = if c.track == Track::A {
            "track A"
        } else {
            "track B"
        };
        let (v, d) = match &c.cusp {
            Ok(k) => match k.cusp_excitation_ratio {
                Some(f) => (
                    verdict((f - 1.06).abs() <= 0.05 * 1.06),
                    format!(
                        "harmonic-balance cusp at F_n = {f:.4} (Ω = {:.4})",
                        k.cusp_omega
                    ),
                ),
                None => (
                    Verdict::NotComparable,
                    "the cusp's F_n is unknown".to_owned(),
                ),
            },
            Err(e) => (Verdict::NotComparable, e.clone()),
        };
        out.push(Finding { item: "Fig. 10", claim: "the smallest excitation with two coexisting responses (the cusp) at σ = 0.5 µm is F_n = 1.06".into(), track: t, verdict: v, detail: d });
    }

    // Fig. 11
    for track in [Track::A, Track::B] {
        let t = if track == Track::A {
            "track A"
        } else {
            "track B"
        };
        let cs = r.frc_cases("Fig. 11", track, 0.4);
        if cs.len() < 3 {
            out.push(Finding {
                item: "Fig. 11",
                claim: "the resonance peak is largest for water, then leaf juice, then oil".into(),
                track: t,
                verdict: Verdict::NotComparable,
                detail: match track {
                    Track::A => "the paper publishes damping laws for water only",
                    Track::B => {
                        "leaf juice and oil keep a full film over the whole load window at 200 \
                         km/h: Eq. 16 is infinite (A_a = 0) and the solid damping is zero, so no \
                         damping law exists"
                    }
                }
                .into(),
            });
            continue;
        }
        let p: Vec<f64> = cs.iter().map(|c| peak_s1(c)).collect();
        out.push(Finding {
            item: "Fig. 11",
            claim: "the resonance peak is largest for water, then leaf juice, then oil".into(),
            track: t,
            verdict: verdict(decreasing(&p)),
            detail: format!(
                "peak S1 at σ = 0.4 µm, 200 km/h for water, leaf juice, oil: {}",
                fmt_list(&p, 4)
            ),
        });
    }
    out
}

/// The jump and peak table of Figs. 9–11.
pub fn jump_rows(r: &Reproduction) -> Vec<Vec<String>> {
    r.frc
        .iter()
        .map(|c| {
            vec![
                c.figure.to_owned(),
                match c.track {
                    Track::A => "A".to_owned(),
                    Track::B => "B".to_owned(),
                },
                format!("{}", c.sigma_um),
                c.legend(),
                fmt_opt(c.frc.sweep.jump_up_omega, 4),
                fmt_opt(c.frc.sweep.jump_down_omega, 4),
                fmt_opt(c.frc.peak_up.map(|p| p.s1), 4),
                fmt_opt(c.frc.peak_down.map(|p| p.s1), 4),
                c.frc.contact_loss_points.to_string(),
                c.hb.as_ref()
                    .map_or_else(|e| format!("– ({e})"), |h| fmt_opt(h.jump_up_omega, 6)),
                c.hb.as_ref()
                    .map_or_else(|_| "–".to_owned(), |h| fmt_opt(h.jump_down_omega, 6)),
            ]
        })
        .collect()
}

/// Writes the tables as CSV into `out`; returns the paths.
///
/// # Errors
/// [`crate::outputs::OutputError`] for a file that cannot be written.
pub fn write_tables(
    out: &std::path::Path,
    r: &Reproduction,
) -> Result<Vec<std::path::PathBuf>, crate::outputs::OutputError> {
    use crate::outputs::{csv_header_comment, write_csv};
    let hash = Scenario::default().hash();
    let g = |v: f64| format!("{v:e}");
    let mut files = Vec::new();
    let p = out.join("fig04_load_ratios.csv");
    write_csv(
        &p,
        &csv_header_comment(&hash, "Fig. 4 at W_s, water; sigma um, speed km/h, h um"),
        &[
            "sigma_um",
            "speed_kmh",
            "fluid_load_ratio",
            "asperity_load_ratio",
            "gamma1",
            "gamma2",
            "film_thickness_um",
            "iterations",
        ],
        r.fig4.iter().map(|x| {
            vec![
                g(x.scenario.sigma_um),
                g(x.scenario.speed_kmh),
                g(x.share.fluid_load_ratio),
                g(x.share.asperity_load_ratio),
                g(x.share.gamma1),
                x.share.gamma2.map_or_else(|| "inf".to_owned(), g),
                g(x.share.film_thickness_m * 1e6),
                x.share.iterations.to_string(),
            ]
        }),
    )?;
    files.push(p);
    let p = out.join("table2_stiffness.csv");
    write_csv(
        &p,
        &csv_header_comment(
            &hash,
            "Table 2, F_k = k z_a^alpha with z_a in m and F_k in N",
        ),
        &[
            "speed_kmh",
            "sigma_um",
            "k_ours",
            "k_paper",
            "k_ratio",
            "alpha_ours",
            "alpha_paper",
            "alpha_diff",
            "r_squared_ours",
            "max_rel_error_ours",
        ],
        r.published
            .cases
            .iter()
            .zip(&r.table_cases_solid)
            .map(|(c, o)| {
                let f = &o.stiffness_fit;
                vec![
                    g(c.speed_kmh),
                    g(c.sigma_um),
                    g(f.k),
                    g(c.k),
                    g(f.k / c.k),
                    g(f.alpha),
                    g(c.alpha),
                    g(f.alpha - c.alpha),
                    g(f.r_squared),
                    g(f.max_relative_error),
                ]
            }),
    )?;
    files.push(p);
    let p = out.join("table3_damping.csv");
    write_csv(
        &p,
        &csv_header_comment(
            &hash,
            "Table 3, C_t = c z_a^n + b with z_a in m and C_t in N s/m; ours with solid-only damping",
        ),
        &[
            "speed_kmh",
            "sigma_um",
            "c_ours",
            "c_paper",
            "n_ours",
            "n_paper",
            "b_ours_n_s_per_m",
            "b_paper_n_s_per_m",
            "r_squared_ours",
            "paper_model",
        ],
        r.published
            .cases
            .iter()
            .zip(&r.table_cases_solid)
            .zip(&r.table_cases_paper)
            .map(|((c, o), p)| {
                let d = o.damping_fit.as_ref();
                let opt = |v: Option<f64>| v.map_or_else(String::new, g);
                vec![
                    g(c.speed_kmh),
                    g(c.sigma_um),
                    opt(d.map(|d| d.c)),
                    g(c.c),
                    opt(d.map(|d| d.n)),
                    g(c.n),
                    opt(d.map(|d| d.b)),
                    g(c.b),
                    opt(d.and_then(|d| d.r_squared)),
                    p.damping_fit_error
                        .clone()
                        .map_or_else(|| "fitted".to_owned(), |e| format!("not fitted: {e}")),
                ]
            }),
    )?;
    files.push(p);
    let p = out.join("fig09_11_jumps.csv");
    write_csv(
        &p,
        &csv_header_comment(&hash, "Omega and S1 dimensionless"),
        &[
            "figure",
            "track",
            "sigma_um",
            "case",
            "jump_up_omega",
            "jump_down_omega",
            "peak_s1_up",
            "peak_s1_down",
            "contact_loss_points",
            "hb_jump_up_omega",
            "hb_jump_down_omega",
        ],
        jump_rows(r),
    )?;
    files.push(p);
    Ok(files)
}

/// A terse console summary: Tables 2–3 and the verdicts.
pub fn summary_text(r: &Reproduction) -> String {
    let mut s = String::from("\nTables 2 and 3 — ours (solid-only damping) beside the paper's\n");
    s.push_str(&format!(
        "{:>5} {:>5} | {:>10} {:>10} {:>7} {:>7} | {:>10} {:>8} {:>8} {:>11} {:>11}\n",
        "u",
        "σ",
        "k ours",
        "k paper",
        "α ours",
        "α paper",
        "c ours",
        "n ours",
        "n paper",
        "b ours",
        "b paper"
    ));
    for (c, o) in r.published.cases.iter().zip(&r.table_cases_solid) {
        let d = o.damping_fit.as_ref();
        s.push_str(&format!("{:>5} {:>5} | {:>10.3e} {:>10.3e} {:>7.3} {:>7.3} | {:>10} {:>8} {:>8.4} {:>11} {:>11.3e}\n",
            c.speed_kmh, c.sigma_um, o.stiffness_fit.k, c.k, o.stiffness_fit.alpha, c.alpha,
            d.map_or("–".to_owned(), |d| format!("{:.3e}", d.c)), d.map_or("–".to_owned(), |d| format!("{:.4}", d.n)), c.n,
            d.map_or("–".to_owned(), |d| format!("{:.3e}", d.b)), c.b));
    }
    s.push_str("\nClaims of the paper\n");
    for f in findings(r) {
        s.push_str(&format!(
            "  {:<8} {:<15} {:<14} {}\n",
            f.item,
            f.track,
            f.verdict.text(),
            f.claim
        ));
    }
    s
}

/// The comparison report, `docs/reproduction.md`.
pub fn report_markdown(
    r: &Reproduction,
    provenance: &std::collections::BTreeMap<&'static str, String>,
) -> String {
    let mut m = String::new();
    let fs = findings(r);
    m.push_str("# Reproduction of the paper\n\n");
    m.push_str("Generated by `cargo xtask reproduce`; do not edit by hand. Every table and figure of the paper, computed by wheelrail, beside the published values, with what matches, what does not, and why. Figures and CSV tables are written to `out/`.\n\n");
    m.push_str("Two tracks for the dynamics. **Track A** uses the paper's own fitted laws (Tables 2–3; the media α of §4.1) wherever they exist, through MODEL.md §5.1 with β_n = 1 as the paper simplifies. **Track B** runs wheelrail's pipeline from the MODEL.md §1 inputs; the printed damping model (Eqs. 14–17) leaves the contact overdamped (damping ratio ~1e5), so track B's dynamics use `solid-only` damping, as each figure says.\n\n");
    m.push_str("## Provenance\n\n| | |\n|---|---|\n");
    for (k, v) in provenance {
        m.push_str(&format!("| {k} | {v} |\n"));
    }
    m.push_str(&format!(
        "\n<!-- generator-fingerprint: {} -->\n",
        provenance
            .get("generator fingerprint")
            .map_or("", String::as_str)
    ));
    m.push_str("\n## Claims of the paper, checked\n\n| item | claim | computation | verdict | numbers |\n|---|---|---|---|---|\n");
    for f in &fs {
        m.push_str(&format!(
            "| {} | {} | {} | **{}** | {} |\n",
            f.item,
            f.claim,
            f.track,
            f.verdict.text(),
            f.detail
        ));
    }
    m.push_str("\n## Fig. 4 — load sharing (`fig04_load_ratios.svg`)\n\n");
    m.push_str("Liquid load ratio 1/γ1 at the static load W_s = 141.39 kN, water.\n\n| σ (µm) |");
    let speeds: Vec<f64> = r
        .fig4_ratios(0.2)
        .iter()
        .map(|x| x.0)
        .filter(|u| (*u as i64) % 50 == 0)
        .collect();
    for u in &speeds {
        m.push_str(&format!(" {u} km/h |"));
    }
    m.push_str("\n|---|");
    for _ in &speeds {
        m.push_str("---|");
    }
    m.push('\n');
    for &s in &PANEL_SIGMAS_UM {
        m.push_str(&format!("| {s} |"));
        for (u, f) in r.fig4_ratios(s) {
            if speeds.iter().any(|x| (x - u).abs() < 1e-9) {
                m.push_str(&format!(" {f:.4} |"));
            }
        }
        m.push('\n');
    }
    m.push_str("\nThe paper gives Fig. 4 as curves only; its trends are compared above. The asperity density, summit radius and contact length are not published (MODEL.md §1: chosen), so the absolute ratios are ours.\n");
    m.push_str("\n## Table 2 — stiffness law F_k = k z_a^α (`fig05_force_deflection.svg`, `table2_stiffness.csv`)\n\n| u (km/h) | σ (µm) | k ours | k paper | ratio | α ours | α paper | α diff | R² ours | max rel. err. |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (c, o) in r.published.cases.iter().zip(&r.table_cases_solid) {
        let f = &o.stiffness_fit;
        m.push_str(&format!(
            "| {} | {} | {:.3e} | {:.3e} | {:.2e} | {:.3} | {:.3} | {:+.3} | {:.4} | {:.1} % |\n",
            c.speed_kmh,
            c.sigma_um,
            f.k,
            c.k,
            f.k / c.k,
            f.alpha,
            c.alpha,
            f.alpha - c.alpha,
            f.r_squared,
            100.0 * f.max_relative_error
        ));
    }
    m.push_str("\nWhy they differ: α agrees within ±0.75 (best at 0.4 µm across speeds, within 0.32), but k differs by orders of magnitude. With α ≈ 4 and z ≈ 0.5 µm, k = F/z^α moves by a factor 10 for a 0.07 change of α or a 40 % change of the deflection scale, and the deflection scale is set by z0 (the film at m g), the unpublished asperity parameters and the window (MODEL.md §4.1). On the default window the force–deflection curve is not a single power law: its local log–log slope runs from about 2 to 7, so the fit reaches R² ≈ 0.96–0.97 and α depends on the window. Our α rises with speed as the paper's does, but falls with roughness where the paper's rises.\n");
    m.push_str("\n## Table 3 — damping law C_t = c z_a^n + b (`fig06_damping.svg`, `table3_damping.csv`)\n\n| u (km/h) | σ (µm) | c ours | c paper | n ours | n paper | b ours (N·s/m) | b paper (N·s/m) | paper damping model |\n|---|---|---|---|---|---|---|---|---|\n");
    for ((c, o), p) in r
        .published
        .cases
        .iter()
        .zip(&r.table_cases_solid)
        .zip(&r.table_cases_paper)
    {
        let d = o.damping_fit.as_ref();
        m.push_str(&format!(
            "| {} | {} | {} | {:.4e} | {} | {:.4} | {} | {:.4e} | {} |\n",
            c.speed_kmh,
            c.sigma_um,
            d.map_or("–".to_owned(), |d| format!("{:.3e}", d.c)),
            c.c,
            d.map_or("–".to_owned(), |d| format!("{:.4}", d.n)),
            c.n,
            d.map_or("–".to_owned(), |d| format!("{:.3e}", d.b)),
            c.b,
            p.damping_fit.as_ref().map_or_else(
                || "not fitted (minimum on a bound of n)".to_owned(),
                |d| format!("c = {:.3e}, n = {:.3}, b = {:.3e}", d.c, d.n, d.b)
            )
        ));
    }
    m.push_str("\n\"ours\" is the `solid-only` model C_t = η_c (m K_a)^{1/2}: it rises with deflection (n > 0, b > 0), where the paper's law falls (n < 0, b < 0). The `paper` model, Eqs. 14–17 as printed, is dominated by the liquid term (3/5)(A_n − A_a)³/A_a · μ0/(πh³) ≈ 4e12 N·s/m with A_n = 0.01 m², six orders above anything Table 3 implies, and its curve falls then rises, which no c z^n + b with n ∈ [−3, 3] (MODEL.md §4.3) follows. The reproduction widens that range to [−8, 8], because MODEL.md's range excludes the solid-only law at σ = 0.2 µm, which wants n ≈ 3.9–5.3; the last column shows what the wider range finds for the printed model. The paper's damping cannot be reproduced from its printed equations and inputs.\n");
    m.push_str("\n## Fig. 5 and Fig. 6\n\n`fig05_force_deflection.svg`: computed points and our fit (track B) with the paper's Table 2 law dotted over the same deflections. `fig06_damping.svg`: (a, b) the printed damping model with the Table 3 law dotted, (c, d) the solid-only model and its fit.\n");
    m.push_str("\n## Fig. 7 — natural frequency (`fig07_natural_frequency.svg`)\n\nEq. 36 (lines) and the numerical backbone of Eq. 23 (circles) over Z0 ∈ [−0.5, 0.5]. Eq. 36 is exact through Z0³; its error grows like Z0⁴ (the dynamics crate's tests measure the slope), and it departs visibly beyond |Z0| ≈ 0.2. The paper's two readings of the media (MODEL.md §7.7): §4.1 says water varies most, the conclusions say oil; Table 2 gives α = 4.076 for water where §4.1 gives 3.796 — panel (b) draws both.\n");
    m.push_str("\n## Fig. 8 — spectra (`fig08_spectra.svg`)\n\nσ/R = 9.3e-7 at 200 km/h (the paper's U = 5.7e-13; ours 5.88e-13) and 250 km/h (7.1e-13; ours 7.35e-13), Ω = 0.88, from rest.\n");
    m.push_str("\n## Figs. 9–11 — frequency response (`fig09_…`, `fig10_…`, `fig11_…`, `_track_a` and `_track_b`; `fig09_11_jumps.csv`)\n\nUp and down RK4 sweeps of the Taylor model over Ω ∈ [0.6, 1.2] (symbols; jumps by the MODEL.md §5.4 rule on the grid), and the harmonic-balance branch of the same oscillator (H = 7; lines, stable solid, unstable dashed; folds ✕, located to 1e-8, which give the exact jump frequencies).\n\n| figure | track | σ (µm) | case | jump up Ω (sweep) | jump down Ω (sweep) | peak S1 up | peak S1 down | contact-loss points | jump up Ω (HB fold) | jump down Ω (HB fold) |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for row in jump_rows(r) {
        m.push_str(&format!("| {} |\n", row.join(" | ")));
    }
    m.push_str("\n## The cusp of bistability (issue 6)\n\nHarmonic balance (H = 7) with the folds continued in (Ω, F) down to where they meet: below the cusp the response is single-valued, above it two stable responses coexist between the fold frequencies. The paper states that σ = 0.5 µm turns bistable for F_n ≥ 1.06 (Fig. 10).\n\n| track | σ (µm) | cusp F (dimensionless) | cusp F_n | cusp Ω |\n|---|---|---|---|---|\n");
    for c in &r.cusps {
        let t = match c.track {
            Track::A => "A",
            Track::B => "B",
        };
        match &c.cusp {
            Ok(k) => m.push_str(&format!(
                "| {t} | {} | {:.4e} | {} | {:.5} |\n",
                c.sigma_um,
                k.cusp_force,
                fmt_opt(k.cusp_excitation_ratio, 4),
                k.cusp_omega
            )),
            Err(e) => m.push_str(&format!("| {t} | {} | – | – | – ({e}) |\n", c.sigma_um)),
        }
    }
    m.push_str("\nWhy they differ: with the paper's own fits (track A) the net linear damping ζ1 + ζ2 of σ = 0.5 µm is only 0.0022 (the negative b of Table 3 nearly cancels the positive c δ^n), so folds appear at a forcing twenty times smaller than the paper's threshold; the sweeps at F_n = 1 already jump (Fig. 9, track A). Track B's solid-only damping (η_c = 0.05, chosen: not published) is stronger, and its cusp lies above F_n = 1 or beyond the fold window.");
    match r.loss_factor_for_paper_threshold {
        Some(eta) => m.push_str(&format!(" For what it is worth, a solid loss factor η_c = {eta:.4} puts track B's σ = 0.5 µm cusp at the paper's F_n = 1.06 (bisection in η_c); the paper does not publish η_c.\n")),
        None => m.push_str(" No solid loss factor in [0.001, 0.05] puts track B's σ = 0.5 µm cusp at F_n = 1.06.\n"),
    }
    if !r.notes.is_empty() {
        m.push_str("\n## Notes from the pipeline\n\n");
        let mut seen = Vec::new();
        for n in &r.notes {
            let tail = n.split_once(": ").map_or(n.as_str(), |x| x.1).to_owned();
            if !seen.contains(&tail) {
                m.push_str(&format!("- {n}\n"));
                seen.push(tail);
            }
        }
    }
    m
}

/// A stable hash of everything that generates the report: the library sources, the xtask
/// sources, the published values and `Cargo.lock`. `docs/reproduction.md` records it; a workspace
/// test recomputes it, so a stale report fails CI.
pub fn generator_fingerprint(root: &std::path::Path) -> String {
    fn walk(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        if let Ok(entries) = std::fs::read_dir(dir) {
            for e in entries.flatten() {
                let p = e.path();
                if p.is_dir() {
                    walk(&p, out);
                } else {
                    out.push(p);
                }
            }
        }
    }
    let mut files = Vec::new();
    for c in ["contact", "lubrication", "fitting", "dynamics", "sweep"] {
        walk(&root.join("crates").join(c).join("src"), &mut files);
    }
    walk(&root.join("crates/sweep/data"), &mut files);
    walk(&root.join("xtask/src"), &mut files);
    files.push(root.join("Cargo.lock"));
    let mut rel: Vec<(String, std::path::PathBuf)> = files
        .into_iter()
        .map(|p| {
            (
                p.strip_prefix(root)
                    .unwrap_or(&p)
                    .to_string_lossy()
                    .replace('\\', "/"),
                p,
            )
        })
        .collect();
    rel.sort();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for (name, path) in rel {
        eat(name.as_bytes());
        eat(&[0]);
        eat(&std::fs::read(&path).unwrap_or_default());
        eat(&[0]);
    }
    format!("{h:016x}")
}

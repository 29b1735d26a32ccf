//! Fig. 8: amplitude spectra of the steady state at the reference roughness, two speeds.

use wheelrail_dynamics::{State, SteadyStateSettings, steady_state_spectrum};
use wheelrail_plot::{Axis, Figure, Panel, Series, SeriesColor, SeriesStyle};
use wheelrail_sweep::{DynamicsPlan, OscillatorSpec};

use super::{Item, ItemId};
use crate::cases::{CaseKey, Inputs, Roughness, Speed, Track, problem_of};
use crate::error::PaperError;
use crate::finding::{Finding, Verdict};

/// The speeds of the paper's two spectra: its printed U = 5.7e-13 and 7.1e-13 scale as 200 : 250.
const SPEEDS: [Speed; 2] = [Speed::U200, Speed::U250];
/// Forcing periods integrated from rest before the spectrum.
const PERIODS: u32 = 64;

/// One spectrum.
struct Spectrum {
    track: Track,
    speed: Speed,
    frequency: Vec<f64>,
    amplitude: Vec<f64>,
}

/// The computed Fig. 8.
pub struct Fig08 {
    omega: f64,
    sigma_over_radius: f64,
    spectra: Vec<Spectrum>,
    /// Per speed: the paper's U and ours.
    speeds_u: Vec<(Speed, f64, f64)>,
}

fn spectrum(
    osc: &OscillatorSpec,
    plan: &DynamicsPlan,
    omega: f64,
) -> Result<(Vec<f64>, Vec<f64>), PaperError> {
    let model = osc.model(plan.model)?;
    let (_, sp) = steady_state_spectrum(
        &model,
        osc.force,
        omega,
        State::REST,
        PERIODS,
        &SteadyStateSettings::default(),
    )?;
    Ok((sp.frequency, sp.amplitude))
}

/// Fig. 8 for both tracks.
///
/// # Errors
/// A failing integration.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    let printed = &inputs.published.fig8;
    let omega = printed.first().map_or(0.88, |s| s.omega);
    let mut spectra = Vec::new();
    let mut speeds_u = Vec::new();
    for (i, &speed) in SPEEDS.iter().enumerate() {
        let key = CaseKey {
            roughness: Roughness::S04,
            speed,
            medium: wheelrail_lubrication::MediumPreset::Water,
        };
        for track in Track::AB {
            if let Some((osc, _)) = inputs.oscillator(track, key, 1.0)? {
                let (frequency, amplitude) = spectrum(&osc, &inputs.plan, omega)?;
                spectra.push(Spectrum {
                    track,
                    speed,
                    frequency,
                    amplitude,
                });
            }
        }
        let p = problem_of(&inputs.base, key)?;
        let ours = p.contact.moes_groups(p.load_n).speed;
        if let Some(s) = printed.get(i) {
            speeds_u.push((speed, s.u, ours));
        }
    }
    Ok(Box::new(Fig08 {
        omega,
        sigma_over_radius: printed.first().map_or(f64::NAN, |s| s.sigma_over_radius),
        spectra,
        speeds_u,
    }))
}

impl Spectrum {
    fn label(&self) -> String {
        format!("{}, {}", self.track.short(), self.speed.label())
    }
}

impl Item for Fig08 {
    fn id(&self) -> ItemId {
        ItemId::Fig8
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        let mut f = Figure::grid(
            format!(
                "Fig. 8 — amplitude spectra of the steady state at Ω = {}, σ = 0.4 µm (σ/R = {})",
                self.omega, self.sigma_over_radius
            ),
            2,
            2,
        )
        .with_size(1800, 1300);
        for (i, s) in self.spectra.iter().enumerate() {
            let pts: Vec<(f64, f64)> = s
                .frequency
                .iter()
                .zip(&s.amplitude)
                .filter(|(w, _)| **w <= 4.0 * self.omega)
                .map(|(w, a)| (*w, *a))
                .collect();
            let panel = Panel::new(
                s.label(),
                Axis::linear("dimensionless frequency (–)"),
                Axis::log10("amplitude (–)"),
            )
            .with_series(
                Series::new("spectrum", pts, SeriesStyle::Line).with_color(SeriesColor::Palette(i)),
            )
            .with_note("peaks at Ω (first harmonic) and 2Ω (second harmonic)");
            f = f.with_panel(panel);
        }
        vec![("fig08_spectra".to_owned(), f)]
    }

    fn findings(&self) -> Vec<Finding> {
        let w0 = self.omega;
        self.spectra
            .iter()
            .map(|s| {
                let bin = |w: f64| {
                    s.frequency
                        .iter()
                        .zip(&s.amplitude)
                        .min_by(|a, b| (a.0 - w).abs().total_cmp(&(b.0 - w).abs()))
                        .map_or(0.0, |x| *x.1)
                };
                let (a1, a2) = (bin(w0), bin(2.0 * w0));
                let mut rest: Vec<f64> = s
                    .frequency
                    .iter()
                    .zip(&s.amplitude)
                    .filter(|(w, _)| {
                        **w > 0.05
                            && (**w - w0).abs() > 0.05
                            && (**w - 2.0 * w0).abs() > 0.05
                            && **w < 4.0 * w0
                    })
                    .map(|x| *x.1)
                    .collect();
                rest.sort_by(f64::total_cmp);
                let floor = rest.get(rest.len() / 2).copied().unwrap_or(0.0);
                Finding::new(
                    "Fig. 8",
                    "first- and second-harmonic peaks are clearly observed",
                    s.track.short(),
                    Verdict::of(a1 > 100.0 * floor && a2 > 100.0 * floor),
                    format!(
                        "{}: amplitude {a1:.3e} at Ω, {a2:.3e} at 2Ω, median elsewhere {floor:.1e}",
                        s.label()
                    ),
                )
            })
            .collect()
    }

    fn section(&self) -> String {
        let speeds: Vec<String> = self
            .speeds_u
            .iter()
            .map(|(s, paper, ours)| {
                format!(
                    "{} (the paper's U = {paper:.1e}; ours {ours:.2e})",
                    s.label()
                )
            })
            .collect();
        format!(
            "## Fig. 8 — spectra (`fig08_spectra.svg`)\n\nσ/R = {} at {}, Ω = {}, from rest, {PERIODS} forcing periods.\n",
            self.sigma_over_radius,
            speeds.join(" and "),
            self.omega
        )
    }
}

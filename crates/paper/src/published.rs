//! The paper's tables and stated values, transcribed in `data/published_values.json`, with the
//! cases keyed by typed ids.

use serde::{Deserialize, Serialize};
use wheelrail_lubrication::MediumPreset;

use crate::cases::{Roughness, Speed};
use crate::error::PaperError;

/// The transcription (a copy of the project's `shared/paper/published_values.json`).
pub const PUBLISHED_JSON: &str = include_str!("../data/published_values.json");

/// One row of Tables 2 and 3 together.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PublishedCase {
    /// The speed of the row.
    pub speed: Speed,
    /// The roughness of the row.
    pub roughness: Roughness,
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

/// The published values the reproduction uses.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Published {
    /// Tables 2 and 3, in the paper's order.
    pub cases: Vec<PublishedCase>,
    /// §4.1: α per medium at 200 km/h, 0.4 µm (for the media the paper studies).
    pub media_alpha: Vec<(MediumPreset, f64)>,
    /// Fig. 8: the spectra the paper prints (σ/R, U, Ω).
    pub fig8: Vec<Fig8Spectrum>,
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

/// One spectrum of the paper's Fig. 8.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fig8Spectrum {
    /// σ/R.
    #[serde(rename = "sigma_over_r")]
    pub sigma_over_radius: f64,
    /// Moes' dimensionless speed U as printed.
    #[serde(rename = "U")]
    pub u: f64,
    /// The forcing frequency Ω.
    pub omega: f64,
}

#[derive(Deserialize)]
struct RawPublished {
    table2_stiffness_fit: RawTable<RawT2>,
    table3_damping_fit: RawTable<RawT3>,
    section4_1_media_alpha: RawMedia,
    figure8_spectra: Vec<Fig8Spectrum>,
    claims: Vec<String>,
}

fn bad(message: impl Into<String>) -> PaperError {
    PaperError::PublishedData {
        message: message.into(),
    }
}

impl Published {
    /// Parses [`PUBLISHED_JSON`], matching every row to its typed case.
    ///
    /// # Errors
    /// [`PaperError::PublishedData`] when the transcription is malformed, its tables disagree or
    /// a row is not one of the paper's cases.
    pub fn load() -> Result<Self, PaperError> {
        let raw: RawPublished =
            serde_json::from_str(PUBLISHED_JSON).map_err(|e| bad(e.to_string()))?;
        let t2 = raw.table2_stiffness_fit.rows;
        let t3 = raw.table3_damping_fit.rows;
        if t2.len() != t3.len() {
            return Err(bad("Tables 2 and 3 have different numbers of rows"));
        }
        let mut cases = Vec::with_capacity(t2.len());
        for (a, d) in t2.iter().zip(&t3) {
            let speed = Speed::from_kmh(a.speed_kmh)
                .ok_or_else(|| bad(format!("Table 2: no case at {} km/h", a.speed_kmh)))?;
            let roughness = Roughness::from_um(a.sigma_um)
                .ok_or_else(|| bad(format!("Table 2: no case at {} um", a.sigma_um)))?;
            if Speed::from_kmh(d.speed_kmh) != Some(speed)
                || Roughness::from_um(d.sigma_um) != Some(roughness)
            {
                return Err(bad(format!(
                    "Tables 2 and 3 disagree on a case: {} km/h {} um vs {} km/h {} um",
                    a.speed_kmh, a.sigma_um, d.speed_kmh, d.sigma_um
                )));
            }
            cases.push(PublishedCase {
                speed,
                roughness,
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
            media_alpha: vec![
                (MediumPreset::Water, m.water),
                (MediumPreset::LeafJuice, m.leaf_juice),
                (MediumPreset::Oil, m.oil),
            ],
            fig8: raw.figure8_spectra,
            claims: raw.claims,
        })
    }

    /// The published case at `speed` and `roughness`, if any.
    pub fn case(&self, speed: Speed, roughness: Roughness) -> Option<&PublishedCase> {
        self.cases
            .iter()
            .find(|c| c.speed == speed && c.roughness == roughness)
    }

    /// The §4.1 α of `medium`, if the paper gives one.
    pub fn medium_alpha(&self, medium: MediumPreset) -> Option<f64> {
        self.media_alpha
            .iter()
            .find(|(m, _)| *m == medium)
            .map(|(_, a)| *a)
    }

    /// The cases at 200 km/h, by roughness (Tables 2–3 (a)).
    pub fn by_roughness(&self) -> Vec<&PublishedCase> {
        Roughness::ALL
            .iter()
            .filter_map(|&r| self.case(Speed::U200, r))
            .collect()
    }

    /// The cases at 0.4 µm, by speed (Tables 2–3 (b)).
    pub fn by_speed(&self) -> Vec<&PublishedCase> {
        Speed::ALL
            .iter()
            .filter_map(|&s| self.case(s, Roughness::S04))
            .collect()
    }
}

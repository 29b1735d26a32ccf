//! Fig. 6: total damping against deflection: the printed damping model and solid-only damping,
//! each beside the paper's Table 3 law.

use wheelrail_figures::{PublishedLaw, damping_panel};
use wheelrail_plot::Figure;

use super::fig05::panel_cases;
use super::{Item, ItemId};
use crate::cases::{Inputs, TableCase};
use crate::error::PaperError;

/// The computed Fig. 6.
pub struct Fig06 {
    cases: Vec<TableCase>,
}

/// Fig. 6 from the shared characterisations.
///
/// # Errors
/// None today; the signature is every item's.
pub fn compute(inputs: &Inputs) -> Result<Box<dyn Item>, PaperError> {
    Ok(Box::new(Fig06 {
        cases: inputs.tables.clone(),
    }))
}

impl Item for Fig06 {
    fn id(&self) -> ItemId {
        ItemId::Fig6
    }

    fn figures(&self) -> Vec<(String, Figure)> {
        let law = |c: &TableCase| PublishedLaw {
            coefficient: c.published.c,
            exponent: c.published.n,
            offset: c.published.b,
        };
        let (mut l1, mut l2, mut l3, mut l4) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let (mut l5, mut l6) = (Vec::new(), Vec::new());
        fn paper(c: &TableCase) -> Option<&wheelrail_sweep::DampingReport> {
            c.paper_damping.as_ref().ok()
        }
        fn solid(c: &TableCase) -> Option<&wheelrail_sweep::DampingReport> {
            Some(&c.solid_only)
        }
        fn ehl(c: &TableCase) -> Option<&wheelrail_sweep::DampingReport> {
            c.ehl.as_ref().ok()
        }
        let pa = panel_cases(&self.cases, false, &mut l1, law, paper);
        let pb = panel_cases(&self.cases, true, &mut l2, law, paper);
        let sa = panel_cases(&self.cases, false, &mut l3, law, solid);
        let sb = panel_cases(&self.cases, true, &mut l4, law, solid);
        let ea = panel_cases(&self.cases, false, &mut l5, law, ehl);
        let eb = panel_cases(&self.cases, true, &mut l6, law, ehl);
        let note = match super::table3::printed_liquid_damping(&self.cases).0 {
            Some(v) => format!("Eq. 16 as printed: liquid term ≈ {v:.0e} N·s/m, see Table 3"),
            None => "Eq. 16 as printed, see Table 3".to_owned(),
        };
        vec![(
            "fig06_damping".to_owned(),
            Figure::grid("Fig. 6 — total damping against deflection: computed (points), our fit (solid), the paper's Table 3 law (dotted)", 3, 2)
                .with_panel(damping_panel("(a) paper damping model, roughness, 200 km/h", &pa).with_note(note.clone()))
                .with_panel(damping_panel("(b) paper damping model, speed, σ = 0.4 µm", &pb).with_note(note))
                .with_panel(damping_panel("(c) solid-only damping, roughness, 200 km/h", &sa))
                .with_panel(damping_panel("(d) solid-only damping, speed, σ = 0.4 µm", &sb))
                .with_panel(damping_panel("(e) ehl damping (film + solid), roughness, 200 km/h", &ea))
                .with_panel(damping_panel("(f) ehl damping (film + solid), speed, σ = 0.4 µm", &eb))
                .with_size(2400, 2100),
        )]
    }

    fn section(&self) -> String {
        "## Fig. 6 — damping against deflection (`fig06_damping.svg`)\n\n(a, b) the printed damping model with the Table 3 law dotted, (c, d) the solid-only model and its fit, (e, f) the ehl model (the film's own damping plus the solid's) and its fit; the numbers are in Table 3 above.\n".to_owned()
    }
}

//! The paper's tables and figures, one module each, behind one trait.
//!
//! To add a figure: write a module with a `compute(&Inputs) -> Result<Box<dyn Item>, PaperError>`
//! and an `impl Item` for its result, add its `pub mod` line and `ItemId` variant here, and one
//! line to [`ITEMS`](crate::ITEMS).

use wheelrail_plot::Figure;
use wheelrail_results::{OutputError, Program};

use crate::finding::Finding;

pub mod cusp;
pub mod fig04;
pub mod fig05;
pub mod fig06;
pub mod fig07;
pub mod fig08;
pub mod fig09;
pub mod fig10;
pub mod fig11;
pub mod response;
pub mod table2;
pub mod table3;

/// Which table or figure of the paper an item reproduces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
pub enum ItemId {
    /// Fig. 4: load ratios against speed.
    Fig4,
    /// Table 2: the stiffness law.
    Table2,
    /// Table 3: the damping law.
    Table3,
    /// Fig. 5: force against deflection.
    Fig5,
    /// Fig. 6: damping against deflection.
    Fig6,
    /// Fig. 7: natural frequency against amplitude.
    Fig7,
    /// Fig. 8: spectra.
    Fig8,
    /// Fig. 9: frequency response at four speeds.
    Fig9,
    /// Fig. 10: frequency response at four excitation ratios.
    Fig10,
    /// Fig. 11: frequency response of the media.
    Fig11,
    /// Beyond the paper's figures: the cusp of bistability.
    Cusp,
}

impl ItemId {
    /// The name the report and the findings use.
    pub fn name(self) -> &'static str {
        match self {
            ItemId::Fig4 => "Fig. 4",
            ItemId::Table2 => "Table 2",
            ItemId::Table3 => "Table 3",
            ItemId::Fig5 => "Fig. 5",
            ItemId::Fig6 => "Fig. 6",
            ItemId::Fig7 => "Fig. 7",
            ItemId::Fig8 => "Fig. 8",
            ItemId::Fig9 => "Fig. 9",
            ItemId::Fig10 => "Fig. 10",
            ItemId::Fig11 => "Fig. 11",
            ItemId::Cusp => "Cusp",
        }
    }
}

/// What the CSV files of an item are stamped with.
#[derive(Clone, Debug)]
pub struct TableContext {
    /// The program.
    pub program: Program,
    /// The base scenario's hash.
    pub scenario_hash: String,
}

/// A CSV file: its name and bytes.
pub type CsvFile = (String, Vec<u8>);

/// What every table or figure of the reproduction provides.
pub trait Item: Send + Sync {
    /// Which table or figure it is.
    fn id(&self) -> ItemId;
    /// Its figures, as (file stem, figure).
    fn figures(&self) -> Vec<(String, Figure)> {
        Vec::new()
    }
    /// The paper's claims about it, checked.
    fn findings(&self) -> Vec<Finding> {
        Vec::new()
    }
    /// Its CSV tables.
    ///
    /// # Errors
    /// [`OutputError::Csv`] for a row that cannot be written.
    fn tables(&self, _ctx: &TableContext) -> Result<Vec<CsvFile>, OutputError> {
        Ok(Vec::new())
    }
    /// Its section of the report (markdown, starting with a `##` heading).
    fn section(&self) -> String;
    /// Lines for the console summary of `cargo xtask reproduce`.
    fn summary(&self) -> Option<String> {
        None
    }
}

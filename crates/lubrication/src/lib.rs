//! Mixed lubrication with load sharing between the liquid film and the asperities (MODEL.md §3–§4).
#![warn(missing_docs)]

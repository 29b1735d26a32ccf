//! Generic regression for power laws (MODEL.md §4.3). Knows nothing about wheels or rails.
#![warn(missing_docs)]

//! Dynamics of a forced single-degree-of-freedom oscillator with power-law stiffness and damping
//! (MODEL.md §5). Knows nothing about wheels or rails.
#![warn(missing_docs)]

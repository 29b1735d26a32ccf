//! The wheelrail pipeline: rough contact → load sharing → fitted laws → nonlinear dynamics.
#![warn(missing_docs)]

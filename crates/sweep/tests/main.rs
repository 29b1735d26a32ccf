//! The sweep crate's integration tests, in one test binary.

mod calibrate;
mod scenario;
mod slices;

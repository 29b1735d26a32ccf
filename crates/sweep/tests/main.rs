//! The sweep crate's integration tests, in one test binary.

mod scenario;
mod slices;

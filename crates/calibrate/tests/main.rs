//! The calibrate crate's integration tests, in one test binary.

mod calibrate;

//! The `wheelrail` command line.
fn main() {}

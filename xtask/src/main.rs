//! `cargo xtask`: developer tasks for wheelrail.
fn main() {}

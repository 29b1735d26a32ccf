//! Integration tests of wheelrail-ehl, one binary with a module per concern.

mod common;
mod dynamics;
mod moes;
mod properties;
mod squeeze;
mod table;
mod twogrid;

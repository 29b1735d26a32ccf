//! Helpers shared by the workspace-level integration and snapshot tests.
#![warn(missing_docs)]

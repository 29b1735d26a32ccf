//! Greenwood–Williamson statistics of a rough surface against a plane (MODEL.md §2).
#![warn(missing_docs)]

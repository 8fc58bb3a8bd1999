//! acv-loads: probabilistic structural design loads of air cushion vehicles.
//!
//! The method is Lavis & Bartholomew (1975) on the linear heave–pitch–roll–cushion model of
//! Lavis, Bartholomew & Jones (1972). Every quantity inside the library is SI (m, kg, N, s,
//! rad); the `units` module converts at the edges. The library does no file I/O and never
//! prints: readers take text, writers return bytes.

pub mod combine;
pub mod craft;
pub mod dynamics;
pub mod environment;
pub mod error;
pub mod fmt;
pub mod loads;
pub mod mission;
pub mod nonlinear;
#[cfg(test)]
mod proptest_config;
pub mod report;
pub mod slam;
pub mod stats;
#[cfg(test)]
mod test_rng;
pub mod units;
mod validate;

pub use dynamics::read_craft;
pub use error::{Error, Result};

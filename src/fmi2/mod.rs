//! The FMI 2.0 Co-Simulation layer: C exports, the instance state machine,
//! the one variable table, the logger, modelDescription.xml and packaging.
//! It knows nothing of rails: it drives [`crate::Simulation`].
//!
//! - [`variables`] holds the one table every other part is generated from.
//! - [`instance`] is the state machine (safe Rust).
//! - [`exports`] is the C ABI, the only place with raw pointers (plus the
//!   logger call in [`logger`]).
//! - [`fmu_state`] holds FMU states and their versioned serialized form.
//! - [`model_description`] writes `modelDescription.xml`.
//! - [`package`] writes `WheelTrack.fmu` with its documentation.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod package;
pub mod types;
pub mod value_references;
pub mod variables;

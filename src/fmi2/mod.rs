//! The FMI 2.0 Co-Simulation layer: C exports, the instance state machine,
//! the one variable table, the logger, modelDescription.xml and packaging.
//! It knows nothing of rails: it drives [`crate::Simulation`].

pub mod package;

//! Track models: the assumed-mode rail used in simulation (`modal`) and the
//! finite element rail kept as its reference (`fe`).

pub mod fe;
pub mod modal;

pub use fe::{static_deflection_under_load, FeSimulation, FeTrack};
pub use modal::ModalTrack;

//! Track models: the assumed-mode rail used in simulation (`modal`), its
//! exact propagator under the moving force (`exact`), its static stiffness
//! solved with its structure (`statics`), the window that makes it a moving
//! track (`window`), the finite element rail kept as their reference (`fe`),
//! and the closed forms of the pinned–pinned Timoshenko beam (`timoshenko`).

pub mod exact;
pub mod fe;
pub mod modal;
pub mod statics;
pub mod timoshenko;
pub mod window;

pub use fe::{static_deflection_under_load, FeSimulation, FeTrack};
pub use modal::ModalTrack;

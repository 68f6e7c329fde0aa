//! Track models: the assumed-mode rail used in simulation (`modal`) and the
//! finite element rail kept as its reference (`fe`).

pub mod modal;

//! The one error type of the crate. Every failure a user can cause is one of
//! these variants, each naming what went wrong in the user's own terms.

use std::fmt;

/// Everything that can go wrong when building or running a simulation.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A parameter outside its physical range.
    InvalidParameter {
        /// Dotted parameter name, e.g. `track.railpad.stiffness`.
        name: String,
        /// The offending value, as the user gave it.
        value: String,
        /// The allowed range, e.g. `> 0`.
        allowed: String,
    },
    /// A wheel, the moving force or a bedding spring left the rail `(0, L)`.
    LeftTrack {
        /// What left the track, e.g. `wheel[1]`.
        what: String,
        /// Its position in m.
        position: f64,
        /// Rail length in m.
        rail_length: f64,
        /// Simulated time in s.
        t: f64,
    },
    /// The Winkler bedding is too short: its outermost spring is in contact.
    BeddingTooShort {
        /// Which wheel.
        wheel: usize,
        /// Configured half-length in m.
        half_length: f64,
        /// Simulated time in s.
        t: f64,
    },
    /// The state became non-finite (NaN or infinite) at time `t`.
    NonFinite {
        /// Simulated time in s.
        t: f64,
    },
    /// The static equilibrium (§6) could not be solved.
    NoEquilibrium {
        /// Why the Newton iteration failed.
        reason: String,
    },
    /// Asked to advance to a time before the current one.
    TimeBackwards {
        /// Requested time, s.
        requested: f64,
        /// Current time, s.
        current: f64,
    },
    /// A scenario file could not be read or understood.
    Scenario {
        /// The file.
        file: String,
        /// What is wrong, including key and line where known.
        message: String,
    },
    /// An I/O failure while writing results.
    Io(String),
}

impl Error {
    /// Shorthand for an [`Error::InvalidParameter`].
    pub fn invalid(name: &str, value: impl fmt::Display, allowed: &str) -> Self {
        Error::InvalidParameter {
            name: name.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { name, value, allowed } => {
                write!(f, "invalid parameter {name} = {value}: allowed {allowed}")
            }
            Error::LeftTrack { what, position, rail_length, t } => write!(
                f,
                "{what} left the track at t = {t:.6} s: position {position:.4} m is outside (0, {rail_length} m)"
            ),
            Error::BeddingTooShort { wheel, half_length, t } => write!(
                f,
                "contact.bedding_half_length = {half_length} m is too short for the contact zone of wheel[{wheel}] at t = {t:.6} s: its outermost spring is in contact; increase it"
            ),
            Error::NonFinite { t } => write!(f, "the state became non-finite at t = {t:.6} s (reduce solver.step)"),
            Error::NoEquilibrium { reason } => write!(f, "no static equilibrium: {reason}"),
            Error::TimeBackwards { requested, current } => {
                write!(f, "cannot advance to t = {requested} s: the simulation is already at {current} s")
            }
            Error::Scenario { file, message } => write!(f, "{file}: {message}"),
            Error::Io(m) => write!(f, "I/O error: {m}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e.to_string())
    }
}

/// Result with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

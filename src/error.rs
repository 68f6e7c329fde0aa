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
        /// How far its contact zone reaches on either side, m (the bedding's
        /// half-length; 0 for a point).
        reach: f64,
        /// Rail length in m.
        rail_length: f64,
        /// Simulated time in s.
        t: f64,
    },
    /// The Winkler bedding is too short: its outermost spring is in contact
    /// (an explicit `contact.bedding_half_length`, or an automatic bedding
    /// that reached the wheel radius).
    BeddingTooShort {
        /// Which wheel.
        wheel: usize,
        /// The bedding's half-length in m: the one configured, or how far an automatic one grew.
        half_length: f64,
        /// Whether the bedding was automatic (`contact.bedding_half_length` not given).
        automatic: bool,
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
    /// A wheel or rail profile file could not be read or understood
    /// (docs/model.md §4.1, §5.1).
    ProfileFile {
        /// The file.
        file: String,
        /// The 1-based line, where the fault is on one.
        line: Option<usize>,
        /// What is wrong.
        reason: String,
    },
    /// A run stopped by a signal (SIGINT, SIGTERM); its output was removed.
    Interrupted {
        /// The signal, e.g. `SIGTERM`.
        signal: String,
    },
    /// An I/O failure while writing results.
    Io(String),
}

impl Error {
    /// Shorthand for an [`Error::InvalidParameter`].
    /// Numbers in `value` and `allowed` are kept compact ([`compact_numbers`]).
    pub fn invalid(name: &str, value: impl fmt::Display, allowed: &str) -> Self {
        Error::InvalidParameter {
            name: name.to_string(),
            value: compact_numbers(&value.to_string()),
            allowed: compact_numbers(allowed),
        }
    }

    /// The message without compacting its numbers.
    fn text(&self) -> String {
        match self {
            Error::InvalidParameter { name, value, allowed } => {
                format!("invalid parameter {name} = {value}: allowed {allowed}")
            }
            Error::LeftTrack { what, position, reach: 0.0, rail_length, t } => format!(
                "{what} left the track at t = {t:.6} s: position {position:.4} m is outside (0, {rail_length} m)"
            ),
            Error::LeftTrack { what, position, reach, rail_length, t } => format!(
                "{what} left the track at t = {t:.6} s: its contact zone, {position:.4} m ± the bedding's half-length {reach:.4} m, reaches outside the rail (0, {rail_length} m)"
            ),
            Error::BeddingTooShort { wheel, half_length, automatic: false, t } => format!(
                "contact.bedding_half_length = {half_length} m is too short for the contact zone of wheel[{wheel}] at t = {t:.6} s: its outermost spring is in contact; increase it, or leave it out for the automatic bedding"
            ),
            Error::BeddingTooShort { wheel, half_length, automatic: true, t } => format!(
                "the automatic bedding (contact.bedding_half_length not given) of wheel[{wheel}] grew to {half_length} m, its last spring inside the wheel radius, and its outermost spring is still in contact at t = {t:.6} s: the wheel has sunk into the rail by about its radius"
            ),
            Error::NonFinite { t } => format!("the state became non-finite at t = {t:.6} s (reduce solver.step)"),
            Error::NoEquilibrium { reason } => format!("no static equilibrium: {reason}"),
            Error::TimeBackwards { requested, current } => {
                format!("cannot advance to t = {requested} s: the simulation is already at {current} s")
            }
            Error::Scenario { file, message } => format!("{}: {message}", clip_to(file, ECHO_PATH_CHARS)),
            Error::ProfileFile { file, line: Some(line), reason } => format!("{}: line {line}: {reason}", clip_to(file, ECHO_PATH_CHARS)),
            Error::ProfileFile { file, line: None, reason } => format!("{}: {reason}", clip_to(file, ECHO_PATH_CHARS)),
            Error::Interrupted { signal } => {
                format!("interrupted by {signal}: the runs were stopped and their partial output removed")
            }
            Error::Io(m) => format!("I/O error: {m}"),
        }
    }
}

/// Most characters of user text an error message echoes ([`clip`]): a
/// value, key, column name or line is shown, not reproduced; a 10 MB field
/// must not become a 10 MB error line.
pub const ECHO_CHARS: usize = 80;

/// Most characters of a file name an error shows: more than [`ECHO_CHARS`],
/// since a real path is often longer, but a name typed into a scenario
/// (`file = "…"`) may be megabytes.
pub const ECHO_PATH_CHARS: usize = 240;

/// `text` as an error echoes it: at most [`ECHO_CHARS`] characters, cut on a
/// character boundary and marked with "…" where cut.
pub fn clip(text: &str) -> String {
    clip_to(text, ECHO_CHARS)
}

/// `text` cut to at most `max` characters (then "…" appended).
pub fn clip_to(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

/// `message` with every quoted part (between `"` and `"`, `\"` inside kept,
/// or between backticks) longer than [`ECHO_CHARS`] clipped: the messages of
/// serde and toml quote the user's value or key in full
/// (`invalid type: string "…", expected f64`, ``unknown field `…` ``) around
/// the words that explain it, which stay.
pub fn clip_quoted(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * ECHO_CHARS));
    let mut rest = message;
    while let Some(open) = rest.find(['"', '`']) {
        let quote = rest.as_bytes()[open];
        out.push_str(&rest[..=open]);
        let inner = &rest[open + 1..];
        // The closing quote: the next one not escaped by a backslash.
        let mut close = None;
        let mut escaped = false;
        for (i, b) in inner.bytes().enumerate() {
            match b {
                b'\\' if quote == b'"' && !escaped => escaped = true,
                b if b == quote && !escaped => {
                    close = Some(i);
                    break;
                }
                _ => escaped = false,
            }
        }
        let end = close.unwrap_or(inner.len());
        out.push_str(&clip(&inner[..end]));
        match close {
            Some(c) => {
                out.push(quote as char);
                rest = &inner[c + 1..];
            }
            None => rest = "",
        }
    }
    out.push_str(rest);
    out
}

/// `x` as error messages print numbers: plain (shortest round trip) from
/// 1e-4 to 1e15, else in `{:e}` form with at most 6 significant digits, e.g.
/// `1e300`, `1.79769e308`, `-2.5e-20`; `NaN`, `inf`, `-inf` as such.
pub fn compact_number(x: f64) -> String {
    if !x.is_finite() || x == 0.0 || (1e-4..1e15).contains(&x.abs()) {
        return if x == 0.0 { "0".to_string() } else { format!("{x}") };
    }
    let s = format!("{x:.5e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => {
            format!("{}e{exponent}", mantissa.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => s,
    }
}

/// `text` with every number that lies outside 1e-4..1e15 and is printed
/// long (a decimal of 10 characters or more, an integer of more than 20
/// digits: e.g. 301 digits for 1e300) rewritten by [`compact_number`];
/// everything else, including integers up to u64's 20 digits, unchanged.
pub fn compact_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let digit = |i: usize| bytes.get(i).is_some_and(u8::is_ascii_digit);
    let mut out = String::with_capacity(text.len());
    let (mut i, mut copied) = (0, 0);
    while i < bytes.len() {
        let word_before = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || matches!(bytes[i - 1], b'_' | b'.'));
        let starts = digit(i) || (matches!(bytes[i], b'-' | b'+' | b'.') && digit(i + 1));
        if word_before || !starts {
            i += 1;
            continue;
        }
        let start = i;
        if matches!(bytes[i], b'-' | b'+') {
            i += 1;
        }
        while digit(i) {
            i += 1;
        }
        if bytes.get(i) == Some(&b'.') && digit(i + 1) {
            i += 1;
            while digit(i) {
                i += 1;
            }
        }
        if matches!(bytes.get(i), Some(b'e' | b'E')) {
            let sign = usize::from(matches!(bytes.get(i + 1), Some(b'-' | b'+')));
            if digit(i + 1 + sign) {
                i += 1 + sign;
                while digit(i) {
                    i += 1;
                }
            }
        }
        let token = &text[start..i];
        // Integers (counts, indices) stay exact up to u64's 20 digits.
        let integer = token.bytes().all(|b| b.is_ascii_digit() || b == b'-' || b == b'+');
        if (integer && token.trim_start_matches(['-', '+']).len() > 20) || (!integer && token.len() >= 10) {
            if let Ok(x) = token.parse::<f64>() {
                if x == 0.0 || !(1e-4..1e15).contains(&x.abs()) {
                    out.push_str(&text[copied..start]);
                    out.push_str(&compact_number(x));
                    copied = i;
                }
            }
        }
    }
    out.push_str(&text[copied..]);
    out
}

impl fmt::Display for Error {
    /// Huge and tiny numbers print compactly ([`compact_numbers`]); file
    /// names and I/O messages as they are.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Scenario { file, message } => write!(f, "{}: {}", clip_to(file, ECHO_PATH_CHARS), compact_numbers(message)),
            Error::Io(m) => write!(f, "I/O error: {m}"),
            Error::ProfileFile { .. } => f.write_str(&self.text()),
            other => f.write_str(&compact_numbers(&other.text())),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn echoed_text_is_clipped_on_a_character_boundary() {
        assert_eq!(clip("angle_deg"), "angle_deg");
        let long = "é".repeat(ECHO_CHARS + 1);
        assert_eq!(clip(&long), format!("{}…", "é".repeat(ECHO_CHARS)));
        assert_eq!(clip(&"x".repeat(ECHO_CHARS)), "x".repeat(ECHO_CHARS), "exactly the limit: kept whole");
        let value = "a".repeat(10_000);
        let m = clip_quoted(&format!("invalid type: string \"{value}\", expected f64"));
        assert_eq!(m, format!("invalid type: string \"{}…\", expected f64", "a".repeat(ECHO_CHARS)));
        let m = clip_quoted(&format!("unknown field `{value}`, expected one of `name`, `title`"));
        assert_eq!(m, format!("unknown field `{}…`, expected one of `name`, `title`", "a".repeat(ECHO_CHARS)));
        // An escaped quote does not end the quoted part; an unclosed one is clipped to the end.
        let m = clip_quoted(&format!("string \"x\\\"{value}\", expected"));
        assert_eq!(m.chars().count(), "string \"".len() + ECHO_CHARS + 1 + "\", expected".len(), "{m}");
        assert_eq!(clip_quoted(&format!("oops `{value}")), format!("oops `{}…", "a".repeat(ECHO_CHARS)));
    }

    #[test]
    fn numbers_print_compactly() {
        assert_eq!(compact_number(1e300), "1e300");
        assert_eq!(compact_number(f64::MAX), "1.79769e308");
        assert_eq!(compact_number(-2.5e-20), "-2.5e-20");
        assert_eq!(compact_number(0.3), "0.3");
        assert_eq!(compact_number(1.5e-5), "1.5e-5");
        assert_eq!(compact_number(f64::NAN), "NaN");
        let huge = format!("{}", 1e300);
        assert_eq!(compact_numbers(&format!("x = {huge}: allowed < 1 and `{huge}.0`")), "x = 1e300: allowed < 1 and `1e300`");
        assert_eq!(compact_numbers("-0.000000000001 and 123456789012345678901"), "-1e-12 and 1.23457e20");
        assert_eq!(compact_numbers("n = 18446744073709551615"), "n = 18446744073709551615");
        // Ordinary numbers, indices and names stay as they are.
        for same in ["t = 0.000015 s", "wheel[1].flat[2]", "0.30000000000000004", "line 12, column 4", "track.sleepers = 2000", "12345678901234"] {
            assert_eq!(compact_numbers(same), same);
        }
        let e = Error::invalid("duration", 1e300, &format!("< {} s", 1e-300));
        assert_eq!(e.to_string(), "invalid parameter duration = 1e300: allowed < 1e-300 s");
    }
}

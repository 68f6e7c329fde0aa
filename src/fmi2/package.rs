//! Packaging of `WheelTrack.fmu`.

use crate::error::{Error, Result};
use std::path::Path;

/// Writes the FMU archive to `out`, taking the shared library from `library`.
pub fn write_fmu(out: &Path, library: &Path) -> Result<()> {
    Err(Error::Io(format!(
        "FMU packaging is not available in this build (asked for {} from {})",
        out.display(),
        library.display()
    )))
}

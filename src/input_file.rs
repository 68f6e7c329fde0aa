//! Reading a user's text input file (scenario, sweep, wheel or rail
//! profile): only a regular file, at most [`MAX_INPUT_BYTES`], UTF-8 with
//! an optional byte-order mark.
//!
//! Why not `std::fs::read_to_string`: it reads whatever the name opens.
//! `/dev/zero` would fill memory (4 GB in seconds), a FIFO blocks the
//! caller forever at `open` — the FMU's host included, since the FMU loads
//! profile files by its String parameters — and a spreadsheet's "CSV UTF-8"
//! starts with a BOM that would become part of the first column's name.

use std::io::Read;
use std::path::Path;

/// Largest input file read, bytes (64 MiB). A scenario or sweep is a few
/// kB; a profile file may hold [`crate::profile::MAX_SAMPLES`] (4 million)
/// rows of up to 16 bytes within it, or 2.6 million rows of 25 bytes (a
/// rail sampled every 0.1 m over 260 km).
pub const MAX_INPUT_BYTES: u64 = 64 * 1024 * 1024;
const _: () = assert!(MAX_INPUT_BYTES == 67_108_864, "TOO_LARGE states the cap");

/// The text of the file at `path`, without a leading UTF-8 BOM. The error
/// (one line, without the file name, which the caller adds) says why not:
/// not found, not a regular file (a directory, FIFO, device or socket,
/// refused before it is opened, so that opening cannot block), larger than
/// [`MAX_INPUT_BYTES`] (also if it grows while it is read), or not UTF-8.
pub fn read_text(path: &Path) -> Result<String, String> {
    // `metadata` follows symbolic links: a link to a regular file is read.
    let metadata = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    let kind = metadata.file_type();
    if !kind.is_file() {
        return Err(format!("cannot read: not a regular file but {}", kind_name(&kind)));
    }
    if metadata.len() > MAX_INPUT_BYTES {
        return Err(format!("cannot read: {} bytes, {TOO_LARGE}", metadata.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read: {e}"))?;
    // The size was checked before opening; the file may have grown since
    // (or be replaced): read one byte past the cap to notice.
    let mut bytes = Vec::with_capacity(metadata.len() as usize);
    file.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes).map_err(|e| format!("cannot read: {e}"))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(format!("cannot read: it grew while read, {TOO_LARGE}"));
    }
    let body = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(&bytes);
    match std::str::from_utf8(body) {
        Ok(text) => Ok(text.to_string()),
        Err(e) => {
            let line = body[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
            Err(format!("line {line}: not UTF-8 text (an invalid byte at offset {})", e.valid_up_to()))
        }
    }
}

/// The reason of a file over the cap, after its size.
const TOO_LARGE: &str = "larger than the 64 MiB (67108864 bytes) an input file may have";

/// What a non-regular file is, for the error.
fn kind_name(kind: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if kind.is_char_device() {
            return "a character device";
        }
        if kind.is_block_device() {
            return "a block device";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if kind.is_dir() {
        "a directory"
    } else {
        "another kind of file"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bom_is_dropped_and_the_rest_kept() {
        let dir = std::env::temp_dir().join(format!("wheeltrack-input-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("bom.csv");
        std::fs::write(&file, b"\xEF\xBB\xBFangle_deg,deficit_m\n").unwrap();
        assert_eq!(read_text(&file).unwrap(), "angle_deg,deficit_m\n");
        std::fs::write(&file, b"a\n\xff\n").unwrap();
        assert_eq!(read_text(&file).unwrap_err(), "line 2: not UTF-8 text (an invalid byte at offset 2)");
        let e = read_text(&dir).unwrap_err();
        assert_eq!(e, "cannot read: not a regular file but a directory");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

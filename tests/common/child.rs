//! Running the release `wheeltrack` binary as a child and reading its own
//! peak memory (shared by the memory tests; include with `#[path]`).

use std::path::Path;

pub use wheeltrack::bench::ChildRun as Finished;

/// Runs `wheeltrack ARGS…`, stdout and stderr to `stdout.txt` and
/// `stderr.txt` in `dir`, reaped for its own resource usage
/// ([`wheeltrack::bench::run_child`]).
pub fn run_measured(dir: &Path, args: &[&std::ffi::OsStr]) -> Finished {
    let log = |name: &str| std::fs::File::create(dir.join(name)).unwrap();
    wheeltrack::bench::run_child(Path::new(env!("CARGO_BIN_EXE_wheeltrack")), args, log("stdout.txt"), log("stderr.txt")).unwrap()
}

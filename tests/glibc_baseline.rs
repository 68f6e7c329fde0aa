//! The shipped binaries load on glibc 2.17 and later (the manylinux2014
//! baseline): the FMU's `binaries/linux64/WheelTrack.so` in
//! `fmu/WheelTrack.fmu` and the `libwheeltrack.so` that
//! `scripts/install-c.sh` installs need no glibc symbol version above
//! GLIBC_2.17. Both are built by `scripts/build-lib-glibc217.sh`
//! (cargo-zigbuild); `./scripts/test.sh` builds and packages them before
//! `cargo test --release`. The versions are read with binutils' `objdump`:
//! `-T` (the version each dynamic symbol binds to) and `-p` (the version
//! references, `.gnu.version_r`, which the loader checks whether or not a
//! symbol uses them).

use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The newest glibc the binaries may need.
const BASELINE: [u32; 2] = [2, 17];

const REBUILD: &str = "build and package them as ./scripts/test.sh does: scripts/build-lib-glibc217.sh, then \
     target/release/wheeltrack fmu --library target/x86_64-unknown-linux-gnu/release/libwheeltrack.so --out fmu/WheelTrack.fmu";

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("glibc-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn objdump(flag: &str, file: &Path) -> String {
    let out = Command::new("objdump").arg(flag).arg(file).output().unwrap_or_else(|e| {
        panic!("cannot run `objdump` ({e}): this test needs binutils (apt-get install binutils) to read the glibc versions")
    });
    assert!(out.status.success(), "objdump {flag} {} failed: {}", file.display(), String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// `GLIBC_2.2.5` → `Some([2, 2, 5])`; `GLIBC_PRIVATE` → `None`.
fn glibc_version(word: &str) -> Option<Vec<u32>> {
    word.strip_prefix("GLIBC_")?.split('.').map(|n| n.parse().ok()).collect()
}

/// Every GLIBC_* version a binary needs, each with what needs it: from
/// `objdump -T` the dynamic symbol (`pow (GLIBC_2.29)`), from `objdump -p`'s
/// "Version References" the library (`required from libm.so.6`).
fn glibc_needs(dynamic_symbols: &str, private_headers: &str) -> Vec<(String, String)> {
    let mut needs = Vec::new();
    for line in dynamic_symbols.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        if let Some(version) = words.iter().map(|w| w.trim_matches(|c| c == '(' || c == ')')).find(|w| w.starts_with("GLIBC_")) {
            let symbol = words.last().unwrap();
            needs.push((version.to_string(), format!("symbol {symbol}")));
        }
    }
    let references = private_headers.split("Version References:").nth(1).unwrap_or("");
    let mut library = "";
    for line in references.lines().skip(1).take_while(|l| !l.trim().is_empty()) {
        if let Some(name) = line.trim().strip_prefix("required from ") {
            library = name.trim_end_matches(':');
        } else if let Some(version) = line.split_whitespace().last().filter(|w| w.starts_with("GLIBC_")) {
            needs.push((version.to_string(), format!("version reference of {library}")));
        }
    }
    needs
}

/// The needs above [`BASELINE`] (and any GLIBC_PRIVATE), as messages.
fn above_baseline(needs: &[(String, String)]) -> Vec<String> {
    needs
        .iter()
        .filter(|(version, _)| glibc_version(version).is_none_or(|v| v.as_slice() > BASELINE.as_slice()))
        .map(|(version, what)| format!("{what} needs {version}"))
        .collect()
}

fn assert_loads_on_glibc_2_17(binary: &Path, what: &str) {
    let needs = glibc_needs(&objdump("-T", binary), &objdump("-p", binary));
    let symbols = needs.iter().filter(|(_, w)| w.starts_with("symbol")).count();
    assert!(symbols > 0, "{what} ({}): objdump -T shows no GLIBC_ symbol version at all: nothing was checked", binary.display());
    assert!(
        needs.iter().any(|(_, w)| w == "version reference of libc.so.6"),
        "{what} ({}): objdump -p shows no version reference of libc.so.6: nothing was checked",
        binary.display()
    );
    let newest = needs.iter().filter_map(|(v, _)| glibc_version(v)).max().unwrap();
    let newer = above_baseline(&needs);
    assert!(
        newer.is_empty(),
        "{what} ({}) does not load on glibc 2.17: {} (build it with scripts/build-lib-glibc217.sh)",
        binary.display(),
        newer.join(", ")
    );
    let newest: Vec<String> = newest.iter().map(u32::to_string).collect();
    println!("{what}: {symbols} symbols with a GLIBC version, the newest GLIBC_{}", newest.join("."));
}

#[test]
fn the_fmu_binary_needs_at_most_glibc_2_17() {
    let fmu = Path::new(ROOT).join("fmu/WheelTrack.fmu");
    let file = std::fs::File::open(&fmu).unwrap_or_else(|e| panic!("{}: {e}: {REBUILD}", fmu.display()));
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let mut entry = archive.by_name(wheeltrack::fmi2::package::BINARY_PATH).expect("the FMU has its linux64 binary");
    let binary = scratch("fmu").join("WheelTrack.so");
    std::io::copy(&mut entry, &mut std::fs::File::create(&binary).unwrap()).unwrap();
    assert_loads_on_glibc_2_17(&binary, "the FMU's binaries/linux64/WheelTrack.so");
}

/// The library as `scripts/install-c.sh --no-build` installs it (the file it
/// picks, not a path this test assumes).
#[test]
fn the_installed_c_library_needs_at_most_glibc_2_17() {
    let prefix = scratch("install");
    let out = Command::new(Path::new(ROOT).join("scripts/install-c.sh")).arg("--prefix").arg(&prefix).arg("--no-build").output().unwrap();
    assert!(out.status.success(), "install-c.sh --no-build failed: {}{REBUILD}", String::from_utf8_lossy(&out.stderr));
    let version = env!("CARGO_PKG_VERSION");
    assert_loads_on_glibc_2_17(&prefix.join(format!("lib/libwheeltrack.so.{version}")), "the installed libwheeltrack.so");
}

/// The check finds what the native build on a current system needs (lines
/// as objdump 2.40 prints them), so a regression cannot pass unnoticed.
#[test]
fn newer_symbol_versions_are_named() {
    let symbols = "\
0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.2.5) memset
0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.35) hypot
0000000000000000  w   DF *UND*\t0000000000000000 (GLIBC_2.30) gettid
0000000000000000      DF *UND*\t0000000000000000  GLIBC_2.17  clock_gettime
000000000002a0b0 g    DF .text\t0000000000000005  Base        fmi2DoStep
";
    let headers = "\
Version References:
  required from libdl.so.2:
    0x0d696917 0x00 08 GLIBC_2.2.5
  required from libc.so.6:
    0x069691b4 0x00 10 GLIBC_2.34
    0x09691a75 0x00 02 GLIBC_2.2.5
    0x0963cf85 0x00 11 GLIBC_PRIVATE

";
    let needs = glibc_needs(symbols, headers);
    assert_eq!(needs.len(), 8, "{needs:?}");
    assert_eq!(
        above_baseline(&needs),
        [
            "symbol hypot needs GLIBC_2.35",
            "symbol gettid needs GLIBC_2.30",
            "version reference of libc.so.6 needs GLIBC_2.34",
            "version reference of libc.so.6 needs GLIBC_PRIVATE",
        ]
    );
}

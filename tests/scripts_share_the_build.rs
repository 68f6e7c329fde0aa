//! `./scripts/test.sh` right after `./scripts/run-default.sh` rebuilds
//! nothing the main job built: every cargo invocation of the scripts and of
//! the Python test fixtures uses the release profile with the default
//! features, no other target, target directory or compiler flags. (With
//! these, `cargo build --release`'s units are a subset of `cargo build
//! --release --all-targets`'s, with the same hashes: the dev-dependency
//! cbindgen only adds units of its own.)
//!
//! The one other build is the library for glibc 2.17 and later, `cargo
//! zigbuild --release --lib --target x86_64-unknown-linux-gnu.2.17`, only in
//! `scripts/build-lib-glibc217.sh`: the same profile and features, its units
//! in target/x86_64-unknown-linux-gnu/ and its build scripts the native
//! build's (cargo-zigbuild keeps its linker off host units when the target is
//! the host), so it neither rebuilds nor dirties the native build. Every
//! script that packages the FMU runs it and passes that library to `wheeltrack
//! fmu --library`.

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every line of the scripts and the pytest fixtures that runs cargo.
fn cargo_lines() -> Vec<(String, String)> {
    let mut files: Vec<_> = std::fs::read_dir(Path::new(ROOT).join("scripts"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "sh"))
        .collect();
    files.push(Path::new(ROOT).join(".ci/run"));
    files.push(Path::new(ROOT).join("tests/python/conftest.py"));
    let mut lines = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let name = f.strip_prefix(ROOT).unwrap().display().to_string();
        for l in text.lines().filter(|l| !l.trim_start().starts_with('#')) {
            for word in ["RUSTFLAGS", "CARGO_TARGET_DIR", "CARGO_PROFILE", "CARGO_BUILD"] {
                assert!(!l.contains(word), "{name}: {l:?} sets {word}: the builds would no longer be shared");
            }
            if l.contains("cargo ") || l.contains("\"cargo\"") {
                lines.push((name.clone(), l.to_string()));
            }
        }
    }
    lines
}

#[test]
fn every_cargo_build_of_the_scripts_is_the_same_release_build() {
    let lines = cargo_lines();
    assert!(lines.iter().any(|(f, _)| f.ends_with("run-default.sh")), "{lines:?}");
    assert!(lines.iter().any(|(f, _)| f.ends_with("test.sh")), "{lines:?}");
    for (file, line) in &lines {
        let words: Vec<&str> = line.split(|c: char| c.is_whitespace() || matches!(c, '"' | ',' | '(' | ')')).filter(|w| !w.is_empty()).collect();
        let Some(k) = words.iter().position(|w| *w == "cargo") else { continue };
        let zig = words.get(k + 1) == Some(&"zigbuild");
        if !zig && !matches!(words.get(k + 1), Some(&"build" | &"test" | &"clippy" | &"run")) {
            continue;
        }
        assert!(words.contains(&"--release"), "{file}: {line:?} is not a release build");
        let mut flags = vec!["--features", "--all-features", "--no-default-features", "--profile", "--target-dir", "--config"];
        if zig {
            assert!(file.ends_with("build-lib-glibc217.sh"), "{file}: {line:?}: the zig build belongs in scripts/build-lib-glibc217.sh");
            let target = words.iter().position(|w| *w == "--target").and_then(|t| words.get(t + 1));
            assert_eq!(target, Some(&ZIG_TARGET), "{file}: {line:?} builds for glibc 2.17 on x86_64");
            assert!(words.contains(&"--lib"), "{file}: {line:?} builds only the library");
        } else {
            flags.push("--target");
        }
        for flag in flags {
            assert!(!words.contains(&flag), "{file}: {line:?} uses {flag}: its units would not be the main job's");
        }
    }
    let zig: Vec<_> = lines.iter().filter(|(_, l)| l.contains("cargo zigbuild")).collect();
    assert_eq!(zig.len(), 1, "one zig build: {zig:?}");
}

const ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// The glibc-2.17 library, where the zig build writes it.
const ZIG_LIBRARY: &str = "target/x86_64-unknown-linux-gnu/release/libwheeltrack.so";

/// Every script that packages the FMU (or installs the C library) builds the
/// glibc-2.17 library first and uses it, never the native one.
#[test]
fn the_scripts_ship_the_glibc_2_17_library() {
    let mut packaging = Vec::new();
    for entry in std::fs::read_dir(Path::new(ROOT).join("scripts")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "sh") {
            continue;
        }
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let code: Vec<&str> = text.lines().filter(|l| !l.trim_start().starts_with('#')).collect();
        let packages: Vec<&&str> = code.iter().filter(|l| l.contains("wheeltrack fmu")).collect();
        for line in &packages {
            assert!(line.contains(&format!("--library {ZIG_LIBRARY}")), "{name}: {line:?} packages the FMU without --library {ZIG_LIBRARY}");
        }
        if !packages.is_empty() {
            let builds = code.iter().position(|l| l.contains("build-lib-glibc217.sh"));
            let first = code.iter().position(|l| l.contains("wheeltrack fmu"));
            assert!(builds.is_some_and(|b| Some(b) < first), "{name}: runs scripts/build-lib-glibc217.sh before `wheeltrack fmu`");
            packaging.push(name);
        }
    }
    packaging.sort();
    assert_eq!(packaging, ["bench.sh", "build_fmu.sh", "run-default.sh", "test.sh"]);
    let install = std::fs::read_to_string(Path::new(ROOT).join("scripts/install-c.sh")).unwrap();
    assert!(install.contains(&format!("lib=\"$root/{ZIG_LIBRARY}\"")), "install-c.sh installs {ZIG_LIBRARY}");
    assert!(install.contains("\"$root/scripts/build-lib-glibc217.sh\""), "install-c.sh builds it");
    let conftest = std::fs::read_to_string(Path::new(ROOT).join("tests/python/conftest.py")).unwrap();
    let fixture = conftest.lines().find(|l| l.contains("\"fmu\", ")).expect("the pytest fixture that packages the FMU");
    assert!(fixture.contains("\"--library\", glibc217_library"), "conftest.py packages the glibc-2.17 library: {fixture:?}");
    let path = ZIG_LIBRARY.split('/').map(|p| format!("{p:?}")).collect::<Vec<_>>().join(" / ");
    assert!(conftest.contains(&format!("ROOT / {path}\n")), "conftest.py's GLIBC217_LIBRARY is {ZIG_LIBRARY}");
}

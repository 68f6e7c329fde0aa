//! `./scripts/test.sh` right after `./scripts/run-default.sh` rebuilds
//! nothing the main job built: every cargo invocation of the scripts and of
//! the Python test fixtures uses the release profile with the default
//! features, no other target, target directory or compiler flags. (With
//! these, `cargo build --release`'s units are a subset of `cargo build
//! --release --all-targets`'s, with the same hashes: the dev-dependency
//! cbindgen only adds units of its own.)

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
        if !matches!(words.get(k + 1), Some(&"build" | &"test" | &"clippy" | &"run")) {
            continue;
        }
        assert!(words.contains(&"--release"), "{file}: {line:?} is not a release build");
        for flag in ["--features", "--all-features", "--no-default-features", "--profile", "--target", "--target-dir", "--config"] {
            assert!(!words.contains(&flag), "{file}: {line:?} uses {flag}: its units would not be the main job's");
        }
    }
}

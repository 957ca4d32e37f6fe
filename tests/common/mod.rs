//! Helpers shared by the end-to-end tests: running the `mrsim` binary and scratch files.
#![allow(dead_code)] // each test crate uses its own subset

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the built `mrsim` with `args`.
pub fn mrsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mrsim")).args(args).output().expect("run mrsim")
}

/// A path for `name` in a per-suite scratch folder under the cargo target directory.
pub fn scratch(suite: &str, name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(suite);
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Reads the JSON file at `path`.
pub fn read_json(path: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()))
}

/// The repository root.
// The folder cargo gives the running test, not the one it was compiled in: a build directory
// shared by checkouts at different paths (as `.ci/run`'s is) keeps one test binary for all.
pub fn root() -> std::path::PathBuf {
    std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR").into()
}

/// The project virtual environment's Python (`MRSIM_VENV`, else `.venv`), where `scripts/test`
/// installs the Python test tools.
pub fn python() -> PathBuf {
    let venv = std::env::var_os("MRSIM_VENV").map_or_else(|| root().join(".venv"), PathBuf::from);
    venv.join("bin").join("python")
}

/// Runs `cmd`, failing loudly if it cannot start or fails; returns stdout and stderr.
pub fn run_tool(cmd: &mut Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| {
        panic!("{what} could not be started ({e}); run scripts/test, which installs it")
    });
    let text =
        format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{what} failed:\n{text}");
    text
}

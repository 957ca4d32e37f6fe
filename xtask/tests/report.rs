//! `xtask report` regenerates docs/validation.md from the studies; the committed file must be
//! what the code computes, so every number in it traces to a computation (and a change to the
//! physics that moves a published comparison shows up as a failing check, not a stale document).
//!
//! Exact: the report runs on rustfft's scalar kernels and re-runs itself on glibc's baseline libm
//! kernels, so the document is the same on every x86-64 CPU (xtask/src/report/check.rs says why a
//! tolerance would not do: FMA builds of libm move published digits).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the built `xtask` with `args`.
fn xtask(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_xtask")).args(args).output().expect("run xtask")
}

/// The repository root (this crate's parent).
// The folder cargo gives the running test, not the one it was compiled in: a build directory
// shared by checkouts at different paths (as `.ci/run`'s is) keeps one test binary for all.
fn root() -> std::path::PathBuf {
    Path::new(&std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR"))
        .join("..")
}

/// A path for `name` in a scratch folder under the cargo target directory.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("xtask_report");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn validation_document_is_current() {
    let doc = root().join("docs/validation.md");
    let out = xtask(&["report", "--check", "--out", doc.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    // A document that differs is an error naming the first differing line and the numbers.
    let stale = scratch("stale.md");
    std::fs::write(&stale, std::fs::read_to_string(&doc).unwrap().replacen("0.", "9.", 1)).unwrap();
    let out = xtask(&["report", "--check", "--out", stale.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("first difference at line"), "{err}");
}

//! The URDF files in `urdf/` are accepted by the established URDF tools and are what
//! `urdf/generate.py` writes.
//!
//! `check_urdf` comes from Debian's liburdfdom-tools and yourdfpy from the project virtual
//! environment; `scripts/test` installs both. A missing tool fails these tests.

use std::path::PathBuf;
use std::process::Command;

const CONFIGS: [&str; 5] = ["pyramid", "vertical", "trapezoid", "vee", "hexapod"];

fn urdf_files() -> Vec<PathBuf> {
    CONFIGS.iter().map(|c| root().join("urdf").join(format!("{c}.urdf"))).collect()
}

mod common;
use common::{python as venv_python, root, run_tool as run};

/// urdfdom's `check_urdf` parses every configuration into a tree rooted at the floor.
#[test]
fn check_urdf_accepts_every_configuration() {
    for f in urdf_files() {
        let text = run(Command::new("check_urdf").arg(&f), &format!("check_urdf {}", f.display()));
        assert!(text.contains("root Link: floor"), "{text}");
    }
}

/// yourdfpy loads and validates every configuration.
#[test]
fn yourdfpy_loads_every_configuration() {
    let script = root().join("tests/python/load_urdf.py");
    run(
        Command::new(venv_python()).arg(script).args(urdf_files()),
        "yourdfpy (tests/python/load_urdf.py)",
    );
}

/// The committed files are exactly what the documented generator writes (no hand edits).
#[test]
fn urdf_files_are_up_to_date_with_their_generator() {
    run(
        Command::new("python3").arg(root().join("urdf/generate.py")).arg("--check"),
        "urdf/generate.py --check",
    );
}

/// The identification (urdf/identify.py: SciPy least_squares on the reference model, through this
/// build's `mrsim modes`) reproduces urdf/identified.json, the parameters the URDF files are
/// generated from: the committed geometry is the fit's output, not a hand edit.
#[test]
fn identified_parameters_are_the_fit_output() {
    run(
        Command::new(venv_python())
            .arg(root().join("urdf/identify.py"))
            .arg("--check")
            .env("MRSIM", env!("CARGO_BIN_EXE_mrsim")),
        "urdf/identify.py --check",
    );
}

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
///
/// Exact text is right here: generate.py is our code, plain Python arithmetic and `math`
/// functions on the committed parameters, run on glibc's baseline libm kernels (it re-executes
/// itself with them), which every x86-64 CPU executes alike.
#[test]
fn urdf_files_are_up_to_date_with_their_generator() {
    run(
        Command::new("python3").arg(root().join("urdf/generate.py")).arg("--check"),
        "urdf/generate.py --check",
    );
}

/// `urdf/identify.py --check` on `file` with extra arguments; its exit status and output.
fn identify_check(file: &std::path::Path, extra: &[&str]) -> (bool, String) {
    let out = Command::new(venv_python())
        .arg(root().join("urdf/identify.py"))
        .args(["--check", "--file", file.to_str().unwrap()])
        .args(extra)
        .env("MRSIM", env!("CARGO_BIN_EXE_mrsim"))
        .output()
        .expect("run urdf/identify.py (scripts/test installs SciPy in the project venv)");
    let text =
        format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    (out.status.success(), text)
}

/// The identification (urdf/identify.py: SciPy least_squares on the reference model, through this
/// build's `mrsim modes`): urdf/identified.json, the parameters the URDF files are generated from,
/// is a solution of the fit on this machine — the targets it records are the model's at its
/// values, and a refit started 1 % of each bound width away returns to it within 1e-3 of the
/// bound width and 1e-6 of the cost (identify.py argues these tolerances). Not text equality:
/// SciPy's trust-region steps run on the LAPACK kernels OpenBLAS picks for the CPU, so another
/// CPU reaches the same optimum by another path, in its sixth or seventh digit.
#[test]
fn identified_parameters_are_a_solution_of_the_fit() {
    let (ok, text) = identify_check(&root().join("urdf/identified.json"), &[]);
    assert!(ok, "urdf/identify.py --check failed:\n{text}");
}

/// Another CPU's path, simulated: a refit from a start 3 % away with SciPy's Jacobian scaling
/// (another sequence of trust-region steps) still accepts the committed file; a file whose
/// parameter is moved by 1 % of its bound width is refused, naming the parameter.
#[test]
fn the_check_holds_on_another_path_and_refuses_a_moved_parameter() {
    let committed = root().join("urdf/identified.json");
    let (ok, text) = identify_check(&committed, &["--start-offset", "0.03", "--x-scale", "jac"]);
    assert!(ok, "another refit path refused the committed file:\n{text}");

    let mut json = common::read_json(&committed);
    let p = &mut json["parameters"]["spring_inset"];
    let width = p["upper"].as_f64().unwrap() - p["lower"].as_f64().unwrap();
    p["value"] = (p["value"].as_f64().unwrap() + 0.01 * width).into();
    let moved = common::scratch("urdf_tools", "identified_moved.json");
    std::fs::write(&moved, serde_json::to_string_pretty(&json).unwrap()).unwrap();
    let (ok, text) = identify_check(&moved, &[]);
    assert!(!ok, "a parameter moved by 1 % of its bound width passed:\n{text}");
    assert!(text.contains("spring_inset: the refit ends at"), "{text}");
}

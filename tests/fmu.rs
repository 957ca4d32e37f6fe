//! The packaged FMU in third-party importers: fmpy (validation, simulation in every control mode
//! against the Rust library, misuse suite) and OSP's libcosim; and the README's fmpy example.
//!
//! The numbers are ours in both paths (the importers only pass them through), so the comparisons
//! are tight but not exact: 1e-12 through fmpy, 1e-9 through libcosim, whose clock counts integer
//! nanoseconds.
//!
//! The Python tools come from the project virtual environment that `scripts/test` installs; a
//! missing tool fails these tests.

use models::damper::DamperDataSet;
use models::leg::{DamperLeg, LegConfig, LegInputs, LegOutputs};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

mod common;
use common::{python, root, run_tool};

fn scratch() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmu");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Packages the FMU once per test run with `mrsim fmu`, as a user would. The shared library is
/// built by `cargo build --workspace` (scripts/test does it first; `cargo test` alone builds
/// the FMU crate only as an rlib).
fn fmu_path() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let out = scratch().join("MRDamperLeg.fmu");
        let status = Command::new(env!("CARGO_BIN_EXE_mrsim"))
            .args(["fmu", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            status.status.success(),
            "mrsim fmu failed: {}",
            String::from_utf8_lossy(&status.stderr)
        );
        out
    })
}

fn run_python(args: &[&std::ffi::OsStr], what: &str) -> String {
    run_tool(Command::new(python()).args(args), what)
}

fn config(mode: i32) -> LegConfig {
    let mode = fmu::variables::default_control_mode(mode).expect("a control_mode value");
    LegConfig {
        dataset: DamperDataSet::builtin("gse").unwrap(),
        q_star_m: -0.0762,
        mode,
        phi_max_a: 2.5,
        coil_lag_s: 0.025,
        characterization_temperature_c: 50.0,
        scatter: models::damper::DamperScatter::NOMINAL,
        sensing: models::control::ic_box::Sensing::Ideal,
    }
}

fn inputs_at(t: f64) -> LegInputs {
    let w = 2.0 * std::f64::consts::PI * 2.0;
    LegInputs {
        stroke_m: -0.0762 + 0.00635 * (w * t).sin(),
        stroke_velocity_mps: 0.00635 * w * (w * t).cos(),
        stroke_acceleration_mps2: -0.00635 * w * w * (w * t).sin(),
        upper_velocity_z_mps: 0.05 * (1.3 * w * t).cos(),
        upper_displacement_z_m: 0.004 * (1.3 * w * t).sin(),
        force_command_n: -300.0 * (0.7 * w * t).cos(),
        temperature_c: 40.0 + 20.0 * (0.5 * w * t).sin(),
        accel_body_mps2: [0.0, 0.0, models::units::G - 0.05 * 1.3 * w * (1.3 * w * t).sin()],
    }
}

/// The numbers of a CSV file the Python scripts write, below its header.
fn csv_rows(path: &Path) -> Vec<Vec<f64>> {
    let csv = std::fs::read_to_string(path).unwrap();
    csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect()
}

/// The library leg's outputs at the start and after each of `n` steps of `h`, driven by `u(t)`:
/// what an FMU simulation of the same leg must write row by row.
fn library_series(
    leg: &mut DamperLeg,
    u: impl Fn(f64) -> LegInputs,
    n: usize,
    h: f64,
) -> Vec<[f64; 5]> {
    let mut expected = vec![outputs_array(&leg.outputs(&u(0.0)).unwrap())];
    for k in 0..n {
        let inputs = u(k as f64 * h);
        leg.step(&inputs, h).unwrap();
        expected.push(outputs_array(&leg.outputs(&inputs).unwrap()));
    }
    expected
}

/// Each row of an FMU's output CSV (time first) against the library's, to 1e-12 relative.
fn assert_rows_match(rows: &[Vec<f64>], expected: &[[f64; 5]], what: &str) {
    for (k, (row, exp)) in rows.iter().zip(expected).enumerate() {
        for (j, (&got, &want)) in row[1..].iter().zip(exp).enumerate() {
            let tol = 1e-12 * want.abs().max(1e-9);
            assert!((got - want).abs() <= tol, "{what}, row {k}, output {j}: {got} vs {want}");
        }
    }
}

fn outputs_array(o: &LegOutputs) -> [f64; 5] {
    [o.force_n, o.current_cmd_a, o.current_a, o.power_w, o.desired_force_n]
}

/// fmpy validates the FMU, and `simulate_fmu` with an input table gives, in every control mode,
/// the outputs of the Rust library driven by the same inputs with the same step, to 1e-12.
/// fmpy applies the inputs at t, calls doStep(t, h) and records the outputs at t + h, which the
/// library reproduces as step(u(t), h) then outputs(u(t)).
#[test]
fn fmpy_simulation_equals_the_library_in_every_mode() {
    let (h, n) = (1e-3, 600usize);
    let dir = scratch().join("fmpy");
    std::fs::create_dir_all(&dir).unwrap();
    let inputs_csv = dir.join("inputs.csv");
    let mut text = String::from(
        "time,stroke_m,stroke_velocity_mps,stroke_acceleration_mps2,upper_velocity_z_mps,upper_displacement_z_m,force_command_n,temperature_c\n",
    );
    for k in 0..=n {
        let t = k as f64 * h;
        let u = inputs_at(t);
        let values: Vec<String> = u.to_array().iter().map(|v| format!("{v:?}")).collect();
        text.push_str(&format!("{t:?},{}\n", values.join(",")));
    }
    std::fs::write(&inputs_csv, text).unwrap();
    let stop = format!("{:?}", n as f64 * h);
    run_python(
        &[
            root().join("tests/python/fmu_fmpy.py").as_os_str(),
            fmu_path().as_os_str(),
            inputs_csv.as_os_str(),
            dir.as_os_str(),
            "0.001".as_ref(),
            stop.as_ref(),
        ],
        "fmpy simulation",
    );
    for mode in 1..=5 {
        let rows = csv_rows(&dir.join(format!("outputs_{mode}.csv")));
        assert_eq!(rows.len(), n + 1, "mode {mode}: rows");
        let mut leg = DamperLeg::new(config(mode)).unwrap();
        let expected = library_series(&mut leg, inputs_at, n, h);
        assert_rows_match(&rows, &expected, &format!("mode {mode} (fmpy vs library)"));
        let active = expected.iter().filter(|o| o[2] > 0.0).count();
        if mode != 1 {
            assert!(active > n / 4, "mode {mode}: the current must be exercised");
        }
    }
}

/// The FMU as the IC box (`sensing` = ic-box) run by FMPy from an accelerometer signal, with no
/// upper-attachment velocity or displacement given: validated, and in Skyhook and Sliding Mode
/// equal to the library's leg with the same box (seed 7) driven by the same inputs, to 1e-12.
#[test]
fn fmpy_runs_the_ic_box_from_an_accelerometer_signal() {
    let (h, n) = (1e-3, 600usize);
    let dir = scratch().join("fmpy-ic-box");
    std::fs::create_dir_all(&dir).unwrap();
    let accel_only = |t: f64| LegInputs {
        upper_velocity_z_mps: 0.0,
        upper_displacement_z_m: 0.0,
        force_command_n: 0.0,
        ..inputs_at(t)
    };
    let mut text = String::from(
        "time,stroke_m,stroke_velocity_mps,stroke_acceleration_mps2,temperature_c,accel_x_body_mps2,accel_y_body_mps2,accel_z_body_mps2\n",
    );
    for k in 0..=n {
        let t = k as f64 * h;
        let u = accel_only(t);
        let values =
            [u.stroke_m, u.stroke_velocity_mps, u.stroke_acceleration_mps2, u.temperature_c]
                .into_iter()
                .chain(u.accel_body_mps2);
        let values: Vec<String> = values.map(|v| format!("{v:?}")).collect();
        text.push_str(&format!("{t:?},{}\n", values.join(",")));
    }
    let inputs_csv = dir.join("inputs.csv");
    std::fs::write(&inputs_csv, text).unwrap();
    let stop = format!("{:?}", n as f64 * h);
    let args = [
        root().join("tests/python/fmu_ic_box.py").into_os_string(),
        fmu_path().as_os_str().to_owned(),
        inputs_csv.into_os_string(),
        dir.clone().into_os_string(),
        "0.001".into(),
        stop.into(),
    ];
    let args: Vec<&std::ffi::OsStr> = args.iter().map(|a| a.as_os_str()).collect();
    run_python(&args, "fmpy IC box simulation");
    let sensing = models::control::ic_box::SensingSettings {
        seed: 7,
        ..models::control::ic_box::SensingSettings::ic_box()
    };
    for mode in [3, 4] {
        let rows = csv_rows(&dir.join(format!("ic_box_{mode}.csv")));
        assert_eq!(rows.len(), n + 1, "mode {mode}: rows");
        let set = DamperDataSet::builtin("gse").unwrap();
        let config = LegConfig { sensing: sensing.for_leg(set.stroke_m, 0), ..config(mode) };
        let mut leg = DamperLeg::new(config).unwrap();
        let expected = library_series(&mut leg, accel_only, n, h);
        assert_rows_match(&rows, &expected, &format!("mode {mode}"));
        if mode == 3 {
            let active = expected.iter().filter(|o| o[1] > 0.0).count();
            assert!(active > n / 4, "Skyhook commands current ({active} steps)");
        }
    }
}

/// An instance reset with fmi2Reset and set up again is a fresh one: a leg dropped leaves its
/// instance to the loaded FMU, the next leg of its name takes it back (reset), and 500 steps on
/// it give the outputs of 500 steps on the first instance, to the bit — in another control law
/// and sensing first, so that nothing of the first setup survives the reset.
#[test]
fn a_reset_instance_runs_like_a_fresh_one() {
    let fmu = cosim::legs::DamperFmu::load(fmu_path()).unwrap();
    let params = |mode: i32, sensing: &str| {
        let mut p = cosim::legs::LegParameters { control_mode: Some(mode), ..Default::default() };
        if sensing == "ic-box" {
            p.add_sensing(&models::control::ic_box::SensingSettings::ic_box(), 0).unwrap();
        }
        p
    };
    let run = |leg: &mut cosim::legs::FmuLeg| -> Vec<[f64; 5]> {
        use cosim::legs::LegUnit;
        (0..500)
            .map(|k| {
                let t = k as f64 * 1e-3;
                leg.set_inputs(&inputs_at(t)).unwrap();
                let o = outputs_array(&leg.outputs().unwrap());
                leg.step(t, 1e-3).unwrap();
                o
            })
            .collect()
    };
    let fresh = run(&mut fmu.instantiate("leg1", &params(3, "ideal")).unwrap());
    assert_eq!(fmu.spare_instances(), 1, "the dropped leg left its instance");
    let other = run(&mut fmu.instantiate("leg1", &params(4, "ic-box")).unwrap());
    assert_ne!(other, fresh);
    let mut reused = fmu.instantiate("leg1", &params(3, "ideal")).unwrap();
    assert_eq!(fmu.spare_instances(), 0, "the new leg took it back");
    assert_eq!(run(&mut reused), fresh);
}

/// OSP's libcosim (libcosimpy) loads and steps the FMU in the control law it set; its last
/// outputs equal the library's in that law (libcosim sets the `control_mode` Integer: it ignores
/// FMI Enumerations, which `control_mode` therefore is not).
#[test]
fn libcosim_steps_the_fmu() {
    let u = LegInputs {
        stroke_m: -0.07,
        stroke_velocity_mps: 0.12,
        stroke_acceleration_mps2: 1.5,
        upper_velocity_z_mps: 0.2,
        upper_displacement_z_m: 0.004,
        force_command_n: 0.0,
        temperature_c: 40.0,
        accel_body_mps2: [0.0, 0.0, models::units::G],
    };
    let mut currents = Vec::new();
    for mode in [1, 2, 3] {
        let out = scratch().join(format!("libcosim-{mode}.json"));
        run_python(
            &[
                root().join("tests/python/fmu_libcosim.py").as_os_str(),
                fmu_path().as_os_str(),
                out.as_os_str(),
                std::ffi::OsStr::new(&mode.to_string()),
            ],
            "libcosim",
        );
        let v: serde_json::Value = common::read_json(&out);
        let mut leg = DamperLeg::new(config(mode)).unwrap();
        for _ in 0..100 {
            leg.step(&u, 1e-3).unwrap();
        }
        let want = outputs_array(&leg.outputs(&u).unwrap());
        let got: Vec<f64> =
            v["outputs"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        for (g, w) in got.iter().zip(want) {
            // libcosim passes the step as integer nanoseconds converted back to seconds.
            assert!(
                (g - w).abs() <= 1e-9 * w.abs().max(1e-6),
                "mode {mode}: libcosim {got:?} vs library {want:?}"
            );
        }
        currents.push(want[2]);
    }
    // The laws differ, so the mode did reach the FMU: Off holds 0 A, Passive On φ_max, Skyhook
    // something raised.
    assert_eq!(currents[0], 0.0, "{currents:?}");
    assert!(currents[1] > currents[2] && currents[2] > 0.1, "{currents:?}");
}

/// Every misuse returns an error and the importer's process survives; instances are independent;
/// FMU state save/restore and serialization are bit-exact; instantiate/free cycles do not leak.
#[test]
fn misuse_suite_from_python() {
    let text = run_python(
        &[root().join("tests/python/fmu_misuse.py").as_os_str(), fmu_path().as_os_str()],
        "misuse suite",
    );
    assert!(text.contains("misuse suite: all"), "{text}");
}

/// The README's fmpy example runs as written, on the FMI 2.0 and the FMI 3.0 archive.
#[test]
fn readme_fmpy_example_runs() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let section =
        readme.split("## Using the FMU in your tool").nth(1).expect("README has the FMU section");
    let code = section
        .split("```python")
        .nth(1)
        .and_then(|s| s.split("```").next())
        .expect("README has an fmpy example");
    let script = scratch().join("readme_example.py");
    std::fs::write(&script, code).unwrap();
    for fmu in [fmu_path(), fmu3_path()] {
        let out = Command::new(python()).arg(&script).env("MRSIM_FMU", fmu).output().unwrap();
        assert!(
            out.status.success(),
            "README example failed on {}:\n{}{}",
            fmu.display(),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The README's variable table names every variable of the FMU, with its value reference, so the
/// documentation cannot drift from the generated modelDescription.xml.
#[test]
fn readme_lists_every_variable() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    for v in fmu::variables::variables() {
        let row = format!("| `{}` | {} |", v.name, v.vr);
        assert!(readme.contains(&row), "README lacks the row for {}", v.name);
    }
}

/// Loaded through the `fmi` crate, as the co-simulation master loads it, the FMU of either FMI
/// version reproduces the library bit for bit in every control mode (the FMU and in-process
/// paths agree exactly).
#[test]
fn fmi_crate_import_reproduces_the_library_bit_for_bit() {
    for fmu in [fmu_path(), fmu3_path()] {
        let out = Command::new(env!("CARGO_BIN_EXE_mrsim"))
            .arg("fmu")
            .arg("--check")
            .arg(fmu)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        assert!(text.contains("bit for bit"), "{}: {text}", fmu.display());
    }
}

/// A third-party FMU missing a documented variable, or declaring one with the wrong causality,
/// is rejected with a list of what is wrong.
#[test]
fn foreign_fmu_with_a_wrong_interface_is_named() {
    use std::io::{Read, Write};
    let mut src = zip::ZipArchive::new(std::fs::File::open(fmu_path()).unwrap()).unwrap();
    let broken = scratch().join("broken.fmu");
    let mut dst = zip::ZipWriter::new(std::fs::File::create(&broken).unwrap());
    for i in 0..src.len() {
        let mut f = src.by_index(i).unwrap();
        let name = f.name().unwrap().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            let text = text.replace("name=\"force_command_n\"", "name=\"force_cmd\"");
            let text = text.replacen("causality=\"output\"", "causality=\"local\"", 1);
            bytes = text.into_bytes();
        }
        dst.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        dst.write_all(&bytes).unwrap();
    }
    dst.finish().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mrsim"))
        .arg("fmu")
        .arg("--check")
        .arg(&broken)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(
        err.contains("missing input `force_command_n`")
            && err.contains("`damper_force_n` has causality"),
        "{err}"
    );
}

/// The names of an ELF64 little-endian file's sections (the section header table and its
/// string table, as the ELF specification lays them out).
fn elf_section_names(elf: &[u8]) -> Vec<String> {
    assert!(elf.starts_with(b"\x7fELF\x02\x01"), "not a little-endian ELF64 file");
    let u16_at = |o: usize| u16::from_le_bytes(elf[o..o + 2].try_into().unwrap()) as usize;
    let u32_at = |o: usize| u32::from_le_bytes(elf[o..o + 4].try_into().unwrap()) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(elf[o..o + 8].try_into().unwrap()) as usize;
    let (shoff, shentsize, shnum, shstrndx) =
        (u64_at(0x28), u16_at(0x3A), u16_at(0x3C), u16_at(0x3E));
    let header = |i: usize| shoff + i * shentsize;
    let strtab = u64_at(header(shstrndx) + 0x18);
    (0..shnum)
        .map(|i| {
            let start = strtab + u32_at(header(i));
            let len = elf[start..].iter().position(|b| *b == 0).unwrap();
            String::from_utf8_lossy(&elf[start..start + len]).into_owned()
        })
        .collect()
}

/// What we ship is stripped and small: the leg FMU's library carries no `.debug_*` section
/// (line tables stay in the build, for backtraces, not in the FMU) and is under 2 MB.
#[test]
fn the_shipped_leg_library_is_stripped_and_small() {
    let file = std::fs::File::open(fmu_path()).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let mut so = Vec::new();
    std::io::Read::read_to_end(
        &mut archive.by_name("binaries/linux64/MRDamperLeg.so").unwrap(),
        &mut so,
    )
    .unwrap();
    let names = elf_section_names(&so);
    assert!(names.iter().any(|n| n == ".dynsym"), "no dynamic symbols: {names:?}");
    let debug: Vec<_> = names.iter().filter(|n| n.starts_with(".debug")).collect();
    assert!(debug.is_empty(), "MRDamperLeg.so carries debug sections {debug:?}");
    assert!(so.len() < 2_000_000, "MRDamperLeg.so is {} bytes, not under 2 MB", so.len());
}

/// The leg FMU packaged for FMI 3.0 (`mrsim fmu --fmi-version 3`), once per test run.
fn fmu3_path() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let out = scratch().join("MRDamperLeg3.fmu");
        let status = Command::new(env!("CARGO_BIN_EXE_mrsim"))
            .args(["fmu", "--fmi-version", "3", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
        out
    })
}

/// The FMI 3.0 leg: FMPy validates it and simulates it to the bit of the FMI 2.0 FMU in every
/// law (one library serves both), and every misuse of the FMI 3.0 entry points — wrong state,
/// null arguments, NaN inputs, non-positive steps, a foreign state, a wrong instantiation token —
/// is fmi3Error with a logged message; threads, state round trips and instantiate/free cycles
/// as in FMI 2.0.
#[test]
fn fmi3_leg_passes_fmpy_and_the_misuse_suite() {
    let text = run_python(
        &[
            root().join("tests/python/fmu3_misuse.py").as_os_str(),
            fmu3_path().as_os_str(),
            fmu_path().as_os_str(),
        ],
        "FMI 3.0 leg suite",
    );
    assert!(text.contains("FMI 3.0 leg suite: all"), "{text}");
}

/// The highest GLIBC symbol version an ELF shared library needs, from its dynamic string table.
fn newest_glibc(elf: &[u8]) -> (u32, u32) {
    let names = elf_section_names(elf);
    let u64_at = |o: usize| u64::from_le_bytes(elf[o..o + 8].try_into().unwrap()) as usize;
    let (shoff, shentsize) = (u64_at(0x28), u16::from_le_bytes([elf[0x3A], elf[0x3B]]) as usize);
    let k = names.iter().position(|n| n == ".dynstr").expect("a .dynstr section");
    let header = shoff + k * shentsize;
    let (offset, size) = (u64_at(header + 0x18), u64_at(header + 0x20));
    elf[offset..offset + size]
        .split(|b| *b == 0)
        .filter_map(|s| std::str::from_utf8(s).ok()?.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut it = v.split('.').map(|x| x.parse::<u32>().ok());
            Some((it.next()??, it.next().flatten().unwrap_or(0)))
        })
        .max()
        .expect("the library needs some GLIBC version")
}

/// What we ship loads on older Linux: neither FMU library needs a GLIBC symbol version above the
/// manylinux2014 baseline, glibc 2.17 (they link through zig, `scripts/bin/mrsim-link`); this
/// machine's own glibc would give 2.34 and later.
#[test]
fn the_fmu_libraries_need_no_glibc_above_2_17() {
    for file in ["libmrdamperleg.so", "libsuspensionplant.so"] {
        let path = PathBuf::from(env!("CARGO_BIN_EXE_mrsim")).parent().unwrap().join(file);
        let elf = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let newest = newest_glibc(&elf);
        assert!(newest <= (2, 17), "{file} needs GLIBC_{}.{}", newest.0, newest.1);
    }
}

/// Two paths that must agree exactly: `mrsim run` with the FMI 3.0 leg, imported through the
/// `fmi` crate's FMI 3.0 importer, gives the FMI 2.0 leg's metrics to the bit (one library
/// behind both).
#[test]
fn an_fmi3_leg_drives_mrsim_run_like_the_fmi2_leg() {
    let run = |fmu: &Path, name: &str| {
        let json = scratch().join(name);
        let out = Command::new(env!("CARGO_BIN_EXE_mrsim"))
            .args(["run", "--duration", "5", "--no-rrd", "--damper-fmu"])
            .arg(fmu)
            .arg("--json")
            .arg(&json)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let value: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        value["metrics"].clone()
    };
    let (three, two) = (run(fmu3_path(), "run3.json"), run(fmu_path(), "run2.json"));
    assert!(three["m8"].as_f64().unwrap() > 0.0, "{three}");
    assert_eq!(three, two);
}

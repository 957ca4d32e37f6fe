//! The suspension as an SSP: `mrsim ssp`, the SuspensionPlant FMU, and the archive run by
//! libcosim, FMPy and our own master against `mrsim run`.
//!
//! `mrsim run --ssp` against `mrsim run` is exact (both are this build's code, run here); the
//! libcosim and FMPy runs are compared within 5 % (their masters couple by Jacobi, one step
//! behind; the README tables the differences).

mod common;

use common::{mrsim, python, read_json, root, run_tool, scratch};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// Steps of the default experiment: 60 s at 1 ms.
const STEPS: usize = 60_000;

fn ok(out: &std::process::Output) -> String {
    let text =
        format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{text}");
    text
}

/// The default experiment's archive, written once.
fn default_ssp() -> &'static Path {
    static SSP: OnceLock<PathBuf> = OnceLock::new();
    SSP.get_or_init(|| {
        let out = scratch("ssp", "suspension.ssp");
        ok(&mrsim(&["ssp", "--out", out.to_str().unwrap()]));
        out
    })
}

/// `mrsim run` on the default experiment (the scene, four leg FMUs, 60 s at 1 ms), once.
fn default_run() -> &'static serde_json::Value {
    static RUN: OnceLock<serde_json::Value> = OnceLock::new();
    RUN.get_or_init(|| {
        let json = scratch("ssp", "run.json");
        ok(&mrsim(&["run", "--no-rrd", "--json", json.to_str().unwrap()]));
        read_json(&json)
    })
}

/// Validates the archive at `ssp` against the SSP 1.0 schemas.
fn validate(ssp: &Path) {
    let script = root().join("tests/python/ssp_validate.py");
    let text = run_tool(Command::new(python()).arg(script).arg(ssp), "SSP validation");
    assert!(text.contains("valid against the SSP 1.0 schemas"), "{text}");
}

/// The README's script for `tool` (scripts/ssp/TOOL_run.py): runs `steps` steps of `ssp` and
/// writes the response CSV `out`.
fn run_in(tool: &str, ssp: &Path, out: &Path, steps: usize) -> String {
    let script = root().join(format!("scripts/ssp/{tool}_run.py"));
    run_tool(Command::new(python()).arg(script).arg(ssp).arg(out).arg(steps.to_string()), tool)
}

/// The metrics `mrsim metrics` computes from a tool's response CSV, with the bands centred where
/// `mrsim run` centred them.
fn metrics_of(csv: &Path, run: &serde_json::Value) -> serde_json::Value {
    // In the order `--mode-frequencies` takes them.
    let freqs: Vec<String> =
        ["rocking1_x", "rocking1_y", "rocking2_x", "rocking2_y", "vertical", "yaw"]
            .iter()
            .map(|n| format!("{:?}", run["mode_frequencies_hz"][n].as_f64().expect(n)))
            .collect();
    let json = csv.with_extension("json");
    ok(&mrsim(&[
        "metrics",
        "--response",
        csv.to_str().unwrap(),
        "--mode-frequencies",
        &freqs.join(","),
        "--json",
        json.to_str().unwrap(),
    ]));
    read_json(&json)
}

/// m1–m8 of `tool` within 5 % of `mrsim run`'s (the issue's tolerance; the Jacobi masters delay
/// every connection by one 1 ms step, which the README quantifies).
fn agrees_with_mrsim_run(tool: &str) {
    let csv = scratch("ssp", &format!("{tool}.csv"));
    run_in(tool, default_ssp(), &csv, STEPS);
    let run = default_run();
    let theirs = metrics_of(&csv, run);
    for k in 1..=8 {
        let key = format!("m{k}");
        let (want, got) =
            (run["metrics"][&key].as_f64().unwrap(), theirs["metrics"][&key].as_f64().unwrap());
        let rel = (got - want).abs() / want.abs();
        assert!(
            rel < 0.05,
            "{tool} {key} = {got} against mrsim run's {want} ({:.1} %)",
            100.0 * rel
        );
    }
}

/// The archive validates against the SSP 1.0 schemas (FMPy's XSDs through lxml), has one leg
/// component per damper and seven connections per leg, for a four- and a six-legged
/// configuration.
#[test]
fn the_archive_is_valid_ssp_with_every_leg_connected() {
    validate(default_ssp());
    let hexapod = scratch("ssp", "hexapod.ssp");
    ok(&mrsim(&[
        "ssp",
        "--config",
        "hexapod",
        "--control",
        "smc",
        "--out",
        hexapod.to_str().unwrap(),
    ]));
    validate(&hexapod);
    let ssd = unzipped(&hexapod, "SystemStructure.ssd");
    assert_eq!(ssd.matches("<ssd:Component ").count(), 7, "plant + 6 legs");
    assert_eq!(ssd.matches("<ssd:Connection ").count(), 6 * 7);
    let ssv = unzipped(&hexapod, "resources/leg6.ssv");
    assert!(ssv.contains(r#"name="control_mode"><ssv:Integer value="4"/>"#), "{ssv}");
    // FMPy cannot set the plant's `config` String: its script refuses rather than quietly run
    // the Pyramid.
    let script = root().join("scripts/ssp/fmpy_run.py");
    let out = Command::new(python())
        .arg(script)
        .arg(&hexapod)
        .arg(scratch("ssp", "hexapod_fmpy.csv"))
        .arg("10")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && text.contains("plant.config = 'hexapod'"), "{text}");
}

/// Centralized Skyhook is refused with the reason, a bad configuration is named, and a floor the
/// plant FMU would refuse (a scale past f64, a coarse step, too long) is refused when written.
#[test]
fn the_archive_refuses_what_it_cannot_carry() {
    let out = scratch("ssp", "refused.ssp");
    let central = mrsim(&["ssp", "--control", "central-skyhook", "--out", out.to_str().unwrap()]);
    assert!(!central.status.success());
    let text = String::from_utf8_lossy(&central.stderr);
    assert!(text.contains("decentralized laws") && text.contains("Jacobi"), "{text}");
    let bad = mrsim(&["ssp", "--config", "nowhere.urdf", "--out", out.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&bad.stderr).contains("nowhere.urdf"));
    // What the plant FMU would refuse at initialization, the archive refuses when written.
    for (args, says) in [
        (["--scale", "1e308"], "the floor scale 1e308"),
        (["--dt", "0.5"], "the step 0.5 s must lie in (0, 0.05] s"),
        (["--duration", "1e9"], "more than the 2000000 a floor may have"),
    ] {
        let bad = mrsim(&[&["ssp", "--out", out.to_str().unwrap()][..], &args[..]].concat());
        let text = String::from_utf8_lossy(&bad.stderr);
        assert!(!bad.status.success() && text.contains(says), "{args:?}: {text}");
    }
    assert!(!out.exists(), "a refused archive leaves no file");
}

/// The SuspensionPlant FMU alone: fmpy's validator, every misuse an fmi2Error with its logged
/// reason, independent instances, bit-exact state restore and serialization, no leak.
#[test]
fn plant_fmu_misuse_suite() {
    let fmu = scratch("ssp", "SuspensionPlant.fmu");
    ok(&mrsim(&["fmu", "--plant", "--out", fmu.to_str().unwrap()]));
    let script = root().join("tests/python/plant_misuse.py");
    let text = run_tool(Command::new(python()).arg(script).arg(&fmu), "plant misuse suite");
    assert!(text.contains("all 18 checks passed"), "{text}");
}

/// libcosim runs the default experiment from the archive (its own parameter sets and step);
/// its top-corner m1–m8 agree with `mrsim run` within 5 %.
#[test]
fn libcosim_runs_the_default_experiment_like_mrsim_run() {
    agrees_with_mrsim_run("libcosim");
}

/// FMPy's simulate_ssp runs the default experiment from the archive; its m1–m8 agree with
/// `mrsim run` within 5 %.
#[test]
fn fmpy_runs_the_default_experiment_like_mrsim_run() {
    agrees_with_mrsim_run("fmpy");
}

/// Two independent paths that must agree exactly: `mrsim run --ssp` steps the archive's FMUs
/// (the plant FMU and four leg FMUs) Gauss–Seidel in the SSD's connection order, which is
/// `mrsim run`'s coupling, so every metric equals `mrsim run`'s bit for bit.
#[test]
fn our_master_runs_the_archive_bit_for_bit_like_mrsim_run() {
    let json = scratch("ssp", "ssp_run.json");
    ok(&mrsim(&[
        "run",
        "--ssp",
        default_ssp().to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]));
    let ours = read_json(&json);
    let run = default_run();
    assert_eq!(ours["mode_frequencies_hz"], run["mode_frequencies_hz"]);
    assert_eq!(ours["metrics"], run["metrics"]);
    assert_eq!(ours["steps"], STEPS);
    let conflict = mrsim(&["run", "--ssp", default_ssp().to_str().unwrap(), "--config", "vee"]);
    assert!(!conflict.status.success(), "--ssp with --config must be refused");
}

/// `mrsim ssp` stores its FMUs uncompressed; an archive whose every entry is deflated (as other
/// SSP tools write them) is read by the same master to the same metrics, bit for bit.
#[test]
fn a_deflated_archive_runs_like_the_stored_one() {
    let plant_fmu = |ssp: &Path| {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
        zip.by_name("resources/SuspensionPlant.fmu").unwrap().compression()
    };
    assert_eq!(plant_fmu(default_ssp()), zip::CompressionMethod::Stored);
    let deflated = scratch("ssp", "deflated.ssp");
    with_ssd(default_ssp(), &deflated, str::to_string);
    assert_eq!(plant_fmu(&deflated), zip::CompressionMethod::Deflated);
    let json = scratch("ssp", "deflated.json");
    let args = ["run", "--ssp", deflated.to_str().unwrap(), "--no-rrd", "--json"];
    ok(&mrsim(&[&args[..], &[json.to_str().unwrap()]].concat()));
    assert_eq!(read_json(&json)["metrics"], default_run()["metrics"]);
}

/// An archive with IC-box legs (`mrsim ssp --sensing ic-box`): its parameter sets select the box
/// with each leg's own seed, the plant's accelerometer outputs are connected to the legs, and our
/// master gives `mrsim run --sensing ic-box`'s metrics to the bit.
#[test]
fn an_ic_box_archive_runs_like_mrsim_run_with_the_ic_box() {
    let ssp = scratch("ssp", "icbox.ssp");
    let json = scratch("ssp", "icbox.json");
    ok(&mrsim(&["ssp", "--duration", "5", "--sensing", "ic-box", "--out", ssp.to_str().unwrap()]));
    let ssd = unzipped(&ssp, "SystemStructure.ssd");
    assert!(ssd.contains("endElement=\"leg4\" endConnector=\"accel_z_body_mps2\""), "{ssd}");
    let leg2 = unzipped(&ssp, "resources/leg2.ssv");
    assert!(leg2.contains("name=\"sensing\"") && leg2.contains("name=\"ic_box_seed\""), "{leg2}");
    assert!(
        leg2.contains(r#"name="ic_box_seed"><ssv:Integer value="2"/>"#),
        "leg 2 draws from seed 1 + 1: {leg2}"
    );
    ok(&mrsim(&["run", "--ssp", ssp.to_str().unwrap(), "--json", json.to_str().unwrap()]));
    let run_json = scratch("ssp", "icbox_run.json");
    let args = ["run", "--sensing", "ic-box", "--duration", "5", "--no-rrd", "--json"];
    ok(&mrsim(&[&args[..], &[run_json.to_str().unwrap()]].concat()));
    assert_eq!(read_json(&json)["metrics"], read_json(&run_json)["metrics"]);
}

/// The README's "Run the suspension in another tool" shows the very scripts these tests run.
#[test]
fn readme_shows_the_scripts_the_tests_run() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let section = readme
        .split("## Run the suspension in another tool")
        .nth(1)
        .expect("README has the SSP section");
    for tool in ["libcosim", "fmpy"] {
        let script =
            std::fs::read_to_string(root().join(format!("scripts/ssp/{tool}_run.py"))).unwrap();
        assert!(
            section.contains(&script),
            "README's SSP section lacks scripts/ssp/{tool}_run.py verbatim"
        );
    }
}

/// A measured floor record travels inside the archive (in the plant FMU's resources): our master
/// on `mrsim ssp --record` equals `mrsim run --record` bit for bit, and libcosim, which sets the
/// plant's String parameters, agrees within 5 %.
#[test]
fn a_measured_floor_record_travels_in_the_archive() {
    let floor = scratch("ssp", "launch_floor.csv");
    let f = floor.to_str().unwrap();
    ok(&mrsim(&["disturbance", "--kind", "launch", "--duration", "5", "--seed", "3", "--csv", f]));
    let ssp = scratch("ssp", "record.ssp");
    ok(&mrsim(&["ssp", "--record", f, "--out", ssp.to_str().unwrap()]));
    let (ours, theirs) = (scratch("ssp", "record_ssp.json"), scratch("ssp", "record_run.json"));
    ok(&mrsim(&["run", "--ssp", ssp.to_str().unwrap(), "--json", ours.to_str().unwrap()]));
    ok(&mrsim(&["run", "--record", f, "--no-rrd", "--json", theirs.to_str().unwrap()]));
    let (ours, run) = (read_json(&ours), read_json(&theirs));
    assert_eq!(ours["metrics"], run["metrics"]);
    let csv = scratch("ssp", "record_libcosim.csv");
    run_in("libcosim", &ssp, &csv, ours["steps"].as_u64().unwrap() as usize);
    let lib = metrics_of(&csv, &run);
    for k in 1..=8 {
        let key = format!("m{k}");
        let (want, got) =
            (run["metrics"][&key].as_f64().unwrap(), lib["metrics"][&key].as_f64().unwrap());
        assert!((got - want).abs() < 0.05 * want.abs(), "libcosim {key} = {got}, mrsim run {want}");
    }
}

/// A copy of the archive `ssp` at `out` with its SSD passed through `edit`.
/// The text of file `name` inside the archive `ssp`.
fn unzipped(ssp: &Path, name: &str) -> String {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    let mut text = String::new();
    std::io::Read::read_to_string(&mut zip.by_name(name).unwrap(), &mut text).unwrap();
    text
}

fn with_ssd(ssp: &Path, out: &Path, edit: impl Fn(&str) -> String) {
    use std::io::{Read, Write};
    let mut src = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    let mut dst = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for i in 0..src.len() {
        let mut entry = src.by_index(i).unwrap();
        let name = entry.name().unwrap().to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "SystemStructure.ssd" {
            bytes = edit(&String::from_utf8(bytes).unwrap()).into_bytes();
        }
        dst.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        dst.write_all(&bytes).unwrap();
    }
    dst.finish().unwrap();
}

/// Our master checks the graph before it steps: a base step coarser than `mrsim ssp` writes, a
/// connection that starts at an input, an input fed by two connections and a declared input fed
/// by none are each refused with the reason (each once ran and printed numbers: m8 = 8.9
/// million g, m10 doubled), a stop time past the floor's bound or past the plant's floor is
/// refused before a step, of two missing FMUs the first is named, and an SSD that inflates past
/// its bound is not read whole.
#[test]
fn run_ssp_refuses_a_graph_it_cannot_couple() {
    let first = r#"<ssd:Connection startElement="plant" startConnector="leg1_stroke_m" endElement="leg1" endConnector="stroke_m"/>"#;
    let reversed = r#"<ssd:Connection startElement="leg1" startConnector="stroke_m" endElement="plant" endConnector="leg1_stroke_m"/>"#;
    let twice = format!(
        "{first}\n      {}",
        first.replace("leg1_stroke_m\" endElement", "leg2_stroke_m\" endElement")
    );
    type Edit = Box<dyn Fn(&str) -> String>;
    let cases: [(&str, Edit, &str); 8] = [
        (
            "coarse",
            Box::new(|s: &str| s.replace("baseStepSize=\"0.001\"", "baseStepSize=\"0.5\"")),
            "baseStepSize = 0.5 s must lie in (0, 0.05] s",
        ),
        ("reversed", Box::new(move |s: &str| s.replace(first, reversed)), "which is not an output"),
        (
            "twice",
            Box::new(move |s: &str| s.replace(first, &twice)),
            "the input leg1.stroke_m is fed by two connections",
        ),
        (
            "unfed",
            Box::new(move |s: &str| s.replace(first, "")),
            "the input leg1.stroke_m is declared in the SSD but no connection feeds it",
        ),
        (
            "long",
            Box::new(|s: &str| s.replace("stopTime=\"60.0\"", "stopTime=\"1e9\"")),
            "more than the 2000000 a floor may have",
        ),
        (
            "past",
            Box::new(|s: &str| s.replace("stopTime=\"60.0\"", "stopTime=\"90.0\"")),
            "past the plant's floor, which lasts duration_s = 60 s",
        ),
        (
            // Two FMUs missing: the error names the first component's, in SSD order, though
            // the FMUs are loaded at once.
            "missing",
            Box::new(|s: &str| {
                s.replace("resources/SuspensionPlant.fmu", "resources/A.fmu")
                    .replace("resources/MRDamperLeg.fmu", "resources/B.fmu")
            }),
            "the archive has no resources/A.fmu",
        ),
        (
            // A few kilobytes in the archive that inflate past the 16 MiB an SSD may have.
            "inflated",
            Box::new(|s: &str| format!("{s}{}", " ".repeat(17 << 20))),
            "inflates to more than",
        ),
    ];
    for (name, edit, needle) in cases {
        let tampered = scratch("ssp", &format!("{name}.ssp"));
        with_ssd(default_ssp(), &tampered, |s| {
            let t = edit(s);
            assert_ne!(t, s, "{name}: the edit changed nothing");
            t
        });
        let out = mrsim(&["run", "--ssp", tampered.to_str().unwrap(), "--no-rrd"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{name}: {err}");
    }
}

/// The FMI 3.0 SuspensionPlant (`mrsim fmu --plant --fmi-version 3`): FMPy validates it and
/// simulates it to the bit of the FMI 2.0 FMU; its state round trip on the scene is bit-exact.
#[test]
fn fmi3_plant_passes_fmpy() {
    let (fmu3, fmu2) =
        (scratch("ssp", "SuspensionPlant3.fmu"), scratch("ssp", "SuspensionPlant2.fmu"));
    ok(&mrsim(&["fmu", "--plant", "--fmi-version", "3", "--out", fmu3.to_str().unwrap()]));
    ok(&mrsim(&["fmu", "--plant", "--out", fmu2.to_str().unwrap()]));
    let script = root().join("tests/python/plant3_fmpy.py");
    let text =
        run_tool(Command::new(python()).arg(script).arg(&fmu3).arg(&fmu2), "FMI 3.0 plant suite");
    assert!(text.contains("FMI 3.0 plant suite: all"), "{text}");
}

/// Two paths that must agree exactly: an archive of FMI 3.0 FMUs (`mrsim ssp --fmi-version 3`:
/// the plant and the legs) run by our master through the `fmi` crate's FMI 3.0 importer gives
/// the FMI 2.0 archive's metrics to the bit (one library behind both versions).
#[test]
fn our_master_runs_an_fmi3_archive_like_the_fmi2_one() {
    let metrics = |version: &str| {
        let ssp = scratch("ssp", &format!("fmi{version}.ssp"));
        let json = scratch("ssp", &format!("fmi{version}.json"));
        let args =
            ["ssp", "--duration", "5", "--fmi-version", version, "--out", ssp.to_str().unwrap()];
        ok(&mrsim(&args));
        ok(&mrsim(&[
            "run",
            "--ssp",
            ssp.to_str().unwrap(),
            "--no-rrd",
            "--json",
            json.to_str().unwrap(),
        ]));
        read_json(&json)["metrics"].clone()
    };
    let (three, two) = (metrics("3"), metrics("2"));
    assert!(three["m8"].as_f64().unwrap() > 0.0, "{three}");
    assert_eq!(three, two);
}

//! Property tests of every input surface's parser — the floor record (CSV), the sweep plan, the
//! scenario file and the SSP archive's SSD and parameter sets — on random bytes, truncations,
//! random insertions and extreme numbers in place of a valid document's. Each outcome must be a
//! result or an error with a message: never a panic (proptest catches it and fails) or an abort
//! (which kills the test process). The CLI's scenario path is exercised end to end, where an
//! abort or a panic would show as a signal or a panic message.

mod common;

use common::{mrsim, root, scratch};
use proptest::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Numbers at and past the edges of f64 and of the inputs' bounds.
const EXTREMES: [&str; 16] = [
    "1e308",
    "-1e308",
    "1e309",
    "nan",
    "inf",
    "-inf",
    "0",
    "-0",
    "1e-300",
    "5e-324",
    "-1",
    "18446744073709551616",
    "1e9",
    "1e7",
    "0.0000001",
    "99999999999999999999999",
];

/// How a valid document is spoiled.
#[derive(Debug, Clone)]
enum Mutation {
    /// Cut at a fraction of its length.
    Truncate(f64),
    /// The k-th number replaced by an extreme one.
    Extreme(usize, usize),
    /// Random bytes inserted at a fraction of its length.
    Insert(f64, Vec<u8>),
    /// Only random bytes.
    Bytes(Vec<u8>),
    /// Every number multiplied (tiny spans: 1e-9; huge: 1e12).
    ScaleNumbers(f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0.0..1.0f64).prop_map(Mutation::Truncate),
        (0..400usize, 0..EXTREMES.len()).prop_map(|(k, e)| Mutation::Extreme(k, e)),
        // Printable text mostly, so that the parsers get past their UTF-8 check.
        (0.0..1.0f64, proptest::collection::vec(32u8..127, 1..40))
            .prop_map(|(at, b)| Mutation::Insert(at, b)),
        proptest::collection::vec(32u8..127, 0..400).prop_map(Mutation::Bytes),
        proptest::collection::vec(any::<u8>(), 0..400).prop_map(Mutation::Bytes),
        prop_oneof![Just(1e-9), Just(1e-3), Just(1e12), Just(-1.0)]
            .prop_map(Mutation::ScaleNumbers),
    ]
}

/// The byte ranges of the numbers in `text` (digits with an optional sign, point and exponent).
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        if text[i].is_ascii_digit() && (i == 0 || !text[i - 1].is_ascii_alphanumeric()) {
            let start = if i > 0 && text[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < text.len()
                && (text[j].is_ascii_digit() || matches!(text[j], b'.' | b'e' | b'E' | b'-'))
            {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

fn apply(base: &[u8], m: &Mutation) -> Vec<u8> {
    let at = |f: f64| ((base.len() as f64 * f) as usize).min(base.len());
    match m {
        Mutation::Truncate(f) => base[..at(*f)].to_vec(),
        Mutation::Extreme(k, e) => {
            let spans = numbers(base);
            let Some(&(a, b)) = spans.get(k % spans.len().max(1)) else { return base.to_vec() };
            [&base[..a], EXTREMES[*e].as_bytes(), &base[b..]].concat()
        }
        Mutation::Insert(f, bytes) => [&base[..at(*f)], bytes, &base[at(*f)..]].concat(),
        Mutation::Bytes(bytes) => bytes.clone(),
        Mutation::ScaleNumbers(factor) => {
            let mut out = Vec::new();
            let mut last = 0;
            for (a, b) in numbers(base) {
                out.extend_from_slice(&base[last..a]);
                let text = String::from_utf8_lossy(&base[a..b]);
                match text.parse::<f64>() {
                    Ok(v) => out.extend_from_slice(format!("{:?}", v * factor).as_bytes()),
                    Err(_) => out.extend_from_slice(text.as_bytes()),
                }
                last = b;
            }
            out.extend_from_slice(&base[last..]);
            out
        }
    }
}

/// `cases` cases from a fixed seed, so that every run (and CI) tries the same inputs; set
/// change the seed here to explore others. No regression files are written into the tree.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261220),
        ..ProptestConfig::default()
    }
}

/// A fresh scratch file for one case.
fn case_file(suite: &str, ext: &str, bytes: &[u8]) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let path = scratch(suite, &format!("case{}.{ext}", N.fetch_add(1, Ordering::Relaxed)));
    std::fs::write(&path, bytes).unwrap();
    path
}

/// An error must say something.
fn said<T, E: std::fmt::Display>(r: Result<T, E>) -> Result<(), TestCaseError> {
    if let Err(e) = r {
        prop_assert!(!e.to_string().trim().is_empty(), "an error without a message");
    }
    Ok(())
}

/// A measured record as `mrsim disturbance --csv` writes it: 2 s at 10 ms.
fn record_text() -> Vec<u8> {
    let mut text = String::from("time_s,disp_x_m,disp_y_m,disp_z_m\n");
    for k in 0..=200 {
        let t = k as f64 * 0.01;
        text +=
            &format!("{t},{},{},{}\n", 1e-3 * (7.0 * t).sin(), 2e-4 * t, -1e-3 * (3.0 * t).cos());
    }
    text.into_bytes()
}

fn plan_text() -> Vec<u8> {
    std::fs::read(root().join("docs/sweeps/qualification.toml")).unwrap()
}

fn scenario_text() -> Vec<u8> {
    b"config = \"pyramid\"\ncontrol = \"skyhook\"\nkind = \"colored-delivered\"\nduration = 1.0\n\
      dt = 0.001\nseed = 3\nscale = 1.0\ntemperature = 25.0\nrecord_hz = 10.0\n\
      in_process = true\nno_rrd = true\n"
        .to_vec()
}

/// The default archive's SSD and parameter sets (`mrsim ssp`), its FMUs left out: the parsers
/// read the SSD and the sets before any FMU is opened.
fn ssp_entries() -> &'static Vec<(String, Vec<u8>)> {
    static ENTRIES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    ENTRIES.get_or_init(|| {
        let path = scratch("parsers", "base.ssp");
        let out = mrsim(&["ssp", "--out", path.to_str().unwrap(), "--duration", "2"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let mut entries = Vec::new();
        for i in 0..zip.len() {
            let mut f = zip.by_index(i).unwrap();
            let name = f.name().unwrap().to_string();
            let mut bytes = Vec::new();
            if !name.ends_with(".fmu") {
                std::io::Read::read_to_end(&mut f, &mut bytes).unwrap();
            }
            entries.push((name, bytes));
        }
        entries
    })
}

fn write_archive(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), zip::write::SimpleFileOptions::default()).unwrap();
        zip.write_all(bytes).unwrap();
    }
    zip.finish().unwrap();
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn a_spoiled_floor_record_is_read_or_refused(m in mutation(), dt in prop_oneof![Just(1e-3), Just(1e-2), Just(0.05)]) {
        let path = case_file("parsers", "csv", &apply(&record_text(), &m));
        said(cosim::floor_csv::read(&path, dt, None, 0.1))?;
    }

    #[test]
    fn a_spoiled_plan_is_parsed_or_refused(m in mutation()) {
        let text = String::from_utf8_lossy(&apply(&plan_text(), &m)).into_owned();
        let plan = cosim::sweep::Plan::parse(&text, &cosim::sweep::configuration_facts);
        if let Ok(plan) = &plan {
            // What `--check` and `--case K` reach without building the list.
            if plan.case_count() <= 10_000 {
                prop_assert!(plan.case(plan.case_count() - 1).is_some());
            }
        }
        said(plan)?;
    }

    #[test]
    fn a_spoiled_scenario_file_is_parsed_or_refused(m in mutation()) {
        let text = String::from_utf8_lossy(&apply(&scenario_text(), &m)).into_owned();
        said(cosim::scenario_file::ScenarioFile::parse("case.toml", &text))?;
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// The SSD or one parameter set spoiled, the rest as written.
    #[test]
    fn a_spoiled_archive_is_opened_or_refused(m in mutation(), which in 0..6usize) {
        let mut entries = ssp_entries().clone();
        let texts: Vec<usize> = (0..entries.len()).filter(|i| !entries[*i].0.ends_with(".fmu")).collect();
        let k = texts[which % texts.len()];
        entries[k].1 = apply(&entries[k].1, &m);
        let path = scratch("parsers", "spoiled.ssp");
        write_archive(&path, &entries);
        said(cosim::ssp::SspArchive::open(&path))?;
    }
}

proptest! {
    #![proptest_config(config(24))]

    /// End to end: `mrsim run --scenario` on a spoiled scenario either runs or exits non-zero
    /// with an error — never a signal (an abort) or a panic.
    #[test]
    fn mrsim_run_on_a_spoiled_scenario_runs_or_says_why(m in mutation()) {
        let path = case_file("parsers", "toml", &apply(&scenario_text(), &m));
        let out = mrsim(&["run", "--scenario", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        prop_assert!(out.status.code().is_some(), "killed by a signal: {err}");
        prop_assert!(!err.contains("panicked"), "{err}");
        if !out.status.success() {
            prop_assert!(err.contains("error:"), "{err}");
        }
    }
}

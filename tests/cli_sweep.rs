//! `mrsim sweep` end to end: one plan gives the identical table alone, sharded and merged, on a
//! Dask LocalCluster (with a shard that fails once and is retried), and after a kill and resume; a case re-run alone equals its row and
//! `mrsim run` with the same options; bad plans are refused with their line before any case runs.
//!
//! Exact comparisons here are right on any CPU: both sides are computed by this build in this test
//! run, on one machine (two runs of our code, not a file written elsewhere).
//! (The LocalCluster's workers run on this machine too: tables from workers on other CPUs may
//! differ in last bits, through rustfft's and libm's CPU-dispatched kernels.)

mod common;

use common::{mrsim, python, read_json, root, run_tool, scratch};
use std::path::{Path, PathBuf};
use std::process::Command;

const PLAN: &str = "docs/sweeps/qualification.toml";

/// A fresh, empty scratch directory.
fn fresh_dir(name: &str) -> PathBuf {
    let dir = scratch("sweep", name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A fresh scratch folder `name` holding the plan `text` as `plan.toml`: the folder and the plan.
fn fresh_plan(name: &str, text: &str) -> (PathBuf, PathBuf) {
    let dir = fresh_dir(name);
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.toml");
    std::fs::write(&plan, text).unwrap();
    (dir, plan)
}

fn ok(args: &[&str]) -> String {
    let out = mrsim(args);
    let text =
        format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "mrsim {args:?} failed:\n{text}");
    text
}

/// Checks with pyarrow that the tables are identical in every column but the wall time.
fn assert_identical(tables: &[&Path]) {
    let mut cmd = Command::new(python());
    cmd.arg(root().join("tests/python/sweep_tables.py")).args(tables);
    let text = run_tool(&mut cmd, "pyarrow (tests/python/sweep_tables.py)");
    assert!(text.contains(&format!("identical: 16 rows in {} tables", tables.len())), "{text}");
}

/// An mrsim whose shard 2/4 fails on its first attempt (a marker file in `dir` remembers it),
/// so the Dask runner must retry it.
fn flaky_mrsim(dir: &Path) -> PathBuf {
    let path = dir.join("flaky-mrsim");
    let marker = dir.join("failed-once-2-of-4");
    std::fs::write(
        &path,
        format!(
            "#!/bin/sh\ncase \"$*\" in *'--shard 2/4'*) [ -e '{m}' ] || {{ touch '{m}'; echo 'injected failure' >&2; exit 3; }};; esac\nexec '{bin}' \"$@\"\n",
            m = marker.display(),
            bin = env!("CARGO_BIN_EXE_mrsim")
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
    path
}

#[test]
fn a_plan_gives_the_identical_table_alone_sharded_merged_and_on_a_dask_local_cluster_with_a_retry()
{
    let plan = root().join(PLAN);
    let plan = plan.to_str().unwrap();
    let alone = fresh_dir("alone");
    ok(&["sweep", plan, "--out", alone.to_str().unwrap(), "--threads", "2"]);
    let sharded = fresh_dir("sharded");
    for i in 1..=4 {
        ok(&[
            "sweep",
            plan,
            "--shard",
            &format!("{i}/4"),
            "--out",
            sharded.to_str().unwrap(),
            "--threads",
            "1",
        ]);
    }
    let parts: Vec<String> = (1..=4)
        .map(|i| sharded.join(format!("part-{i}-of-4.parquet")).display().to_string())
        .collect();
    let mut merge = vec!["sweep", "merge"];
    merge.extend(parts.iter().map(String::as_str));
    merge.extend(["--out", sharded.to_str().unwrap()]);
    ok(&merge);
    let dask = fresh_dir("dask");
    std::fs::create_dir_all(&dask).unwrap();
    let flaky = flaky_mrsim(&dask);
    let mut cmd = Command::new(python());
    cmd.arg(root().join("scripts/sweep_dask.py"))
        .args([
            plan,
            "--out",
            dask.to_str().unwrap(),
            "--workers",
            "2",
            "--shards",
            "4",
            "--retries",
            "1",
        ])
        .env("MRSIM", &flaky);
    let text = run_tool(&mut cmd, "the Dask runner (scripts/sweep_dask.py)");
    assert!(text.contains("4 shards on 2 workers"), "{text}");
    assert!(dask.join("failed-once-2-of-4").exists(), "shard 2 failed once and was retried");
    assert_identical(&[
        &alone.join("cases.parquet"),
        &sharded.join("cases.parquet"),
        &dask.join("cases.parquet"),
    ]);
    // The summary is the same whichever way the table was made.
    let strip = |mut v: serde_json::Value| {
        v.as_object_mut().unwrap().remove("case_wall_time_s");
        v
    };
    let a = strip(read_json(&alone.join("summary.json")));
    assert_eq!(a, strip(read_json(&sharded.join("summary.json"))));
    assert_eq!(a["cases"], 16);
    assert_eq!(a["groups"].as_array().unwrap().len(), 2, "skyhook and smc on the Pyramid");
    assert!(
        std::fs::read_to_string(alone.join("boxplots.svg")).unwrap().contains("m8, overall RMS")
    );
}

#[test]
fn merging_refuses_missing_and_duplicated_cases() {
    let plan = root().join(PLAN);
    let dir = fresh_dir("merge-checks");
    for i in [1, 2] {
        ok(&[
            "sweep",
            plan.to_str().unwrap(),
            "--shard",
            &format!("{i}/2"),
            "--out",
            dir.to_str().unwrap(),
        ]);
    }
    let part = |i: usize| dir.join(format!("part-{i}-of-2.parquet")).display().to_string();
    let out = mrsim(&["sweep", "merge", &part(1), "--out", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("8 of the plan's 16 cases are missing"), "{err}");
    let out =
        mrsim(&["sweep", "merge", &part(1), &part(2), &part(1), "--out", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("appears in more than one part"), "{err}");
    // A part with a row beyond the plan's cases (its other rows complete): refused by index.
    let extra = dir.join("part-extra.parquet");
    let script = "import sys, pyarrow as pa, pyarrow.parquet as pq\n\
                  t = pq.read_table(sys.argv[1]); row = t.slice(0, 1)\n\
                  i = row.schema.get_field_index('case_index')\n\
                  row = row.set_column(i, row.schema.field(i), pa.array([99], row.schema.field(i).type))\n\
                  kv = {k: v for k, v in pq.ParquetFile(sys.argv[1]).metadata.metadata.items() if k.startswith(b'mrsim.')}\n\
                  pq.write_table(pa.concat_tables([t, row]).replace_schema_metadata(kv), sys.argv[2], compression='none')";
    run_tool(Command::new(python()).arg("-c").arg(script).arg(part(2)).arg(&extra), "pyarrow");
    let extra = extra.display().to_string();
    let out = mrsim(&["sweep", "merge", &part(1), &extra, "--out", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("case 99 is outside the plan"), "{err}");
}

#[test]
fn a_journal_or_table_of_another_plan_is_refused_not_resumed() {
    let plan = root().join(PLAN);
    let dir = fresh_dir("foreign-journal");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("cases.journal.csv"),
        "# mrsim sweep journal: plan 0123456789abcdef shard all cases 16\n",
    )
    .unwrap();
    let out = mrsim(&["sweep", plan.to_str().unwrap(), "--out", dir.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("is the journal of another plan"), "{err}");
    let other = fresh_dir("foreign-table");
    let small = other.with_extension("toml");
    std::fs::write(&small, "[factors]\nduration_s = 2.0\n").unwrap();
    ok(&["sweep", small.to_str().unwrap(), "--out", other.to_str().unwrap()]);
    let out = mrsim(&["sweep", plan.to_str().unwrap(), "--out", other.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("holds the results of another plan"), "{err}");
}

#[test]
fn a_killed_sweep_resumed_gives_the_same_table() {
    let plan = root().join(PLAN);
    let plan = plan.to_str().unwrap();
    let clean = fresh_dir("resume-clean");
    ok(&["sweep", plan, "--out", clean.to_str().unwrap()]);
    let (dir, _) = killed_journal("resume-killed");
    assert!(!dir.join("cases.parquet").exists(), "a killed sweep leaves no table");
    let text = ok(&["sweep", plan, "--out", dir.to_str().unwrap(), "--threads", "1"]);
    assert!(text.contains("resuming,"), "{text}");
    assert!(
        !dir.join("cases.journal.csv").exists(),
        "the journal is removed once the table is written"
    );
    assert_identical(&[&clean.join("cases.parquet"), &dir.join("cases.parquet")]);
}

/// The folder of a sweep of the test plan killed once its journal holds three finished cases
/// (after its identity line and header), and the journal's lines.
fn killed_journal(name: &str) -> (PathBuf, Vec<String>) {
    let plan = root().join(PLAN);
    let dir = fresh_dir(name);
    let journal = dir.join("cases.journal.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mrsim"))
        .args(["sweep", plan.to_str().unwrap(), "--out", dir.to_str().unwrap(), "--threads", "1"])
        .spawn()
        .expect("start mrsim");
    let lines = || std::fs::read_to_string(&journal).map_or(0, |t| t.lines().count());
    while lines() < 5 {
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended before it could be killed");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let text = std::fs::read_to_string(&journal).unwrap();
    (dir, text.lines().map(String::from).collect())
}

/// A resumed sweep verifies its journal: a row whose metric was edited (its checksum no longer
/// matches), a row relabelled to another case (its seed is not that case's) and one relabelled
/// with the other case's seed too (its factors are not that case's) are each run again, and the
/// resume says so; the table then equals an unkilled run's.
#[test]
fn an_edited_or_relabelled_journal_row_is_rerun_not_trusted() {
    let plan = root().join(PLAN);
    let plan = plan.to_str().unwrap();
    let clean = fresh_dir("verify-clean");
    ok(&["sweep", plan, "--out", clean.to_str().unwrap()]);
    let (dir, mut rows) = killed_journal("verify-killed");
    let header: Vec<&str> = rows[1].split(',').collect();
    let column = |name: &str| header.iter().position(|c| *c == name).expect(name);
    let (m8, index, seed) = (column("m8_mps2"), column("case_index"), column("case_seed"));
    let mut edited: Vec<String> = rows[2].split(',').map(String::from).collect();
    edited[m8] = "0.123".into();
    rows[2] = edited.join(",");
    // Relabelled with a checksum made to match (as a careful forger would): the seed check
    // catches it.
    let relabel = |row: &str, edits: &[(usize, String)]| {
        let mut cells: Vec<String> = row.split(',').map(String::from).collect();
        for (k, v) in edits {
            cells[*k] = v.clone();
        }
        let mut crc = crc32fast::Hasher::new();
        for f in &cells[..cells.len() - 1] {
            crc.update(f.as_bytes());
            crc.update(&[0x1f]);
        }
        *cells.last_mut().unwrap() = format!("{:08x}", crc.finalize());
        cells.join(",")
    };
    rows[3] = relabel(&rows[3], &[(index, "9".into())]);
    // Case 2 relabelled as case 3 with case 3's own seed: its factors (floor seed 1, not 2)
    // are not case 3's.
    let printed = ok(&["sweep", plan, "--case", "3"]);
    let json_end = printed.find("\n}").expect("the row's JSON") + 2;
    let case3: serde_json::Value = serde_json::from_str(&printed[..json_end]).unwrap();
    let seed3 = case3["case_seed"].as_u64().unwrap().to_string();
    rows[4] = relabel(&rows[4], &[(index, "3".into()), (seed, seed3)]);
    std::fs::write(dir.join("cases.journal.csv"), rows.join("\n") + "\n").unwrap();
    let text = ok(&["sweep", plan, "--out", dir.to_str().unwrap(), "--threads", "1"]);
    assert!(text.contains("3 journal row(s) failed verification and run again"), "{text}");
    assert!(text.contains("its checksum does not match its content"), "{text}");
    assert!(text.contains("case 9: its seed"), "{text}");
    assert!(text.contains("case 3: its `floor_seed`"), "{text}");
    assert_identical(&[&clean.join("cases.parquet"), &dir.join("cases.parquet")]);
}

/// A table whose m8 is NaN (edited outside mrsim) is merged with the row flagged in the
/// summary and left out of the percentiles and box plots, which once panicked on it.
#[test]
fn a_non_finite_metric_is_flagged_not_a_panic() {
    let plan = root().join(PLAN);
    let dir = fresh_dir("nan-merge");
    for i in [1, 2] {
        let shard = format!("{i}/2");
        ok(&["sweep", plan.to_str().unwrap(), "--shard", &shard, "--out", dir.to_str().unwrap()]);
    }
    let part = |i: usize| dir.join(format!("part-{i}-of-2.parquet"));
    let nan = dir.join("part-nan.parquet");
    let script = "import sys, pyarrow as pa, pyarrow.parquet as pq\n\
                  t = pq.read_table(sys.argv[1]); i = t.schema.get_field_index('m8_mps2')\n\
                  m8 = t.column(i).to_pylist(); m8[0] = float('nan')\n\
                  t = t.set_column(i, t.schema.field(i), pa.array(m8, pa.float64()))\n\
                  kv = {k: v for k, v in pq.ParquetFile(sys.argv[1]).metadata.metadata.items() if k.startswith(b'mrsim.')}\n\
                  pq.write_table(t.replace_schema_metadata(kv), sys.argv[2], compression='none')";
    run_tool(Command::new(python()).arg("-c").arg(script).arg(part(1)).arg(&nan), "pyarrow");
    let out_dir = dir.join("merged");
    let text = ok(&[
        "sweep",
        "merge",
        nan.to_str().unwrap(),
        part(2).to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(text.contains("non-finite m8 or m10"), "{text}");
    let summary = read_json(&out_dir.join("summary.json"));
    let groups = summary["groups"].as_array().unwrap();
    let flagged: u64 = groups.iter().map(|g| g["non_finite"].as_u64().unwrap()).sum();
    assert_eq!(flagged, 1, "{summary}");
}

/// The rows of a sweep table as pyarrow reads it (NaN as null): a reader of our Parquet
/// independent of ours.
fn table_rows(path: &Path) -> serde_json::Value {
    let mut cmd = Command::new(python());
    cmd.arg("-c")
        .arg(
            "import json,sys,pyarrow.parquet as pq; \
             print(json.dumps([{k: None if v != v else v for k, v in r.items()} for r in pq.read_table(sys.argv[1]).to_pylist()]))",
        )
        .arg(path);
    serde_json::from_str(run_tool(&mut cmd, "pyarrow").trim()).unwrap()
}

#[test]
fn a_case_run_alone_equals_its_row() {
    let plan = root().join(PLAN);
    let plan = plan.to_str().unwrap();
    let dir = fresh_dir("case");
    ok(&["sweep", plan, "--out", dir.to_str().unwrap()]);
    let row_json = dir.join("case5.json");
    ok(&["sweep", plan, "--case", "5", "--json", row_json.to_str().unwrap()]);
    let row = read_json(&row_json);
    let table_row = &table_rows(&dir.join("cases.parquet"))[5];
    for (k, v) in row.as_object().unwrap() {
        if k != "wall_time_s" {
            assert_eq!(table_row[k], *v, "column {k}");
        }
    }
}

/// Case `k` of `plan` written as a `mrsim run` scenario file at `scenario` (`--scenario-out`)
/// and run from it: the run's JSON.
fn run_case_scenario(plan: &Path, k: usize, scenario: &Path) -> serde_json::Value {
    let (plan, scenario_path) = (plan.to_str().unwrap(), scenario.to_str().unwrap());
    ok(&["sweep", plan, "--case", &k.to_string(), "--scenario-out", scenario_path]);
    let json = scenario.with_extension("json");
    ok(&["run", "--scenario", scenario_path, "--no-rrd", "--json", json.to_str().unwrap()]);
    read_json(&json)
}

#[test]
fn a_case_equals_mrsim_run_given_its_options_and_given_its_scenario_file() {
    // Two paths, one engine: a plan without scatter run as a case and as `mrsim run`.
    let (dir, single) = fresh_plan(
        "case-as-run",
        "[factors]\ncontrol = \"smc\"\nmass_kg = 400.0\ntemperature_c = 35.0\nfloor_seed = 3\nduration_s = 5.0\n",
    );
    let case = dir.join("single.json");
    ok(&["sweep", single.to_str().unwrap(), "--case", "0", "--json", case.to_str().unwrap()]);
    let case = read_json(&case);
    let inertia: Vec<String> = ["inertia_xx_kg_m2", "inertia_yy_kg_m2", "inertia_zz_kg_m2"]
        .iter()
        .map(|k| case[k].to_string())
        .collect();
    let run = dir.join("run.json");
    ok(&[
        "run",
        "--control",
        "smc",
        "--mass",
        "400",
        "--inertia",
        &inertia.join(","),
        "--temperature",
        "35",
        "--seed",
        "3",
        "--duration",
        "5",
        "--in-process",
        "--no-rrd",
        "--json",
        run.to_str().unwrap(),
    ]);
    // The scenario file the sweep writes for the case runs the same co-simulation.
    let from_file = run_case_scenario(&single, 0, &dir.join("single-case.toml"));
    for run in [read_json(&run), from_file] {
        for k in 1..=10 {
            let column = if k == 10 { "m10_m".to_string() } else { format!("m{k}_mps2") };
            assert_eq!(case[&column], run["metrics"][format!("m{k}")], "m{k}");
        }
    }
}

#[test]
fn a_case_on_a_measured_floor_record_equals_mrsim_run_with_that_record() {
    let dir = fresh_dir("record");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("launch.csv");
    ok(&[
        "disturbance",
        "--kind",
        "launch",
        "--duration",
        "4",
        "--seed",
        "4",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let plan = dir.join("record.toml");
    std::fs::write(
        &plan,
        format!(
            "[factors]\ncontrol = [\"skyhook\", \"smc\"]\nfloor_record = {:?}\nfloor_scale = 0.5\n",
            csv.display().to_string()
        ),
    )
    .unwrap();
    let case = dir.join("case1.json");
    ok(&["sweep", plan.to_str().unwrap(), "--case", "1", "--json", case.to_str().unwrap()]);
    let case = read_json(&case);
    assert_eq!(case["control"], "smc");
    let run = dir.join("run.json");
    ok(&[
        "run",
        "--record",
        csv.to_str().unwrap(),
        "--scale",
        "0.5",
        "--control",
        "smc",
        "--in-process",
        "--no-rrd",
        "--json",
        run.to_str().unwrap(),
    ]);
    let run = read_json(&run);
    // The record sets the duration, as with `mrsim run --record`.
    assert_eq!(case["duration_s"], run["scenario"]["duration_s"]);
    for k in 1..=10 {
        let column = if k == 10 { "m10_m".to_string() } else { format!("m{k}_mps2") };
        assert_eq!(case[&column], run["metrics"][format!("m{k}")], "m{k}");
    }
}

#[test]
fn bad_plans_are_refused_naming_the_line_before_any_case_runs() {
    let cases: &[(&str, &str, &str)] = &[
        ("seed = 1\n[factors]\nmas_kg = 300.0\n", ":3:", "unknown factor `mas_kg`"),
        (
            "[factors]\ncontrol = \"smc\"\nmass_kg = { min = 600.0, max = 400.0, levels = 2 }\n",
            ":3:",
            "empty range",
        ),
        ("[factors]\ncontrol = []\n", ":2:", "empty list"),
        ("[factors]\n\nmass_kg = [500.0, -3.0]\n", ":3:", "a mass must be positive"),
        (
            "design = \"random\"\nsamples = 4\n[factors]\ntemperature_c = { distribution = \"normal\", mean = 25.0, sd = 5.0 }\n",
            ":4:",
            "can produce non-physical values",
        ),
        (
            "design = \"latin-hypercube\"\nsamples = 4\n[factors]\nmass_kg = { distribution = \"normal\", mean = 500.0, sd = 90.0, min = -10.0, max = 900.0 }\n",
            ":4:",
            "the distribution can produce values in [-10, 900]",
        ),
        ("[factors]\ntemperature_c = [25.0, 400.0]\n", ":2:", "characterized over"),
        ("[scatter]\nf_y = 0.5\n", ":2:", "can make the parameter zero or negative"),
        ("[factors]\ncontrol = [\"skyhook\", \"fuzzy\"]\n", ":2:", "unknown value `fuzzy`"),
        ("colour = \"red\"\n", ":1:", "unknown field `colour`"),
        ("[factors]\nmass_kg = [500.0, nan]\n", ":2:", "expected a finite number"),
        (
            "[factors]\ncontrol = \"smc\"\nfloor_record = \"/no/such/floor.csv\"\n",
            ":3:",
            "there is no floor record file",
        ),
        ("design = \"random\"\n[factors]\ncontrol = \"smc\"\n", ":1:", "needs `samples = N`"),
        (
            "[factors]\nlegs = [\"fmu\", \"in-process\"]\n[scatter]\nf_y = 0.05\n",
            ":2:",
            "runs only in process",
        ),
        ("[factors]\nduration_s = 1e9\n", ":2:", "more than the 2000000 a floor may have"),
        ("[factors]\ndt_s = 1e-300\n", ":2:", "more than the 2000000 a floor may have"),
    ];
    for (i, (plan, line, message)) in cases.iter().enumerate() {
        let path = scratch("sweep", &format!("bad{i}.toml"));
        std::fs::write(&path, plan).unwrap();
        let out_dir = fresh_dir(&format!("bad{i}-out"));
        let out = mrsim(&["sweep", path.to_str().unwrap(), "--out", out_dir.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "plan {i} was accepted");
        assert!(
            err.contains(&format!("{}{line}", path.display())) && err.contains(message),
            "plan {i}: {err}"
        );
        assert!(!out_dir.exists(), "plan {i}: the sweep wrote output before refusing the plan");
    }
}

/// `--check` and `--case K` of a plan at the 10-million-case bound build no case list (about
/// 1 kB a case: 10 GB): both run in a process limited to 3 GB of address space, and case K is
/// the plan's last.
#[test]
fn a_ten_million_case_plan_is_checked_and_one_case_drawn_without_the_list() {
    let (_, plan) = fresh_plan(
        "ten-million",
        "design = \"latin-hypercube\"\nsamples = 10000000\nseed = 3\n[factors]\nmass_kg = { min = 400.0, max = 600.0 }\ntemperature_c = { min = 10.0, max = 40.0 }\nduration_s = 2.0\n",
    );
    let limited = |args: &str| {
        let out = Command::new("bash")
            .arg("-c")
            .arg(format!(
                "ulimit -v 3000000 && exec {} sweep {} {args}",
                env!("CARGO_BIN_EXE_mrsim"),
                plan.display()
            ))
            .output()
            .unwrap();
        assert!(out.status.success(), "{args}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    assert!(limited("--check").contains("10000000 cases"));
    assert!(limited("--case 9999999").contains("\"case_index\": 9999999"));
}

/// Two paths that must agree exactly: with FMU legs, a sweep's worker loads the leg FMU once and
/// every case after the first runs on the instances the case before left, reset with fmi2Reset;
/// each case's row equals the row `--case K` gives on fresh instances of an FMU loaded for that
/// case alone.
#[test]
fn a_case_on_a_reused_fmu_equals_the_case_on_a_fresh_one() {
    let (dir, plan) = fresh_plan(
        "reused-fmu",
        "seed = 5\n[factors]\nlegs = \"fmu\"\ncontrol = [\"skyhook\", \"smc\"]\ntemperature_c = [15.0, 35.0]\nduration_s = 5.0\n",
    );
    let (plan, out) = (plan.to_str().unwrap(), dir.join("out"));
    ok(&["sweep", plan, "--out", out.to_str().unwrap(), "--threads", "1"]);
    let rows = table_rows(&out.join("cases.parquet"));
    for k in [1, 3] {
        let json = dir.join(format!("case{k}.json"));
        ok(&["sweep", plan, "--case", &k.to_string(), "--json", json.to_str().unwrap()]);
        let alone = read_json(&json);
        for (column, v) in alone.as_object().unwrap() {
            if column != "wall_time_s" {
                assert_eq!(rows[k][column], *v, "case {k}, column {column}");
            }
        }
    }
}

/// The `sensing` factor: a plan's IC-box case is not its ideal case, equals `mrsim run
/// --scenario` of the file `--scenario-out` writes for it (the box seeded by the case), and gives
/// the same row on FMU legs as in process.
#[test]
fn the_sensing_factor_runs_the_ic_box_like_mrsim_run() {
    let dir = fresh_dir("sensing");
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let both =
        write("both.toml", "[factors]\nsensing = [\"ideal\", \"ic-box\"]\nduration_s = 3.0\n");
    let case = |plan: &Path, k: usize, name: &str| {
        let json = dir.join(name);
        ok(&[
            "sweep",
            plan.to_str().unwrap(),
            "--case",
            &k.to_string(),
            "--json",
            json.to_str().unwrap(),
        ]);
        read_json(&json)
    };
    let (ideal, ic_box) = (case(&both, 0, "ideal.json"), case(&both, 1, "ic_box.json"));
    assert_eq!(ic_box["sensing"].as_str(), Some("ic-box"), "{ic_box}");
    assert_ne!(ideal["m8_mps2"], ic_box["m8_mps2"], "the box is not ideal sensing");
    let run = run_case_scenario(&both, 1, &dir.join("ic_box_case.toml"));
    for k in 1..=9 {
        assert_eq!(ic_box[format!("m{k}_mps2")], run["metrics"][format!("m{k}")], "m{k}");
    }
    let in_process = write("ic_box.toml", "[factors]\nsensing = \"ic-box\"\nduration_s = 3.0\n");
    let fmu = write(
        "ic_box_fmu.toml",
        "[factors]\nsensing = \"ic-box\"\nlegs = \"fmu\"\nduration_s = 3.0\n",
    );
    let (a, b) = (case(&in_process, 0, "in_process.json"), case(&fmu, 0, "fmu.json"));
    for k in 1..=9 {
        let column = format!("m{k}_mps2");
        assert_eq!(a[&column], b[&column], "{column}");
    }
}

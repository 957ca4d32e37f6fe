//! `xtask bench`'s sweep throughput: the 16-case plan of `docs/sweeps/qualification.toml` as
//! `mrsim sweep` runs it on 1 and 2 threads, and through the Dask runner on a 2-worker
//! LocalCluster, and one case alone in process (the sweep's own cost per case is the
//! difference), measured side by side in one run.

use anyhow::{Context, Result, ensure};
use serde_json::json;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// The plan the throughput is measured on.
const PLAN: &str = "docs/sweeps/qualification.toml";

/// Cases per second of the three ways to run one plan.
#[derive(Debug, Clone, Copy)]
pub struct SweepFigures {
    /// Cases in the plan.
    pub cases: usize,
    /// `mrsim sweep --threads 1`, cases per second.
    pub one_thread: f64,
    /// `mrsim sweep --threads 2`, cases per second.
    pub two_threads: f64,
    /// `scripts/sweep_dask.py` on a 2-worker LocalCluster (its start included), cases per
    /// second.
    pub dask: f64,
    /// One case run alone in this process (`cosim::sweep::run_case`, its floor synthesized, the
    /// best of three) [s]: what a case costs without the sweep around it.
    pub case_alone_s: f64,
}

impl SweepFigures {
    /// The Dask runner's extra wall time per case over `mrsim sweep --threads 2` [s].
    pub fn dask_overhead_per_case_s(&self) -> f64 {
        (1.0 / self.dask - 1.0 / self.two_threads).max(0.0)
    }

    /// The sweep's wall time per case on one thread beyond the case itself [s]: the process
    /// start, the plan, the journal and the table, spread over the cases.
    pub fn per_case_overhead_s(&self) -> f64 {
        1.0 / self.one_thread - self.case_alone_s
    }

    /// Prints the figures as a line of `xtask bench`.
    pub fn print(&self) {
        say!(
            "  sweep of {} cases: 1 thread {:.1}, 2 threads {:.1} ({:.2}×), Dask 2 workers {:.1} cases/s (+{:.3} s per case); one case alone {:.3} s, the sweep's own cost {:.4} s per case",
            self.cases,
            self.one_thread,
            self.two_threads,
            self.two_threads / self.one_thread,
            self.dask,
            self.dask_overhead_per_case_s(),
            self.case_alone_s,
            self.per_case_overhead_s()
        );
    }

    /// The figures as JSON (keys name their unit).
    pub fn json(&self) -> serde_json::Value {
        json!({
            "plan": PLAN,
            "cases": self.cases,
            "one_thread_cases_per_s": self.one_thread,
            "two_threads_cases_per_s": self.two_threads,
            "dask_two_workers_cases_per_s": self.dask,
            "dask_overhead_per_case_s": self.dask_overhead_per_case_s(),
            "case_alone_s": self.case_alone_s,
            "per_case_overhead_s": self.per_case_overhead_s(),
        })
    }
}

/// Wall time [s] of `cmd`, which must succeed.
pub fn timed(cmd: &mut Command, what: &str) -> Result<f64> {
    let start = Instant::now();
    let out = cmd.output().with_context(|| format!("{what}: cannot start"))?;
    ensure!(out.status.success(), "{what} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    Ok(start.elapsed().as_secs_f64())
}

/// Measures the plan's throughput, writing its tables under `dir`.
pub fn measure(python: &Path, dir: &Path) -> Result<SweepFigures> {
    let mrsim = super::mrsim_exe()?;
    let plan = cosim::sweep::Plan::load(Path::new(PLAN))?;
    let cases = plan.case_count();
    let local = |threads: &str| -> Result<f64> {
        let out = dir.join(format!("sweep-{threads}"));
        let _ = std::fs::remove_dir_all(&out);
        let mut cmd = Command::new(&mrsim);
        cmd.args(["sweep", PLAN, "--threads", threads, "--out"]).arg(&out);
        timed(&mut cmd, &format!("mrsim sweep --threads {threads}"))
    };
    let one = local("1")?;
    let two = local("2")?;
    let out = dir.join("sweep-dask");
    let _ = std::fs::remove_dir_all(&out);
    let mut cmd = Command::new(python);
    cmd.args(["scripts/sweep_dask.py", PLAN, "--workers", "2", "--shards", "4", "--out"])
        .arg(&out)
        .env("MRSIM", &mrsim);
    let dask = timed(&mut cmd, "the Dask sweep runner")?;
    let case = plan.case(0).context("the plan's first case")?;
    let mut case_alone_s = f64::INFINITY;
    for _ in 0..3 {
        let start = Instant::now();
        cosim::sweep::run_case(&plan, &case, cosim::sweep::CaseResources::default())?;
        case_alone_s = case_alone_s.min(start.elapsed().as_secs_f64());
    }
    let n = cases as f64;
    Ok(SweepFigures {
        cases,
        one_thread: n / one,
        two_threads: n / two,
        dask: n / dask,
        case_alone_s,
    })
}

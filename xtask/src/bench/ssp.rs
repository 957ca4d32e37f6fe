//! `xtask bench`'s SSP figures: the default experiment's archive (`mrsim ssp`) run for 60 s in
//! libcosim and in FMPy (the README's scripts), and by our master (`mrsim run --ssp`), against
//! `mrsim run` on the same experiment without a recording, measured side by side in one run.

use super::sweep::timed;
use anyhow::{Context, Result};
use serde_json::json;
use std::path::Path;
use std::process::Command;

/// Wall times [s] of the 60 s default experiment, each with its loading (our two commands best
/// of three, alternating).
#[derive(Debug, Clone, Copy)]
pub struct SspFigures {
    /// `mrsim run --no-rrd` (the scene with four leg FMUs, in process of the master).
    pub mrsim_run_s: f64,
    /// `mrsim run --ssp`: the plant FMU and four leg FMUs through the `fmi` crate.
    pub mrsim_ssp_s: f64,
    /// `scripts/ssp/libcosim_run.py`: libcosim's own wall time, loading included.
    pub libcosim_s: f64,
    /// `scripts/ssp/fmpy_run.py`: FMPy's own wall time, loading included.
    pub fmpy_s: f64,
}

impl SspFigures {
    /// Prints the figures as a line of `xtask bench`.
    pub fn print(&self) {
        say!(
            "  SSP, 60 s: mrsim run {:.2} s, mrsim run --ssp {:.2} s ({:.2}×), libcosim {:.2} s ({:.1}×), FMPy {:.2} s ({:.1}×)",
            self.mrsim_run_s,
            self.mrsim_ssp_s,
            self.mrsim_ssp_s / self.mrsim_run_s,
            self.libcosim_s,
            self.libcosim_s / self.mrsim_run_s,
            self.fmpy_s,
            self.fmpy_s / self.mrsim_run_s
        );
    }

    /// The figures as JSON (keys name their unit; ratios are the tool's wall time over `mrsim
    /// run`'s).
    pub fn json(&self) -> serde_json::Value {
        json!({
            "mrsim_run_wall_s": self.mrsim_run_s,
            "mrsim_run_ssp_wall_s": self.mrsim_ssp_s,
            "libcosim_wall_s": self.libcosim_s,
            "fmpy_wall_s": self.fmpy_s,
            "mrsim_run_ssp_vs_mrsim_run_ratio": self.mrsim_ssp_s / self.mrsim_run_s,
            "libcosim_vs_mrsim_run_ratio": self.libcosim_s / self.mrsim_run_s,
            "fmpy_vs_mrsim_run_ratio": self.fmpy_s / self.mrsim_run_s,
        })
    }
}

/// The wall time a tool script reports on its last line (`…: N steps in X s wall`).
fn tool_wall(python: &Path, tool: &str, ssp: &Path, dir: &Path) -> Result<f64> {
    let what = format!("the {tool} SSP run (scripts/ssp/{tool}_run.py)");
    let out = Command::new(python)
        .arg(format!("scripts/ssp/{tool}_run.py"))
        .arg(ssp)
        .arg(dir.join(format!("{tool}.csv")))
        .arg("60000")
        .output()
        .with_context(|| format!("{what}: cannot start {}", python.display()))?;
    anyhow::ensure!(
        out.status.success(),
        "{what} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .last()
        .and_then(|l| l.split(" steps in ").nth(1))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|x| x.parse().ok())
        .with_context(|| format!("{what}: no wall time in its output:\n{text}"))
}

/// Measures the four runs, writing the archive and the tools' responses under `dir`.
pub fn measure(python: &Path, dir: &Path) -> Result<SspFigures> {
    let mrsim = super::mrsim_exe()?;
    let ssp = dir.join("suspension.ssp");
    timed(Command::new(&mrsim).args(["ssp", "--out"]).arg(&ssp), "mrsim ssp")?;
    // Best of three, the two commands alternating: on a shared machine a single pair can land
    // on either side of a burst of other load.
    let (mut mrsim_run_s, mut mrsim_ssp_s) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        let run = timed(Command::new(&mrsim).args(["run", "--no-rrd"]), "mrsim run")?;
        let ssp = timed(Command::new(&mrsim).args(["run", "--ssp"]).arg(&ssp), "mrsim run --ssp")?;
        (mrsim_run_s, mrsim_ssp_s) = (mrsim_run_s.min(run), mrsim_ssp_s.min(ssp));
    }
    let libcosim_s = tool_wall(python, "libcosim", &ssp, dir)?;
    let fmpy_s = tool_wall(python, "fmpy", &ssp, dir)?;
    Ok(SspFigures { mrsim_run_s, mrsim_ssp_s, libcosim_s, fmpy_s })
}

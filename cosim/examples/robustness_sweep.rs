//! A robustness sweep from Rust through the library (`cosim::sweep`), without the command line:
//! a Latin hypercube over payload mass and damper temperature with damper-to-damper scatter,
//! both decentralized laws, run in parallel; prints each case and the summary per control law.
//! The same plan text in a file runs as `mrsim sweep PLAN.toml`, with the same rows.
//!
//! Run with `cargo run --example robustness_sweep [SAMPLES]` (default 8 cases of 5 s).

use anyhow::Result;
use cosim::sweep::{
    CaseResources, CaseRow, FactorName, Plan, configuration_facts, run_cases, summarize,
};
use std::sync::Mutex;

fn main() -> Result<()> {
    let samples: usize = std::env::args().nth(1).map_or(Ok(8), |s| s.parse())?;
    let plan_text = format!(
        r#"
design = "latin-hypercube"
samples = {samples}
seed = 3

[factors]
control = ["skyhook", "smc"]
mass_kg = {{ min = 450.0, max = 600.0 }}
temperature_c = {{ distribution = "normal", mean = 25.0, sd = 8.0, min = 0.0, max = 60.0 }}
duration_s = 5.0

[scatter]
c_po = 0.05
f_y = 0.05
"#
    );
    let plan = Plan::parse(&plan_text, &configuration_facts)?;
    let cases = plan.cases();
    let rows = Mutex::new(Vec::new());
    run_cases(&plan, &cases, CaseResources::default(), 2, &|row: CaseRow| {
        rows.lock().expect("no panic while holding the rows").push(row);
        Ok(())
    })?;
    let mut rows = rows.into_inner().expect("no panic while holding the rows");
    rows.sort_by_key(|r| r.case_index);
    for r in &rows {
        println!(
            "case {:>2}: {:<8} {:>5.0} kg {:>5.1} °C  m8 {:.3} g  m10 {:.2} in{}",
            r.case_index,
            r.text(FactorName::Control),
            r.number(FactorName::MassKg),
            r.number(FactorName::TemperatureC),
            r.metrics[7] / models::units::G,
            r.metrics[9] / models::units::INCH_M,
            if r.error.is_empty() { String::new() } else { format!("  failed: {}", r.error) }
        );
    }
    for g in summarize(&rows) {
        let m8 = g.m8_mps2.map_or(f64::NAN, |p| p.median / models::units::G);
        println!(
            "{} on {}: {} cases, median m8 {m8:.3} g, P(left the working range) {:.2}",
            g.control, g.config, g.cases, g.probability_left_working_range
        );
    }
    Ok(())
}

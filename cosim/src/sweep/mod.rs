//! Robustness sweeps: a plan names factors (configuration, control law, payload, temperatures,
//! floor, damper-to-damper scatter, …) and a design (full factorial, Latin hypercube, random);
//! each case is one co-simulation through the library engine, seeded from the plan seed and its
//! index so that any case, alone, in any shard or on any worker, gives the identical row.
//!
//! ```no_run
//! use cosim::sweep::{Plan, CaseResources, run_case};
//! let plan = Plan::parse(
//!     "[factors]\ncontrol = [\"skyhook\", \"smc\"]\nduration_s = 5.0\n",
//!     &cosim::sweep::configuration_facts,
//! )?;
//! for case in plan.cases() {
//!     let row = run_case(&plan, &case, CaseResources::default())?;
//!     println!("case {}: m8 = {} m/s²", row.case_index, row.metrics[7]);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod case;
mod design;
mod factor;
mod plan;
mod summary;

pub use case::{
    CaseResources, CaseRow, Cell, ColumnType, FloorReader, METRIC_COLUMNS, prepare_row, run_case,
};
pub use design::CaseSpec;
pub use factor::{
    CONTROLS, FLOORS, Factor, FactorName, NumberSpread, SeedSpread, Spread, Value, control, engine,
    floor,
};
pub use plan::{ConfigurationFacts, Design, Plan, PlanError, SCATTER_NAMES};
pub use summary::{GroupSummary, Percentiles, quantile, summarize};

use crate::error::Result;
use rayon::prelude::*;

/// What a plan needs to know of configuration `name` (a built-in name or a URDF path): its
/// dampers' common temperature range and its payload mass.
pub fn configuration_facts(name: &str) -> std::result::Result<ConfigurationFacts, String> {
    let sus = crate::configurations::suspension(name, models::leg::defaults::TEMPERATURE_C)
        .map_err(|e| format!("configuration `{name}`: {e}"))?;
    let temperature_range_c =
        sus.dampers.iter().fold((f64::NEG_INFINITY, f64::INFINITY), |r, d| {
            let (lo, hi) = d.dataset.temperature_range();
            (r.0.max(lo), r.1.min(hi))
        });
    Ok(ConfigurationFacts {
        temperature_range_c,
        mass_kg: sus.payload.mass_kg,
        cg_fraction: sus.cg_fraction(),
    })
}

/// Runs `cases` of `plan` on `threads` threads (0: one per core), handing each row to
/// `finished` as it completes (in completion order; rows carry their index). Stops at the
/// first error `finished` or a case's set-up returns.
pub fn run_cases(
    plan: &Plan,
    cases: &[CaseSpec],
    legs: CaseResources<'_>,
    threads: usize,
    finished: &(dyn Fn(CaseRow) -> Result<()> + Sync),
) -> Result<()> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| {
        crate::error::CoSimError::Options(format!("cannot start {threads} threads: {e}"))
    })?;
    pool.install(|| cases.par_iter().try_for_each(|c| finished(run_case(plan, c, legs)?)))
}

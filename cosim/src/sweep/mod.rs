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
mod journal;
mod plan;
mod resume;
mod summary;
mod table;

pub use case::{
    CaseOutcome, CaseResources, CaseRow, Cell, ColumnType, FloorReader, METRIC_COLUMNS,
    case_sensing, prepare_row, run_case, run_case_outcome,
};
pub use design::CaseSpec;
pub use factor::{Factor, FactorName, NumberSpread, SeedSpread, Spread, Value};
pub use journal::{Journal, JournalRows, read_journal};
pub use plan::{ConfigurationFacts, Design, Plan, PlanError, SCATTER_NAMES};
pub use resume::{FloorRecords, PreviousRows, merge_parts, previous_rows, row_json};
pub use summary::{GroupSummary, Percentiles, quantile, summarize};
pub use table::{CASES_KEY, PLAN_KEY, SHARD_KEY, TableOrigin, read_parquet, write_parquet};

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
    let run =
        pool.install(|| cases.par_iter().try_for_each(|c| finished(run_case(plan, c, legs)?)));
    // Each worker's loaded leg FMU is dropped (its unpacked copy removed) before the pool ends.
    pool.broadcast(|_| case::release_worker_fmu());
    run
}

impl Plan {
    /// Reads and checks the plan file at `path` against the built-in and URDF configurations it
    /// names; an error names the file and line.
    pub fn load(path: &std::path::Path) -> crate::Result<Plan> {
        let text = std::fs::read_to_string(path).map_err(|source| crate::CoSimError::Read {
            path: format!("the plan {}", path.display()),
            source,
        })?;
        Plan::parse(&text, &configuration_facts).map_err(|e| {
            crate::CoSimError::Options(format!("{}:{}: {}", path.display(), e.line, e.message))
        })
    }
}

/// A sweep's table or journal error with its message.
fn sweep_error(message: String) -> crate::CoSimError {
    crate::CoSimError::Sweep(message)
}

/// What failed, before why, for the errors of the table and the journal (as `anyhow`'s
/// context prints them).
trait Context<T> {
    fn context(self, what: &str) -> Result<T>;
    fn with_context(self, what: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: std::fmt::Display> Context<T> for std::result::Result<T, E> {
    fn context(self, what: &str) -> Result<T> {
        self.map_err(|e| sweep_error(format!("{what}: {e}")))
    }

    fn with_context(self, what: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| sweep_error(format!("{}: {e}", what())))
    }
}

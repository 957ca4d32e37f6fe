//! What a sweep starts from and joins: the measured floor records its plan names (read once),
//! the rows a killed run of the same plan left (verified, not trusted), and the parts of a
//! sharded sweep merged into one table.

use super::case::{CaseRow, Cell};
use super::design::CaseSpec;
use super::factor::{FactorName, Spread, Value};
use super::journal::read_journal;
use super::plan::Plan;
use super::table::{TableOrigin, read_parquet};
use super::{Context, sweep_error};
use crate::error::Result;
use models::signals::FloorRecord;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};

/// The measured floor records the plan names, read once per record and sample period before
/// any case runs (a malformed file fails the sweep before it starts).
#[derive(Debug, Default)]
pub struct FloorRecords {
    records: HashMap<(PathBuf, u64), FloorRecord>,
}

impl FloorRecords {
    /// Reads every record the cases name, at each case's step.
    pub fn load(cases: &[CaseSpec]) -> Result<Self> {
        let mut records = Self::default();
        for c in cases {
            if let (Value::Text(path), Value::Number(dt)) =
                (c.value(FactorName::FloorRecord), c.value(FactorName::DtS))
            {
                records.read(path, *dt)?;
            }
        }
        Ok(records)
    }

    /// Reads every record `plan` names at every step a case can take, without building its
    /// cases (`sweep --check`): each listed step, and the smallest of a sampled range, where a
    /// record has the most samples and its differences the largest values — where the bounds of
    /// [`FloorRecord::from_samples`] bite first.
    pub fn check_plan(plan: &Plan) -> Result<()> {
        let dt = plan.factor(FactorName::DtS);
        let mut steps: Vec<f64> = (0..dt.levels())
            .filter_map(|i| match dt.level(i) {
                Value::Number(v) => Some(v),
                _ => None,
            })
            .collect();
        if let Spread::Number(spread) = &dt.spread {
            steps.extend(spread.bounds().map(|(lo, _)| lo));
        }
        let mut records = Self::default();
        for path in plan.factor(FactorName::FloorRecord).texts() {
            for &step in &steps {
                records.read(&path, step)?;
            }
        }
        Ok(())
    }

    /// Reads the record at `path` (none if empty) at step `dt`, once.
    fn read(&mut self, path: &str, dt: f64) -> Result<()> {
        let key = (PathBuf::from(path), dt.to_bits());
        if path.is_empty() || self.records.contains_key(&key) {
            return Ok(());
        }
        let record = crate::floor_csv::read(&key.0, dt, None, 0.1)
            .with_context(|| format!("floor_record {path}"))?;
        self.records.insert(key, record);
        Ok(())
    }

    /// The record at `path` resampled to `dt` [s], as read by [`FloorRecords::load`].
    pub fn get(&self, path: &Path, dt: f64) -> std::result::Result<FloorRecord, String> {
        self.records
            .get(&(path.to_path_buf(), dt.to_bits()))
            .cloned()
            .ok_or_else(|| format!("floor record {} at {dt} s was not read", path.display()))
    }
}

/// The rows a previous run left, and why each refused journal line will run again.
#[derive(Debug, Default)]
pub struct PreviousRows {
    /// The rows to keep: the table's, then the journal's verified rows of other cases.
    pub rows: Vec<CaseRow>,
    /// The refused journal rows, each with its reason.
    pub refused: Vec<String>,
}

/// The rows a previous run of the same plan left in `table_path` and in its `journal`, whose
/// rows are verified (checksum, and the case's seed against the plan's case of that index in
/// `cases`) and refused where they fail.
pub fn previous_rows(
    table_path: &Path,
    journal: &Path,
    origin: &TableOrigin,
    cases: &[CaseSpec],
) -> Result<PreviousRows> {
    let mut rows = Vec::new();
    if table_path.exists() {
        let (old, old_origin) = read_parquet(table_path)?;
        if old_origin.plan != origin.plan || old_origin.shard != origin.shard {
            return Err(sweep_error(format!(
                "{} holds the results of another plan or shard (plan {} shard {}, this run plan {} shard {}): \
                 remove it or give another --out",
                table_path.display(),
                old_origin.plan,
                old_origin.shard,
                origin.plan,
                origin.shard
            )));
        }
        rows = old;
    }
    let have: BTreeSet<u64> = rows.iter().map(|r| r.case_index).collect();
    let mut read = read_journal(journal, origin)?;
    let by_index: BTreeMap<u64, &CaseSpec> = cases.iter().map(|c| (c.index as u64, c)).collect();
    read.rows.retain(|r| match by_index.get(&r.case_index) {
        Some(case) => match unlike_the_plan(r, case) {
            None => true,
            Some(why) => {
                read.refused.push(format!("case {}: {why}", r.case_index));
                false
            }
        },
        None => {
            read.refused.push(format!("case {} is not a case of this run", r.case_index));
            false
        }
    });
    rows.extend(read.rows.into_iter().filter(|r| !have.contains(&r.case_index)));
    Ok(PreviousRows { rows, refused: read.refused })
}

/// Why journal row `r` is not the plan's `case`: its seed, or a factor the plan fixes.
fn unlike_the_plan(r: &CaseRow, case: &CaseSpec) -> Option<String> {
    if r.case_seed != case.seed {
        return Some(format!("its seed {} is not the plan's {}", r.case_seed, case.seed));
    }
    FactorName::ALL.iter().find_map(|&n| {
        let planned = super::case::planned_cell(case, n)?;
        let journal = r.factors.get(n as usize);
        (journal != Some(&planned))
            .then(|| format!("its `{}` is {journal:?}, not the plan's {planned:?}", n.key()))
    })
}

/// The part files of a sharded sweep joined into one table in case order, refusing parts of
/// different plans, cases outside the plan, duplicates and gaps.
pub fn merge_parts(parts: &[PathBuf]) -> Result<(Vec<CaseRow>, TableOrigin)> {
    let mut rows: Vec<CaseRow> = Vec::new();
    let mut origin: Option<TableOrigin> = None;
    for p in parts {
        let (part, o) = read_parquet(p)?;
        if let Some(first) =
            origin.as_ref().filter(|f| f.plan != o.plan || f.plan_cases != o.plan_cases)
        {
            return Err(sweep_error(format!(
                "{} belongs to another plan (fingerprint {}) than {} (fingerprint {})",
                p.display(),
                o.plan,
                parts[0].display(),
                first.plan
            )));
        }
        origin.get_or_insert(o);
        rows.extend(part);
    }
    let origin = origin.ok_or_else(|| sweep_error("no part to merge".into()))?;
    rows.sort_by_key(|r| r.case_index);
    check_cases(&rows, origin.plan_cases)?;
    Ok((rows, TableOrigin { shard: "all".into(), ..origin }))
}

/// Every case of a plan of `plan_cases` cases exactly once in `rows` (sorted by case).
fn check_cases(rows: &[CaseRow], plan_cases: usize) -> Result<()> {
    let mut seen = BTreeSet::new();
    for r in rows {
        if r.case_index >= plan_cases as u64 {
            return Err(sweep_error(format!(
                "case {} is outside the plan, whose cases are 0 to {}",
                r.case_index,
                plan_cases.saturating_sub(1)
            )));
        }
        if !seen.insert(r.case_index) {
            return Err(sweep_error(format!(
                "case {} appears in more than one part",
                r.case_index
            )));
        }
    }
    let missing: Vec<usize> = (0..plan_cases).filter(|i| !seen.contains(&(*i as u64))).collect();
    if !missing.is_empty() {
        return Err(sweep_error(format!(
            "{} of the plan's {plan_cases} cases are missing from the parts (first: {:?})",
            missing.len(),
            &missing[..missing.len().min(10)]
        )));
    }
    Ok(())
}

/// A row as a JSON object keyed by the table's column names (NaN as null).
pub fn row_json(row: &CaseRow) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for ((name, _), cell) in CaseRow::columns().into_iter().zip(row.cells()) {
        let v = match cell {
            Cell::U64(v) => serde_json::json!(v),
            Cell::F64(v) => serde_json::json!(v),
            Cell::Text(s) => serde_json::json!(s),
            Cell::Bool(b) => serde_json::json!(b),
        };
        m.insert(name, v);
    }
    serde_json::Value::Object(m)
}

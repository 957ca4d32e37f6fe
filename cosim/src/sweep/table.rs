//! The sweep's result table on disk: a Parquet file (arrow-rs) with one row per case and the
//! plan it belongs to in its metadata.

use super::case::{CaseRow, Cell, ColumnType};
use super::{Context, sweep_error};
use crate::error::Result;
use arrow_array::{
    Array, ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::path::Path;
use std::sync::Arc;

/// Metadata key: the plan's fingerprint.
pub const PLAN_KEY: &str = "mrsim.plan_fingerprint";
/// Metadata key: the number of cases of the whole plan.
pub const CASES_KEY: &str = "mrsim.plan_cases";
/// Metadata key: the shard (`I/N`, or `all`).
pub const SHARD_KEY: &str = "mrsim.shard";

/// What a result file says of its origin.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TableOrigin {
    /// The plan's fingerprint.
    pub plan: String,
    /// Cases in the whole plan.
    pub plan_cases: usize,
    /// The shard, `I/N` or `all`.
    pub shard: String,
}

fn schema() -> Arc<Schema> {
    let fields: Vec<Field> = CaseRow::columns()
        .into_iter()
        .map(|(name, t)| {
            let dt = match t {
                ColumnType::U64 => DataType::UInt64,
                ColumnType::F64 => DataType::Float64,
                ColumnType::Text => DataType::Utf8,
                ColumnType::Bool => DataType::Boolean,
            };
            Field::new(name, dt, false)
        })
        .collect();
    Arc::new(Schema::new(fields))
}

/// Writes `rows` (sorted by case index here) to `path` as Parquet, through `PATH.partial`.
pub fn write_parquet(path: &Path, rows: &[CaseRow], origin: &TableOrigin) -> Result<()> {
    let mut rows: Vec<&CaseRow> = rows.iter().collect();
    rows.sort_by_key(|r| r.case_index);
    let cells: Vec<Vec<Cell>> = rows.iter().map(|r| r.cells()).collect();
    let columns: Vec<ArrayRef> =
        CaseRow::columns().iter().enumerate().map(|(k, (_, t))| column(&cells, k, *t)).collect();
    let batch = RecordBatch::try_new(schema(), columns).context("building the result table")?;
    let props = WriterProperties::builder()
        .set_key_value_metadata(Some(vec![
            KeyValue::new(PLAN_KEY.into(), origin.plan.clone()),
            KeyValue::new(CASES_KEY.into(), origin.plan_cases.to_string()),
            KeyValue::new(SHARD_KEY.into(), origin.shard.clone()),
        ]))
        .build();
    let partial = path.with_extension("parquet.partial");
    let file = std::fs::File::create(&partial)
        .with_context(|| format!("cannot create {}", partial.display()))?;
    let written = || format!("cannot write {}", partial.display());
    let mut w = ArrowWriter::try_new(file, schema(), Some(props)).with_context(written)?;
    w.write(&batch).with_context(written)?;
    w.close().with_context(written)?;
    std::fs::rename(&partial, path).with_context(|| format!("cannot write {}", path.display()))
}

fn column(cells: &[Vec<Cell>], k: usize, t: ColumnType) -> ArrayRef {
    let at = |r: &Vec<Cell>| r[k].clone();
    match t {
        ColumnType::U64 => {
            Arc::new(UInt64Array::from_iter_values(cells.iter().map(|r| match at(r) {
                Cell::U64(v) => v,
                _ => unreachable!("the row's cells follow the columns"),
            })))
        }
        ColumnType::F64 => {
            Arc::new(Float64Array::from_iter_values(cells.iter().map(|r| match at(r) {
                Cell::F64(v) => v,
                _ => unreachable!("the row's cells follow the columns"),
            })))
        }
        ColumnType::Text => {
            Arc::new(StringArray::from_iter_values(cells.iter().map(|r| match at(r) {
                Cell::Text(v) => v,
                _ => unreachable!("the row's cells follow the columns"),
            })))
        }
        ColumnType::Bool => Arc::new(BooleanArray::from_iter(cells.iter().map(|r| match at(r) {
            Cell::Bool(v) => Some(v),
            _ => unreachable!("the row's cells follow the columns"),
        }))),
    }
}

/// Reads a result file written by [`write_parquet`].
pub fn read_parquet(path: &Path) -> Result<(Vec<CaseRow>, TableOrigin)> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .with_context(|| format!("{} is not a Parquet file", path.display()))?;
    let kv = builder.metadata().file_metadata().key_value_metadata().cloned().unwrap_or_default();
    let get = |k: &str| kv.iter().find(|e| e.key == k).and_then(|e| e.value.clone());
    let (Some(plan), Some(cases), Some(shard)) = (get(PLAN_KEY), get(CASES_KEY), get(SHARD_KEY))
    else {
        return Err(sweep_error(format!(
            "{} is not an mrsim sweep table (its plan metadata is missing)",
            path.display()
        )));
    };
    let origin = TableOrigin {
        plan,
        plan_cases: cases.parse().with_context(|| format!("{}: plan_cases", path.display()))?,
        shard,
    };
    if builder.schema().fields().len() != CaseRow::columns().len() {
        return Err(sweep_error(format!(
            "{}: the table's columns differ from this mrsim's",
            path.display()
        )));
    }
    let read = || format!("cannot read {}", path.display());
    let mut rows = Vec::new();
    for batch in builder.build().with_context(read)? {
        let batch = batch.with_context(read)?;
        for i in 0..batch.num_rows() {
            let cells: Vec<Cell> =
                batch.columns().iter().map(|c| cell(c.as_ref(), i)).collect::<Result<_>>()?;
            rows.push(CaseRow::from_cells(&cells).with_context(|| path.display().to_string())?);
        }
    }
    Ok((rows, origin))
}

fn cell(c: &dyn Array, i: usize) -> Result<Cell> {
    let any = c.as_any();
    if let Some(a) = any.downcast_ref::<UInt64Array>() {
        return Ok(Cell::U64(a.value(i)));
    }
    if let Some(a) = any.downcast_ref::<Float64Array>() {
        return Ok(Cell::F64(a.value(i)));
    }
    if let Some(a) = any.downcast_ref::<StringArray>() {
        return Ok(Cell::Text(a.value(i).to_string()));
    }
    if let Some(a) = any.downcast_ref::<BooleanArray>() {
        return Ok(Cell::Bool(a.value(i)));
    }
    Err(sweep_error(format!("a column of unexpected type {:?}", c.data_type())))
}

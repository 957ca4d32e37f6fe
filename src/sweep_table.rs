//! The sweep's result table on disk: a Parquet file (arrow-rs) with one row per case, and the
//! journal a running sweep appends each finished case to, which makes a killed sweep resumable.
//!
//! Numbers go through the journal as Rust's shortest round-trip decimal and come back with
//! `str::parse`, which is correctly rounded: a resumed table is bit-identical.

use anyhow::{Context, Result, bail, ensure};
use arrow_array::{
    Array, ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use cosim::sweep::{CaseRow, Cell, ColumnType};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::io::Write;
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
    let mut w = ArrowWriter::try_new(file, schema(), Some(props))?;
    w.write(&batch)?;
    w.close()?;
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
        bail!("{} is not an mrsim sweep table (its plan metadata is missing)", path.display());
    };
    let origin = TableOrigin { plan, plan_cases: cases.parse().context("plan_cases")?, shard };
    ensure!(
        builder.schema().fields().len() == CaseRow::columns().len(),
        "{}: the table's columns differ from this mrsim's",
        path.display()
    );
    let mut rows = Vec::new();
    for batch in builder.build()? {
        let batch = batch?;
        for i in 0..batch.num_rows() {
            let cells: Vec<Cell> =
                batch.columns().iter().map(|c| cell(c.as_ref(), i)).collect::<Result<_>>()?;
            rows.push(
                CaseRow::from_cells(&cells)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?,
            );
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
    bail!("a column of unexpected type {:?}", c.data_type())
}

/// The journal of a running sweep: an identity line (plan fingerprint, shard, cases), the
/// header, then one CSV line per finished case, flushed as it is written, each ending in the
/// CRC-32 of its other fields, so that an edited or damaged line is found on resume.
pub struct Journal {
    file: std::fs::File,
}

/// The journal's first line for `origin`.
fn identity(origin: &TableOrigin) -> String {
    format!(
        "# mrsim sweep journal: plan {} shard {} cases {}\n",
        origin.plan, origin.shard, origin.plan_cases
    )
}

/// The complete lines of the journal at `path` (None if there is none), checked to belong to
/// `origin`; a journal a kill left empty counts as none.
fn journal_lines(path: &Path, origin: &TableOrigin) -> Result<Option<Vec<String>>> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    let lines: Vec<String> =
        text.split_inclusive('\n').filter(|l| l.ends_with('\n')).map(str::to_string).collect();
    match lines.first() {
        None => Ok(None),
        Some(first) if *first == identity(origin) => Ok(Some(lines)),
        Some(first) => bail!(
            "{} is the journal of another plan or shard ({}), not of this run ({}): remove it or give another --out",
            path.display(),
            first.trim_end(),
            identity(origin).trim_end()
        ),
    }
}

impl Journal {
    /// Opens the journal at `path` for appending: a new one starts with its identity and the
    /// header; an existing one must belong to `origin` and loses a last line that a killed run
    /// left unfinished.
    pub fn open(path: &Path, origin: &TableOrigin) -> Result<Self> {
        let mut header = CaseRow::columns().into_iter().map(|c| c.0).collect::<Vec<_>>();
        header.push(CHECKSUM_COLUMN.into());
        let header = header.join(",");
        let kept = match journal_lines(path, origin)? {
            Some(lines) if lines.len() >= 2 => lines.concat(),
            _ => format!("{}{header}\n", identity(origin)),
        };
        let partial = path.with_extension("csv.partial");
        std::fs::write(&partial, &kept)
            .and_then(|()| std::fs::rename(&partial, path))
            .with_context(|| format!("cannot write {}", path.display()))?;
        let file = std::fs::OpenOptions::new()
            .append(true)
            .open(path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        Ok(Self { file })
    }

    /// Appends `row` and flushes it to the file.
    pub fn append(&mut self, row: &CaseRow) -> Result<()> {
        let mut w = csv::WriterBuilder::new().has_headers(false).from_writer(Vec::new());
        let mut fields: Vec<String> = row.cells().iter().map(journal_text).collect();
        fields.push(checksum(&fields));
        w.write_record(&fields)?;
        let line = w.into_inner().map_err(|e| anyhow::anyhow!("journal: {e}"))?;
        self.file.write_all(&line)?;
        self.file.sync_data().context("flushing the sweep journal")
    }
}

/// The journal's last column: the CRC-32 of a line's other fields.
const CHECKSUM_COLUMN: &str = "row_crc32";

/// The CRC-32 (hexadecimal) of `fields`, separated by a byte no field holds.
fn checksum(fields: &[String]) -> String {
    let mut h = crc32fast::Hasher::new();
    for f in fields {
        h.update(f.as_bytes());
        h.update(&[0x1f]);
    }
    format!("{:08x}", h.finalize())
}

fn journal_text(c: &Cell) -> String {
    match c {
        Cell::U64(v) => v.to_string(),
        Cell::F64(v) => v.to_string(),
        Cell::Text(s) => s.clone(),
        Cell::Bool(b) => b.to_string(),
    }
}

/// What a journal holds: the rows that pass their checks, and why each other line was refused
/// (its line number and the reason), so that its case runs again.
#[derive(Debug, Default)]
pub struct JournalRows {
    /// The verified rows, each case once.
    pub rows: Vec<CaseRow>,
    /// The refused lines: "line N: why".
    pub refused: Vec<String>,
}

/// The rows of the journal of `origin` at `path` (none if it does not exist), without an
/// unfinished last line, each case once; a line whose checksum does not match its content, or
/// that is no case row, is refused, not trusted.
pub fn read_journal(path: &Path, origin: &TableOrigin) -> Result<JournalRows> {
    let Some(lines) = journal_lines(path, origin)? else { return Ok(JournalRows::default()) };
    let body = lines[1..].concat();
    let mut reader =
        csv::ReaderBuilder::new().has_headers(true).flexible(true).from_reader(body.as_bytes());
    let types: Vec<ColumnType> = CaseRow::columns().iter().map(|c| c.1).collect();
    let mut out = JournalRows::default();
    for (n, record) in reader.records().enumerate() {
        let line = n + 3;
        match journal_row(record, &types) {
            Ok(row) if !out.rows.iter().any(|r| r.case_index == row.case_index) => {
                out.rows.push(row)
            }
            Ok(_) => {}
            Err(why) => out.refused.push(format!("line {line}: {why}")),
        }
    }
    Ok(out)
}

/// One journal line as a row, checked against its checksum.
fn journal_row(
    record: csv::Result<csv::StringRecord>,
    types: &[ColumnType],
) -> std::result::Result<CaseRow, String> {
    let record = record.map_err(|e| e.to_string())?;
    let fields: Vec<String> = record.iter().map(str::to_string).collect();
    let Some((sum, fields)) = fields.split_last().filter(|(_, f)| f.len() == types.len()) else {
        return Err(format!("{} fields, not the {} of a case row", fields.len(), types.len() + 1));
    };
    if *sum != checksum(fields) {
        return Err("its checksum does not match its content".into());
    }
    let cells = fields
        .iter()
        .zip(types)
        .map(|(s, t)| parse_cell(s, *t))
        .collect::<Option<Vec<_>>>()
        .ok_or("a field is not of its column's type")?;
    CaseRow::from_cells(&cells).map_err(|e| e.to_string())
}

fn parse_cell(s: &str, t: ColumnType) -> Option<Cell> {
    Some(match t {
        ColumnType::U64 => Cell::U64(s.parse().ok()?),
        ColumnType::F64 => Cell::F64(s.parse().ok()?),
        ColumnType::Text => Cell::Text(s.to_string()),
        ColumnType::Bool => Cell::Bool(s.parse().ok()?),
    })
}

//! The journal a running sweep appends each finished case to, which makes a killed sweep
//! resumable: every line carries the CRC-32 of its fields, so that an edited or damaged line is
//! found on resume and its case run again.
//!
//! Numbers go through the journal as Rust's shortest round-trip decimal and come back with
//! `str::parse`, which is correctly rounded: a resumed table is bit-identical.

use super::case::{CaseRow, Cell, ColumnType};
use super::table::TableOrigin;
use super::{Context, sweep_error};
use crate::error::Result;
use std::io::Write;
use std::path::Path;

/// The journal of a running sweep: an identity line (plan fingerprint, shard, cases), the
/// header, then one CSV line per finished case, flushed as it is written, each ending in the
/// CRC-32 of its other fields, so that an edited or damaged line is found on resume.
#[derive(Debug)]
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
        Some(first) => Err(sweep_error(format!(
            "{} is the journal of another plan or shard ({}), not of this run ({}): remove it or give another --out",
            path.display(),
            first.trim_end(),
            identity(origin).trim_end()
        ))),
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
        w.write_record(&fields).context("writing the sweep journal")?;
        let line = w.into_inner().map_err(|e| sweep_error(format!("sweep journal: {e}")))?;
        self.file.write_all(&line).context("writing the sweep journal")?;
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

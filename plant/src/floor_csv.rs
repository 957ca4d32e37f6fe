//! Floor records as CSV: the columns `mrsim disturbance` writes, and measured records read back
//! (by `mrsim run --record`, the sweeps and the SuspensionPlant FMU).

use crate::error::{CoSimError, Result};
use models::signals::{FloorRecord, RecordQuantity};
use models::units::G;
use std::path::Path;

/// A floor-record error naming the file.
fn record_error(message: impl Into<String>) -> CoSimError {
    CoSimError::Record(message.into())
}

/// The largest floor CSV read [bytes]: about ten million rows, far more than the longest floor
/// ([`models::signals::MAX_SAMPLES`]) needs, so that a wrong path (a device, a huge file) is
/// refused instead of read into memory.
pub const MAX_BYTES: u64 = 256 << 20;

/// Checks that `path` is a regular file of at most [`MAX_BYTES`] before it is read.
fn check_file(path: &Path) -> Result<()> {
    let file = path.display();
    let meta =
        std::fs::metadata(path).map_err(|e| record_error(format!("cannot read {file}: {e}")))?;
    if !meta.is_file() {
        return Err(record_error(format!("{file} is not a regular file")));
    }
    if meta.len() > MAX_BYTES {
        return Err(record_error(format!(
            "{file} is {} bytes, more than the {MAX_BYTES} a floor record may have",
            meta.len()
        )));
    }
    Ok(())
}

/// The columns of a floor CSV, in order.
pub const COLUMNS: [&str; 10] = [
    "time_s",
    "disp_x_m",
    "disp_y_m",
    "disp_z_m",
    "vel_x_mps",
    "vel_y_mps",
    "vel_z_mps",
    "acc_x_mps2",
    "acc_y_mps2",
    "acc_z_mps2",
];

/// Writes `rec` as CSV with [`COLUMNS`].
pub fn write(path: &Path, rec: &FloorRecord) -> Result<()> {
    let failed = |e: csv::Error| record_error(format!("cannot write {}: {e}", path.display()));
    let mut w = csv::Writer::from_path(path).map_err(failed)?;
    w.write_record(COLUMNS).map_err(failed)?;
    for k in 0..rec.len() {
        let row = [
            k as f64 * rec.dt,
            rec.disp[0][k],
            rec.disp[1][k],
            rec.disp[2][k],
            rec.vel[0][k],
            rec.vel[1][k],
            rec.vel[2][k],
            rec.acc[0][k],
            rec.acc[1][k],
            rec.acc[2][k],
        ];
        w.write_record(row.iter().map(|v| format!("{v:?}"))).map_err(failed)?;
    }
    w.flush().map_err(|e| record_error(format!("cannot write {}: {e}", path.display())))?;
    Ok(())
}

/// Units a measured record may be given in, when its header does not name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum RecordUnits {
    /// Displacement in metres.
    M,
    /// Displacement in millimetres.
    Mm,
    /// Displacement in inches.
    In,
    /// Acceleration in m/s².
    Mps2,
    /// Acceleration in g.
    G,
}

impl RecordUnits {
    fn quantity_and_scale(self, highpass_hz: f64) -> (RecordQuantity, f64) {
        match self {
            Self::M => (RecordQuantity::Displacement, 1.0),
            Self::Mm => (RecordQuantity::Displacement, 1e-3),
            Self::In => (RecordQuantity::Displacement, models::units::INCH_M),
            Self::Mps2 => (RecordQuantity::Acceleration { highpass_hz }, 1.0),
            Self::G => (RecordQuantity::Acceleration { highpass_hz }, G),
        }
    }
}

/// The value columns of a record's `header` (their indices and names) and their units: named by
/// the header's unit suffixes, or plain `x, y, z` in the given `units`; `file` names the record
/// in errors.
fn value_columns(
    header: &[String],
    units: Option<RecordUnits>,
    file: &str,
) -> Result<(Vec<usize>, Vec<String>, RecordUnits)> {
    let find = |name: &str| header.iter().position(|h| h == name);
    let candidates: [(&str, RecordUnits); 5] = [
        ("disp_{}_m", RecordUnits::M),
        ("disp_{}_mm", RecordUnits::Mm),
        ("disp_{}_in", RecordUnits::In),
        ("acc_{}_mps2", RecordUnits::Mps2),
        ("acc_{}_g", RecordUnits::G),
    ];
    let mut chosen = None;
    for (pattern, u) in candidates {
        let names: Vec<String> = ["x", "y", "z"].iter().map(|a| pattern.replace("{}", a)).collect();
        let idx: Vec<Option<usize>> = names.iter().map(|n| find(n)).collect();
        if idx.iter().all(Option::is_some) {
            chosen = Some((idx.into_iter().flatten().collect::<Vec<_>>(), names, u));
            break;
        }
    }
    match (chosen, units) {
        (Some((idx, names, header_units)), given) => {
            if let Some(g) = given.filter(|g| *g != header_units) {
                return Err(record_error(format!(
                    "{file}: --record-units {g:?} contradicts the header's units ({})",
                    names.join(", ")
                )));
            }
            Ok((idx, names, header_units))
        }
        (None, Some(u)) => {
            let idx =
                ["x", "y", "z"].iter().map(|a| find(a)).collect::<Option<Vec<_>>>().ok_or_else(
                    || {
                        record_error(format!(
                            "{file}: with --record-units the value columns must be named x, y, z"
                        ))
                    },
                )?;
            Ok((idx, vec!["x".into(), "y".into(), "z".into()], u))
        }
        (None, None) => Err(record_error(format!(
            "{file}: missing value columns: expected disp_x_m, disp_y_m, disp_z_m (or _mm, _in), or acc_x_mps2 … (or _g), \
             or x, y, z with --record-units; found {}",
            header.join(", ")
        ))),
    }
}

/// Reads a measured floor record and resamples it to `dt`. The header names the time column
/// (`time_s`) and three value columns whose names carry the unit: `disp_{x,y,z}_{m,mm,in}` or
/// `acc_{x,y,z}_{mps2,g}` (a file written by `mrsim disturbance` is read by its displacement).
/// Plain `x, y, z` columns need `units`.
pub fn read(
    path: &Path,
    dt: f64,
    units: Option<RecordUnits>,
    highpass_hz: f64,
) -> Result<FloorRecord> {
    check_file(path)?;
    let file = path.display();
    let unreadable = |e: csv::Error| record_error(format!("cannot read {file}: {e}"));
    let mut r = csv::Reader::from_path(path).map_err(unreadable)?;
    let header: Vec<String> =
        r.headers().map_err(unreadable)?.iter().map(|h| h.trim().to_string()).collect();
    let find = |name: &str| header.iter().position(|h| h == name);
    let time = find("time_s").ok_or_else(|| {
        record_error(format!("{file}: no `time_s` column (columns: {})", header.join(", ")))
    })?;
    let (idx, names, u) = value_columns(&header, units, &file.to_string())?;
    let (quantity, scale) = u.quantity_and_scale(highpass_hz);
    let (mut times, mut values) = (Vec::new(), Vec::new());
    for (row, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| record_error(format!("{file}: row {}: {e}", row + 1)))?;
        let num = |i: usize, name: &str| -> Result<f64> {
            let text = rec.get(i).ok_or_else(|| {
                record_error(format!("{file}: row {}: missing column `{name}`", row + 1))
            })?;
            text.trim().parse::<f64>().map_err(|_| {
                record_error(format!(
                    "{file}: row {}, column `{name}`: `{text}` is not a number",
                    row + 1
                ))
            })
        };
        times.push(num(time, "time_s")?);
        values.push([
            num(idx[0], &names[0])? * scale,
            num(idx[1], &names[1])? * scale,
            num(idx[2], &names[2])? * scale,
        ]);
    }
    let cols = [names[0].as_str(), names[1].as_str(), names[2].as_str()];
    FloorRecord::from_samples(&times, &values, quantity, dt, cols)
        .map_err(|e| record_error(format!("{file}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Only a regular file is read: a device (an endless stream) or a folder is refused by name
    /// before any byte is read.
    #[test]
    fn only_regular_files_are_read() {
        for path in ["/dev/zero", "/"] {
            let e = read(Path::new(path), 1e-3, None, 0.1).unwrap_err().to_string();
            assert!(e.contains(path) && e.contains("not a regular file"), "{e}");
        }
        let e = read(Path::new("/nonexistent/floor.csv"), 1e-3, None, 0.1).unwrap_err();
        assert!(e.to_string().contains("cannot read /nonexistent/floor.csv"), "{e}");
    }
}

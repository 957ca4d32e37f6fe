//! Result files: JSON documents and CSV tables, each error naming the file. Every command's
//! results go through these two writers.

use crate::error::{CoSimError, Result};
use serde::Serialize;
use std::path::Path;

fn write_error(path: &Path, why: impl std::fmt::Display) -> CoSimError {
    CoSimError::Options(format!("cannot write {}: {why}", path.display()))
}

/// Writes `value` to `path` as pretty JSON with a final newline.
pub fn write_json(path: &Path, value: &impl Serialize) -> Result<()> {
    let text = serde_json::to_string_pretty(value).map_err(|e| write_error(path, e))?;
    std::fs::write(path, text + "\n").map_err(|e| write_error(path, e))
}

/// Writes `rows` to `path` as CSV, the header from the rows' field names (which name their
/// units).
pub fn write_csv<R: Serialize>(path: &Path, rows: &[R]) -> Result<()> {
    let mut w = csv::Writer::from_path(path).map_err(|e| write_error(path, e))?;
    for r in rows {
        w.serialize(r).map_err(|e| write_error(path, e))?;
    }
    w.flush().map_err(|e| write_error(path, e))
}

#[cfg(test)]
mod tests {
    /// What is written reads back: a JSON value and a CSV table with its header.
    #[test]
    fn results_read_back() {
        let dir = std::env::temp_dir().join(format!("mrsim-output-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let json = dir.join("a.json");
        super::write_json(&json, &serde_json::json!({"time_s": 0.5})).unwrap();
        let text = std::fs::read_to_string(&json).unwrap();
        assert!(text.ends_with("}\n"));
        assert_eq!(serde_json::from_str::<serde_json::Value>(&text).unwrap()["time_s"], 0.5);
        #[derive(serde::Serialize)]
        struct Row {
            time_s: f64,
            force_n: f64,
        }
        let csv = dir.join("a.csv");
        super::write_csv(&csv, &[Row { time_s: 0.0, force_n: 1.5 }]).unwrap();
        assert_eq!(std::fs::read_to_string(&csv).unwrap(), "time_s,force_n\n0.0,1.5\n");
        assert!(super::write_json(&dir.join("no/such/dir.json"), &1).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

//! A failed FMI call and the resource-location URI decoding every FMU needs.

use std::path::PathBuf;

/// Severity of a failed call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// fmi2Discard.
    Discard,
    /// fmi2Error.
    Error,
}

/// A failed call: its severity and the logged reason.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    /// fmi2Discard or fmi2Error.
    pub severity: Severity,
    /// What went wrong, naming the variable or call.
    pub message: String,
}

impl FmiError {
    /// An fmi2Error.
    pub fn error(message: impl Into<String>) -> Self {
        Self { severity: Severity::Error, message: message.into() }
    }

    /// An fmi2Discard.
    pub fn discard(message: impl Into<String>) -> Self {
        Self { severity: Severity::Discard, message: message.into() }
    }
}

/// Decodes a `file:` URI of fmuResourceLocation into a path.
pub fn resource_path(uri: &str) -> Result<PathBuf, FmiError> {
    let rest = uri
        .strip_prefix("file://localhost")
        .or_else(|| uri.strip_prefix("file://"))
        .or_else(|| uri.strip_prefix("file:"))
        .ok_or_else(|| {
            FmiError::error(format!("fmuResourceLocation `{uri}` is not a file: URI"))
        })?;
    let mut bytes = Vec::with_capacity(rest.len());
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' && i + 2 < raw.len() {
            let hex = std::str::from_utf8(&raw[i + 1..i + 3])
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => {
                    bytes.push(b);
                    i += 3;
                    continue;
                }
                None => {
                    return Err(FmiError::error(format!(
                        "fmuResourceLocation `{uri}` has a bad %-escape"
                    )));
                }
            }
        }
        bytes.push(raw[i]);
        i += 1;
    }
    let path = String::from_utf8(bytes)
        .map_err(|_| FmiError::error(format!("fmuResourceLocation `{uri}` is not UTF-8")))?;
    Ok(PathBuf::from(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RFC 8089 forms importers pass (fmpy: `file:///`, libcosim: `file:///`, some `file:/`)
    /// decode to the same path, with %-escapes undone.
    #[test]
    fn file_uris_decode_to_paths() {
        for uri in
            ["file:///tmp/a%20b/res", "file://localhost/tmp/a%20b/res", "file:/tmp/a%20b/res"]
        {
            assert_eq!(resource_path(uri).unwrap(), PathBuf::from("/tmp/a b/res"), "{uri}");
        }
        assert!(resource_path("http://x/y").unwrap_err().message.contains("not a file: URI"));
        assert!(resource_path("file:///a%zz").unwrap_err().message.contains("bad %-escape"));
    }
}

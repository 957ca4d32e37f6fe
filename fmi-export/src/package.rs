//! Packaging an FMU: the archive of `modelDescription.xml`, the shared library under
//! `binaries/linux64/` (FMI 2.0, 2.2.1) or `binaries/x86_64-linux/` (FMI 3.0, 2.5.1), the
//! documentation and the resources, written as a zip.
//! Each FMU crate says what its archive holds ([`FmuContents`]); this module writes it.

use crate::lifecycle::Version;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

pub use zip::CompressionMethod;

/// Why an FMU or another archive could not be written, naming the file.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// A file that could not be read, created or written.
    #[error("{what} {path}: {source}")]
    Io {
        /// What was being done (`cannot read the FMU library`, `cannot write`, …).
        what: &'static str,
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The zip writer failed on one entry.
    #[error("cannot add {entry} to {path}: {source}")]
    Zip {
        /// The entry.
        entry: String,
        /// The archive.
        path: String,
        /// Why.
        #[source]
        source: zip::result::ZipError,
    },
    /// The shared library is not where a build puts it.
    #[error(
        "the FMU library {file} is not next to {exe}: build it with `cargo build -p {package}` (same profile) or give its path"
    )]
    LibraryMissing {
        /// The library's file name.
        file: String,
        /// The running executable.
        exe: String,
        /// The crate that builds it.
        package: String,
    },
}

fn io(what: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> PackageError {
    let path = path.display().to_string();
    move |source| PackageError::Io { what, path, source }
}

/// What an FMU archive holds besides its binary.
#[derive(Debug, Clone)]
pub struct FmuContents {
    /// The model identifier (the binary's name in the archive).
    pub identifier: &'static str,
    /// `modelDescription.xml`.
    pub model_description: String,
    /// `documentation/index.html`.
    pub documentation: String,
    /// Files under `resources/`: name and content.
    pub resources: Vec<(String, Vec<u8>)>,
    /// The GUID (FMI 3.0: the instantiation token).
    pub guid: String,
    /// The FMI version of the model description, which places the binary.
    pub version: Version,
}

impl FmuContents {
    /// The binaries folder of this platform in the version's naming.
    pub fn platform(&self) -> &'static str {
        match self.version {
            Version::Fmi2 => "linux64",
            Version::Fmi3 => "x86_64-linux",
        }
    }

    /// Writes the FMU archive `out` from these contents and the shared library `binary`, each
    /// entry compressed by the method `method` gives for its name; returns the GUID.
    pub fn write(
        &self,
        out: &Path,
        binary: &Path,
        method: impl Fn(&str) -> CompressionMethod,
    ) -> Result<String, PackageError> {
        let so = std::fs::read(binary).map_err(io("cannot read the FMU library", binary))?;
        let mut files = vec![
            ("modelDescription.xml".to_string(), self.model_description.as_bytes()),
            (format!("binaries/{}/{}.so", self.platform(), self.identifier), so.as_slice()),
            ("documentation/index.html".to_string(), self.documentation.as_bytes()),
        ];
        files.extend(self.resources.iter().map(|(n, b)| (format!("resources/{n}"), b.as_slice())));
        write_zip(out, &files, method)?;
        Ok(self.guid.clone())
    }
}

/// Writes the zip archive `out` of `files` (name, content), each entry compressed by the
/// method `method` gives for its name, creating its folder.
pub fn write_zip(
    out: &Path,
    files: &[(String, &[u8])],
    method: impl Fn(&str) -> CompressionMethod,
) -> Result<(), PackageError> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io("cannot create", dir))?;
    }
    let file = std::fs::File::create(out).map_err(io("cannot write", out))?;
    let mut zip = zip::ZipWriter::new(file);
    let zip_err = |entry: &str| {
        let (entry, path) = (entry.to_string(), out.display().to_string());
        move |source| PackageError::Zip { entry, path, source }
    };
    for (name, bytes) in files {
        let options = SimpleFileOptions::default().compression_method(method(name));
        zip.start_file(name.as_str(), options).map_err(zip_err(name))?;
        zip.write_all(bytes).map_err(io("cannot write", out))?;
    }
    zip.finish().map_err(zip_err("the central directory"))?;
    Ok(())
}

/// The shared library `file` of crate `package`, next to the running executable (where cargo
/// puts a workspace's cdylibs beside its binaries, or one folder up from `examples/` and `deps/`).
pub fn library_next_to_exe(file: &str, package: &str) -> Result<PathBuf, PackageError> {
    let exe = std::env::current_exe().unwrap_or_default();
    let dir = exe.parent().unwrap_or(Path::new("."));
    for candidate in [dir.join(file), dir.join("..").join(file)] {
        if candidate.exists() {
            return Ok(candidate);
        }
    }
    Err(PackageError::LibraryMissing {
        file: file.into(),
        exe: exe.display().to_string(),
        package: package.into(),
    })
}

/// A private temporary folder for one command's scratch files, removed when dropped.
#[derive(Debug)]
pub struct Scratch {
    dir: PathBuf,
}

impl Scratch {
    /// A fresh folder of our own: `create_dir` fails on one that already exists (planted or
    /// another run's), and the counter keeps two in one process apart.
    pub fn new() -> Result<Self, PackageError> {
        static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let mut attempt = 0;
        loop {
            let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let nanos = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.subsec_nanos());
            let dir =
                std::env::temp_dir().join(format!("mrsim-run-{}-{n}-{nanos}", std::process::id()));
            match std::fs::create_dir(&dir) {
                Ok(()) => return Ok(Self { dir }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 100 => {
                    attempt += 1;
                }
                Err(e) => return Err(io("cannot create", &dir)(e)),
            }
        }
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

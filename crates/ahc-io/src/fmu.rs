//! The `.fmu` archive of one design: where the FMU's shared library comes from (a file, or the
//! copy an `ahc` built with `embed-fmu` carries), and the zip written whole (a temporary file renamed into
//! place, so a failed export leaves an earlier FMU as it was).

use crate::{Error, Result};
use ahc::design::catalog::Catalog;
use ahc::params::Params;
use ahc_fmu::package::{Contents, binary_path};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Environment variable naming the FMU's shared library (overrides the search).
pub const LIBRARY_ENV: &str = "AHC_FMU_LIBRARY";

/// File name cargo gives the `ahc-fmu` cdylib.
const LIBRARY: &str = "libahc_fmu.so";

/// `--out` must end in `.fmu` and must not be a directory.
pub fn check_out(out: &Path) -> Result<()> {
    let allowed = "a file path ending in .fmu (an existing .fmu is replaced)";
    if out.extension().is_none_or(|e| e != "fmu") || out.is_dir() {
        return Err(Error::bad_value("--out", out.display(), allowed));
    }
    Ok(())
}

/// The FMU's shared library: a file, or the bytes the `ahc` executable `exe` carries.
#[derive(Debug, Clone)]
pub enum Library {
    File(PathBuf),
    Embedded { exe: PathBuf, bytes: &'static [u8] },
}

impl Library {
    /// Where the library came from, as `export-fmu --json`'s `binary` says it.
    pub fn describe(&self) -> String {
        match self {
            Library::File(path) => path.display().to_string(),
            Library::Embedded { exe, .. } => format!("(embedded in {})", exe.display()),
        }
    }

    fn bytes(&self) -> Result<std::borrow::Cow<'static, [u8]>> {
        match self {
            Library::File(path) => std::fs::read(path)
                .map(Into::into)
                .map_err(|e| Error::bad_message(format!("cannot read {}: {e}", path.display()))),
            Library::Embedded { bytes, .. } => Ok((*bytes).into()),
        }
    }
}

/// The FMU's shared library for the executable `exe`: `$AHC_FMU_LIBRARY` if set, else the
/// copy `exe` carries (`embedded`: a build with the `embed-fmu` feature, docs/development.md §4), else
/// `libahc_fmu.so` next to `exe` or in its `deps/` directory ([`locate_binary`]).
pub fn locate_library(exe: &Path, embedded: Option<&'static [u8]>) -> Result<Library> {
    match (std::env::var_os(LIBRARY_ENV), embedded) {
        (None, Some(bytes)) => Ok(Library::Embedded {
            exe: exe.to_path_buf(),
            bytes,
        }),
        _ => locate_binary(exe).map(Library::File),
    }
}

/// The shared library of the FMU as a file: `$AHC_FMU_LIBRARY`, or `libahc_fmu.so` next to the
/// executable `exe` or in its `deps/` directory (where cargo puts it when it builds the `ahc`
/// binary: the binary depends on `ahc-fmu` through this crate, so cargo builds its cdylib too).
pub fn locate_binary(exe: &Path) -> Result<PathBuf> {
    if let Some(p) = std::env::var_os(LIBRARY_ENV) {
        let p = PathBuf::from(p);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(Error::bad_value(
                LIBRARY_ENV,
                p.display(),
                "the path of libahc_fmu.so",
            ))
        };
    }
    let dir = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    let candidates = [dir.join(LIBRARY), dir.join("deps").join(LIBRARY)];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            Error::bad_message(format!(
                "the FMU binary {LIBRARY} is not next to {} (looked in {} and {}), and this \
                 build carries none (only release builds do): build with \
                 `cargo build --release -p ahc-cli` or install with \
                 `cargo install --path crates/ahc-cli`, or set {LIBRARY_ENV}",
                exe.display(),
                candidates[0].display(),
                candidates[1].display()
            ))
        })
}

/// An exported FMU: what it holds, and its size in bytes.
pub struct Exported {
    pub contents: Contents,
    pub size_bytes: u64,
}

impl Exported {
    /// What was written where, as `export-fmu --json` prints it and Python's `export_fmu`
    /// returns it.
    pub fn document(&self, out: &Path, library: &Library) -> serde_json::Value {
        serde_json::json!({
            "fmu": out.display().to_string(),
            "guid": self.contents.guid,
            "sheaves": self.contents.sheaves,
            "variables": self.contents.variables,
            "continuous_states": self.contents.states,
            "binary": library.describe(),
            "size_bytes": self.size_bytes,
        })
    }
}

/// The FMU of design `sheaves` on the drive `rig.drive` selects, with the shared library
/// `library`, written to `out`.
pub fn export(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    out: &Path,
    library: &Library,
) -> Result<Exported> {
    let (drive, _) = ahc::pipeline::drive(params, catalog, sheaves)?;
    let contents = ahc_fmu::package::contents(&drive, sheaves)?;
    let size_bytes = write(out, &contents, &library.bytes()?)?;
    Ok(Exported {
        contents,
        size_bytes,
    })
}

/// Write the FMU with the shared library `library` to `out`; returns its size in bytes.
fn write(out: &Path, contents: &Contents, library: &[u8]) -> Result<u64> {
    let cannot = |what: &str, path: &Path, e: std::io::Error| {
        Error::bad_message(format!("cannot {what} {}: {e}", path.display()))
    };
    let dir = out
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| cannot("create", dir, e))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        out.file_name().unwrap_or_default().to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> Result<()> {
        let file = std::fs::File::create(&tmp).map_err(|e| cannot("write", &tmp, e))?;
        let mut zip = zip::ZipWriter::new(file);
        let deflated = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let mut entries: Vec<(String, &[u8])> = contents
            .files
            .iter()
            .map(|(name, bytes)| (name.clone(), bytes.as_slice()))
            .collect();
        entries.push((binary_path(), library));
        for (name, bytes) in entries {
            let options = if name == binary_path() {
                deflated.unix_permissions(0o755)
            } else {
                deflated
            };
            zip.start_file(name, options)?;
            zip.write_all(bytes).map_err(Error::io("write", &tmp))?;
        }
        zip.finish()?.sync_all().map_err(Error::io("write", &tmp))?;
        std::fs::rename(&tmp, out).map_err(|e| cannot("write", out, e))?;
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result?;
    Ok(std::fs::metadata(out)
        .map_err(Error::io("read", out))?
        .len())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A release binary's own library comes before any file beside it, and says where it came
    /// from; without one, the search for the file names what to build.
    #[test]
    fn the_library_the_binary_carries_comes_first() {
        if std::env::var_os(LIBRARY_ENV).is_some() {
            return;
        }
        let exe = std::env::temp_dir().join("ahc-fmu-lookup-none").join("ahc");
        let lib = locate_library(&exe, Some(b"\x7fELF")).unwrap();
        assert_eq!(lib.describe(), format!("(embedded in {})", exe.display()));
        assert_eq!(lib.bytes().unwrap().as_ref(), b"\x7fELF");
        let e = locate_library(&exe, None).unwrap_err().to_string();
        assert!(e.contains("cargo install --path crates/ahc-cli"), "{e}");
    }
}

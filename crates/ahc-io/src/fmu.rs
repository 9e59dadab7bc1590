//! The `.fmu` archive of one design: where the FMU's shared library is found, and the zip
//! written whole (a temporary file renamed into place, so a failed export leaves an earlier FMU
//! as it was).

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

/// The shared library of the FMU: `$AHC_FMU_LIBRARY`, or `libahc_fmu.so` next to the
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
                "the FMU binary {LIBRARY} is not next to {} (looked in {} and {}): build it with \
             `cargo build --release -p ahc-cli` (or `-p ahc-fmu`), or set {LIBRARY_ENV}",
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
    pub fn document(&self, out: &Path, binary: &Path) -> serde_json::Value {
        serde_json::json!({
            "fmu": out.display().to_string(),
            "guid": self.contents.guid,
            "sheaves": self.contents.sheaves,
            "variables": self.contents.variables,
            "continuous_states": self.contents.states,
            "binary": binary.display().to_string(),
            "size_bytes": self.size_bytes,
        })
    }
}

/// The FMU of design `sheaves` on the drive `rig.drive` selects, with the shared library
/// `binary`, written to `out`.
pub fn export(
    params: &Params,
    catalog: &Catalog,
    sheaves: u32,
    out: &Path,
    binary: &Path,
) -> Result<Exported> {
    let (drive, _) = ahc::pipeline::drive(params, catalog, sheaves)?;
    let contents = ahc_fmu::package::contents(&drive, sheaves)?;
    let size_bytes = write(out, &contents, binary)?;
    Ok(Exported {
        contents,
        size_bytes,
    })
}

/// Write the FMU to `out`; returns its size in bytes.
fn write(out: &Path, contents: &Contents, binary: &Path) -> Result<u64> {
    let cannot = |what: &str, path: &Path, e: std::io::Error| {
        Error::bad_message(format!("cannot {what} {}: {e}", path.display()))
    };
    let library = std::fs::read(binary).map_err(|e| cannot("read", binary, e))?;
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
        entries.push((binary_path(), &library));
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

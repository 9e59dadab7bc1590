//! A run directory is written whole or not at all, and never mixes two runs (docs/outputs.md):
//! every file goes into a private temporary directory beside the target, which is renamed into
//! place at the end with its `manifest.json`; of two runs into one place the last to finish
//! wins. A killed run leaves only its temporary directory, which the next run into the same
//! place removes (when no process of that id runs on this machine).

use crate::{Error, Result};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// The private directory of one run and where it goes when it is done.
pub struct RunDir {
    target: PathBuf,
    tmp: PathBuf,
    committed: bool,
}

fn unique_suffix() -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    format!("{}-{nanos}", std::process::id())
}

/// Whether process `pid` still runs (Linux `/proc`; elsewhere assume it does).
fn alive(pid: u32) -> bool {
    !Path::new("/proc").exists() || Path::new(&format!("/proc/{pid}")).exists()
}

impl RunDir {
    /// Check, before any work, that `target` can become this run's directory (bad input naming
    /// the path otherwise): a new path, an empty directory, or an earlier run's output. Creates the
    /// private directory it will be written in.
    pub fn prepare(target: &Path) -> Result<RunDir> {
        let shown = target.display();
        let bad = |why: String| Error::bad_value("--out", shown.to_string(), why);
        if target.is_symlink() {
            return Err(bad("a real directory, not a symbolic link".into()));
        }
        let cwd = std::env::current_dir()
            .ok()
            .and_then(|d| d.canonicalize().ok());
        if let (Some(cwd), Ok(t)) = (cwd, target.canonicalize())
            && cwd.starts_with(&t)
        {
            return Err(bad(
                "a directory that is not the current one or above it".into()
            ));
        }
        if target.exists() {
            if !target.is_dir() {
                return Err(bad("a directory; this path exists and is not one".into()));
            }
            if !replaceable(target).map_err(|e| bad(format!("a readable directory ({e})")))? {
                return Err(bad(
                    "a new or empty directory, or an earlier ahc run's (its manifest.json lists \
                     every file in it); this one holds other files, which a run would delete"
                        .into(),
                ));
            }
        }
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| n != "." && n != "..")
            .ok_or_else(|| bad("a path that ends in a directory name".into()))?;
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent)
            .map_err(|e| bad(format!("a writable place ({}: {e})", parent.display())))?;
        remove_stale(&parent, &name);
        let tmp = parent.join(format!(".{name}.tmp-{}", unique_suffix()));
        std::fs::create_dir(&tmp)
            .map_err(|e| bad(format!("a writable place ({}: {e})", parent.display())))?;
        Ok(RunDir {
            target: target.to_path_buf(),
            tmp,
            committed: false,
        })
    }

    /// Where this run writes its files until [`RunDir::commit`].
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Where the files end up.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Write `manifest.json` (with `manifest` and the hash of every file) and move the whole
    /// directory into place, replacing an earlier run's as one rename.
    pub fn commit(mut self, mut manifest: Value) -> Result<()> {
        manifest["outputs"] = json!(hashes(&self.tmp)?);
        crate::write_json(&self.tmp.join("manifest.json"), &manifest)?;
        let parent = self.tmp.parent().unwrap_or(Path::new(".")).to_path_buf();
        let name = self
            .target
            .file_name()
            .unwrap_or_default()
            .to_string_lossy();
        // Another run may rename its directory in between: try again a few times.
        let mut last = None;
        for _ in 0..20 {
            let old = parent.join(format!(".{name}.old-{}", unique_suffix()));
            let moved = std::fs::rename(&self.target, &old).is_ok();
            match std::fs::rename(&self.tmp, &self.target) {
                Ok(()) => {
                    if moved {
                        let _ = std::fs::remove_dir_all(&old);
                    }
                    self.committed = true;
                    return Ok(());
                }
                Err(e) => {
                    if moved {
                        let _ = std::fs::remove_dir_all(&old);
                    }
                    last = Some(e);
                }
            }
        }
        Err(Error::Io {
            action: "move the run into",
            path: self.target.clone(),
            source: last.unwrap_or_else(|| std::io::Error::other("rename failed")),
        })
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.tmp);
        }
    }
}

/// Whether `dir` may be replaced whole: it is empty, or it is an earlier run's, every file in it
/// listed in its `manifest.json` (a user's own file anywhere below it keeps it).
fn replaceable(dir: &Path) -> std::io::Result<bool> {
    let files = relative_files(dir)?;
    if files.is_empty() {
        return Ok(true);
    }
    let Ok(text) = std::fs::read(dir.join("manifest.json")) else {
        return Ok(false);
    };
    let Ok(manifest) = serde_json::from_slice::<Value>(&text) else {
        return Ok(false);
    };
    let listed = |f: &String| f == "manifest.json" || manifest["outputs"].get(f).is_some();
    Ok(manifest["ahc_version"].is_string() && files.iter().all(listed))
}

/// Every file below `dir`, as a `/`-separated path relative to it.
fn relative_files(dir: &Path) -> std::io::Result<Vec<String>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d)? {
            let path = e?.path();
            if path.is_dir() && !path.is_symlink() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(dir).unwrap_or(&path);
                out.push(rel.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Remove temporary and replaced directories of runs into `parent/name` whose process is gone.
fn remove_stale(parent: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for e in entries.filter_map(|e| e.ok()) {
        let file = e.file_name().to_string_lossy().into_owned();
        let rest = file
            .strip_prefix(&format!(".{name}.tmp-"))
            .or_else(|| file.strip_prefix(&format!(".{name}.old-")));
        let pid = rest.and_then(|r| r.split('-').next()?.parse::<u32>().ok());
        if pid.is_some_and(|p| !alive(p)) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// `sha256:<hex>` of every file below `dir`, keyed by its relative path, sorted.
fn hashes(dir: &Path) -> Result<std::collections::BTreeMap<String, String>> {
    let mut out = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(Error::io("read", &d))?;
        for e in entries {
            let path = e.map_err(Error::io("read", &d))?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(dir).unwrap_or(&path);
                let hash = sha256_file(&path).map_err(Error::io("read", &path))?;
                out.insert(rel.to_string_lossy().replace('\\', "/"), hash);
            }
        }
    }
    Ok(out)
}

/// `sha256:<hex>` of `bytes`.
pub fn sha256(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    hex(&Sha256::digest(bytes))
}

/// `sha256:<hex>` of the file at `path`, read in blocks: a long run's time series is never
/// held in memory whole.
fn sha256_file(path: &Path) -> std::io::Result<String> {
    use sha2::{Digest, Sha256};
    use std::io::Read;
    let mut file = std::fs::File::open(path)?;
    let mut hasher = Sha256::new();
    let mut block = vec![0u8; 1 << 16];
    loop {
        let n = file.read(&mut block)?;
        if n == 0 {
            return Ok(hex(&hasher.finalize()));
        }
        hasher.update(&block[..n]);
    }
}

fn hex(digest: &[u8]) -> String {
    let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
    format!("sha256:{hex}")
}

//! Where a run's inputs come from, in terms no front end owns: the CLI turns its flags into a
//! [`Sources`], the Python module its keyword arguments. The manifest records them as given.

use std::path::{Path, PathBuf};

/// The inputs of a run: a config overlaid on the embedded default, `KEY=VALUE` sets applied
/// after it in order, and a catalogue whose lists replace the embedded ones.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Sources {
    pub config: Option<Config>,
    pub sets: Vec<String>,
    pub catalog: Option<PathBuf>,
}

impl Sources {
    /// The directory the data files the config names are relative to (empty: the working
    /// one).
    pub fn data_dir(&self) -> PathBuf {
        self.config.as_ref().map(Config::base).unwrap_or_default()
    }
}

/// A config: a TOML file, or TOML text given directly (Python's TOML strings and dicts).
#[derive(Debug, Clone, PartialEq)]
pub enum Config {
    /// Read as UTF-8; the data files it names are relative to its directory.
    File(PathBuf),
    /// The data files it names are relative to the working directory; `origin` names the text
    /// in the manifest and in errors.
    Text { toml: String, origin: String },
}

impl Config {
    /// How the manifest and errors name the config: the file's path, or the text's origin.
    pub fn origin(&self) -> String {
        match self {
            Config::File(path) => path.display().to_string(),
            Config::Text { origin, .. } => origin.clone(),
        }
    }

    /// The directory the data files a config names are relative to (empty: the working one).
    pub fn base(&self) -> PathBuf {
        match self {
            Config::File(path) => path.parent().map(Path::to_path_buf).unwrap_or_default(),
            Config::Text { .. } => PathBuf::new(),
        }
    }
}

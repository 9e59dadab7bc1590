//! How reading inputs and writing outputs fails: one enum whose variants keep the fields a front
//! end needs (the key, value and allowed range of bad input; the path of a file; the input a
//! library error was found in), so each front end maps them to its own contract.
//!
//! Every variant displays its own message only; the cause, when there is one, is its
//! [`source`](std::error::Error::source), so a chain printer shows each once.

use std::fmt;
use std::path::PathBuf;

pub type Result<T, E = Error> = std::result::Result<T, E>;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The library refused an input or its solver failed.
    #[error(transparent)]
    Ahc(#[from] ahc::Error),
    /// The library refused what an input holds: its error, and which input it was found in.
    #[error("{input}")]
    In {
        input: Input,
        source: Box<ahc::Error>,
    },
    /// A flag, argument, path or file the user must change.
    #[error("{message}")]
    BadInput {
        message: String,
        key: Option<String>,
        value: Option<String>,
        allowed: Option<String>,
        /// The kind of input file that cannot be read as text (`config`, `catalogue`, `scatter
        /// diagram`), as the library's syntax errors name it.
        file: Option<&'static str>,
    },
    /// A file or directory that cannot be read or written.
    #[error("cannot {action} {}", path.display())]
    Io {
        action: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    /// A figure, table or document the renderer refused (plotters, CSV, JSON, TOML, zip).
    #[error("{0}")]
    Render(String),
    /// A defect of ahc itself (an output that would hold a bare `null`).
    #[error("internal error (please report): {0}")]
    Internal(String),
}

/// The input a library error was found in, named as the command line names it.
#[derive(Debug, Clone, PartialEq)]
pub enum Input {
    /// The config (a file's path, or where its text came from) or a set applied after it.
    Config(String),
    /// A `KEY=VALUE` set, without a config.
    Sets,
    Catalog(PathBuf),
    Scatter(PathBuf),
    Alpha(PathBuf),
}

impl fmt::Display for Input {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Input::Config(origin) => write!(f, "in config {origin} (or --set)"),
            Input::Sets => write!(f, "in --set"),
            Input::Catalog(path) => write!(f, "in catalogue {}", path.display()),
            Input::Scatter(path) => write!(f, "in scatter diagram {}", path.display()),
            Input::Alpha(path) => write!(f, "in α table {}", path.display()),
        }
    }
}

impl Error {
    /// The library's error `source`, found in `input`.
    pub fn within(input: Input, source: ahc::Error) -> Self {
        Error::In {
            input,
            source: Box::new(source),
        }
    }

    /// Bad input: `key` (a flag, argument or path) with a value outside what it allows.
    pub fn bad_value(key: &str, value: impl fmt::Display, allowed: impl Into<String>) -> Self {
        let allowed = allowed.into();
        Error::BadInput {
            message: format!("invalid value for `{key}`: {value} (allowed: {allowed})"),
            key: Some(key.to_string()),
            value: Some(value.to_string()),
            allowed: Some(allowed),
            file: None,
        }
    }

    /// Bad input with no single key (a file that cannot be read, …).
    pub fn bad_message(message: impl Into<String>) -> Self {
        Error::BadInput {
            message: message.into(),
            key: None,
            value: None,
            allowed: None,
            file: None,
        }
    }

    /// A failed read or write of `path`.
    pub fn io(
        action: &'static str,
        path: impl Into<PathBuf>,
    ) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Error::Io {
            action,
            path,
            source,
        }
    }

    /// The library's error behind this one, with or without the input it was found in.
    pub fn library(&self) -> Option<&ahc::Error> {
        match self {
            Error::Ahc(e) => Some(e),
            Error::In { source, .. } => Some(source),
            _ => None,
        }
    }

    /// The message and every cause after it, `: `-separated (as the CLI prints it).
    pub fn chain(&self) -> String {
        let mut out = self.to_string();
        let mut cause = std::error::Error::source(self);
        while let Some(c) = cause {
            out.push_str(&format!(": {c}"));
            cause = c.source();
        }
        out
    }
}

/// A renderer's error by its message: a defect, not something the user can change.
macro_rules! render_errors {
    ($($t:ty),*) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::Render(e.to_string())
            }
        }
    )*};
}

render_errors!(
    serde_json::Error,
    csv::Error,
    toml::ser::Error,
    zip::result::ZipError
);

/// A CSV writer that could not hand over its bytes.
impl From<csv::IntoInnerError<csv::Writer<Vec<u8>>>> for Error {
    fn from(e: csv::IntoInnerError<csv::Writer<Vec<u8>>>) -> Self {
        Error::Render(format!("csv: {e}"))
    }
}

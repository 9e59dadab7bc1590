//! Python's exceptions of the library's and ahc-io's errors: bad input as `ahc.BadInput` (a
//! `ValueError` with `.key`, `.value`, `.allowed`), a failed run as `ahc.SolverFailed` (a
//! `RuntimeError` with `.t`, `.reason`), a file that cannot be written as `OSError`.

use crate::convert::to_py;
use pyo3::create_exception;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    ahc,
    BadInput,
    PyValueError,
    "Bad input: `.key`, `.value` and `.allowed` say what to change."
);
create_exception!(
    ahc,
    SolverFailed,
    PyRuntimeError,
    "The solver failed: `.t` is the simulated time [s], `.reason` why."
);

/// The Python exception of a library error, with its fields as attributes.
pub fn py_err(py: Python<'_>, e: ahc::Error) -> PyErr {
    let message = e.to_string();
    let (err, attrs): (PyErr, Vec<(&str, Py<PyAny>)>) = match e {
        ahc::Error::SolverFailed { t, reason } => (
            SolverFailed::new_err(message),
            vec![("t", to_py(py, t)), ("reason", to_py(py, reason))],
        ),
        ahc::Error::InvalidParameter {
            key,
            value,
            allowed,
        } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", to_py(py, value)),
                ("allowed", to_py(py, allowed)),
            ],
        ),
        ahc::Error::UnknownKey { key, suggestion } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", py.None()),
                ("allowed", to_py(py, suggestion.unwrap_or_default())),
            ],
        ),
        ahc::Error::WrongType {
            key,
            found,
            allowed,
            ..
        } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, key)),
                ("value", to_py(py, found)),
                ("allowed", to_py(py, allowed)),
            ],
        ),
        ahc::Error::Syntax { file, .. } | ahc::Error::Schema { file, .. } => (
            BadInput::new_err(message),
            vec![
                ("key", to_py(py, file)),
                ("value", py.None()),
                ("allowed", py.None()),
            ],
        ),
        // Only a call that Ctrl-C stopped meets it; the signal's own exception is raised.
        ahc::Error::Stopped { .. } => (PyKeyboardInterrupt::new_err(message), vec![]),
    };
    let value = err.value(py);
    for (name, v) in attrs {
        let _ = value.setattr(name, v);
    }
    err
}

/// Bad input of the Python call itself (an argument, not a config key).
pub fn bad_argument(py: Python<'_>, key: &str, value: String, allowed: &str) -> PyErr {
    py_err(py, ahc::Error::invalid(key, value, allowed))
}

/// The Python exception of an ahc-io failure: the library's error as [`py_err`] makes it, bad
/// input with its fields, and any other (a file that cannot be written, a figure that cannot be
/// drawn) as an `OSError` with every cause in its message.
pub fn io_err(py: Python<'_>, e: ahc_io::Error) -> PyErr {
    match e {
        ahc_io::Error::Ahc(lib) => py_err(py, lib),
        ahc_io::Error::In { source, .. } => py_err(py, *source),
        ahc_io::Error::BadInput {
            message,
            key,
            value,
            allowed,
        } => {
            let err = BadInput::new_err(message);
            let v = err.value(py);
            let _ = v.setattr("key", key);
            let _ = v.setattr("value", value);
            let _ = v.setattr("allowed", allowed);
            err
        }
        e => pyo3::exceptions::PyOSError::new_err(e.chain()),
    }
}

/// An internal failure to convert a result (a defect of ahc, not of the input).
pub fn json_err(e: serde_json::Error) -> PyErr {
    PyRuntimeError::new_err(format!("internal: {e}"))
}

//! FMI 2.0 export of the ahc plant (docs/interfaces.md §1–3): one shared library that is
//! both a Model Exchange and a Co-Simulation FMU, and, as a Rust library, the variable table and
//! the `modelDescription.xml` / `documentation/index.html` that `ahc export-fmu` packs with it.

mod cosim;
pub mod documentation;
mod exchange;
pub mod ffi;
mod inputs;
pub mod instance;
pub mod model_description;
pub mod package;
pub mod resources;
pub mod state;
pub mod units;
pub mod variables;

pub use instance::{Instance, Kind, Status};
pub use variables::Table;

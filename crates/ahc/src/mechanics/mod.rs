//! Mechanical model (docs/model.md §2–4; paper §3.2–3.4): pure component laws, the reeving of n sheaves,
//! and [`Rig`], the derived constants of one design.

pub mod compensator;
pub mod drum;
pub mod hydro;
pub mod lift;
pub mod line;
pub mod payload;
pub mod reeving;
pub mod rig;
pub mod sheave;
pub mod wire;

pub use compensator::Compensator;
pub use lift::{Lift, LiftForces};
pub use reeving::Reeving;
pub use rig::Rig;

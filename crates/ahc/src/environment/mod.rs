//! The rig's surroundings: heave motion (sea states later).

pub mod heave;

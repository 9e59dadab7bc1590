//! Design calculations: static dimensioning and slip/bending checks (paper §3.1, §3.4), sizing,
//! cost, the controller's tuning, optimization, operability and the frequency-domain screen of
//! a lift plan.

pub mod catalog;
pub mod compensator;
pub mod cost;
pub mod drive;
pub mod families;
pub mod operability;
pub mod optimize;
pub mod plan;
pub mod screen;
pub mod shard;
pub mod sizing;
pub mod statics;
pub mod tune;

//! Design calculations: static dimensioning and slip/bending checks (paper §3.1, §3.4), sizing,
//! cost, the controller's tuning, optimization and operability.

pub mod catalog;
pub mod compensator;
pub mod cost;
pub mod drive;
pub mod families;
pub mod operability;
pub mod optimize;
pub mod shard;
pub mod sizing;
pub mod statics;
pub mod tune;

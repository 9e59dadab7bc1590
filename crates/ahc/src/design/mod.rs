//! Design calculations: static dimensioning and slip/bending checks (paper §3.1, §3.4), and the
//! paper's reference numbers to compare with.

pub mod catalog;
pub mod cost;
pub mod operability;
pub mod optimize;
pub mod paper;
pub mod shard;
pub mod sizing;
pub mod statics;

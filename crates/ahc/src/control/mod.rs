//! Control (docs/model.md §7; paper §5): the cascade P-PI law, its sensors and the lowering reference.

pub mod acoustic;
pub mod cascade;
pub mod sensors;
pub mod trajectory;

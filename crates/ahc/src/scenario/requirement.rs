//! A requirement as DESIGN.md writes it: `{"limit", "value", "pass"}`.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Requirement {
    pub limit: f64,
    pub value: f64,
    pub pass: bool,
}

impl Requirement {
    pub fn at_most(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value <= limit,
        }
    }
    pub fn below(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value < limit,
        }
    }
    pub fn at_least(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value >= limit,
        }
    }
    pub fn above(value: f64, limit: f64) -> Self {
        Requirement {
            limit,
            value,
            pass: value > limit,
        }
    }
}

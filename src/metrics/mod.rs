//! What a run is measured by, on the true positions, every physics step.
//!
//! - [`separation`]: the thesis's measures: minimum separation (overall and per drone) and
//!   possible collisions (pairs closer than the collision distance, each counted once).

pub mod separation;

pub use separation::Separation;

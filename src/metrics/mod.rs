//! What a run is measured by, on the true positions, every physics step.
//!
//! - [`separation`]: the thesis's measures: minimum separation (overall and per drone) and
//!   possible collisions (pairs closer than the collision distance, each counted once).
//! - [`stalls`]: drones that make no progress toward their waypoint for `metrics.stall_s`.

pub mod separation;
pub mod stalls;

pub use separation::Separation;

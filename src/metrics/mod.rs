//! What a run is measured by, on the true positions, every physics step.
//!
//! - [`separation`]: the thesis's measures: minimum separation (overall and per drone) and
//!   possible collisions (pairs closer than the collision distance, each counted once).
//! - [`los`], [`conflicts`], [`route`]: the field's measures (losses of separation, predicted
//!   conflicts, IPR and DEP, route efficiency), defined with their references in the README.

pub mod conflicts;
pub mod los;
pub mod route;
pub mod separation;

pub use conflicts::Conflicts;
pub use los::Los;
pub use separation::Separation;

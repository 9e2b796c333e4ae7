//! capstan: robot descriptions with tendon-driven and coupled mechanisms.

pub mod coupling;
pub mod graph;

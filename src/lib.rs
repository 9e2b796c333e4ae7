//! capstan: robot descriptions with tendon-driven and coupled mechanisms.

pub mod xacro;

//! Writers: the analysis as JSON, YAML and text, and the mechanism graph as DOT.

pub mod analysis;
pub mod dot;
pub mod text;
pub mod yaml;

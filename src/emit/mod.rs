//! Writers: the IR and the analysis out to other formats. Each takes what it
//! writes in typed form — the robot, the [`crate::analysis::Analysed`] stage
//! (the MJCF and URDF writers; the URDF and controller-parameter writers
//! only a complete one), or the analysis document built from it
//! ([`analysis::Document`]: JSON, YAML, text, HTML, SVG, DOT) — refuses
//! with diagnostics what it cannot write faithfully (the MJCF writer only a
//! robot its [`mjcf::validate`] step accepted from the lint findings), and
//! returns text plus any files it generated; the CLI decides where they go.

pub mod analysis;
pub mod dot;
pub mod html;
pub mod layout;
pub mod mjcf;
pub mod svg;
pub mod text;
pub mod urdf;
pub mod xml;
pub mod yaml;

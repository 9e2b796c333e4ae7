//! Writers: the IR and the analysis out to other formats. Each writer takes
//! a robot the lint stage has checked, refuses (with diagnostics) what it
//! cannot write faithfully, and returns text plus any files it generated;
//! the CLI decides where they go.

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

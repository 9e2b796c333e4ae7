//! URDF robot → MJCF (MuJoCo XML). Conventions and choices are in
//! `docs/mjcf.md`.
//!
//! Two steps: [`validate`] decides from the lint findings and its own
//! physics checks whether the robot can be written (and applies the
//! `--fix-inertia` repairs); [`emit`] resolves and converts meshes and
//! builds the text. Neither writes files: [`Mjcf::generated`] lists the
//! converted meshes for the caller to write.

mod actuator;
mod assets;
mod body;
mod cache;
mod names;
mod omit;
mod parts;
pub mod physics;
mod pulleys;
mod spatial;
mod tendons;
mod tree;
mod validate;

pub use assets::GeneratedFile;
pub use tree::{BodyTree, WORLD};
pub use validate::{Validated, validate};

use crate::diag::Diagnostic;
use crate::source::PackageResolver;
use std::path::{Path, PathBuf};

/// What the writer does beyond the fixed mapping.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Give each root body a free joint instead of welding it to the world.
    pub floating_base: bool,
    /// Leave out visual geoms.
    pub no_visual: bool,
    /// Repair impossible inertias and massless moving bodies.
    pub fix_inertia: bool,
    /// Leave out geoms whose mesh is missing or unreadable (a warning each)
    /// instead of refusing.
    pub skip_bad_meshes: bool,
    /// Where converted meshes (COLLADA, ASCII STL → OBJ) go; required when
    /// there are any.
    pub mesh_dir: Option<PathBuf>,
    /// Add visual cylinders for the tendon extension's pulleys.
    pub pulley_geoms: bool,
    /// Write the extension's tendons as `<spatial>` tendons routed over
    /// cylinder geoms (`--tendons spatial`) instead of fixed tendons.
    pub spatial_tendons: bool,
}

impl Options {
    /// Whether `flag` is on.
    pub fn repairs(&self, flag: crate::diag::codes::Flag) -> bool {
        match flag {
            crate::diag::codes::Flag::FixInertia => self.fix_inertia,
            crate::diag::codes::Flag::SkipBadMeshes => self.skip_bad_meshes,
        }
    }
}

/// The writer's result.
#[derive(Debug, Clone)]
pub struct Mjcf {
    /// The MJCF document.
    pub text: String,
    /// Files the document refers to that the caller must write.
    pub generated: Vec<GeneratedFile>,
    /// Warnings (repairs, skipped items).
    pub diags: Vec<Diagnostic>,
    /// Meshes this run converted to OBJ.
    pub meshes_converted: usize,
    /// Converted meshes found unchanged in the mesh folder's cache (not
    /// converted again; not in `generated` when already under their name).
    pub meshes_cached: usize,
}

/// Everything `emit` reads besides the validated robot.
pub struct Inputs<'a> {
    pub resolver: &'a PackageResolver,
    /// The URDF's folder (relative mesh paths, upward package search).
    pub base_dir: Option<&'a Path>,
    /// Model name when the robot has none (the file stem).
    pub fallback_name: &'a str,
    /// The tendon extension's analysis, when the robot has the extension.
    pub analysis: Option<&'a crate::analysis::Analysed>,
    /// Reads the meshes that are converted (the size limit, regular files
    /// only) and records those the output refers to, so that none of them
    /// is overwritten by an output.
    pub reader: &'a crate::source::Reader,
}

/// Builds the MJCF text of a validated robot. Mesh problems that cannot be
/// skipped are errors.
pub fn emit(
    v: &Validated<'_>,
    inputs: &Inputs<'_>,
    opts: &Options,
) -> Result<Mjcf, Vec<Diagnostic>> {
    let mut diags = v.diags.clone();
    let meshes = assets::plan_meshes(v.robot, inputs, opts, &mut diags);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    let (root, depth) = body::document(v, &meshes, inputs, opts, &mut diags);
    if depth > MUJOCO_MAX_OPEN_DEPTH {
        diags.push(too_deep(v, depth));
        return Err(diags);
    }
    Ok(Mjcf {
        text: body::render(&root),
        generated: meshes.generated,
        diags,
        meshes_converted: meshes.converted,
        meshes_cached: meshes.cached,
    })
}

/// The deepest nesting of elements with children MuJoCo's XML parser
/// reads: tinyxml2's `TINYXML2_MAX_ELEMENT_DEPTH` is 500 and counts the
/// document too, so `<mujoco>`, `<worldbody>` and 496 nested bodies load
/// and one more body is "XML_ELEMENT_DEPTH_EXCEEDED". MJCF has no other
/// way to say which body is the parent of which (no `parent` attribute;
/// `<frame>` nests too), so a deeper tree cannot be written as one file.
pub const MUJOCO_MAX_OPEN_DEPTH: usize = 498;

/// The refusal of a body tree nested deeper than MuJoCo reads, at the
/// deepest link.
fn too_deep(v: &Validated<'_>, depth: usize) -> Diagnostic {
    let deepest = v.tree.deepest(v.robot);
    let name = deepest.map_or("?", |(l, _)| v.robot.link_name(l));
    let bodies = deepest.map_or(0, |(_, d)| d);
    let mut d = Diagnostic::new(
        crate::diag::codes::MJCF_REFUSED,
        format!(
            "not writing MJCF: link `{name}` is {bodies} bodies deep, and MuJoCo's XML parser \
             refuses elements nested more than {MUJOCO_MAX_OPEN_DEPTH} deep (this model: {depth})"
        ),
    )
    .help("MJCF nests each body in its parent; split the chain or shorten it (docs/mjcf.md)");
    if let Some(l) = deepest.and_then(|(l, _)| v.robot.links.get(l)) {
        d = d.at(l.name.span);
    }
    d
}

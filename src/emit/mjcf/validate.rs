//! Whether a robot can be written as MJCF: which lint errors block, plus
//! the writer's own physics checks.

use super::Options;
use super::physics::{BodyInertial, physics};
use super::tree::BodyTree;
use crate::diag::Diagnostic;
use crate::lint::codes;
use crate::model::Robot;

/// Lint errors the writer handles itself, so they do not block:
/// several roots (several top-level bodies), limit problems (unlimited
/// joint), mimic problems (no equality, a warning), undefined materials
/// (no colour), transmissions naming unknown joints (no actuator), and
/// meshes that do not resolve (the writer resolves meshes itself, with
/// its own diagnostics).
const HANDLED: &[&str] = &[
    codes::MISSING_ROBOT_NAME,
    codes::DUPLICATE_MATERIAL,
    codes::MULTIPLE_ROOTS,
    codes::NON_UNIT_AXIS,
    codes::MISSING_LIMIT,
    codes::LIMIT_ORDER,
    codes::NEGATIVE_LIMIT,
    codes::MIMIC_UNKNOWN_JOINT,
    codes::MIMIC_SELF,
    codes::MIMIC_CYCLE,
    codes::MIMIC_TYPE_MISMATCH,
    codes::MESH_NOT_FOUND,
    codes::UNDEFINED_MATERIAL,
    codes::TRANSMISSION_UNKNOWN_JOINT,
];

/// Lint errors `--fix-inertia` repairs.
const REPAIRABLE: &[&str] = &[codes::INVALID_INERTIA, codes::NONPOSITIVE_MASS];

/// A robot the MJCF writer accepts, with the inertials it will write.
#[derive(Debug)]
pub struct Validated<'r> {
    pub robot: &'r Robot,
    pub tree: BodyTree,
    /// Per link (arena index), after repairs.
    pub inertials: Vec<Option<BodyInertial>>,
    /// Warnings: what was repaired.
    pub diags: Vec<Diagnostic>,
}

/// Accepts `robot` for MJCF, or returns the errors that block it (the
/// blocking lint findings, the writer's own, and an M001 summary).
/// `lint` is everything `Session::lint` found for the file.
pub fn validate<'r>(
    robot: &'r Robot,
    lint: &[Diagnostic],
    opts: &Options,
) -> Result<Validated<'r>, Vec<Diagnostic>> {
    let mut blocking: Vec<Diagnostic> = lint
        .iter()
        .filter(|d| d.is_error() && blocks(d.code, opts))
        .cloned()
        .collect();
    if robot.links.is_empty() && blocking.is_empty() {
        blocking.push(Diagnostic::error(
            codes::MJCF_REFUSED,
            "the robot has no links",
        ));
    }
    let tree = BodyTree::new(robot);
    if !blocking.is_empty() {
        return Err(refuse(blocking, opts));
    }
    let phys = physics(robot, &tree, opts.floating_base, opts.fix_inertia);
    if phys.errors {
        blocking.extend(phys.diags.into_iter().filter(Diagnostic::is_error));
        return Err(refuse(blocking, opts));
    }
    Ok(Validated {
        robot,
        tree,
        inertials: phys.bodies,
        diags: phys.diags,
    })
}

fn blocks(code: &str, opts: &Options) -> bool {
    if HANDLED.contains(&code) {
        return false;
    }
    !(opts.fix_inertia && REPAIRABLE.contains(&code))
}

fn refuse(mut blocking: Vec<Diagnostic>, opts: &Options) -> Vec<Diagnostic> {
    let fixable = blocking
        .iter()
        .any(|d| REPAIRABLE.contains(&d.code) || d.code == codes::MJCF_NO_INERTIA);
    let mut summary = Diagnostic::error(
        codes::MJCF_REFUSED,
        format!(
            "not writing MJCF: {} error{} above would make a model MuJoCo refuses or misreads",
            blocking.len(),
            if blocking.len() == 1 { "" } else { "s" }
        ),
    );
    if fixable && !opts.fix_inertia {
        summary = summary
            .help("--fix-inertia repairs inertias and massless moving bodies (docs/mjcf.md)");
    }
    blocking.push(summary);
    blocking
}

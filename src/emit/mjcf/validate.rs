//! Whether a robot can be written as MJCF: the lint errors whose code
//! declares that they block MJCF ([`Code::effect`]), plus the writer's own
//! physics checks.

use super::Options;
use super::physics::{BodyInertial, physics};
use super::tree::BodyTree;
use crate::diag::codes::{self, Effect, Flag, Output};
use crate::diag::{Code, Diagnostic};
use crate::model::Robot;

/// A robot the MJCF writer accepts, with the inertials it will write: the
/// token [`super::emit`] takes. Only [`validate`] makes one (its fields are
/// the writer's own).
#[derive(Debug)]
pub struct Validated<'r> {
    pub(super) robot: &'r Robot,
    pub(super) tree: BodyTree,
    /// Per link (arena index), after repairs.
    pub(super) inertials: Vec<Option<BodyInertial>>,
    /// Warnings: what was repaired.
    pub(super) diags: Vec<Diagnostic>,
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
        .filter(|d| (d.is_error() || repairable(d.code)) && blocks(d.code, opts))
        .cloned()
        .collect();
    if robot.links.is_empty() && blocking.is_empty() {
        blocking.push(Diagnostic::new(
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

/// Whether findings of `code` need a repair flag for MJCF: then its
/// warnings block too (U025's virtual links: MuJoCo refuses a massless
/// moving body whatever the ROS tools think of it).
fn repairable(code: Code) -> bool {
    matches!(code.effect(Output::Mjcf), Effect::Repairable(_))
}

/// Whether an error with `code` stops the writer under `opts`' repair flags.
fn blocks(code: Code, opts: &Options) -> bool {
    code.effect(Output::Mjcf).blocks(|f| opts.repairs(f))
}

fn refuse(mut blocking: Vec<Diagnostic>, opts: &Options) -> Vec<Diagnostic> {
    let fixable = blocking
        .iter()
        .any(|d| d.code.effect(Output::Mjcf) == Effect::Repairable(Flag::FixInertia));
    let what = if blocking.iter().all(Diagnostic::is_error) {
        "error"
    } else {
        "finding"
    };
    let mut summary = Diagnostic::new(
        codes::MJCF_REFUSED,
        format!(
            "not writing MJCF: {} {what}{} above would make a model MuJoCo refuses or misreads",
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

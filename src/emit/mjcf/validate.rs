//! Whether a robot can be written as MJCF: the lint errors whose code
//! declares that they block MJCF ([`Code::effect`]), those that degrade it
//! but are about nothing it can leave out, plus the writer's own physics
//! checks; and what it leaves out for the others ([`Omitted`]).

use super::Options;
use super::omit::{Omitted, degrades};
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
    /// What degrading findings leave out.
    pub(super) omitted: Omitted,
    /// The lint findings the writer wrote the model despite, as warnings
    /// (those that left something out say what).
    pub tolerated: Vec<Diagnostic>,
}

/// Accepts `robot` for MJCF, or returns the errors that block it (the
/// blocking lint findings, the writer's own, and an M001 summary).
/// `lint` is everything `Session::lint` found for the file.
pub fn validate<'r>(
    robot: &'r Robot,
    lint: &[Diagnostic],
    opts: &Options,
) -> Result<Validated<'r>, Vec<Diagnostic>> {
    let mut omitted = Omitted::default();
    let mut blocking = Vec::new();
    let mut tolerated = Vec::new();
    for d in lint {
        match tolerate(robot, d, opts, &mut omitted) {
            Ok(Some(w)) => tolerated.push(w),
            Ok(None) => {}
            Err(()) => blocking.push(d.clone()),
        }
    }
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
        omitted,
        tolerated,
    })
}

/// What becomes of one lint finding: `Err` when it blocks, else the warning
/// to show (`None` when a flag repaired it: the repair's own warning says
/// so). An error is shown as a warning with a note saying the model was
/// written anyway, and what was left out.
fn tolerate(
    robot: &Robot,
    d: &Diagnostic,
    opts: &Options,
    omitted: &mut Omitted,
) -> Result<Option<Diagnostic>, ()> {
    if (d.is_error() || repairable(d.code)) && blocks(d.code, opts) {
        return Err(());
    }
    if let Effect::Repairable(f) = d.code.effect(Output::Mjcf) {
        if opts.repairs(f) {
            return Ok(None);
        }
    }
    // An effect is what an *error* does: a warning of a degrading code
    // (U023's unit mix) leaves nothing out.
    let left_out = degrades(d)
        .filter(|_| d.is_error())
        .map(|parts| omitted.place(robot, d, parts));
    let mut w = d.clone();
    match left_out {
        Some(None) if d.is_error() => return Err(()),
        Some(Some(what)) => w.notes.push(format!("left out of the MJCF: {what}")),
        Some(None) | None => {}
    }
    if w.is_error() {
        w.severity = crate::diag::Severity::Warning;
        w.notes
            .push("convert wrote the model anyway (see docs/mjcf.md)".into());
    }
    Ok(Some(w))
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

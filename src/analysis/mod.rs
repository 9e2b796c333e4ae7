//! The analysis stage of the tendon extension: from the robot and the
//! extension the reader produced ([`crate::extension::read`]) to an
//! [`Analysed`] robot.
//!
//! [`analyze`] finds the arm joints of `link` pulleys by coaxiality (the
//! equivalent open-loop chain, [`chain`]), builds a [`crate::graph::Mechanism`]
//! in document order ([`build`]), runs [`crate::coupling::analyze_within`]
//! under the wall-clock limit and turns every problem into a T-coded
//! diagnostic with names and spans ([`problems`]). What the analysis compiles
//! to for standard URDF — mimic joints and Simple/Differential/FourBar
//! transmissions — is [`plan`] and [`recognize`].
//!
//! An [`Analysed`] can only be built here: its fields are private. The
//! reports (`capstan analyze`, `capstan graph`) show what was found even when
//! the analysis is incomplete; the writers that need a finished analysis (URDF,
//! controller parameters, MJCF tendons, the lint rules that compare
//! transmissions) ask [`Analysed::complete`], the one place that decides it.

pub mod build;
pub mod chain;
pub mod kin;
pub mod plan;
pub mod problems;
pub mod recognize;
pub mod route;
pub mod statics;

pub use build::Built;
pub use plan::Plan;
pub use problems::Names;
pub use recognize::{Form, GENERAL_PLUGIN};
pub use statics::{InputPhysics, Statics};

use crate::coupling::{Analysis, Coupling, analyze_guarded};
use crate::diag::Diagnostic;
use crate::extension::{Read, TendonLimits};
use crate::graph::{Mechanism, MechanismGraph, Problem};
use crate::model::{Extension, Robot};
use std::sync::OnceLock;

/// The tendon extension of one robot, analysed: its IR, the mechanism built
/// from it (with the maps back to the IR), the coupling analysis and every
/// diagnostic of the reader and the analysis.
#[derive(Debug)]
pub struct Analysed {
    ext: Extension,
    built: Built,
    analysis: Analysis,
    diags: Vec<Diagnostic>,
    /// Version 1.1's verdict and maps (a 1.1 file with a coupling only).
    statics: Option<Statics>,
    /// The spring of each mechanism joint (1.1).
    joint_springs: Vec<Option<statics::JointSpring>>,
    /// What a complete analysis compiles to, made on first use.
    plan: OnceLock<Plan>,
}

/// Proof that an analysis is complete: every item of the extension is in the
/// mechanism and the coupling matrices exist. Only [`Analysed::complete`]
/// makes one.
#[derive(Clone, Copy, Debug)]
pub struct Complete<'a> {
    analysed: &'a Analysed,
    coupling: &'a Coupling,
}

/// Analyses `read`, the extension of `robot`, under `limits`' wall clock and
/// memory bound.
pub fn analyze(robot: &Robot, read: Read, limits: &TendonLimits) -> Analysed {
    let Read {
        ext,
        mut diags,
        limited,
    } = read;
    if limited {
        let built = Built {
            incomplete: true,
            ..Built::default()
        };
        let analysis = Analysis {
            problems: Vec::new(),
            graph: None,
            coupling: None,
        };
        return Analysed::new(ext, built, analysis, diags);
    }
    let chain = chain::build(robot, &ext, &mut diags);
    let mut built = build::build(robot, &ext, chain, &mut diags);
    let joint_springs = statics::springs(robot, &ext, &built, &mut diags);
    if diags.iter().any(Diagnostic::is_error) {
        built.incomplete = true;
    }
    let guard = crate::coupling::budget::Guard {
        time: limits.max_analysis_time,
        memory: (limits.max_analysis_memory > 0).then_some(limits.max_analysis_memory),
    };
    let mut analysis = analyze_guarded(&built.mech, guard);
    if built.incomplete {
        analysis.problems.retain(|p| {
            !matches!(
                p,
                Problem::NotControllable { .. } | Problem::DependentPairs { .. }
            )
        });
    }
    let statics = v11_statics(
        robot,
        &ext,
        &built,
        &mut analysis,
        &joint_springs,
        &mut diags,
    );
    let names = Names {
        robot,
        ext: &ext,
        built: &built,
    };
    diags.extend(problems::diagnostics(&names, &analysis));
    let mut an = Analysed::new(ext, built, analysis, diags);
    an.statics = statics;
    an.joint_springs = joint_springs;
    an
}

/// Version 1.1's statics of a 1.1 file's coupling; the verdict "not
/// controllable" becomes "not restrained": dropped when the springs
/// restrain the mechanism, its direction the restrained certificate
/// otherwise. A version 1 file has none (its output is unchanged).
fn v11_statics(
    robot: &Robot,
    ext: &Extension,
    built: &Built,
    analysis: &mut Analysis,
    joint_springs: &[Option<statics::JointSpring>],
    diags: &mut Vec<Diagnostic>,
) -> Option<Statics> {
    if !ext.is_v11() {
        return None;
    }
    let c = analysis.coupling.as_ref()?;
    statics::unused_springs(robot, ext, built, c, joint_springs, diags);
    let s = statics::statics(ext, built, c, joint_springs);
    let r = &s.restraint;
    analysis.problems.retain_mut(|p| match p {
        Problem::NotControllable { direction } => {
            if let Some(x) = &r.direction {
                direction.clone_from(x);
            }
            !r.restrained
        }
        _ => true,
    });
    Some(s)
}

impl Analysed {
    fn new(ext: Extension, built: Built, analysis: Analysis, diags: Vec<Diagnostic>) -> Self {
        Analysed {
            ext,
            built,
            analysis,
            diags,
            statics: None,
            joint_springs: Vec::new(),
            plan: OnceLock::new(),
        }
    }

    /// Version 1.1's verdict and maps: `None` for a version 1 file or when
    /// the coupling could not be computed.
    pub fn statics(&self) -> Option<&Statics> {
        self.statics.as_ref()
    }

    /// The spring (stiffness, rest) on mechanism joint `j`, if any.
    pub fn joint_spring(&self, j: usize) -> Option<(f64, f64)> {
        self.joint_springs
            .get(j)
            .copied()
            .flatten()
            .map(|s| (s.stiffness, s.rest))
    }

    /// The spring (stiffness, rest) on robot joint `h`, if it is a joint
    /// of the chain with one (1.1; what the MJCF writer gives the joint).
    pub fn spring_on(&self, h: crate::model::Handle<crate::model::Joint>) -> Option<(f64, f64)> {
        let j = self
            .built
            .chain
            .joint_index
            .get(h.index())
            .copied()
            .flatten()?;
        self.joint_spring(j)
    }

    /// Whether the analysis is complete (see [`Analysed::complete`]).
    pub fn is_complete(&self) -> bool {
        self.complete().is_ok()
    }

    /// The analysis as complete, or the errors that left it incomplete:
    /// items left out of the mechanism because of problems already
    /// reported, a limit, or a problem that stopped the coupling analysis.
    pub fn complete(&self) -> Result<Complete<'_>, Vec<Diagnostic>> {
        match &self.analysis.coupling {
            Some(coupling) if !self.built.incomplete => Ok(Complete {
                analysed: self,
                coupling,
            }),
            _ => Err(self
                .diags
                .iter()
                .filter(|d| d.is_error())
                .cloned()
                .collect()),
        }
    }

    /// The extension's IR.
    pub fn ext(&self) -> &Extension {
        &self.ext
    }

    /// The mechanism and where its items came from.
    pub fn built(&self) -> &Built {
        &self.built
    }

    /// The mechanism the analysis ran on.
    pub fn mechanism(&self) -> &Mechanism {
        &self.built.mech
    }

    /// Every problem the analysis found, validation first.
    pub fn problems(&self) -> &[Problem] {
        &self.analysis.problems
    }

    /// The mechanism graph, unless a problem stopped the analysis before it.
    pub fn graph(&self) -> Option<&MechanismGraph> {
        self.analysis.graph.as_ref()
    }

    /// The coupling matrices and verdicts of the mechanism as built — of an
    /// incomplete analysis too (without the items left out), for the
    /// reports; the writers use [`Complete::coupling`].
    pub fn coupling(&self) -> Option<&Coupling> {
        self.analysis.coupling.as_ref()
    }

    /// The reader's and the analysis' diagnostics.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diags
    }

    /// Names and spans for the mechanism's indices.
    pub fn names<'a>(&'a self, robot: &'a Robot) -> Names<'a> {
        Names {
            robot,
            ext: &self.ext,
            built: &self.built,
        }
    }
}

impl<'a> Complete<'a> {
    /// The analysis this proves complete.
    pub fn analysed(self) -> &'a Analysed {
        self.analysed
    }

    /// The coupling matrices and verdicts.
    pub fn coupling(self) -> &'a Coupling {
        self.coupling
    }

    /// What the extension compiles to (mimics, transmissions), made on
    /// first use; `robot` is the robot the analysis is of.
    pub fn plan(self, robot: &Robot) -> &'a Plan {
        self.analysed.plan.get_or_init(|| plan::plan(robot, self))
    }
}

/// The extension of `robot` read and analysed; `None` when it has none.
pub fn check(doc: &crate::xml::Document, robot: &Robot, limits: &TendonLimits) -> Option<Analysed> {
    let read = crate::extension::read(doc, robot, limits)?;
    Some(analyze(robot, read, limits))
}

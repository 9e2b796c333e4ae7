//! The tendon-routing extension (`urn:capstan:tendon:1`; the contract is the
//! shared spec, the reader's own choices are in `docs/analysis.md`): reader,
//! equivalent chain, mechanism and analysis.
//!
//! [`check`] reads the extension elements among the robot's `other` nodes,
//! resolves names once, finds the arm joints of `link` pulleys by coaxiality,
//! builds a [`crate::graph::Mechanism`] in document order, runs
//! [`crate::coupling::analyze`] and turns every problem into a T-coded
//! diagnostic with names and spans.

mod attrs;
pub mod build;
pub mod chain;
mod extract;
pub mod kin;
pub mod problems;
mod read;
mod resolve;

pub use build::Built;
pub use extract::extension_document;
pub use read::{is_ext, present};

use crate::coupling::{Analysis, analyze};
use crate::diag::Diagnostic;
use crate::graph::Problem;
use crate::model::{Extension, Robot};
use crate::xml::Document;

/// Everything the extension gave for one robot.
#[derive(Debug, Clone)]
pub struct Report {
    pub ext: Extension,
    pub built: Built,
    pub analysis: Analysis,
    /// Reader and analysis diagnostics.
    pub diags: Vec<Diagnostic>,
}

impl Report {
    /// True when items were left out of the mechanism (their problems are
    /// reported), so whole-mechanism verdicts are not reported.
    pub fn incomplete(&self) -> bool {
        self.built.incomplete
    }

    /// Names and spans for the mechanism's indices.
    pub fn names<'a>(&'a self, robot: &'a Robot) -> problems::Names<'a> {
        problems::Names {
            robot,
            ext: &self.ext,
            built: &self.built,
        }
    }
}

/// Reads and analyses the extension; `None` when the robot has none.
pub fn check(doc: &Document, robot: &Robot) -> Option<Report> {
    if !present(doc, robot) {
        return None;
    }
    let mut sink = attrs::Sink::default();
    let mut ext = read::read_elements(doc, robot, &mut sink);
    resolve::resolve(robot, &mut ext, &mut sink);
    let chain = chain::build(robot, &ext, &mut sink);
    let mut built = build::build(robot, &ext, chain, &mut sink);
    if sink.diags.iter().any(Diagnostic::is_error) {
        built.incomplete = true;
    }
    let mut analysis = analyze(&built.mech);
    if built.incomplete {
        analysis.problems.retain(|p| {
            !matches!(
                p,
                Problem::NotControllable { .. } | Problem::DependentPairs { .. }
            )
        });
    }
    let mut diags = sink.diags;
    let names = problems::Names {
        robot,
        ext: &ext,
        built: &built,
    };
    diags.extend(problems::diagnostics(&names, &analysis));
    Some(Report {
        ext,
        built,
        analysis,
        diags,
    })
}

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

use crate::coupling::{Analysis, analyze_guarded};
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

/// The resource limits of the extension reader and the analysis
/// (`docs/limits.md`): past `max_pulleys` pulleys or `max_wraps` wraps the
/// reader stops and nothing is analysed; past `max_analysis_time`, or when
/// its dense matrices would take more than `max_analysis_memory` bytes, the
/// analysis is stopped. Each is reported as X003 with the limit's name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TendonLimits {
    /// Most `<capstan:pulley>` elements (`--max-pulleys`).
    pub max_pulleys: usize,
    /// Most `<capstan:wrap>` elements over all tendons (`--max-wraps`).
    pub max_wraps: usize,
    /// Longest analysis (`--max-analysis-time`); `None`: no limit.
    pub max_analysis_time: Option<std::time::Duration>,
    /// Most bytes of dense matrices in one analysis
    /// (`--max-analysis-memory`); 0: no limit.
    pub max_analysis_memory: u64,
}

impl Default for TendonLimits {
    fn default() -> Self {
        TendonLimits {
            max_pulleys: 1_000_000,
            max_wraps: 2_000_000,
            max_analysis_time: Some(std::time::Duration::from_secs(60)),
            max_analysis_memory: 1 << 30,
        }
    }
}

impl TendonLimits {
    /// `max_analysis_time` in seconds, 0 for none (the CLI's form).
    pub fn max_analysis_secs(&self) -> f64 {
        self.max_analysis_time.map_or(0.0, |d| d.as_secs_f64())
    }

    /// The limit for `secs` seconds (0: none); `None` if `secs` is not a
    /// finite number ≥ 0.
    pub fn analysis_time(secs: f64) -> Option<Option<std::time::Duration>> {
        if secs == 0.0 {
            return Some(None);
        }
        std::time::Duration::try_from_secs_f64(secs).ok().map(Some)
    }
}

/// Reads and analyses the extension under `limits`; `None` when the robot
/// has none.
pub fn check(doc: &Document, robot: &Robot, limits: &TendonLimits) -> Option<Report> {
    if !present(doc, robot) {
        return None;
    }
    let mut sink = attrs::Sink::default();
    let (mut ext, limited) = read::read_elements(doc, robot, limits, &mut sink);
    if limited {
        return Some(Report {
            ext,
            built: Built {
                incomplete: true,
                ..Built::default()
            },
            analysis: crate::coupling::Analysis {
                problems: Vec::new(),
                graph: None,
                coupling: None,
            },
            diags: sink.diags,
        });
    }
    resolve::resolve(robot, &mut ext, &mut sink);
    let chain = chain::build(robot, &ext, &mut sink);
    let mut built = build::build(robot, &ext, chain, &mut sink);
    if sink.diags.iter().any(Diagnostic::is_error) {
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

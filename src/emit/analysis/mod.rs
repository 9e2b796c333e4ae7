//! The analysis of a robot with tendons as a typed document (what
//! `schema/analysis.schema.json` describes), built from the
//! [`crate::analysis::Analysed`] stage: every writer of the analysis — JSON,
//! YAML, text, HTML, SVG, DOT — reads this document's fields, so all say the
//! same thing with the same numbers.
//!
//! The document serializes to the version-1 JSON with its keys in sorted
//! order. Its graph section ([`GraphSection`]) is not held: every writer
//! streams it one vertex, edge and f-circuit at a time, so a mechanism with
//! 500,000 pulley pairs never sits in memory as values.

mod chain;
mod coupling;
mod graph;
mod statics;
mod values;
mod wire;

pub use chain::{ChainDoc, DhRowDoc, DhTable};
pub use coupling::{
    Certificate, ControllabilityDoc, CouplingDoc, DofCount, FactorDoc, InputDoc, InverseDoc,
    InverseKind, Kind, OpenRuleDoc, TensionRequest, TensionSolution,
};
pub use graph::{
    CircuitItem, EdgeItem, Entry, GraphSection, PairItem, PairKind, ThinItem, ThinKind, VertexItem,
    VertexKind,
};
pub use statics::{CommandDoc, EquilibriumDoc, EquilibriumRequest, Held, SpringDoc, StaticsDoc};
pub use values::{Matrix, Num};

use crate::analysis::Analysed;
use crate::diag::Diagnostic;
use crate::model::Robot;
use crate::source::SourceMap;
use serde::Serialize;
use serde_json::Value;

/// Version of the JSON document.
pub const ANALYSIS_VERSION: u32 = 1;

/// Everything `capstan analyze` prints.
pub struct Input<'a> {
    pub file: &'a str,
    pub robot: &'a Robot,
    pub analysis: &'a Analysed,
    pub diags: &'a [Diagnostic],
    pub sources: &'a SourceMap,
    pub request: Option<&'a TensionRequest>,
    /// `--tension`/`--length`: the commands to find the rest posture under.
    pub equilibrium: Option<&'a EquilibriumRequest>,
}

/// One diagnostic of the file, positioned.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiagnosticDoc {
    pub code: crate::diag::Code,
    pub column: Option<usize>,
    pub line: Option<usize>,
    pub message: String,
    pub severity: &'static str,
}

/// The analysis document.
pub struct Document<'a> {
    pub version: u32,
    /// The input file, as named on the command line.
    pub file: String,
    pub robot: Option<String>,
    /// Whether the analysis is complete ([`Analysed::complete`]).
    pub complete: bool,
    /// Every finding of the file: lint rules and the analysis.
    pub diagnostics: Vec<DiagnosticDoc>,
    /// The graph section; `None` when the analysis stopped before the graph.
    pub graph: Option<GraphSection<'a>>,
    pub equivalent_chain: ChainDoc,
    /// The coupling; `None` when the analysis could not run (the document
    /// then lists no joints or tendons and has null verdicts).
    pub coupling: Option<CouplingDoc>,
}

impl<'a> Document<'a> {
    /// The document of `inp`.
    pub fn of(inp: &Input<'a>) -> Self {
        let an = inp.analysis;
        let names = an.names(inp.robot);
        Document {
            version: ANALYSIS_VERSION,
            file: inp.file.to_string(),
            robot: inp.robot.name.as_ref().map(|n| n.value.clone()),
            complete: an.is_complete(),
            diagnostics: inp
                .diags
                .iter()
                .map(|d| diagnostic(d, inp.sources))
                .collect(),
            graph: GraphSection::of(inp.robot, an),
            equivalent_chain: ChainDoc::of(inp.robot, an),
            coupling: an.coupling().map(|c| {
                let mut d = CouplingDoc::of(&names, c, inp.request);
                d.statics = StaticsDoc::of(an, &d.joints);
                let inputs: Vec<String> = d.tendons.iter().map(|t| t.name.clone()).collect();
                d.equilibrium = inp
                    .equilibrium
                    .map(|r| statics::equilibrium_doc(an, c, r, &inputs));
                d
            }),
        }
    }

    /// Writes the document, compact, the graph section streamed. The
    /// serializer's many small writes go to a buffer of a known type here
    /// (inlined, not one call through `w` each: 221 MB at n = 1000, issue
    /// 14 item 1); writes of a whole buffer pass through `w`'s own.
    ///
    /// The rest of the document is serialized straight into that buffer with
    /// a `null` for `graph`; `Splice` writes the section by
    /// [`GraphSection::write_json`] in place of that one `null`: the same
    /// bytes as serializing the whole document, without holding the rest
    /// (hundreds of megabytes of matrices at n = 1000) in memory first.
    pub fn write_json<W: std::io::Write>(&self, w: W) -> serde_json::Result<()> {
        use std::io::Write;
        let b = std::io::BufWriter::with_capacity(1 << 16, w);
        let Some(g) = self.graph else {
            let mut b = b;
            serde_json::to_writer(&mut b, self)?;
            return b.flush().map_err(serde_json::Error::io);
        };
        let hole = std::cell::Cell::new(false);
        let mut s = Splice {
            out: b,
            hole: &hole,
            graph: Some(g),
        };
        serde_json::to_writer(&mut s, &wire::Wire::with_hole(self, &hole))?;
        s.out.flush().map_err(serde_json::Error::io)
    }

    /// The document pretty-printed (two-space indent) with a final newline.
    pub fn to_pretty_string(&self) -> String {
        let mut out = serde_json::to_string_pretty(self).unwrap_or_default();
        out.push('\n');
        out
    }

    /// The document as one value, the graph section collected.
    pub fn to_value(&self) -> Value {
        serde_json::to_value(self).unwrap_or(Value::Null)
    }

    /// The document as one value with `graph` null, for a writer that
    /// streams the section itself.
    pub fn value_without_graph(&self) -> Value {
        serde_json::to_value(wire::Wire::of(self, None)).unwrap_or(Value::Null)
    }
}

/// A writer that passes everything to `out` but the one `null` written
/// while `hole` is set (the graph entry's), for which it writes `graph`.
struct Splice<'h, 'a, W: std::io::Write> {
    out: std::io::BufWriter<W>,
    hole: &'h std::cell::Cell<bool>,
    graph: Option<GraphSection<'a>>,
}

impl<W: std::io::Write> std::io::Write for Splice<'_, '_, W> {
    #[inline]
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.hole.get() {
            self.hole.set(false);
            if buf == b"null"
                && let Some(g) = self.graph.take()
            {
                g.write_json(&mut self.out)?;
                return Ok(buf.len());
            }
        }
        self.out.write(buf)
    }

    #[inline]
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        if self.hole.get() {
            return std::io::Write::write(self, buf).map(|_| ());
        }
        self.out.write_all(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }
}

impl Serialize for Document<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        wire::Wire::of(self, self.graph).serialize(s)
    }
}

/// The JSON document as one value, the graph section collected.
pub fn to_json(inp: &Input<'_>) -> Value {
    Document::of(inp).to_value()
}

fn diagnostic(d: &Diagnostic, sources: &SourceMap) -> DiagnosticDoc {
    let loc = d.span.and_then(|s| sources.location(s));
    DiagnosticDoc {
        code: d.code,
        column: loc.as_ref().map(|(_, lc)| lc.col),
        line: loc.as_ref().map(|(_, lc)| lc.line),
        message: d.message.clone(),
        severity: d.severity.as_str(),
    }
}

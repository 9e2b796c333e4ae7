//! The order the version-1 JSON document writes its keys in: sorted, as the
//! `serde_json::Map` it used to be built as held them, with the coupling's
//! keys left out (or `[]`/`null`) when the analysis could not run.

use super::coupling::{
    Certificate, ControllabilityDoc, DofCount, FactorDoc, InputDoc, InverseDoc, OpenRuleDoc,
    TensionSolution,
};
use super::statics::{EquilibriumDoc, SpringDoc};
use super::{ChainDoc, DiagnosticDoc, Document, GraphSection, Matrix, Num};
use serde::Serialize;

static EMPTY: Matrix = Matrix(Vec::new());

/// The document's entries by reference, in key order.
#[derive(Serialize)]
pub(super) struct Wire<'d, 'a> {
    #[serde(rename = "A")]
    a: &'d Matrix,
    #[serde(rename = "A_rot")]
    a_rot: &'d Matrix,
    #[serde(rename = "A_rows", skip_serializing_if = "Option::is_none")]
    a_rows: Option<&'d [String]>,
    #[serde(rename = "M", skip_serializing_if = "Option::is_none")]
    m: Option<&'d Matrix>,
    #[serde(skip_serializing_if = "Option::is_none")]
    allowed_motions: Option<Option<&'d Matrix>>,
    complete: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    compliance: Option<&'d Matrix>,
    constraints: &'d Matrix,
    #[serde(skip_serializing_if = "Option::is_none")]
    controllability: Option<&'d ControllabilityDoc>,
    controllable: Option<bool>,
    diagnostics: &'d [DiagnosticDoc],
    dof: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    dof_count: Option<&'d DofCount>,
    #[serde(skip_serializing_if = "Option::is_none")]
    equilibrium: Option<&'d EquilibriumDoc>,
    equivalent_chain: &'d ChainDoc,
    #[serde(skip_serializing_if = "Option::is_none")]
    factorization: Option<&'d FactorDoc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    factorization_rot: Option<&'d FactorDoc>,
    file: &'d str,
    graph: GraphEntry<'d, 'a>,
    #[serde(skip_serializing_if = "Option::is_none")]
    inverse: Option<Option<&'d InverseDoc>>,
    joints: &'d [String],
    #[serde(skip_serializing_if = "Option::is_none")]
    open_tendon_rule: Option<Option<&'d OpenRuleDoc>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    posture_map: Option<&'d Matrix>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rank: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    restrained: Option<bool>,
    robot: Option<&'d str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    spring_motions: Option<&'d [Vec<Num>]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    springs: Option<&'d [SpringDoc]>,
    tendons: &'d [InputDoc],
    #[serde(skip_serializing_if = "Option::is_none")]
    tension_null_space: Option<&'d Matrix>,
    #[serde(skip_serializing_if = "Option::is_none")]
    tension_solution: Option<&'d TensionSolution>,
    #[serde(skip_serializing_if = "Option::is_none")]
    tensions: Option<&'d [Num]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncontrollable_direction: Option<&'d [Num]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    underactuation: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    unrestrained_direction: Option<&'d [Num]>,
    version: u32,
}

/// The `graph` entry: the section, or (`hole`) a `null` that marks its
/// place for a writer that streams the section itself.
pub(super) struct GraphEntry<'d, 'a> {
    section: Option<GraphSection<'a>>,
    hole: Option<&'d std::cell::Cell<bool>>,
}

impl Serialize for GraphEntry<'_, '_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.hole {
            // Set right before the serializer writes this entry's `null`:
            // the writer below it knows that write is the graph's place.
            Some(hole) => {
                hole.set(true);
                s.serialize_unit()
            }
            None => self.section.serialize(s),
        }
    }
}

impl<'d, 'a> Wire<'d, 'a> {
    /// `doc`'s entries with a `null` for `graph` that sets `hole` as it is
    /// written.
    pub(super) fn with_hole(doc: &'d Document<'a>, hole: &'d std::cell::Cell<bool>) -> Self {
        let mut w = Wire::of(doc, None);
        w.graph.hole = Some(hole);
        w
    }

    /// `doc`'s entries, with `graph` as its section (null when `None`).
    pub(super) fn of(doc: &'d Document<'a>, graph: Option<GraphSection<'a>>) -> Self {
        let c = doc.coupling.as_ref();
        let (tensions, direction) = match c.map(|c| &c.certificate) {
            Some(Certificate::Tensions(t)) => (Some(t.as_slice()), None),
            Some(Certificate::Direction(x)) => (None, Some(x.as_slice())),
            _ => (None, None),
        };
        let st = c.and_then(|c| c.statics.as_ref());
        Wire {
            compliance: st.and_then(|s| s.compliance.as_ref()),
            equilibrium: c.and_then(|c| c.equilibrium.as_ref()),
            posture_map: st.and_then(|s| s.posture_map.as_ref()),
            restrained: st.map(|s| s.restrained),
            spring_motions: st.map(|s| s.spring_motions.as_slice()),
            springs: st.map(|s| s.springs.as_slice()),
            underactuation: st.map(|s| s.underactuation),
            unrestrained_direction: st.and_then(|s| s.unrestrained_direction.as_deref()),
            a: c.map_or(&EMPTY, |c| &c.a),
            a_rot: c.map_or(&EMPTY, |c| &c.a_rot),
            a_rows: c.map(|c| c.a_rows.as_slice()),
            m: c.map(|c| &c.m),
            allowed_motions: c.map(|c| c.allowed_motions.as_ref()),
            complete: doc.complete,
            constraints: c.map_or(&EMPTY, |c| &c.constraints),
            controllability: c.map(|c| &c.controllability),
            controllable: c.map(|c| c.controllable),
            diagnostics: &doc.diagnostics,
            dof: c.map(|c| c.dof),
            dof_count: c.map(|c| &c.dof_count),
            equivalent_chain: &doc.equivalent_chain,
            factorization: c.map(|c| &c.factorization),
            factorization_rot: c.map(|c| &c.factorization_rot),
            file: &doc.file,
            graph: GraphEntry {
                section: graph,
                hole: None,
            },
            inverse: c.map(|c| c.inverse.as_ref()),
            joints: c.map_or(&[], |c| c.joints.as_slice()),
            open_tendon_rule: c.map(|c| c.open_tendon_rule.as_ref()),
            rank: c.map(|c| c.rank),
            robot: doc.robot.as_deref(),
            tendons: c.map_or(&[], |c| c.tendons.as_slice()),
            tension_null_space: c.map(|c| &c.tension_null_space),
            tension_solution: c.and_then(|c| c.tension_solution.as_ref()),
            tensions,
            uncontrollable_direction: direction,
            version: doc.version,
        }
    }
}

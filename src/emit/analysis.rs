//! The analysis of a robot with tendons as one JSON value (the document
//! `schema/analysis.schema.json` describes). The YAML and text outputs are
//! written from this value, so all three say the same thing.

use crate::analysis::{Analysed, Names, kin::robot_kin};
use crate::coupling::linalg::Inverse;
use crate::coupling::{Coupling, InputKind, NotFactorable, TensionFailure};
use crate::diag::Diagnostic;
use crate::graph::{MechanismGraph, Routing, Vertex};
use crate::model::Robot;
use crate::source::SourceMap;
use nalgebra::DMatrix;
use serde::ser::{Serialize, SerializeMap, Serializer};
use serde_json::{Value, json};

/// Version of the JSON document.
pub const ANALYSIS_VERSION: u32 = 1;

/// Joint torques to distribute over the tendons.
#[derive(Debug, Clone, Default)]
pub struct TensionRequest {
    /// τ in θ order (N·m).
    pub torque: Vec<f64>,
    /// Smallest tension on open tendons (N).
    pub min_tension: f64,
}

/// Everything `capstan analyze` prints.
pub struct Input<'a> {
    pub file: &'a str,
    pub robot: &'a Robot,
    pub analysis: &'a Analysed,
    pub diags: &'a [Diagnostic],
    pub sources: &'a SourceMap,
    pub request: Option<&'a TensionRequest>,
}

fn matrix(m: &DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| Value::Array((0..m.ncols()).map(|j| num(m[(i, j)])).collect()))
            .collect(),
    )
}

/// A number; −0 is written 0, non-finite values as null.
fn num(x: f64) -> Value {
    if x == 0.0 { json!(0.0) } else { json!(x) }
}

fn nums(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|&x| num(x)).collect())
}

/// Columns of `m` as arrays.
fn columns(m: &DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.ncols())
            .map(|j| Value::Array((0..m.nrows()).map(|i| num(m[(i, j)])).collect()))
            .collect(),
    )
}

fn kind_str(k: InputKind) -> &'static str {
    match k {
        InputKind::Open => "open",
        InputKind::Endless => "endless",
        InputKind::Drive => "drive",
    }
}

/// The JSON document as one value, the graph section collected.
pub fn to_json(inp: &Input<'_>) -> Value {
    let doc = Document::of(inp);
    let mut v = doc.value;
    if let (Value::Object(o), Some(g)) = (&mut v, doc.graph) {
        o.insert("graph".into(), g.to_value());
    }
    v
}

/// The document with `graph` null, for [`Document`] to fill in as it
/// writes.
fn document(inp: &Input<'_>) -> Value {
    let r = inp.analysis;
    let names = r.names(inp.robot);
    let mut out = json!({
        "version": ANALYSIS_VERSION,
        "file": inp.file,
        "robot": inp.robot.name.as_ref().map(|n| n.value.clone()),
        "complete": r.is_complete(),
        "diagnostics": diagnostics(inp),
        "graph": Value::Null,
        "equivalent_chain": chain(inp),
    });
    let body = match r.coupling() {
        Some(c) => coupling(&names, c, inp.request),
        None => blocked(),
    };
    if let (Value::Object(o), Value::Object(b)) = (&mut out, body) {
        o.extend(b);
    }
    out
}

fn blocked() -> Value {
    json!({
        "joints": [], "tendons": [], "A": [], "A_rot": [], "constraints": [],
        "dof": null, "controllable": null,
    })
}

fn diagnostics(inp: &Input<'_>) -> Value {
    let list = inp.diags.iter().map(|d| {
        let loc = d.span.and_then(|s| inp.sources.location(s));
        json!({
            "code": d.code,
            "severity": d.severity.as_str(),
            "message": d.message,
            "line": loc.as_ref().map(|(_, lc)| lc.line),
            "column": loc.as_ref().map(|(_, lc)| lc.col),
        })
    });
    Value::Array(list.collect())
}

fn joint_names(n: &Names<'_>, c: &Coupling) -> Vec<String> {
    let mech = &n.built.mech;
    c.joints
        .iter()
        .map(|&j| mech.joints.get(j).map_or(String::new(), |x| x.name.clone()))
        .collect()
}

fn element_name(n: &Names<'_>, e: usize) -> String {
    match n.built.mech.elements.get(e) {
        Some(crate::graph::Element::Tendon(t)) => t.name.clone(),
        Some(crate::graph::Element::Drive { name, .. }) => name.clone(),
        None => String::new(),
    }
}

fn coupling(n: &Names<'_>, c: &Coupling, req: Option<&TensionRequest>) -> Value {
    let joints = joint_names(n, c);
    let tendons: Vec<Value> = c
        .inputs
        .iter()
        .map(|i| json!({"name": element_name(n, i.element), "kind": kind_str(i.kind)}))
        .collect();
    let tendon_rows: Vec<String> = c.tendon_rows.iter().map(|&e| element_name(n, e)).collect();
    let ctl = &c.controllability;
    let mut v = json!({
        "joints": joints,
        "tendons": tendons,
        "A_rows": tendon_rows,
        "A": matrix(&c.a),
        "A_rot": matrix(&c.a_rot),
        "M": matrix(&c.m),
        "constraints": matrix(&c.constraints),
        "allowed_motions": c.motions.as_ref().map(columns),
        "dof": c.dof.dof,
        "dof_count": {
            "turning_pairs": c.dof.turning_pairs,
            "pair_rank": c.dof.pair_rank,
            "paper_F": c.dof.paper_dof,
        },
        "rank": c.rank_a_rot,
        "controllable": ctl.controllable,
        "controllability": {"motions": ctl.motions, "rank": ctl.rank},
        "inverse": c.inverse.as_ref().map(inverse),
        "tension_null_space": columns(&c.tension_null_space),
        "factorization": factor(&c.factor, &joints, n, c),
        "factorization_rot": factor(&c.factor_rot, &joints, n, c),
        "open_tendon_rule": c.open_rule.map(|r| json!({
            "joints": r.joints, "open_tendons": r.tendons, "satisfied": r.satisfied,
        })),
    });
    if let Value::Object(o) = &mut v {
        match (&ctl.tensions, &ctl.direction) {
            (Some(t), _) if ctl.controllable => {
                o.insert("tensions".into(), nums(t));
            }
            (_, Some(x)) => {
                o.insert("uncontrollable_direction".into(), nums(x));
            }
            _ => {}
        }
        if let Some(req) = req {
            o.insert("tension_solution".into(), tension(c, req));
        }
    }
    v
}

fn inverse(i: &Inverse) -> Value {
    let kind = match i {
        Inverse::Exact(_) => "inverse",
        Inverse::Pseudo(_) => "pseudo_inverse",
    };
    json!({"kind": kind, "matrix": matrix(i.matrix())})
}

fn factor(
    f: &Result<crate::coupling::Factorization, NotFactorable>,
    joints: &[String],
    n: &Names<'_>,
    c: &Coupling,
) -> Value {
    let col = |k: usize| joints.get(k).cloned().unwrap_or_default();
    match f {
        Ok(f) => json!({"B": matrix(&f.b), "R": nums(&f.r)}),
        Err(NotFactorable::RadiiDiffer {
            column,
            pulleys,
            radii,
        }) => {
            let p = |k: usize| {
                n.built
                    .mech
                    .pulleys
                    .get(k)
                    .map_or(String::new(), |p| p.name.clone())
            };
            json!({"reason": format!(
                "pulleys `{}` ({}) and `{}` ({}) on joint `{}` differ in radius",
                p(pulleys[0]), radii[0], p(pulleys[1]), radii[1], col(*column)
            )})
        }
        Err(NotFactorable::EntryNotUnit { row, column, value }) => {
            let r = c
                .tendon_rows
                .get(*row)
                .map_or(String::new(), |&e| element_name(n, e));
            json!({"reason": format!(
                "entry ({r}, {}) = {value} is not ±R of its column", col(*column)
            )})
        }
        Err(NotFactorable::MagnitudesDiffer {
            column,
            rows,
            values,
        }) => {
            let r = |k: usize| {
                c.inputs
                    .get(k)
                    .map_or(String::new(), |i| element_name(n, i.element))
            };
            json!({"reason": format!(
                "column `{}`: rows `{}` ({}) and `{}` ({}) differ in magnitude",
                col(*column), r(rows[0]), values[0], r(rows[1]), values[1]
            )})
        }
    }
}

fn tension(c: &Coupling, req: &TensionRequest) -> Value {
    let base = json!({"torque": nums(&req.torque), "min_tension": req.min_tension});
    let result = match c.distribute_tensions(&req.torque, req.min_tension) {
        Ok(f) => json!({"tensions": nums(&f)}),
        Err(TensionFailure::Infeasible { direction }) => json!({
            "error": "no admissible tensions produce these torques",
            "direction": nums(&direction),
        }),
        Err(TensionFailure::WrongLength { expected, got }) => {
            json!({"error": format!("{got} torques for {expected} joints")})
        }
        Err(TensionFailure::BadMinimum) => json!({"error": "bad torque or minimum tension"}),
        Err(TensionFailure::Numerical) => json!({"error": "the LP gave up"}),
    };
    match (base, result) {
        (Value::Object(mut a), Value::Object(b)) => {
            a.extend(b);
            Value::Object(a)
        }
        (a, _) => a,
    }
}

fn vertex_name(n: &Names<'_>, v: &Vertex) -> String {
    let mech = &n.built.mech;
    match v {
        Vertex::Link(l) => mech.links.get(*l).cloned().unwrap_or_default(),
        Vertex::Idler(p) => mech
            .pulleys
            .get(*p)
            .map_or(String::new(), |p| p.name.clone()),
    }
}

/// The graph section of the document, one vertex, edge or f-circuit at a
/// time, so that [`Document::write_json`] and `capstan graph` can stream it and
/// [`to_json`] collect it from the same code: a chain of 1000 joints has
/// 500,000 pulley pairs, and the whole section as one value takes gigabytes.
#[derive(Clone, Copy)]
pub struct GraphSection<'a> {
    n: Names<'a>,
    g: &'a MechanismGraph,
}

impl<'a> GraphSection<'a> {
    /// The section of `report`'s analysis; `None` when the analysis stopped
    /// before building the graph.
    pub fn of(robot: &'a Robot, analysis: &'a Analysed) -> Option<Self> {
        let g = analysis.graph()?;
        Some(GraphSection {
            n: analysis.names(robot),
            g,
        })
    }

    /// Numbers of vertices and of edges (thin and pulley-pair).
    pub fn counts(self) -> (usize, usize) {
        (
            self.g.vertices.len(),
            self.g.thin_edges.len() + self.g.pair_edges.len(),
        )
    }

    /// The section's entries in the order a `serde_json::Map` holds them
    /// (sorted by key), so that every writer of them, collected or streamed,
    /// writes the same bytes: three lists and the paper's F = n − 1 − p.
    pub fn entries(self) -> [(&'static str, Entry<'a>); 4] {
        [
            ("edges", Entry::List(Box::new(self.edges()))),
            ("f_circuits", Entry::List(Box::new(self.circuits()))),
            ("paper_F", Entry::Value(Value::from(self.g.paper_dof()))),
            ("vertices", Entry::List(Box::new(self.vertices()))),
        ]
    }

    /// The whole section as one value (the document's `graph` entry).
    pub fn to_value(self) -> Value {
        let map = self.entries().into_iter().map(|(k, e)| {
            let v = match e {
                Entry::List(items) => Value::Array(items.collect()),
                Entry::Value(v) => v,
            };
            (k.to_string(), v)
        });
        Value::Object(map.collect())
    }

    fn vname(self, v: usize) -> String {
        self.g
            .vertices
            .get(v)
            .map_or(String::new(), |x| vertex_name(&self.n, x))
    }

    fn jname(self, j: usize) -> String {
        self.n
            .built
            .mech
            .joints
            .get(j)
            .map_or(String::new(), |x| x.name.clone())
    }

    fn pname(self, p: usize) -> String {
        self.n
            .built
            .mech
            .pulleys
            .get(p)
            .map_or(String::new(), |x| x.name.clone())
    }

    /// Each vertex as `{name, kind}`.
    pub fn vertices(self) -> impl Iterator<Item = Value> + 'a {
        self.g.vertices.iter().map(move |v| {
            let kind = if matches!(v, Vertex::Link(_)) {
                "link"
            } else {
                "idler"
            };
            json!({"name": vertex_name(&self.n, v), "kind": kind})
        })
    }

    /// Each edge: the thin ones (turning pairs), then the pulley pairs.
    pub fn edges(self) -> impl Iterator<Item = Value> + 'a {
        let thin = self.g.thin_edges.iter().map(move |e| {
            json!({"kind": "thin", "from": self.vname(e.parent), "to": self.vname(e.child), "axis": self.jname(e.joint)})
        });
        let pairs = self.g.pair_edges.iter().map(move |e| {
            let kind = if e.routing == Routing::Parallel {
                "double"
            } else {
                "heavy"
            };
            let tendons: Vec<String> = e
                .tendons
                .iter()
                .map(|&t| element_name(&self.n, t))
                .collect();
            json!({
                "kind": kind,
                "from": self.vname(e.vertices[0]),
                "to": self.vname(e.vertices[1]),
                "pulleys": [self.pname(e.pulleys[0]), self.pname(e.pulleys[1])],
                "axes": [self.jname(e.axes[0]), self.jname(e.axes[1])],
                "carrier": self.n.built.mech.links.get(e.carrier).cloned().unwrap_or_default(),
                "tendons": tendons,
            })
        });
        thin.chain(pairs)
    }

    /// Each f-circuit with its pulley pair and transfer vertex.
    pub fn circuits(self) -> impl Iterator<Item = Value> + 'a {
        self.g.circuits.iter().map(move |f| {
            let pair = self.g.pair_edges.get(f.pair);
            json!({
                "pulleys": pair.map(|p| vec![self.pname(p.pulleys[0]), self.pname(p.pulleys[1])]),
                "vertices": f.path.iter().map(|&v| self.vname(v)).collect::<Vec<_>>(),
                "transfer_vertex": f.transfer.map(|v| self.vname(v)),
            })
        })
    }
}

/// One entry of the graph section: a list made item by item, or a value.
pub enum Entry<'a> {
    List(Box<dyn Iterator<Item = Value> + 'a>),
    Value(Value),
}

/// A list serialized as its iterator yields it, never collected.
struct Streamed<'a>(std::cell::RefCell<Option<Box<dyn Iterator<Item = Value> + 'a>>>);

impl Serialize for Streamed<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let items = self.0.borrow_mut().take().into_iter().flatten();
        s.collect_seq(items)
    }
}

impl Serialize for GraphSection<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(4))?;
        for (k, e) in self.entries() {
            match e {
                Entry::List(items) => {
                    m.serialize_entry(k, &Streamed(std::cell::RefCell::new(Some(items))))?;
                }
                Entry::Value(v) => m.serialize_entry(k, &v)?,
            }
        }
        m.end()
    }
}

/// The document with its graph section kept apart, to be written one edge
/// at a time: what `capstan analyze` writes every format from, so that a
/// mechanism with 500,000 pulley pairs never holds its graph as one value.
pub struct Document<'a> {
    /// The document of [`to_json`] with `graph` null.
    pub value: Value,
    /// The graph section; `None` when the analysis stopped before the graph.
    pub graph: Option<GraphSection<'a>>,
}

impl<'a> Document<'a> {
    /// The document of `inp`.
    pub fn of(inp: &Input<'a>) -> Self {
        Document {
            value: document(inp),
            graph: GraphSection::of(inp.robot, inp.analysis),
        }
    }

    /// Writes the document, compact and byte for byte what serializing
    /// [`to_json`]'s value writes, with the graph section streamed.
    pub fn write_json<W: std::io::Write>(&self, w: W) -> serde_json::Result<()> {
        serde_json::to_writer(w, self)
    }

    /// The document pretty-printed (two-space indent, as
    /// `serde_json::to_string_pretty` writes [`to_json`]'s value), with a
    /// final newline.
    pub fn to_pretty_string(&self) -> String {
        let mut out = serde_json::to_string_pretty(self).unwrap_or_default();
        out.push('\n');
        out
    }
}

impl Serialize for Document<'_> {
    /// The value's entries, the `graph` one taken from the section.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let Value::Object(doc) = &self.value else {
            return self.value.serialize(s);
        };
        let mut m = s.serialize_map(Some(doc.len()))?;
        for (k, v) in doc {
            match self.graph {
                Some(g) if k == "graph" => m.serialize_entry(k, &g)?,
                _ => m.serialize_entry(k, v)?,
            }
        }
        m.end()
    }
}

/// The modified-DH tables of the equivalent chain (pulley links removed).
fn chain(inp: &Input<'_>) -> Value {
    let ch = &inp.analysis.built().chain;
    let kin = match robot_kin(inp.robot, &ch.dropped_links, &ch.dropped_joints) {
        Ok(k) => k,
        Err(e) => return json!({"error": e.to_string()}),
    };
    let chains = match kin.dh() {
        Ok(c) => c,
        Err(e) => return json!({"error": e.to_string()}),
    };
    let list = chains.iter().filter(|c| !c.rows.is_empty()).map(|c| {
        let rows: Vec<Value> = c
            .rows
            .iter()
            .map(|r| {
                let j = kin.robot_joint(r.joint).map(crate::model::Handle::new);
                json!({
                    "joint": j.map(|h| inp.robot.joint_name(h).to_string()),
                    "type": if r.prismatic { "prismatic" } else { "revolute" },
                    "a": num(r.a), "alpha": num(r.alpha), "d": num(r.d), "theta": num(r.theta),
                })
            })
            .collect();
        json!({
            "tip": inp.robot.link_name(crate::model::Handle::new(c.tip)),
            "convention": "modified DH (Craig): a_{i-1}, alpha_{i-1}, d_i, theta_i at q = 0",
            "rows": rows,
        })
    });
    json!({"chains": list.collect::<Vec<_>>()})
}

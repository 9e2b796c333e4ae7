//! The graph section of the analysis document, one vertex, edge or
//! f-circuit at a time, so that the JSON and YAML writers and `capstan
//! graph` stream it and the collected value is made from the same items: a
//! chain of 1000 joints has 500,000 pulley pairs, and the whole section as
//! one value takes gigabytes.

use super::coupling::element_name;
use crate::analysis::{Analysed, Names};
use crate::graph::{MechanismGraph, Routing, Vertex};
use crate::model::Robot;
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use serde_json::Value;

/// A vertex: a link or an idler pulley.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VertexItem {
    pub kind: VertexKind,
    pub name: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum VertexKind {
    Link,
    Idler,
}

/// An edge: a turning pair (thin) or a pulley pair.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum EdgeItem {
    Thin(ThinItem),
    Pair(PairItem),
}

/// A turning pair, labelled by its axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThinItem {
    pub axis: String,
    pub from: String,
    pub kind: ThinKind,
    pub to: String,
    /// The indices of `from` and `to` among the section's vertices: a
    /// pulley may be named like a link (names are unique per kind), so the
    /// pictures join edges to vertices by index, never by name.
    #[serde(skip)]
    pub ends: [usize; 2],
}

/// The `kind` of a thin edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ThinKind {
    Thin,
}

/// A pulley pair: a double-line (parallel) or heavy (cross) edge.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairItem {
    pub axes: [String; 2],
    pub carrier: String,
    pub from: String,
    pub kind: PairKind,
    pub pulleys: [String; 2],
    pub tendons: Vec<String>,
    pub to: String,
    /// The indices of `from` and `to` among the section's vertices.
    #[serde(skip)]
    pub ends: [usize; 2],
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PairKind {
    /// Parallel routing.
    Double,
    /// Cross routing.
    Heavy,
}

impl PairKind {
    pub fn as_str(self) -> &'static str {
        match self {
            PairKind::Double => "double",
            PairKind::Heavy => "heavy",
        }
    }
}

impl EdgeItem {
    pub fn from(&self) -> &str {
        match self {
            EdgeItem::Thin(t) => &t.from,
            EdgeItem::Pair(p) => &p.from,
        }
    }

    pub fn to(&self) -> &str {
        match self {
            EdgeItem::Thin(t) => &t.to,
            EdgeItem::Pair(p) => &p.to,
        }
    }

    /// The indices of the two ends among the section's vertices.
    pub fn ends(&self) -> [usize; 2] {
        match self {
            EdgeItem::Thin(t) => t.ends,
            EdgeItem::Pair(p) => p.ends,
        }
    }
}

/// An f-circuit: its pulley pair, tree path and transfer vertex.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CircuitItem {
    pub pulleys: Option<[String; 2]>,
    pub transfer_vertex: Option<String>,
    pub vertices: Vec<String>,
    /// The index of the transfer vertex among the section's vertices.
    #[serde(skip)]
    pub transfer_index: Option<usize>,
}

/// The graph section of an analysis.
#[derive(Clone, Copy)]
pub struct GraphSection<'a> {
    n: Names<'a>,
    g: &'a MechanismGraph,
}

/// One entry of the section as values: a list made item by item, or a value.
pub enum Entry<'a> {
    List(Box<dyn Iterator<Item = Value> + 'a>),
    Value(Value),
}

fn value(item: impl Serialize) -> Value {
    serde_json::to_value(item).unwrap_or(Value::Null)
}

impl<'a> GraphSection<'a> {
    /// The section of `analysis`; `None` when it stopped before the graph.
    pub fn of(robot: &'a Robot, analysis: &'a Analysed) -> Option<Self> {
        Some(GraphSection {
            n: analysis.names(robot),
            g: analysis.graph()?,
        })
    }

    /// Numbers of vertices and of edges (thin and pulley-pair).
    pub fn counts(self) -> (usize, usize) {
        (
            self.g.vertices.len(),
            self.g.thin_edges.len() + self.g.pair_edges.len(),
        )
    }

    /// The number of f-circuits.
    pub fn circuit_count(self) -> usize {
        self.g.circuits.len()
    }

    /// The paper's F = n − 1 − p.
    pub fn paper_f(self) -> i64 {
        self.g.paper_dof()
    }

    /// The section's entries as values, in the order a `serde_json::Map`
    /// holds them (sorted by key), so that every writer of them, collected
    /// or streamed, writes the same bytes: three lists and the paper's F.
    pub fn entries(self) -> [(&'static str, Entry<'a>); 4] {
        [
            ("edges", Entry::List(Box::new(self.edges().map(value)))),
            (
                "f_circuits",
                Entry::List(Box::new(self.circuits().map(value))),
            ),
            ("paper_F", Entry::Value(Value::from(self.paper_f()))),
            (
                "vertices",
                Entry::List(Box::new(self.vertices().map(value))),
            ),
        ]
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
            .map_or(String::new(), |x| x.name.as_str().to_owned())
    }

    /// Each vertex.
    pub fn vertices(self) -> impl Iterator<Item = VertexItem> + 'a {
        self.g.vertices.iter().map(move |v| VertexItem {
            kind: match v {
                Vertex::Link(_) => VertexKind::Link,
                Vertex::Idler(_) => VertexKind::Idler,
            },
            name: vertex_name(&self.n, v),
        })
    }

    /// Each edge: the thin ones (turning pairs), then the pulley pairs.
    pub fn edges(self) -> impl Iterator<Item = EdgeItem> + 'a {
        let thin = self.g.thin_edges.iter().map(move |e| {
            EdgeItem::Thin(ThinItem {
                axis: self.jname(e.joint),
                from: self.vname(e.parent),
                kind: ThinKind::Thin,
                to: self.vname(e.child),
                ends: [e.parent, e.child],
            })
        });
        let pairs = self.g.pair_edges.iter().map(move |e| {
            EdgeItem::Pair(PairItem {
                axes: e.axes.map(|a| self.jname(a)),
                carrier: self
                    .n
                    .built
                    .mech
                    .links
                    .get(e.carrier)
                    .cloned()
                    .unwrap_or_default(),
                from: self.vname(e.vertices[0]),
                kind: match e.routing {
                    Routing::Parallel => PairKind::Double,
                    Routing::Cross => PairKind::Heavy,
                },
                pulleys: e.pulleys.map(|p| self.pname(p)),
                tendons: e
                    .tendons
                    .iter()
                    .map(|&t| element_name(&self.n, t))
                    .collect(),
                to: self.vname(e.vertices[1]),
                ends: e.vertices,
            })
        });
        thin.chain(pairs)
    }

    /// Each f-circuit with its pulley pair and transfer vertex.
    pub fn circuits(self) -> impl Iterator<Item = CircuitItem> + 'a {
        self.g.circuits.iter().map(move |f| CircuitItem {
            pulleys: self
                .g
                .pair_edges
                .get(f.pair)
                .map(|p| p.pulleys.map(|k| self.pname(k))),
            transfer_vertex: f.transfer.map(|v| self.vname(v)),
            vertices: f.path.iter().map(|&v| self.vname(v)).collect(),
            transfer_index: f.transfer,
        })
    }
}

fn vertex_name(n: &Names<'_>, v: &Vertex) -> String {
    let mech = &n.built.mech;
    match v {
        Vertex::Link(l) => mech.links.get(*l).cloned().unwrap_or_default(),
        Vertex::Idler(p) => mech
            .pulleys
            .get(*p)
            .map_or(String::new(), |p| p.name.as_str().to_owned()),
    }
}

/// A list serialized as its iterator yields it, never collected.
struct Streamed<I>(std::cell::RefCell<Option<I>>);

impl<I: Iterator<Item = T>, T: Serialize> Serialize for Streamed<I> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let items = self.0.borrow_mut().take().into_iter().flatten();
        s.collect_seq(items)
    }
}

fn streamed<I>(items: I) -> Streamed<I> {
    Streamed(std::cell::RefCell::new(Some(items)))
}

impl<'a> GraphSection<'a> {
    fn vstr(self, v: usize) -> &'a str {
        let mech = &self.n.built.mech;
        match self.g.vertices.get(v) {
            Some(Vertex::Link(l)) => mech.links.get(*l).map_or("", String::as_str),
            Some(Vertex::Idler(p)) => mech.pulleys.get(*p).map_or("", |p| p.name.as_str()),
            None => "",
        }
    }

    fn jstr(self, j: usize) -> &'a str {
        self.n
            .built
            .mech
            .joints
            .get(j)
            .map_or("", |x| x.name.as_str())
    }

    fn pstr(self, p: usize) -> &'a str {
        self.n
            .built
            .mech
            .pulleys
            .get(p)
            .map_or("", |x| x.name.as_str())
    }

    fn estr(self, e: usize) -> &'a str {
        match self.n.built.mech.elements.get(e) {
            Some(crate::graph::Element::Tendon(t)) => t.name.as_str(),
            Some(crate::graph::Element::Drive { name, .. }) => name.as_str(),
            None => "",
        }
    }

    /// The edges as [`GraphSection::edges`] makes them, borrowing every
    /// name: the serialized form of each [`EdgeItem`] without its strings
    /// copied (500,000 pulley pairs at n = 1000; issue 14 item 1).
    fn edge_refs(self) -> impl Iterator<Item = EdgeRef<'a>> + 'a {
        let thin = self.g.thin_edges.iter().map(move |e| {
            EdgeRef::Thin(ThinRef {
                axis: self.jstr(e.joint),
                from: self.vstr(e.parent),
                kind: ThinKind::Thin,
                to: self.vstr(e.child),
            })
        });
        let pairs = self.g.pair_edges.iter().map(move |e| {
            EdgeRef::Pair(PairRef {
                axes: e.axes.map(|a| self.jstr(a)),
                carrier: self
                    .n
                    .built
                    .mech
                    .links
                    .get(e.carrier)
                    .map_or("", String::as_str),
                from: self.vstr(e.vertices[0]),
                kind: match e.routing {
                    Routing::Parallel => PairKind::Double,
                    Routing::Cross => PairKind::Heavy,
                },
                pulleys: e.pulleys.map(|p| self.pstr(p)),
                tendons: NameList {
                    sec: self,
                    idx: &e.tendons,
                    elements: true,
                },
                to: self.vstr(e.vertices[1]),
            })
        });
        thin.chain(pairs)
    }

    /// The f-circuits as [`GraphSection::circuits`] makes them, borrowing.
    fn circuit_refs(self) -> impl Iterator<Item = CircuitRef<'a>> + 'a {
        self.g.circuits.iter().map(move |f| CircuitRef {
            pulleys: self
                .g
                .pair_edges
                .get(f.pair)
                .map(|p| p.pulleys.map(|k| self.pstr(k))),
            transfer_vertex: f.transfer.map(|v| self.vstr(v)),
            vertices: NameList {
                sec: self,
                idx: &f.path,
                elements: false,
            },
        })
    }

    /// The vertices as [`GraphSection::vertices`] makes them, borrowing.
    fn vertex_refs(self) -> impl Iterator<Item = VertexRef<'a>> + 'a {
        self.g
            .vertices
            .iter()
            .enumerate()
            .map(move |(i, v)| VertexRef {
                kind: match v {
                    Vertex::Link(_) => VertexKind::Link,
                    Vertex::Idler(_) => VertexKind::Idler,
                },
                name: self.vstr(i),
            })
    }
}

/// The names of elements (tendons, drives) or of vertices, by index.
struct NameList<'a> {
    sec: GraphSection<'a>,
    idx: &'a [usize],
    elements: bool,
}

impl Serialize for NameList<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let sec = self.sec;
        if self.elements {
            s.collect_seq(self.idx.iter().map(|&e| sec.estr(e)))
        } else {
            s.collect_seq(self.idx.iter().map(|&v| sec.vstr(v)))
        }
    }
}

/// [`VertexItem`]'s serialized form, the name borrowed.
#[derive(Serialize)]
struct VertexRef<'a> {
    kind: VertexKind,
    name: &'a str,
}

/// [`EdgeItem`]'s serialized form, the names borrowed.
#[derive(Serialize)]
#[serde(untagged)]
enum EdgeRef<'a> {
    Thin(ThinRef<'a>),
    Pair(PairRef<'a>),
}

/// [`ThinItem`]'s serialized form (same keys, same order).
#[derive(Serialize)]
struct ThinRef<'a> {
    axis: &'a str,
    from: &'a str,
    kind: ThinKind,
    to: &'a str,
}

/// [`PairItem`]'s serialized form (same keys, same order).
#[derive(Serialize)]
struct PairRef<'a> {
    axes: [&'a str; 2],
    carrier: &'a str,
    from: &'a str,
    kind: PairKind,
    pulleys: [&'a str; 2],
    tendons: NameList<'a>,
    to: &'a str,
}

/// [`CircuitItem`]'s serialized form (same keys, same order).
#[derive(Serialize)]
struct CircuitRef<'a> {
    pulleys: Option<[&'a str; 2]>,
    transfer_vertex: Option<&'a str>,
    vertices: NameList<'a>,
}

impl Serialize for GraphSection<'_> {
    /// The section, its lists streamed item by item (keys in sorted order),
    /// each item serialized from borrowed names (the same keys and values
    /// as the owned items of [`GraphSection::edges`] and the others).
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(4))?;
        m.serialize_entry("edges", &streamed(self.edge_refs()))?;
        m.serialize_entry("f_circuits", &streamed(self.circuit_refs()))?;
        m.serialize_entry("paper_F", &self.paper_f())?;
        m.serialize_entry("vertices", &streamed(self.vertex_refs()))?;
        m.end()
    }
}

/// `s` as serde_json writes a string: quoted, with `"`, `\` and control
/// characters escaped; names without them (all of them, nearly always)
/// are copied whole. `b` is a `str`'s bytes (a `Name`'s are not checked
/// again as UTF-8).
fn json_str(out: &mut Vec<u8>, b: &[u8]) {
    if b.iter().all(|&c| c >= 0x20 && c != b'"' && c != b'\\') {
        out.reserve(b.len() + 2);
        out.push(b'"');
        out.extend_from_slice(b);
        out.push(b'"');
    } else {
        // Writing into a vector cannot fail; `b` is UTF-8, so nothing is
        // replaced (borrowed, not copied).
        let _ = serde_json::to_writer(&mut *out, &*String::from_utf8_lossy(b));
    }
}

/// The names of one list (links, joints, pulleys, elements), each quoted
/// and escaped once ([`json_str`]) into one buffer: an idler's name is
/// written eight times over the section.
struct Quoted {
    text: Vec<u8>,
    ends: Vec<usize>,
}

impl Quoted {
    fn of<'s>(names: impl Iterator<Item = &'s [u8]>) -> Quoted {
        let mut q = Quoted {
            text: Vec::new(),
            ends: Vec::new(),
        };
        for n in names {
            json_str(&mut q.text, n);
            q.ends.push(q.text.len());
        }
        q
    }

    /// Name `i` as JSON; `""` when there is none (as the section's
    /// lookups write a missing name).
    fn get(&self, i: usize) -> &[u8] {
        let from = match i.checked_sub(1) {
            None => 0,
            Some(j) => self.ends.get(j).copied().unwrap_or(usize::MAX),
        };
        let to = self.ends.get(i).copied().unwrap_or(0);
        self.text.get(from..to).unwrap_or(b"\"\"")
    }
}

/// The quoted names of the section's four lists.
struct Names4 {
    links: Quoted,
    joints: Quoted,
    pulleys: Quoted,
    elements: Quoted,
}

impl Names4 {
    /// The name of vertex `v` (a link's or an idler's), as [`GraphSection::vstr`].
    fn vertex(&self, sec: GraphSection<'_>, v: usize) -> &[u8] {
        match sec.g.vertices.get(v) {
            Some(Vertex::Link(l)) => self.links.get(*l),
            Some(Vertex::Idler(p)) => self.pulleys.get(*p),
            None => b"\"\"",
        }
    }

    /// `[a,b]` of two names of `list`.
    fn pair(&self, out: &mut Vec<u8>, list: &Quoted, [a, b]: [usize; 2]) {
        out.push(b'[');
        out.extend_from_slice(list.get(a));
        out.push(b',');
        out.extend_from_slice(list.get(b));
        out.push(b']');
    }
}

impl GraphSection<'_> {
    /// The section as compact JSON: the bytes `serde_json::to_writer` makes
    /// of it (keys in the same order, strings escaped the same way), written
    /// straight into a byte buffer handed to `w` every 64 KiB, without a
    /// serializer call per key and value (the section is 185 of the 222 MB
    /// at n = 1000; issue 14 item 1).
    pub fn write_json<W: std::io::Write>(self, w: &mut W) -> std::io::Result<()> {
        let mech = &self.n.built.mech;
        let q = Names4 {
            links: Quoted::of(mech.links.iter().map(String::as_bytes)),
            joints: Quoted::of(mech.joints.iter().map(|j| j.name.as_bytes())),
            pulleys: Quoted::of(mech.pulleys.iter().map(|p| p.name.as_bytes())),
            elements: Quoted::of((0..mech.elements.len()).map(|e| self.estr(e).as_bytes())),
        };
        let mut out = Chunked {
            buf: Vec::with_capacity(2 * CHUNK),
            w,
        };
        out.buf.extend_from_slice(b"{\"edges\":[");
        self.write_edges(&q, &mut out)?;
        out.buf.extend_from_slice(b"],\"f_circuits\":[");
        self.write_circuits(&q, &mut out)?;
        out.buf.extend_from_slice(b"],\"paper_F\":");
        out.buf
            .extend_from_slice(self.paper_f().to_string().as_bytes());
        out.buf.extend_from_slice(b",\"vertices\":[");
        for (i, v) in self.g.vertices.iter().enumerate() {
            if i > 0 {
                out.buf.push(b',');
            }
            out.buf.extend_from_slice(match v {
                Vertex::Link(_) => &b"{\"kind\":\"link\",\"name\":"[..],
                Vertex::Idler(_) => &b"{\"kind\":\"idler\",\"name\":"[..],
            });
            out.buf.extend_from_slice(q.vertex(self, i));
            out.buf.push(b'}');
            out.spill()?;
        }
        out.buf.extend_from_slice(b"]}");
        out.w.write_all(&out.buf)
    }

    /// The items of `"edges"`: thin edges, then pulley pairs.
    fn write_edges<W: std::io::Write>(
        self,
        q: &Names4,
        out: &mut Chunked<'_, W>,
    ) -> std::io::Result<()> {
        for (k, e) in self.g.thin_edges.iter().enumerate() {
            let b = &mut out.buf;
            if k > 0 {
                b.push(b',');
            }
            b.extend_from_slice(b"{\"axis\":");
            b.extend_from_slice(q.joints.get(e.joint));
            b.extend_from_slice(b",\"from\":");
            b.extend_from_slice(q.vertex(self, e.parent));
            b.extend_from_slice(b",\"kind\":\"thin\",\"to\":");
            b.extend_from_slice(q.vertex(self, e.child));
            b.push(b'}');
            out.spill()?;
        }
        let mut first = self.g.thin_edges.is_empty();
        for e in &self.g.pair_edges {
            let b = &mut out.buf;
            if !std::mem::take(&mut first) {
                b.push(b',');
            }
            b.extend_from_slice(b"{\"axes\":");
            q.pair(b, &q.joints, e.axes);
            b.extend_from_slice(b",\"carrier\":");
            b.extend_from_slice(q.links.get(e.carrier));
            b.extend_from_slice(b",\"from\":");
            b.extend_from_slice(q.vertex(self, e.vertices[0]));
            b.extend_from_slice(match e.routing {
                Routing::Parallel => &b",\"kind\":\"double\",\"pulleys\":"[..],
                Routing::Cross => &b",\"kind\":\"heavy\",\"pulleys\":"[..],
            });
            q.pair(b, &q.pulleys, e.pulleys);
            b.extend_from_slice(b",\"tendons\":[");
            for (k, &t) in e.tendons.iter().enumerate() {
                if k > 0 {
                    b.push(b',');
                }
                b.extend_from_slice(q.elements.get(t));
            }
            b.extend_from_slice(b"],\"to\":");
            b.extend_from_slice(q.vertex(self, e.vertices[1]));
            b.push(b'}');
            out.spill()?;
        }
        Ok(())
    }

    /// The items of `"f_circuits"`.
    fn write_circuits<W: std::io::Write>(
        self,
        q: &Names4,
        out: &mut Chunked<'_, W>,
    ) -> std::io::Result<()> {
        for (k, f) in self.g.circuits.iter().enumerate() {
            let b = &mut out.buf;
            if k > 0 {
                b.push(b',');
            }
            b.extend_from_slice(b"{\"pulleys\":");
            match self.g.pair_edges.get(f.pair) {
                Some(p) => q.pair(b, &q.pulleys, p.pulleys),
                None => b.extend_from_slice(b"null"),
            }
            b.extend_from_slice(b",\"transfer_vertex\":");
            match f.transfer {
                Some(v) => b.extend_from_slice(q.vertex(self, v)),
                None => b.extend_from_slice(b"null"),
            }
            b.extend_from_slice(b",\"vertices\":[");
            for (k, &v) in f.path.iter().enumerate() {
                if k > 0 {
                    b.push(b',');
                }
                b.extend_from_slice(q.vertex(self, v));
            }
            b.extend_from_slice(b"]}");
            out.spill()?;
        }
        Ok(())
    }
}

/// Bytes handed to the writer of [`GraphSection::write_json`] every
/// [`CHUNK`] bytes.
const CHUNK: usize = 1 << 16;

/// A byte buffer in front of a writer.
struct Chunked<'w, W> {
    buf: Vec<u8>,
    w: &'w mut W,
}

impl<W: std::io::Write> Chunked<'_, W> {
    /// Writes the buffer out once it holds a chunk.
    fn spill(&mut self) -> std::io::Result<()> {
        if self.buf.len() >= CHUNK {
            self.w.write_all(&self.buf)?;
            self.buf.clear();
        }
        Ok(())
    }
}

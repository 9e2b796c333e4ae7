//! A small COLLADA (`.dae`) triangle reader, so meshes MuJoCo cannot read
//! can be written as OBJ.
//!
//! Reads `library_geometries/geometry/mesh` with `triangles`, `polylist`
//! and `polygons` (fan-triangulated; `<ph>` holes and `lines` ignored),
//! positions from the `VERTEX` input's `POSITION` source (`float_array` +
//! `accessor` stride/offset), the visual scene's node transforms
//! (`matrix`, `translate`, `rotate`, `scale`, nested nodes,
//! `instance_node`), `<unit meter>` and `<up_axis>` (Y_UP and X_UP turned
//! to Z_UP as assimp — hence RViz — does). Without a scene every geometry
//! is taken untransformed.

use super::trimesh::TriMesh;
use crate::source::FileId;
use crate::xml::{self, Document, NodeId, ParseOptions};
use nalgebra::{Matrix4, Vector3, Vector4};
use std::collections::HashMap;

type Mat4 = Matrix4<f64>;

/// Deepest `instance_node` chain followed (cycles end there).
const MAX_INSTANCE_DEPTH: usize = 32;

/// Most vertices, and most triangles, one COLLADA file may give once its
/// nodes are instanced (ten times the facets MuJoCo's STL reader takes):
/// a 2.6 KB file whose nodes each instance the one before twice, 24 deep,
/// would otherwise make 16 million triangles (docs/limits.md).
pub const MAX_MESH_ELEMENTS: usize = 2_000_000;

/// The triangles of a COLLADA document, in metres, Z up.
pub fn read(text: &str) -> Result<TriMesh, String> {
    let text = crate::source::Text::from(text);
    let opts = ParseOptions {
        max_depth: 1000,
        max_nodes: 50_000_000,
        // Read only: the indentation between tags is not needed.
        blank_text: false,
    };
    let (doc, diags) = xml::parse(&text, FileId::default(), &opts);
    let doc = doc.ok_or_else(|| {
        diags
            .first()
            .map_or("not well-formed XML".to_string(), |d| d.message.clone())
    })?;
    let root = doc.root.ok_or("no root element")?;
    if doc.element(root).map(|e| e.local_name()) != Some("COLLADA") {
        return Err("the root element is not <COLLADA>".into());
    }
    let r = Reader::new(&doc, root);
    let mut mesh = TriMesh::default();
    let global = r.global()?;
    match r.scene_nodes() {
        Some(nodes) => {
            for n in nodes {
                r.node(n, &global, &mut mesh, 0)?;
            }
        }
        None => {
            for g in r.all("geometry") {
                r.geometry(g, &global, &mut mesh)?;
            }
        }
    }
    if mesh.triangles.is_empty() {
        return Err("no triangles (only triangles, polylist and polygons are read)".into());
    }
    Ok(mesh)
}

struct Reader<'d> {
    doc: &'d Document,
    root: NodeId,
    ids: HashMap<&'d str, NodeId>,
}

impl<'d> Reader<'d> {
    fn new(doc: &'d Document, root: NodeId) -> Reader<'d> {
        let mut ids = HashMap::new();
        for n in doc.descendants(root) {
            if let Some(id) = doc.element(n).and_then(|e| e.attr_value("id")) {
                ids.entry(id).or_insert(n);
            }
        }
        Reader { doc, root, ids }
    }

    fn name(&self, n: NodeId) -> &str {
        self.doc.element(n).map_or("", |e| e.local_name())
    }

    fn attr(&self, n: NodeId, key: &str) -> Option<&'d str> {
        self.doc.element(n).and_then(|e| e.attr_value(key))
    }

    fn children(&self, n: NodeId) -> impl Iterator<Item = NodeId> + '_ {
        self.doc.child_elements(n).map(|(id, _)| id)
    }

    fn child(&self, n: NodeId, name: &str) -> Option<NodeId> {
        self.children(n).find(|&c| self.name(c) == name)
    }

    fn all(&self, name: &str) -> Vec<NodeId> {
        self.doc
            .descendants(self.root)
            .filter(|&n| self.name(n) == name)
            .collect()
    }

    /// The element a `#id` URL points to.
    fn url(&self, url: Option<&str>) -> Option<NodeId> {
        self.ids.get(url?.strip_prefix('#')?).copied()
    }

    /// Unit scale and up-axis correction; a unit that is not a positive
    /// length is an error (it would collapse or mirror the mesh).
    fn global(&self) -> Result<Mat4, String> {
        let asset = self.child(self.root, "asset");
        let meter = match asset
            .and_then(|a| self.child(a, "unit"))
            .and_then(|u| self.attr(u, "meter"))
        {
            None => 1.0,
            Some(m) => m
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|m| m.is_finite() && *m > 0.0)
                .ok_or_else(|| {
                    format!(
                        "<unit meter=\"{}\"> is not a positive length",
                        crate::diag::text::quote(m)
                    )
                })?,
        };
        let up = asset
            .and_then(|a| self.child(a, "up_axis"))
            .map(|u| self.doc.text(u).trim().to_string());
        let rot = match up.as_deref() {
            // (x, y, z) -> (x, -z, y): +Y becomes +Z.
            Some("Y_UP") => Mat4::new(
                1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            ),
            // (x, y, z) -> (-z, y, x): +X becomes +Z.
            Some("X_UP") => Mat4::new(
                0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
            ),
            _ => Mat4::identity(),
        };
        Ok(rot * Mat4::new_scaling(meter))
    }

    /// The top-level nodes of the instanced (or first) visual scene.
    fn scene_nodes(&self) -> Option<Vec<NodeId>> {
        let instanced = self
            .child(self.root, "scene")
            .and_then(|s| self.child(s, "instance_visual_scene"))
            .and_then(|i| self.url(self.attr(i, "url")));
        let scene = instanced.or_else(|| self.all("visual_scene").into_iter().next())?;
        Some(
            self.children(scene)
                .filter(|&c| self.name(c) == "node")
                .collect(),
        )
    }

    fn node(
        &self,
        n: NodeId,
        parent: &Mat4,
        out: &mut TriMesh,
        depth: usize,
    ) -> Result<(), String> {
        if depth > MAX_INSTANCE_DEPTH {
            return Err("instance_node nesting too deep (a cycle?)".into());
        }
        let mut m = *parent;
        for c in self.children(n) {
            if let Some(t) = self.transform(c)? {
                m *= t;
            }
        }
        for c in self.children(n) {
            match self.name(c) {
                "node" => self.node(c, &m, out, depth + 1)?,
                "instance_node" => {
                    if let Some(target) = self.url(self.attr(c, "url")) {
                        self.node(target, &m, out, depth + 1)?;
                    }
                }
                "instance_geometry" => {
                    if let Some(g) = self.url(self.attr(c, "url")) {
                        self.geometry(g, &m, out)?;
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// A node transform element as a matrix (`None`: not a transform).
    fn transform(&self, c: NodeId) -> Result<Option<Mat4>, String> {
        let name = self.name(c);
        if !matches!(name, "matrix" | "translate" | "rotate" | "scale") {
            return Ok(None);
        }
        let v = floats(&self.doc.text(c))?;
        let bad = || format!("<{name}> has {} numbers", v.len());
        let m = match (name, v.as_slice()) {
            ("matrix", s) if s.len() == 16 => Mat4::from_row_slice(s),
            ("translate", &[x, y, z]) => Mat4::new_translation(&Vector3::new(x, y, z)),
            ("scale", &[x, y, z]) => Mat4::new_nonuniform_scaling(&Vector3::new(x, y, z)),
            ("rotate", &[x, y, z, deg]) => {
                let axis = Vector3::new(x, y, z);
                match nalgebra::Unit::try_new(axis, 1e-12) {
                    Some(u) => {
                        nalgebra::Rotation3::from_axis_angle(&u, deg.to_radians()).to_homogeneous()
                    }
                    None => Mat4::identity(),
                }
            }
            _ => return Err(bad()),
        };
        Ok(Some(m))
    }

    fn geometry(&self, g: NodeId, m: &Mat4, out: &mut TriMesh) -> Result<(), String> {
        let Some(mesh) = self.child(g, "mesh") else {
            return Ok(()); // convex_mesh, spline: not read
        };
        let flip = m.fixed_view::<3, 3>(0, 0).determinant() < 0.0;
        for prim in self.children(mesh) {
            let kind = self.name(prim);
            if !matches!(kind, "triangles" | "polylist" | "polygons") {
                continue;
            }
            let (stride, voff, src) = self.inputs(mesh, prim)?;
            let positions = self.positions(src)?;
            let base = out.vertices.len();
            if base + positions.len() > MAX_MESH_ELEMENTS {
                return Err(too_many("vertices"));
            }
            for p in &positions {
                let h = m * Vector4::new(p[0], p[1], p[2], 1.0);
                out.vertices.push([h.x, h.y, h.z]);
            }
            let n = positions.len();
            let mut polys: Vec<Vec<usize>> = Vec::new();
            match kind {
                "triangles" => {
                    let idx = self.indices(prim, stride, voff)?;
                    polys.extend(idx.chunks(3).map(<[usize]>::to_vec));
                }
                "polylist" => {
                    let idx = self.indices(prim, stride, voff)?;
                    let counts = self
                        .child(prim, "vcount")
                        .map(|v| uints(&self.doc.text(v)))
                        .transpose()?
                        .unwrap_or_default();
                    let mut at = 0usize;
                    for c in counts {
                        let poly = idx.get(at..at + c).ok_or("vcount exceeds <p>")?;
                        polys.push(poly.to_vec());
                        at += c;
                    }
                }
                _ => {
                    for p in self.children(prim).filter(|&c| self.name(c) == "p") {
                        polys.push(index_list(&self.doc.text(p), stride, voff)?);
                    }
                }
            }
            for poly in polys {
                fan(&poly, n, base, flip, out)?;
                if out.triangles.len() > MAX_MESH_ELEMENTS {
                    return Err(too_many("triangles"));
                }
            }
        }
        Ok(())
    }

    /// (index stride, VERTEX offset, POSITION source) of a primitive.
    fn inputs(&self, mesh: NodeId, prim: NodeId) -> Result<(usize, usize, NodeId), String> {
        let mut stride = 1;
        let mut vertex = None;
        for i in self.children(prim).filter(|&c| self.name(c) == "input") {
            let off = self
                .attr(i, "offset")
                .and_then(|o| o.trim().parse::<usize>().ok())
                .unwrap_or(0);
            stride = stride.max(off + 1);
            if self.attr(i, "semantic") == Some("VERTEX") {
                vertex = Some((off, self.attr(i, "source")));
            }
        }
        let (off, url) = vertex.ok_or("a primitive has no VERTEX input")?;
        let vertices = self.url(url).ok_or("VERTEX input names no <vertices>")?;
        let pos = self
            .children(vertices)
            .find(|&c| self.name(c) == "input" && self.attr(c, "semantic") == Some("POSITION"))
            .and_then(|c| self.url(self.attr(c, "source")))
            .or_else(|| self.child(mesh, "source"))
            .ok_or("<vertices> has no POSITION source")?;
        Ok((stride, off, pos))
    }

    /// The points of a `<source>` (accessor stride, offset, count).
    fn positions(&self, src: NodeId) -> Result<Vec<[f64; 3]>, String> {
        let arr = self
            .child(src, "float_array")
            .ok_or("a POSITION source has no float_array")?;
        let v = floats(&self.doc.text(arr))?;
        let acc = self
            .child(src, "technique_common")
            .and_then(|t| self.child(t, "accessor"));
        let get = |k: &str, d: usize| {
            acc.and_then(|a| self.attr(a, k))
                .and_then(|s| s.trim().parse::<usize>().ok())
                .unwrap_or(d)
        };
        let stride = get("stride", 3).max(3);
        let offset = get("offset", 0);
        let count = get("count", v.len().saturating_sub(offset) / stride);
        (0..count)
            .map(|i| {
                let s = offset + i * stride;
                match v.get(s..s + 3) {
                    Some(&[x, y, z]) => Ok([x, y, z]),
                    _ => Err("accessor reads past its float_array".to_string()),
                }
            })
            .collect()
    }

    fn indices(&self, prim: NodeId, stride: usize, voff: usize) -> Result<Vec<usize>, String> {
        match self.child(prim, "p") {
            Some(p) => index_list(&self.doc.text(p), stride, voff),
            None => Ok(Vec::new()),
        }
    }
}

/// Every `stride`-th index of a `<p>`, starting at `voff`.
fn index_list(text: &str, stride: usize, voff: usize) -> Result<Vec<usize>, String> {
    Ok(uints(text)?
        .into_iter()
        .skip(voff)
        .step_by(stride.max(1))
        .collect())
}

/// Fan-triangulates one polygon into `out`, checking the indices.
/// The error of a file past [`MAX_MESH_ELEMENTS`].
fn too_many(what: &str) -> String {
    format!(
        "more than {MAX_MESH_ELEMENTS} {what} once its nodes are instanced (capstan's fixed guard against runaway input)"
    )
}

fn fan(poly: &[usize], n: usize, base: usize, flip: bool, out: &mut TriMesh) -> Result<(), String> {
    if let Some(&bad) = poly.iter().find(|&&i| i >= n) {
        return Err(format!(
            "index {bad} out of range (the source has {n} points)"
        ));
    }
    let Some((&first, rest)) = poly.split_first() else {
        return Ok(());
    };
    for w in rest.windows(2) {
        if let [b, c] = *w {
            let t = [base + first, base + b, base + c];
            out.triangles
                .push(if flip { [t[0], t[2], t[1]] } else { t });
        }
    }
    Ok(())
}

fn floats(text: &str) -> Result<Vec<f64>, String> {
    text.split_ascii_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("`{t}` is not a number"))
        })
        .collect()
}

fn uints(text: &str) -> Result<Vec<usize>, String> {
    text.split_ascii_whitespace()
        .map(|t| {
            t.parse::<usize>()
                .map_err(|_| format!("`{t}` is not an index"))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD: &str = r##"<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 1 1 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <polylist count="1"><input semantic="VERTEX" source="#v" offset="0"/>
      <input semantic="NORMAL" source="#n" offset="1"/>
      <vcount>4</vcount><p>0 0 1 0 2 0 3 0</p></polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node><translate>10 0 0</translate>
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>"##;

    #[test]
    fn reads_polylist_with_transform_and_unit() {
        let m = read(QUAD).unwrap_or_default();
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        // translate 10 (file units) then unit 0.001 m
        assert!((m.vertices[1][0] - 0.011).abs() < 1e-15, "{:?}", m.vertices);
    }

    #[test]
    fn y_up_becomes_z_up() {
        let y = QUAD.replace("Z_UP", "Y_UP").replace("0.001", "1");
        let m = read(&y).unwrap_or_default();
        // (0, 1, 0) -> (0, 0, 1) before the node's translation
        assert_eq!(m.vertices[3], [10.0, 0.0, 1.0]);
    }

    #[test]
    fn errors_are_messages() {
        assert!(read("<COLLADA/>").is_err());
        assert!(read("<x/>").is_err());
        let bad = QUAD.replace("0 0 1 0 2 0 3 0", "0 0 1 0 2 0 9 0");
        assert!(read(&bad).unwrap_err().contains("out of range"));
        for unit in ["0", "-1", "nan", "inf", "x"] {
            let e = read(&QUAD.replace("0.001", unit)).unwrap_err();
            assert!(e.contains("not a positive length"), "{unit}: {e}");
        }
        let nan = QUAD.replace("<translate>10 0 0</translate>", "<scale>nan 1 1</scale>");
        assert!(read(&nan).unwrap_err().contains("not a number"));
    }

    #[test]
    fn a_zero_scale_collapses_the_mesh_and_mujoco_would_refuse_it() {
        let flat = QUAD.replace("<translate>10 0 0</translate>", "<scale>0 0 0</scale>");
        let m = read(&flat).unwrap_or_default();
        assert!(m.mujoco_refuses([1.0; 3]).is_some(), "{m:?}");
    }
}

//! Triangle meshes in memory: what the COLLADA and ASCII STL readers
//! produce and the OBJ text MuJoCo is given instead.

use super::xml::num;

/// Vertices and triangles (indices into `vertices`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriMesh {
    pub vertices: Vec<[f64; 3]>,
    pub triangles: Vec<[usize; 3]>,
}

impl TriMesh {
    /// Wavefront OBJ text (`v` lines with round-trip numbers, 1-based `f`).
    pub fn to_obj(&self) -> String {
        let mut s = String::with_capacity(self.vertices.len() * 40 + self.triangles.len() * 24);
        s.push_str("# written by capstan\n");
        for v in &self.vertices {
            s.push_str(&format!("v {} {} {}\n", num(v[0]), num(v[1]), num(v[2])));
        }
        for t in &self.triangles {
            s.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
        }
        s
    }
}

/// Whether `bytes` is a binary STL: 80-byte header, triangle count, and
/// exactly 50 bytes per triangle.
pub fn is_binary_stl(bytes: &[u8]) -> bool {
    let Some(count) = bytes.get(80..84).and_then(|c| <[u8; 4]>::try_from(c).ok()) else {
        return false;
    };
    let n = u32::from_le_bytes(count) as u64;
    bytes.len() as u64 == 84 + 50 * n
}

/// The triangles of an ASCII STL (`vertex x y z` lines, three per facet).
pub fn read_ascii_stl(text: &str) -> Result<TriMesh, String> {
    let mut mesh = TriMesh::default();
    for line in text.lines() {
        let mut words = line.split_ascii_whitespace();
        if words.next() != Some("vertex") {
            continue;
        }
        let mut p = [0.0; 3];
        for c in &mut p {
            *c = words
                .next()
                .and_then(|w| w.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "bad vertex line `{}`",
                        crate::diag::text::quote(line.trim())
                    )
                })?;
        }
        mesh.vertices.push(p);
    }
    if mesh.vertices.len() % 3 != 0 || mesh.vertices.is_empty() {
        return Err(format!(
            "{} vertices: not a whole number of facets",
            mesh.vertices.len()
        ));
    }
    mesh.triangles = (0..mesh.vertices.len() / 3)
        .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
        .collect();
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_stl_to_obj() {
        let t = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
        let m = read_ascii_stl(t).unwrap_or_default();
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        assert!(m.to_obj().ends_with("v 0 1 0\nf 1 2 3\n"));
        assert!(read_ascii_stl("solid\nvertex 1 2\n").is_err());
    }

    #[test]
    fn binary_stl_detected_by_size() {
        let mut b = vec![0u8; 84 + 50];
        b[80] = 1;
        assert!(is_binary_stl(&b));
        assert!(!is_binary_stl(b"solid x\n"));
    }
}

//! Triangle meshes in memory: what the STL, OBJ and COLLADA readers
//! produce, and the OBJ text MuJoCo is given instead of COLLADA and ASCII
//! STL (`emit::mjcf`).

use crate::xml::num::push_num;
use std::fmt::Write;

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
            s.push('v');
            for &c in v {
                s.push(' ');
                push_num(&mut s, c);
            }
            s.push('\n');
        }
        for t in &self.triangles {
            // Writing into a String cannot fail.
            let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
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

/// The most facets MuJoCo reads from a binary STL (its STL decoder
/// refuses 0 or more than this); a larger one is converted to OBJ.
pub const STL_MAX_FACETS: u64 = 200_000;

/// The largest coordinate magnitude MuJoCo reads from a binary STL (2³⁰).
pub const STL_MAX_COORD: f64 = 1_073_741_824.0;

/// The smallest surface area MuJoCo compiles a mesh with (`mjMINVAL`; it
/// computes the area after the asset's scale, for inertia "shell").
pub const MIN_AREA: f64 = 1e-15;

/// The facet count a binary STL declares.
pub fn stl_facets(bytes: &[u8]) -> u64 {
    bytes
        .get(80..84)
        .and_then(|c| <[u8; 4]>::try_from(c).ok())
        .map_or(0, |c| u64::from(u32::from_le_bytes(c)))
}

/// The triangles of a binary STL (see [`is_binary_stl`]), vertices merged
/// when their bits are equal, as MuJoCo's STL decoder does. Refuses what
/// that decoder refuses: no facets, or a coordinate past ±2³⁰ (or not
/// finite).
pub fn read_binary_stl(bytes: &[u8]) -> Result<TriMesh, String> {
    if stl_facets(bytes) == 0 {
        return Err("a binary STL with no facets".into());
    }
    let mut mesh = TriMesh::default();
    let mut index: std::collections::HashMap<[u32; 3], usize> = std::collections::HashMap::new();
    for facet in bytes.get(84..).unwrap_or(&[]).chunks_exact(50) {
        let mut tri = [0; 3];
        for (k, slot) in tri.iter_mut().enumerate() {
            let mut bits = [0u32; 3];
            for (c, b) in bits.iter_mut().enumerate() {
                let at = 12 + 12 * k + 4 * c;
                let word = facet
                    .get(at..at + 4)
                    .and_then(|w| <[u8; 4]>::try_from(w).ok());
                *b = u32::from_le_bytes(word.unwrap_or_default());
            }
            let p = bits.map(|b| f64::from(f32::from_bits(b)));
            if p.iter().any(|v| v.is_nan() || v.abs() > STL_MAX_COORD) {
                return Err(format!(
                    "a vertex ({} {} {}) past MuJoCo's bound of ±2^30",
                    p[0], p[1], p[2]
                ));
            }
            *slot = *index.entry(bits).or_insert_with(|| {
                mesh.vertices.push(p);
                mesh.vertices.len() - 1
            });
        }
        mesh.triangles.push(tri);
    }
    Ok(mesh)
}

impl TriMesh {
    /// Why MuJoCo's mesh compiler refuses this mesh under the asset scale
    /// `scale`, or `None`: a coordinate that is not finite, fewer than 4
    /// vertices, or a surface area under [`MIN_AREA`] (a flat or
    /// collapsed mesh, a zero scale).
    pub fn mujoco_refuses(&self, scale: [f64; 3]) -> Option<String> {
        if self.vertices.iter().flatten().any(|v| !v.is_finite()) {
            return Some("a vertex coordinate is not finite".into());
        }
        if self.vertices.len() < 4 {
            return Some(format!(
                "{} distinct vertices; MuJoCo needs at least 4",
                self.vertices.len()
            ));
        }
        let at = |i: usize| {
            let v = self.vertices.get(i).copied().unwrap_or_default();
            nalgebra::Vector3::new(v[0] * scale[0], v[1] * scale[1], v[2] * scale[2])
        };
        let area: f64 = self
            .triangles
            .iter()
            .map(|t| 0.5 * (at(t[1]) - at(t[0])).cross(&(at(t[2]) - at(t[0]))).norm())
            .sum();
        (area.is_nan() || area < MIN_AREA).then(|| {
            format!(
                "its surface area is {area:e} (scaled); MuJoCo refuses meshes under {MIN_AREA:e}"
            )
        })
    }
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

    fn binary_stl(tris: &[[[f32; 3]; 3]]) -> Vec<u8> {
        let mut b = vec![0u8; 80];
        b.extend((tris.len() as u32).to_le_bytes());
        for t in tris {
            b.extend([0u8; 12]);
            for v in t.iter().flatten() {
                b.extend(v.to_le_bytes());
            }
            b.extend([0u8; 2]);
        }
        b
    }

    #[test]
    fn what_mujoco_refuses() {
        let o = [0.0, 0.0, 0.0];
        let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let tet = [[o, x, y], [o, y, z], [o, z, x], [x, z, y]];
        let m = read_binary_stl(&binary_stl(&tet)).unwrap_or_default();
        assert_eq!((m.vertices.len(), m.triangles.len()), (4, 4));
        assert_eq!(m.mujoco_refuses([1.0; 3]), None);
        assert!(
            m.mujoco_refuses([0.0; 3])
                .is_some_and(|e| e.contains("area"))
        );
        assert!(m.mujoco_refuses([1e-9; 3]).is_some(), "area 1e-18");
        assert!(m.mujoco_refuses([f64::NAN, 1.0, 1.0]).is_some());
        let flat = read_binary_stl(&binary_stl(&[[o, x, y]])).unwrap_or_default();
        assert!(
            flat.mujoco_refuses([1.0; 3])
                .is_some_and(|e| e.contains("at least 4"))
        );
        assert!(read_binary_stl(&binary_stl(&[])).is_err());
        let far = [[o, [2e9, 0.0, 0.0], y], [o, y, z], [o, z, x], [x, z, y]];
        assert!(read_binary_stl(&binary_stl(&far)).is_err());
        let inf = [[o, [f32::INFINITY, 0.0, 0.0], y], [o, y, z]];
        assert!(read_binary_stl(&binary_stl(&inf)).is_err());
    }

    #[test]
    fn binary_stl_detected_by_size() {
        let mut b = vec![0u8; 84 + 50];
        b[80] = 1;
        assert!(is_binary_stl(&b));
        assert!(!is_binary_stl(b"solid x\n"));
    }
}

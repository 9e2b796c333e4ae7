//! A small Wavefront OBJ reader: the triangles of any OBJ a URDF may name
//! (`v x y z [w]` vertices; `f` faces of three or more corners, each
//! `v`, `v/vt`, `v//vn` or `v/vt/vn`, 1-based or negative (relative)
//! indices, fan-triangulated as MuJoCo and assimp do). Every other line
//! (normals, texture coordinates, groups, materials, lines, points,
//! comments) is skipped.

use super::trimesh::TriMesh;

/// The triangles of an OBJ text; an error names the first bad line.
pub fn read(text: &str) -> Result<TriMesh, String> {
    let mut mesh = TriMesh::default();
    for (n, line) in text.lines().enumerate() {
        let bad = |what: &str| {
            format!(
                "line {}: {what} `{}`",
                n + 1,
                crate::diag::text::quote(line.trim())
            )
        };
        let mut words = line.split_ascii_whitespace();
        match words.next() {
            Some("v") => {
                let mut p = [0.0; 3];
                for c in &mut p {
                    *c = words
                        .next()
                        .and_then(|w| w.parse::<f64>().ok())
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| bad("bad vertex"))?;
                }
                mesh.vertices.push(p);
            }
            Some("f") => {
                let n = mesh.vertices.len();
                let corners = words
                    .map(|w| corner(w, n))
                    .collect::<Option<Vec<usize>>>()
                    .filter(|c| c.len() >= 3)
                    .ok_or_else(|| bad("bad face"))?;
                if let Some((&first, rest)) = corners.split_first() {
                    for pair in rest.windows(2) {
                        if let [b, c] = *pair {
                            mesh.triangles.push([first, b, c]);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    if mesh.triangles.is_empty() {
        return Err("no faces".into());
    }
    Ok(mesh)
}

/// The vertex index (0-based) of a face corner `v[/vt[/vn]]` when `n`
/// vertices are defined: `1..=n`, or `-n..=-1` counted back from the last.
fn corner(word: &str, n: usize) -> Option<usize> {
    let v: i64 = word.split('/').next()?.parse().ok()?;
    let n = i64::try_from(n).ok()?;
    let i = match v {
        1.. if v <= n => v - 1,
        ..=-1 if -v <= n => n + v,
        _ => return None,
    };
    usize::try_from(i).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_in_every_form() {
        let t = "# a quad and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\ng x\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -3//1 -1//1\n";
        let m = read(t).unwrap_or_default();
        assert_eq!(m.vertices.len(), 4);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 1, 3]]);
    }

    #[test]
    fn bad_lines_are_named() {
        assert!(read("v 0 0\n").is_err_and(|e| e.contains("line 1")));
        assert!(read("v 0 0 0\nv 1 0 0\nf 1 2\n").is_err_and(|e| e.contains("bad face")));
        assert!(read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").is_err());
        assert!(read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n").is_err());
        assert!(read("v 0 0 0\n").is_err_and(|e| e.contains("no faces")));
        assert!(read("v 0 0 nan\nf 1 1 1\n").is_err());
    }
}

//! Triangle meshes: the readers of the mesh files a URDF names (binary and
//! ASCII STL, Wavefront OBJ, COLLADA), below both the lint rules (T024
//! checks tendons against collision meshes) and the MJCF writer (which
//! converts COLLADA and ASCII STL to OBJ for MuJoCo).
//!
//! [`load`] resolves a `<mesh filename>` the way every reader of meshes in
//! capstan does (`source::PackageResolver`: `package://`, `file://`,
//! relative to the URDF's folder) and reads it through the run's
//! [`Reader`] (the size limit, regular files only).

pub mod collada;
pub mod obj;
pub mod trimesh;

use crate::source::{FileKind, PackageResolver, Reader, kind_of};
use std::path::{Path, PathBuf};
pub use trimesh::TriMesh;

/// The file a mesh URI names, resolved against `base_dir` (the URDF's
/// folder) and canonicalised: `None` when it does not resolve or is not a
/// regular file (the rule `mesh-not-found` reports those).
pub fn resolve(resolver: &PackageResolver, uri: &str, base_dir: Option<&Path>) -> Option<PathBuf> {
    let res = resolver.resolve(uri, base_dir).ok()?;
    if kind_of(&res.path) != Some(FileKind::File) {
        return None;
    }
    Some(std::fs::canonicalize(&res.path).unwrap_or(res.path))
}

/// The lower-case extension of a path.
pub fn extension(path: &Path) -> String {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default()
}

/// The triangles of a mesh file, by its extension: `.stl` (binary or
/// ASCII), `.obj`, `.dae`; any other extension (MuJoCo's `.msh`) or a file
/// that cannot be read is an error message.
pub fn read(reader: &Reader, path: &Path) -> Result<TriMesh, String> {
    let shown = path.display();
    let cannot = |e: crate::source::ReadError| {
        e.limit_message(path)
            .unwrap_or_else(|| format!("cannot read `{shown}`: {e}"))
    };
    match extension(path).as_str() {
        "stl" => {
            let b = reader.read(path).map_err(cannot)?;
            if trimesh::is_binary_stl(&b) {
                trimesh::read_binary_stl(&b).map_err(|e| format!("`{shown}`: {e}"))
            } else {
                trimesh::read_ascii_stl(&String::from_utf8_lossy(&b))
                    .map_err(|e| format!("ASCII STL `{shown}`: {e}"))
            }
        }
        "obj" => {
            let t = reader.read(path).map_err(cannot)?;
            obj::read(&String::from_utf8_lossy(&t)).map_err(|e| format!("OBJ `{shown}`: {e}"))
        }
        "dae" => {
            let t = reader.read_to_string(path).map_err(cannot)?;
            collada::read(&t).map_err(|e| format!("COLLADA `{shown}`: {e}"))
        }
        ext => Err(format!(
            "`{shown}`: capstan reads STL, OBJ and COLLADA meshes, not .{ext}"
        )),
    }
}

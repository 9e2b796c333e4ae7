//! Mesh assets: resolving URDF mesh URIs, unique asset names, and the
//! conversion of formats MuJoCo cannot read (COLLADA, ASCII STL) to OBJ.

use super::names::NameSet;
use super::trimesh::{
    STL_MAX_FACETS, TriMesh, is_binary_stl, read_ascii_stl, read_binary_stl, stl_facets,
};
use super::{Inputs, Options, collada};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Robot, Shape, Spanned};
use crate::source::{FileKind, ReadError, kind_of};
use crate::xml::num::nums;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The file MuJoCo reads for a mesh, and its triangles when capstan read
/// them (to check them as MuJoCo will).
type Readable = (PathBuf, Option<Arc<TriMesh>>);

/// A file the MJCF refers to that the caller must write.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedFile {
    pub path: PathBuf,
    pub bytes: Vec<u8>,
}

/// One `<mesh>` asset.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshAsset {
    pub name: String,
    /// The file MuJoCo reads (absolute).
    pub file: PathBuf,
    pub scale: [f64; 3],
}

/// The mesh assets of a robot, looked up by (URI, scale).
#[derive(Debug, Default)]
pub struct Meshes {
    pub assets: Vec<MeshAsset>,
    by_key: HashMap<(String, [u64; 3]), usize>,
    pub generated: Vec<GeneratedFile>,
}

impl Meshes {
    /// The asset for a mesh geom (`None`: skipped, already reported).
    pub fn lookup(&self, uri: &str, scale: [f64; 3]) -> Option<&MeshAsset> {
        let i = self.by_key.get(&key(uri, scale))?;
        self.assets.get(*i)
    }
}

fn key(uri: &str, scale: [f64; 3]) -> (String, [u64; 3]) {
    (uri.to_string(), scale.map(f64::to_bits))
}

/// Resolves, checks and (where needed) converts every mesh the output
/// uses, in link order (collisions, then visuals).
pub fn plan_meshes(
    robot: &Robot,
    inputs: &Inputs<'_>,
    opts: &Options,
    diags: &mut Vec<Diagnostic>,
) -> Meshes {
    let mut p = Planner {
        inputs,
        opts,
        out: Meshes::default(),
        names: NameSet::default(),
        files: HashMap::new(),
        seen: HashMap::new(),
    };
    for link in robot.links.values() {
        let collisions = link.collisions.iter().map(|c| &c.geometry);
        let visuals = link
            .visuals
            .iter()
            .filter(|_| !opts.no_visual)
            .map(|v| &v.geometry);
        for g in collisions.chain(visuals).flatten() {
            if let Shape::Mesh { filename, scale } = &g.shape {
                p.add(filename, *scale, diags);
            }
        }
    }
    p.out
}

struct Planner<'a, 'b> {
    inputs: &'a Inputs<'b>,
    opts: &'a Options,
    out: Meshes,
    names: NameSet,
    /// Resolved source file → file MuJoCo reads and the triangles capstan
    /// read from it, if it read them (`None`: unusable).
    files: HashMap<PathBuf, Option<Readable>>,
    /// URIs already resolved (`None`: failed, reported once).
    seen: HashMap<String, Option<PathBuf>>,
}

impl Planner<'_, '_> {
    fn add(&mut self, uri: &Spanned<String>, scale: [f64; 3], diags: &mut Vec<Diagnostic>) {
        if self.out.by_key.contains_key(&key(&uri.value, scale)) {
            return;
        }
        let source = match self.seen.get(&uri.value) {
            Some(s) => s.clone(),
            None => {
                let s = self.resolve(uri, diags);
                self.seen.insert(uri.value.clone(), s.clone());
                s
            }
        };
        let Some(source) = source else { return };
        let stem = source
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("mesh")
            .to_string();
        let name = self.names.claim(&stem);
        let file = match self.files.get(&source) {
            Some(f) => f.clone(),
            None => {
                let f = self.readable(&source, &name, uri, diags);
                self.files.insert(source.clone(), f.clone());
                f
            }
        };
        let Some((file, mesh)) = file else { return };
        // MuJoCo compiles each asset under its scale: refuse what it would.
        if let Some(why) = mesh.and_then(|m| m.mujoco_refuses(scale)) {
            let shown = nums(&scale);
            self.bad(
                uri,
                format!(
                    "MuJoCo refuses mesh `{}` at scale {shown}: {why}",
                    source.display()
                ),
                diags,
            );
            return;
        }
        self.out
            .by_key
            .insert(key(&uri.value, scale), self.out.assets.len());
        self.out.assets.push(MeshAsset { name, file, scale });
    }

    /// The existing file a URI names (absolute), or a diagnostic.
    fn resolve(&self, uri: &Spanned<String>, diags: &mut Vec<Diagnostic>) -> Option<PathBuf> {
        let r = self.inputs.resolver;
        let base = self.inputs.base_dir;
        let path = r.resolve(&uri.value, base).map(|res| {
            if res.empty_authority {
                let fixed = format!("package://{}", uri.value.trim_start_matches("package:///"));
                diags.push(
                    Diagnostic::new(
                        codes::MJCF_EMPTY_PACKAGE,
                        format!(
                            "`{}` has an empty package name; read as `{fixed}`",
                            uri.value
                        ),
                    )
                    .at(uri.span),
                );
            }
            res.path
        });
        match path {
            Ok(p) => match kind_of(&p) {
                Some(FileKind::File) => Some(std::fs::canonicalize(&p).unwrap_or(p)),
                Some(k) => {
                    self.bad(
                        uri,
                        format!("mesh `{}` is {}, not a file", p.display(), k.describe()),
                        diags,
                    );
                    None
                }
                None => {
                    self.bad(
                        uri,
                        format!("mesh file `{}` does not exist", p.display()),
                        diags,
                    );
                    None
                }
            },
            Err(e) => {
                self.bad(
                    uri,
                    format!("mesh `{}` does not resolve: {e}", uri.value),
                    diags,
                );
                None
            }
        }
    }

    /// Reports an unusable mesh: an error, or with `--skip-bad-meshes` a
    /// warning (its geoms are left out).
    fn bad(&self, uri: &Spanned<String>, msg: String, diags: &mut Vec<Diagnostic>) {
        let d = if self.opts.skip_bad_meshes {
            Diagnostic::new(
                codes::MJCF_MESH_DROPPED,
                format!("{msg}; its geoms are left out"),
            )
        } else {
            Diagnostic::new(codes::MJCF_MESH, msg)
                .help("fix the path, or pass --skip-bad-meshes to leave such geoms out")
        };
        diags.push(d.at(uri.span));
    }

    /// The file MuJoCo can read for `source`: itself, or a converted OBJ.
    fn readable(
        &mut self,
        source: &Path,
        name: &str,
        uri: &Spanned<String>,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<Readable> {
        let ext = source
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .unwrap_or_default();
        let reader = self.inputs.reader;
        let cannot_read = |e: ReadError| {
            e.limit_message(source)
                .unwrap_or_else(|| format!("cannot read `{}`: {e}", source.display()))
        };
        let converted = match ext.as_str() {
            "obj" | "msh" => {
                reader.note(source);
                return Some((source.to_path_buf(), None));
            }
            "stl" => match reader.read(source) {
                // MuJoCo reads it as it is, unless it has too many facets
                Ok(b) if is_binary_stl(&b) => match read_binary_stl(&b) {
                    Ok(m) if stl_facets(&b) <= STL_MAX_FACETS => {
                        return Some((source.to_path_buf(), Some(Arc::new(m))));
                    }
                    Ok(m) => Ok(m),
                    Err(e) => Err(format!("`{}`: {e}", source.display())),
                },
                Ok(b) => read_ascii_stl(&String::from_utf8_lossy(&b))
                    .map_err(|e| format!("ASCII STL `{}`: {e}", source.display())),
                Err(e) => Err(cannot_read(e)),
            },
            "dae" => match reader.read_to_string(source) {
                Ok(t) => {
                    collada::read(&t).map_err(|e| format!("COLLADA `{}`: {e}", source.display()))
                }
                Err(e) => Err(cannot_read(e)),
            },
            _ => Err(format!(
                "`{}`: MuJoCo reads STL, OBJ and MSH meshes; capstan converts COLLADA (.dae) and ASCII STL, not .{ext}",
                source.display()
            )),
        };
        match converted {
            Ok(mesh) => {
                let path = self.write_obj(&mesh, name, source, uri, diags)?;
                Some((path, Some(Arc::new(mesh))))
            }
            Err(msg) => {
                self.bad(uri, msg, diags);
                None
            }
        }
    }

    /// An OBJ for a mesh MuJoCo cannot read as it is.
    fn write_obj(
        &mut self,
        mesh: &TriMesh,
        name: &str,
        source: &Path,
        uri: &Spanned<String>,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<PathBuf> {
        let Some(dir) = &self.opts.mesh_dir else {
            self.bad(
                uri,
                format!(
                    "`{}` must be converted to OBJ for MuJoCo; give a folder for it with --mesh-dir (or -o)",
                    source.display()
                ),
                diags,
            );
            return None;
        };
        let path = dir.join(format!("{name}.obj"));
        self.out.generated.push(GeneratedFile {
            path: path.clone(),
            bytes: mesh.to_obj().into_bytes(),
        });
        Some(path)
    }
}

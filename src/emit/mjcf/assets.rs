//! Mesh assets: resolving URDF mesh URIs, unique asset names, and the
//! conversion of formats MuJoCo cannot read (COLLADA, ASCII STL) to OBJ.
//!
//! The meshes are read and converted on a small pool of threads first
//! (`prepare`; at most `available_parallelism`), each distinct file once,
//! and a mesh already converted into the mesh folder by an earlier run is
//! taken from there ([`super::cache`]); the assets, names and diagnostics
//! are then made in link order from those results, so the output does not
//! depend on the threads.

use super::cache::{self, Entry, Manifest};
use super::names::NameSet;
use super::{Inputs, Options};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::mesh::trimesh::{
    STL_MAX_FACETS, TriMesh, is_binary_stl, read_ascii_stl, read_binary_stl, stl_facets,
};
use crate::mesh::{collada, extension};
use crate::model::{Robot, Shape, Spanned};
use crate::source::{FileKind, ReadError, Reader, kind_of};
use crate::xml::num::nums;
use std::collections::{BTreeMap, HashMap, HashSet};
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
    /// Meshes converted to OBJ by this run.
    pub converted: usize,
    /// Converted meshes taken from the mesh folder's cache unchanged.
    pub cached: usize,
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
    let manifest = opts
        .mesh_dir
        .as_deref()
        .map(Manifest::load)
        .unwrap_or_default();
    let prepared = prepare(robot, inputs, opts, &manifest);
    let mut p = Planner {
        inputs,
        opts,
        out: Meshes::default(),
        names: NameSet::default(),
        files: HashMap::new(),
        seen: HashMap::new(),
        prepared,
        manifest,
        entries: BTreeMap::new(),
    };
    for (filename, scale) in mesh_geoms(robot, opts) {
        p.add(filename, scale, diags);
    }
    p.finish_manifest();
    p.out
}

/// Every mesh geom the output uses, in link order (collisions, then
/// visuals).
fn mesh_geoms<'r>(
    robot: &'r Robot,
    opts: &Options,
) -> impl Iterator<Item = (&'r Spanned<String>, [f64; 3])> {
    let no_visual = opts.no_visual;
    robot.links.values().flat_map(move |link| {
        let collisions = link.collisions.iter().map(|c| &c.geometry);
        let visuals = link
            .visuals
            .iter()
            .filter(move |_| !no_visual)
            .map(|v| &v.geometry);
        collisions
            .chain(visuals)
            .flatten()
            .filter_map(|g| match &g.shape {
                Shape::Mesh(m) => Some((&m.filename, m.scale)),
                _ => None,
            })
    })
}

/// What reading a mesh file gave.
enum Conversion {
    /// MuJoCo reads the file as it is (with its triangles, when read).
    AsIs(Option<Arc<TriMesh>>),
    /// An OBJ for it: converted now, or (`hit`, its name) verified in the
    /// mesh folder's cache.
    Obj {
        mesh: TriMesh,
        obj: Vec<u8>,
        /// The cache entry the OBJ gets (hashed on the worker thread).
        entry: Entry,
        hit: Option<String>,
    },
}

/// The most threads the meshes are converted on.
const MAX_THREADS: usize = 8;

/// Reads and converts every distinct STL and COLLADA file the robot's
/// mesh geoms resolve to, on at most `available_parallelism` threads.
/// Resolution here is silent: the planner resolves again in order and
/// reports; a file it does not find here it reads itself.
fn prepare(
    robot: &Robot,
    inputs: &Inputs<'_>,
    opts: &Options,
    manifest: &Manifest,
) -> HashMap<PathBuf, Result<Conversion, String>> {
    let mut jobs: Vec<(PathBuf, String)> = Vec::new();
    let mut seen = HashSet::new();
    for (uri, _) in mesh_geoms(robot, opts) {
        let Some(path) = crate::mesh::resolve(inputs.resolver, &uri.value, inputs.base_dir) else {
            continue;
        };
        let ext = extension(&path);
        if matches!(ext.as_str(), "stl" | "dae") && seen.insert(path.clone()) {
            jobs.push((path, ext));
        }
    }
    let cache = opts.mesh_dir.as_deref().map(|d| (d, manifest));
    let reader = inputs.reader;
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(MAX_THREADS)
        .min(jobs.len());
    if threads <= 1 {
        return jobs
            .into_iter()
            .map(|(p, ext)| {
                let c = convert(reader, &p, &ext, cache);
                (p, c)
            })
            .collect();
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let jobs = &jobs;
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some((p, ext)) = jobs.get(i) else {
                            return done;
                        };
                        done.push((p.clone(), convert(reader, p, ext, cache)));
                    }
                })
            })
            .collect();
        // A worker that panicked left its files unprepared: the planner
        // reads them itself.
        workers
            .into_iter()
            .filter_map(|w| w.join().ok())
            .flatten()
            .collect()
    })
}

/// Reads an STL or COLLADA file and converts what MuJoCo cannot read to
/// OBJ, unless the mesh folder's cache has that OBJ for these bytes.
fn convert(
    reader: &Reader,
    source: &Path,
    ext: &str,
    cache: Option<(&Path, &Manifest)>,
) -> Result<Conversion, String> {
    let cannot_read = |e: ReadError| {
        e.limit_message(source)
            .unwrap_or_else(|| format!("cannot read `{}`: {e}", source.display()))
    };
    let to_obj = |kind: &str, bytes: &[u8], read: &dyn Fn() -> Result<TriMesh, String>| {
        let key = cache::key(kind, bytes);
        if let Some(hit) = cache.and_then(|(dir, m)| m.lookup(dir, &key, None)) {
            let entry = Entry {
                key,
                sha: hit.sha,
                len: hit.obj.len() as u64,
            };
            return Ok(Conversion::Obj {
                mesh: hit.mesh,
                obj: hit.obj,
                entry,
                hit: Some(hit.name),
            });
        }
        let mesh = read()?;
        let obj = match cache {
            Some(_) => mesh.to_obj().into_bytes(),
            None => Vec::new(),
        };
        let entry = Entry {
            key,
            sha: cache::content_hash(&obj),
            len: obj.len() as u64,
        };
        Ok(Conversion::Obj {
            mesh,
            obj,
            entry,
            hit: None,
        })
    };
    match ext {
        "stl" => match reader.read(source) {
            // MuJoCo reads it as it is, unless it has too many facets
            Ok(b) if is_binary_stl(&b) => match read_binary_stl(&b) {
                Ok(m) if stl_facets(&b) <= STL_MAX_FACETS => {
                    Ok(Conversion::AsIs(Some(Arc::new(m))))
                }
                Ok(m) => to_obj("stl-binary", &b, &|| Ok(m.clone())),
                Err(e) => Err(format!("`{}`: {e}", source.display())),
            },
            Ok(b) => to_obj("stl-ascii", &b, &|| {
                read_ascii_stl(&String::from_utf8_lossy(&b))
                    .map_err(|e| format!("ASCII STL `{}`: {e}", source.display()))
            }),
            Err(e) => Err(cannot_read(e)),
        },
        "dae" => match reader.read_to_string(source) {
            Ok(t) => to_obj("dae", t.as_bytes(), &|| {
                collada::read(&t).map_err(|e| format!("COLLADA `{}`: {e}", source.display()))
            }),
            Err(e) => Err(cannot_read(e)),
        },
        _ => Err(format!(
            "`{}`: MuJoCo reads STL, OBJ and MSH meshes; capstan converts COLLADA (.dae) and ASCII STL, not .{ext}",
            source.display()
        )),
    }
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
    /// What `prepare` read and converted, by source file.
    prepared: HashMap<PathBuf, Result<Conversion, String>>,
    /// The mesh folder's cache as this run found it.
    manifest: Manifest,
    /// The cache entries of the OBJ files this run refers to.
    entries: BTreeMap<String, Entry>,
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
        let ext = extension(source);
        if matches!(ext.as_str(), "obj" | "msh") {
            self.inputs.reader.note(source);
            return Some((source.to_path_buf(), None));
        }
        let done = match self.prepared.remove(source) {
            Some(done) => done,
            None => {
                let cache = self.opts.mesh_dir.as_deref().map(|d| (d, &self.manifest));
                convert(self.inputs.reader, source, &ext, cache)
            }
        };
        match done {
            Ok(Conversion::AsIs(mesh)) => Some((source.to_path_buf(), mesh)),
            Ok(Conversion::Obj {
                mesh,
                obj,
                entry,
                hit,
            }) => {
                let path = self.write_obj(name, obj, entry, hit, source, uri, diags)?;
                Some((path, Some(Arc::new(mesh))))
            }
            Err(msg) => {
                self.bad(uri, msg, diags);
                None
            }
        }
    }

    /// An OBJ for a mesh MuJoCo cannot read as it is: written unless the
    /// cache already holds it under this name, and entered in the cache.
    #[allow(
        clippy::too_many_arguments,
        reason = "the conversion's parts and where it is reported"
    )]
    fn write_obj(
        &mut self,
        name: &str,
        obj: Vec<u8>,
        entry: Entry,
        hit: Option<String>,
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
        let file = format!("{name}.obj");
        let path = dir.join(&file);
        // A hit under another name (the same bytes used twice): this name
        // may be cached too.
        let here = match hit.as_deref() {
            Some(h) if h == file => true,
            Some(_) => self
                .manifest
                .lookup(dir, &entry.key, Some(&file))
                .is_some_and(|h| h.name == file),
            None => false,
        };
        if here {
            self.out.cached += 1;
        } else {
            if hit.is_none() {
                self.out.converted += 1;
            } else {
                self.out.cached += 1;
            }
            self.out.generated.push(GeneratedFile {
                path: path.clone(),
                bytes: obj,
            });
        }
        self.entries.insert(file, entry);
        Some(path)
    }

    /// The manifest with this run's OBJ files, written (after the meshes)
    /// only when it changed.
    fn finish_manifest(&mut self) {
        let Some(dir) = &self.opts.mesh_dir else {
            return;
        };
        if self.entries.is_empty() {
            return;
        }
        let mut m = self.manifest.clone();
        m.entries.extend(std::mem::take(&mut self.entries));
        let text = m.render();
        if m.on_disk.as_deref() != Some(text.as_str()) {
            self.out.generated.push(GeneratedFile {
                path: dir.join(cache::MANIFEST),
                bytes: text.into_bytes(),
            });
        }
    }
}

//! Package resolution shared by every reader: `package://NAME/…` in URDF
//! and `$(find NAME)` in xacro.
//!
//! A package name is looked up, in order, in
//! 1. the explicit `--package NAME=DIR` mappings,
//! 2. the roots of `ROS_PACKAGE_PATH` (each searched for `package.xml`
//!    files whose `<name>` matches, as rospack does),
//! 3. `AMENT_PREFIX_PATH` prefixes (`PREFIX/share/NAME`, as ament does),
//! 4. the folders above the file being read: each ancestor and its
//!    children, two levels deep, for a `package.xml` naming the package;
//!    when none names it, for a package folder (one holding a
//!    `package.xml`) whose folder name is the package's, as ament's install
//!    layout has it (`share/NAME/package.xml`). The pip install of
//!    example-robot-data is such a folder: `share/example-robot-data/`,
//!    whose package.xml says `example_robot_descriptions`.
//!
//! `package:///NAME/…` (an empty authority, in example-robot-data's TALOS
//! files) is read as `package://NAME/…`, as Pinocchio reads it;
//! [`Resolved::empty_authority`] tells the caller to warn, since ROS's
//! resource_retriever refuses it ("Package [] does not exist").
//!
//! The resolver never reads the environment itself: the CLI passes the
//! variables in (the library does no I/O policy).

use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// How far a `package.xml` search descends below a root.
const SCAN_DEPTH_ROOT: usize = 4;
/// How far below each ancestor the upward search looks.
const SCAN_DEPTH_ANCESTOR: usize = 2;
/// How many ancestors the upward search visits.
const MAX_ANCESTORS: usize = 8;

/// (name, folder) pairs found by one scan.
type Packages = Vec<(String, PathBuf)>;

/// A file reference resolved by [`PackageResolver::resolve`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resolved {
    pub path: PathBuf,
    /// The URI was `package:///NAME/…` and was read as `package://NAME/…`
    /// (Pinocchio reads it so; ROS's resource_retriever refuses it).
    pub empty_authority: bool,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ResolveError {
    /// No folder was found for the package.
    UnknownPackage { name: String },
    /// The URI has a form capstan does not read.
    BadUri { uri: String, why: &'static str },
}

impl fmt::Display for ResolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ResolveError::UnknownPackage { name } => write!(
                f,
                "package `{name}` not found (searched --package, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH and package.xml files above the file)"
            ),
            ResolveError::BadUri { uri, why } => write!(f, "cannot resolve `{uri}`: {why}"),
        }
    }
}

impl std::error::Error for ResolveError {}

/// Finds package folders. Cheap to share between threads.
///
/// A clone has the same search paths and shares what was found on the
/// disk so far with the original (the same [`Caches`]): the expansion's
/// pass and the thread reading its includes ahead resolve the same
/// packages from the same folders, and each folder is read once.
#[derive(Debug, Default, Clone)]
pub struct PackageResolver {
    explicit: Vec<(String, PathBuf)>,
    ros_package_path: Vec<PathBuf>,
    ament_prefix_path: Vec<PathBuf>,
    caches: Arc<Caches>,
}

/// What a resolver and its clones found on the disk.
#[derive(Debug, Default)]
struct Caches {
    /// package.xml scans already done: folder -> (name -> package dir).
    scans: Mutex<HashMap<(PathBuf, usize), Packages>>,
    /// What each folder a scan visited holds: scans from sibling folders
    /// (every include of a description asks from its own folder) visit
    /// the same folders, each read once.
    folders: Mutex<HashMap<PathBuf, Arc<Folder>>>,
    /// Canonical forms of the folders searched from.
    canonical: Mutex<HashMap<PathBuf, PathBuf>>,
}

/// One folder, as a package scan reads it.
#[derive(Debug, Default)]
struct Folder {
    /// It holds a package.xml (then it is not descended into).
    manifest: bool,
    /// The `<name>` of that package.xml.
    name: Option<String>,
    /// Its sub-folders, sorted, hidden ones left out (read when needed).
    subdirs: std::sync::OnceLock<Vec<PathBuf>>,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl PackageResolver {
    pub fn new() -> PackageResolver {
        PackageResolver::default()
    }

    /// Adds an explicit `NAME=DIR` mapping; earlier mappings win.
    pub fn add_package(&mut self, name: impl Into<String>, dir: impl Into<PathBuf>) {
        self.explicit.push((name.into(), dir.into()));
    }

    /// Sets the `ROS_PACKAGE_PATH` value (colon separated).
    pub fn set_ros_package_path(&mut self, value: &str) {
        self.ros_package_path = split_path_list(value);
    }

    /// Sets the `AMENT_PREFIX_PATH` value (colon separated).
    pub fn set_ament_prefix_path(&mut self, value: &str) {
        self.ament_prefix_path = split_path_list(value);
    }

    /// The folder of package `name`, searching upward from `from_dir` last.
    pub fn find_package(
        &self,
        name: &str,
        from_dir: Option<&Path>,
    ) -> Result<PathBuf, ResolveError> {
        if let Some((_, dir)) = self.explicit.iter().find(|(n, _)| n == name) {
            return Ok(dir.clone());
        }
        for root in &self.ros_package_path {
            if let Some(dir) = self.scan_for(root, SCAN_DEPTH_ROOT, |n, _| n == name) {
                return Ok(dir);
            }
        }
        for prefix in &self.ament_prefix_path {
            let dir = prefix.join("share").join(name);
            if dir.is_dir() {
                return Ok(dir);
            }
        }
        if let Some(start) = from_dir {
            let start = self.canonical(start);
            let ancestors = || start.ancestors().take(MAX_ANCESTORS);
            let by_name = |d: &Path| self.scan_for(d, SCAN_DEPTH_ANCESTOR, |n, _| n == name);
            let by_folder = |d: &Path| {
                self.scan_for(d, SCAN_DEPTH_ANCESTOR, |_, dir| {
                    dir.file_name().is_some_and(|f| f == name)
                })
            };
            if let Some(found) = ancestors().find_map(by_name) {
                return Ok(found);
            }
            if let Some(found) = ancestors().find_map(by_folder) {
                return Ok(found);
            }
        }
        Err(ResolveError::UnknownPackage {
            name: name.to_string(),
        })
    }

    /// [`PackageResolver::resolve_uri`], also reading `package:///NAME/…` (an
    /// empty authority) as `package://NAME/…`; the result says so, for the
    /// caller's warning.
    pub fn resolve(&self, uri: &str, base_dir: Option<&Path>) -> Result<Resolved, ResolveError> {
        match uri.strip_prefix("package:///") {
            Some(rest) if !rest.is_empty() && !rest.starts_with('/') => {
                let path = self.resolve_uri(&format!("package://{rest}"), base_dir)?;
                Ok(Resolved {
                    path,
                    empty_authority: true,
                })
            }
            _ => Ok(Resolved {
                path: self.resolve_uri(uri, base_dir)?,
                empty_authority: false,
            }),
        }
    }

    /// Resolves a URDF file reference: `package://NAME/rest`, `file://PATH`,
    /// an absolute path, or a path relative to `base_dir`.
    pub fn resolve_uri(&self, uri: &str, base_dir: Option<&Path>) -> Result<PathBuf, ResolveError> {
        if let Some(rest) = uri.strip_prefix("package://") {
            let (name, tail) = rest.split_once('/').unwrap_or((rest, ""));
            if name.is_empty() {
                return Err(ResolveError::BadUri {
                    uri: uri.to_string(),
                    why: "no package name after package://",
                });
            }
            let dir = self.find_package(name, base_dir)?;
            return Ok(dir.join(tail));
        }
        if let Some(path) = uri.strip_prefix("file://") {
            // a URI: `file:///a%20b.stl` is `/a b.stl` (RFC 8089; the
            // `localhost` host is the empty one)
            let path = match path.strip_prefix("localhost") {
                Some(p) if p.starts_with('/') => p,
                _ => path,
            };
            return Ok(percent_decode(path));
        }
        if uri.contains("://") {
            return Err(ResolveError::BadUri {
                uri: uri.to_string(),
                why: "only package://, file:// and file paths are supported",
            });
        }
        let p = Path::new(uri);
        if p.is_absolute() {
            return Ok(p.to_path_buf());
        }
        Ok(base_dir.map_or_else(|| p.to_path_buf(), |b| b.join(p)))
    }

    /// The first package at or below `root` (`depth` levels) that `wanted`
    /// accepts (by package.xml name and folder); scans are cached.
    fn scan_for(
        &self,
        root: &Path,
        depth: usize,
        wanted: impl Fn(&str, &Path) -> bool,
    ) -> Option<PathBuf> {
        let key = (root.to_path_buf(), depth);
        let mut scans = lock(&self.caches.scans);
        let found = scans
            .entry(key)
            .or_insert_with(|| self.scan_packages(root, depth));
        found
            .iter()
            .find(|(n, d)| wanted(n, d))
            .map(|(_, d)| d.clone())
    }

    /// All packages (name, folder) at or below `root`, `depth` levels down.
    /// Like rospack, a folder holding a package.xml is not descended further.
    fn scan_packages(&self, root: &Path, depth: usize) -> Vec<(String, PathBuf)> {
        let mut out = Vec::new();
        let mut stack = vec![(root.to_path_buf(), 0usize)];
        while let Some((dir, level)) = stack.pop() {
            let folder = self.folder(&dir);
            if folder.manifest {
                if let Some(name) = &folder.name {
                    out.push((name.clone(), dir));
                }
                continue;
            }
            if level >= depth {
                continue;
            }
            let subdirs = folder.subdirs.get_or_init(|| subdirs(&dir));
            for d in subdirs.iter().rev() {
                stack.push((d.clone(), level + 1));
            }
        }
        out.sort();
        out
    }

    /// What `dir` holds (its package.xml read once).
    fn folder(&self, dir: &Path) -> Arc<Folder> {
        if let Some(f) = lock(&self.caches.folders).get(dir) {
            return f.clone();
        }
        let manifest = dir.join("package.xml");
        let mut f = Folder::default();
        if manifest.is_file() {
            f.manifest = true;
            f.name = std::fs::read_to_string(&manifest)
                .ok()
                .and_then(|t| package_name(&t));
        }
        let f = Arc::new(f);
        lock(&self.caches.folders).insert(dir.to_path_buf(), f.clone());
        f
    }

    /// `std::fs::canonicalize(dir)`, or `dir` when that fails, remembered.
    /// A plain absolute path whose last component is no symbolic link is
    /// its parent's canonical form joined with that name: one `lstat`, not
    /// a `readlink` for every component of it.
    fn canonical(&self, dir: &Path) -> PathBuf {
        if let Some(c) = lock(&self.caches.canonical).get(dir) {
            return c.clone();
        }
        let plain = dir.is_absolute()
            && dir.components().collect::<PathBuf>().as_os_str() == dir.as_os_str()
            && dir.components().all(|c| {
                matches!(
                    c,
                    std::path::Component::RootDir | std::path::Component::Normal(_)
                )
            });
        let c = match (plain, dir.parent(), dir.file_name()) {
            (true, Some(parent), Some(name))
                if std::fs::symlink_metadata(dir).is_ok_and(|m| !m.file_type().is_symlink()) =>
            {
                self.canonical(parent).join(name)
            }
            _ => std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf()),
        };
        lock(&self.caches.canonical).insert(dir.to_path_buf(), c.clone());
        c
    }
}

/// The sub-folders of `dir`, sorted, hidden ones left out.
fn subdirs(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut subdirs: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .filter(|e| e.file_type().map(|t| t.is_dir()).unwrap_or(false))
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| !n.starts_with('.'))
        })
        .collect();
    subdirs.sort();
    subdirs
}

fn split_path_list(value: &str) -> Vec<PathBuf> {
    value
        .split(':')
        .filter(|s| !s.is_empty())
        .map(PathBuf::from)
        .collect()
}

/// The `<name>` of a package.xml, found without a full XML parse.
pub(crate) fn package_name(text: &str) -> Option<String> {
    let start = text.find("<name>")? + "<name>".len();
    let end = text.get(start..)?.find("</name>")? + start;
    let name = text.get(start..end)?.trim();
    (!name.is_empty()).then(|| name.to_string())
}

/// A URI path with its `%XX` escapes decoded into bytes (a `%` not
/// followed by two hex digits stays as it is).
fn percent_decode(path: &str) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    let b = path.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while let Some(&c) = b.get(i) {
        let hex = |k: usize| b.get(k).and_then(|&h| (h as char).to_digit(16));
        match (c, hex(i + 1), hex(i + 2)) {
            (b'%', Some(hi), Some(lo)) => {
                out.push(u8::try_from(hi * 16 + lo).unwrap_or(b'%'));
                i += 3;
            }
            _ => {
                out.push(c);
                i += 1;
            }
        }
    }
    PathBuf::from(std::ffi::OsString::from_vec(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("capstan-resolve-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn make_pkg(dir: &Path, name: &str) {
        std::fs::create_dir_all(dir).unwrap();
        std::fs::write(
            dir.join("package.xml"),
            format!("<package format=\"3\">\n  <name>{name}</name>\n</package>\n"),
        )
        .unwrap();
    }

    #[test]
    fn explicit_mapping_wins() {
        let mut r = PackageResolver::new();
        r.add_package("foo", "/opt/foo");
        assert_eq!(
            r.resolve_uri("package://foo/meshes/a.stl", None).unwrap(),
            PathBuf::from("/opt/foo/meshes/a.stl")
        );
    }

    #[test]
    fn upward_search_finds_sibling_package() {
        let root = tmp("up");
        make_pkg(&root.join("desc"), "my_description");
        make_pkg(&root.join("example_1"), "example_1");
        std::fs::create_dir_all(root.join("example_1/urdf")).unwrap();
        let r = PackageResolver::new();
        let got = r
            .find_package("my_description", Some(&root.join("example_1/urdf")))
            .unwrap();
        assert_eq!(got, std::fs::canonicalize(root.join("desc")).unwrap());
        assert!(matches!(
            r.find_package("nope", Some(&root.join("example_1/urdf"))),
            Err(ResolveError::UnknownPackage { .. })
        ));
    }

    #[test]
    fn a_clone_shares_what_was_found_on_the_disk() {
        // The expansion's pass and the thread reading ahead for it each
        // hold a clone: a folder one of them read is not read again.
        let root = tmp("shared");
        make_pkg(&root.join("desc"), "shared_description");
        std::fs::create_dir_all(root.join("desc/urdf")).unwrap();
        let original = PackageResolver::new();
        let from = root.join("desc/urdf");
        let found = original
            .clone()
            .find_package("shared_description", Some(&from));
        let want = std::fs::canonicalize(root.join("desc")).unwrap();
        assert_eq!(found.unwrap(), want);
        // Gone from the disk now: only what the clone found can answer.
        std::fs::remove_dir_all(&root).unwrap();
        let again = original.find_package("shared_description", Some(&from));
        assert_eq!(again.unwrap(), want);
        // A new resolver reads the disk.
        assert!(
            PackageResolver::new()
                .find_package("shared_description", Some(&from))
                .is_err()
        );
    }

    #[test]
    fn ros_package_path_and_ament() {
        let root = tmp("env");
        make_pkg(&root.join("src/a/b"), "deep_pkg");
        std::fs::create_dir_all(root.join("install/share/ament_pkg")).unwrap();
        let mut r = PackageResolver::new();
        r.set_ros_package_path(&root.join("src").to_string_lossy());
        r.set_ament_prefix_path(&format!("/nonexistent:{}", root.join("install").display()));
        assert_eq!(
            r.find_package("deep_pkg", None).unwrap(),
            root.join("src/a/b")
        );
        assert_eq!(
            r.find_package("ament_pkg", None).unwrap(),
            root.join("install/share/ament_pkg")
        );
    }

    #[test]
    fn folder_name_when_no_package_xml_names_it() {
        // the pip install of example-robot-data: share/example-robot-data/
        // holds a package.xml naming example_robot_descriptions
        let root = tmp("folder");
        let share = root.join("share/example-robot-data");
        make_pkg(&share, "example_robot_descriptions");
        let urdf_dir = share.join("robots/ur_description/urdf");
        std::fs::create_dir_all(&urdf_dir).unwrap();
        let r = PackageResolver::new();
        let canon = std::fs::canonicalize(&share).unwrap();
        assert_eq!(
            r.find_package("example-robot-data", Some(&urdf_dir))
                .unwrap(),
            canon
        );
        assert_eq!(
            r.find_package("example_robot_descriptions", Some(&urdf_dir))
                .unwrap(),
            canon
        );
        // a package.xml that names the package wins over a folder so named,
        // even one nearer to the file (a fresh resolver: scans are cached)
        make_pkg(&urdf_dir.join("pkg_a"), "other");
        make_pkg(&root.join("elsewhere"), "pkg_a");
        let r = PackageResolver::new();
        assert_eq!(
            r.find_package("pkg_a", Some(&urdf_dir)).unwrap(),
            std::fs::canonicalize(root.join("elsewhere")).unwrap()
        );
        // a folder without package.xml is not a package
        std::fs::create_dir_all(root.join("share/bare")).unwrap();
        assert!(r.find_package("bare", Some(&urdf_dir)).is_err());
    }

    #[test]
    fn empty_authority_is_read_and_flagged() {
        let mut r = PackageResolver::new();
        r.add_package("talos_data", "/opt/talos");
        let got = r
            .resolve("package:///talos_data/meshes/a.stl", None)
            .unwrap();
        assert_eq!(got.path, PathBuf::from("/opt/talos/meshes/a.stl"));
        assert!(got.empty_authority);
        let plain = r
            .resolve("package://talos_data/meshes/a.stl", None)
            .unwrap();
        assert_eq!(plain.path, got.path);
        assert!(!plain.empty_authority);
        assert!(r.resolve("package:///", None).is_err());
        assert!(r.resolve("package:////a.stl", None).is_err());
        // the strict form still refuses it
        assert!(r.resolve_uri("package:///talos_data/a.stl", None).is_err());
    }

    #[test]
    fn relative_and_bad_uris() {
        let r = PackageResolver::new();
        assert_eq!(
            r.resolve_uri("meshes/a.stl", Some(Path::new("/x/urdf")))
                .unwrap(),
            PathBuf::from("/x/urdf/meshes/a.stl")
        );
        assert!(r.resolve_uri("http://example/a.stl", None).is_err());
        assert!(r.resolve_uri("package:///a.stl", None).is_err());
    }

    /// Issue 17.15: a `file://` URI is percent-decoded (bytes too, so a
    /// name that is not UTF-8 can be named), `localhost` is no host.
    #[test]
    fn file_uris_are_percent_decoded() {
        use std::os::unix::ffi::OsStrExt;
        let r = PackageResolver::new();
        let got = |u: &str| r.resolve_uri(u, None).unwrap();
        assert_eq!(
            got("file:///m/a%20b%2Fc.stl"),
            PathBuf::from("/m/a b/c.stl")
        );
        assert_eq!(
            got("file://localhost/m/x%41.stl"),
            PathBuf::from("/m/xA.stl")
        );
        assert_eq!(got("file:///m/100%.stl"), PathBuf::from("/m/100%.stl"));
        assert_eq!(got("file:///m/%zz%4"), PathBuf::from("/m/%zz%4"));
        assert_eq!(
            got("file:///m/%E9.stl").as_os_str().as_bytes(),
            b"/m/\xe9.stl"
        );
    }
}

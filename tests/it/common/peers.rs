//! Finding the peer tools (check_urdf, xmllint, the Python venv with MuJoCo
//! and the reference xacro, ../shared) from integration tests.
//!
//! Use from a module of the test binary with `use crate::common;` and
//! `use common::peers::*;`.
//! A test that needs a peer does
//!
//! ```ignore
//! let Some(py) = require_peer("python with mujoco", python()) else { return };
//! ```
//!
//! With `CAPSTAN_REQUIRE_PEERS=1` (as CI sets it) a missing peer panics;
//! otherwise the test prints `skipping: … not available` and returns early.
//! `scripts/setup-peers.sh` installs everything found here.
#![allow(dead_code)]

use std::env;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The crate root (where Cargo.toml is).
pub fn repo_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn env_path(var: &str) -> Option<PathBuf> {
    env::var_os(var)
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
}

/// The peer venv's Python: `$CAPSTAN_PYTHON` if set (and present), else
/// `<repo>/.venv/bin/python` if it exists and can import mujoco.
pub fn python() -> Option<PathBuf> {
    if let Some(p) = env_path("CAPSTAN_PYTHON") {
        return p.is_file().then_some(p);
    }
    let p = repo_dir().join(".venv").join("bin").join("python");
    if !p.is_file() {
        return None;
    }
    let ok = Command::new(&p)
        .args(["-c", "import mujoco"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    ok.then_some(p)
}

fn is_executable(p: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    p.metadata()
        .map(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
        .unwrap_or(false)
}

/// An executable called `name` on `PATH` (check_urdf, urdf_to_graphiz, xmllint, …).
pub fn tool(name: &str) -> Option<PathBuf> {
    let path = env::var_os("PATH")?;
    env::split_paths(&path)
        .map(|dir| dir.join(name))
        .find(|p| is_executable(p))
}

/// A headless-capable Chromium: `$CAPSTAN_CHROMIUM` if set (and present),
/// else `chromium` (Debian's package) or `chromium-browser` on `PATH`.
pub fn chromium() -> Option<PathBuf> {
    if let Some(p) = env_path("CAPSTAN_CHROMIUM") {
        return is_executable(&p).then_some(p);
    }
    tool("chromium").or_else(|| tool("chromium-browser"))
}

/// The peer venv's Python if it can also `import PIL` (Pillow, for PNG checks).
pub fn python_with_pillow() -> Option<PathBuf> {
    let p = python()?;
    let ok = Command::new(&p)
        .args(["-c", "import PIL"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    ok.then_some(p)
}

/// The shared folder (spec, reference docs, corpus): `$CAPSTAN_SHARED`, else
/// `<repo>/../shared` if it exists.
pub fn shared_dir() -> Option<PathBuf> {
    if let Some(p) = env_path("CAPSTAN_SHARED") {
        return p.is_dir().then_some(p);
    }
    let p = repo_dir().join("..").join("shared");
    p.is_dir().then(|| p.canonicalize().unwrap_or(p))
}

/// A script in `tools/peers/` (erd_urdfs.py, urdfdom_tree.py, mujoco_load.py, xacro.py).
pub fn peer_script(name: &str) -> PathBuf {
    repo_dir().join("tools").join("peers").join(name)
}

/// Whether missing peers are errors (`CAPSTAN_REQUIRE_PEERS=1`).
pub fn peers_required() -> bool {
    env::var("CAPSTAN_REQUIRE_PEERS").is_ok_and(|v| v == "1")
}

/// Pass a found peer through; for a missing one panic when peers are
/// required, else print `skipping: WHAT not available` and return None.
#[track_caller]
pub fn require_peer<T>(what: &str, found: Option<T>) -> Option<T> {
    require_peer_with(what, found, peers_required())
}

/// [`require_peer`] with the "required" decision made by the caller.
#[track_caller]
pub fn require_peer_with<T>(what: &str, found: Option<T>, required: bool) -> Option<T> {
    match found {
        Some(v) => Some(v),
        None if required => panic!(
            "peer {what} required but missing (CAPSTAN_REQUIRE_PEERS=1; run scripts/setup-peers.sh)"
        ),
        None => {
            eprintln!("skipping: {what} not available");
            None
        }
    }
}

/// A fresh empty scratch folder under target/ for one test.
pub fn scratch_dir(test: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("peers")
        .join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch dir");
    dir
}

/// Run a program to completion with no stdin, panicking only if it cannot start.
pub fn run<I, S>(program: &Path, args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    Command::new(program)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", program.display()))
}

/// Describe a finished process for assertion messages.
pub fn describe(out: &Output) -> String {
    format!(
        "status {}\n--- stdout\n{}\n--- stderr\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

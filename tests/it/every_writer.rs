//! Issue 17, "Done when": one test runs every writer (each command and
//! output format that writes a file: `convert --to mjcf|urdf|yaml|json`,
//! `analyze --format text|json|yaml|html`, `graph --format dot|svg`,
//! `expand`, each with `-o`, and `convert --to urdf --in-place`) against each
//! hostile target: a symbolic link planted at the target, the devices
//! `/dev/full` and `/dev/null` themselves, a FIFO and a read-only folder.
//! `lint` writes only to stdout, which is checked on the same devices.

use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn bin() -> String {
    std::env::var("CAPSTAN_TEST_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_capstan").into())
}

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("every_writer")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::set_permissions(&d, std::fs::Permissions::from_mode(0o755)).unwrap();
    d
}

/// Every `-o` writer, reading `input` and writing `out`.
fn writers(input: &Path, out: &Path) -> Vec<Vec<String>> {
    let (i, o) = (input.to_str().unwrap(), out.to_str().unwrap());
    let mut all: Vec<Vec<&str>> = Vec::new();
    for to in ["mjcf", "urdf", "yaml", "json"] {
        all.push(vec!["convert", i, "--to", to, "-o", o]);
    }
    for f in ["text", "json", "yaml", "html"] {
        all.push(vec!["analyze", i, "--format", f, "-o", o]);
    }
    for f in ["dot", "svg"] {
        all.push(vec!["graph", i, "--format", f, "-o", o]);
    }
    all.push(vec!["expand", i, "-o", o]);
    all.into_iter()
        .map(|a| a.into_iter().map(String::from).collect())
        .collect()
}

fn in_place(input: &Path) -> Vec<String> {
    [
        "convert",
        input.to_str().unwrap(),
        "--to",
        "urdf",
        "--in-place",
    ]
    .map(String::from)
    .to_vec()
}

/// Runs capstan; as root, `nobody` runs it when `as_nobody` (so that a
/// folder's mode holds).
fn run(args: &[String], as_nobody: bool) -> Output {
    let mut c = Command::new(bin());
    c.args(args).stdin(Stdio::null());
    // SAFETY: geteuid has no preconditions.
    if as_nobody && unsafe { libc::geteuid() } == 0 {
        c.uid(65534).gid(65534);
    }
    c.output().unwrap()
}

fn finger(dir: &Path, name: &str) -> PathBuf {
    let input = dir.join(name);
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tsai-lee-finger.urdf"),
        &input,
    )
    .unwrap();
    std::fs::set_permissions(&input, std::fs::Permissions::from_mode(0o644)).unwrap();
    input
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn file_type(p: &Path) -> std::fs::FileType {
    std::fs::symlink_metadata(p).unwrap().file_type()
}

/// The device numbers of a character device.
fn rdev(p: &Path) -> u64 {
    let m = std::fs::symlink_metadata(p).unwrap();
    assert!(
        m.file_type().is_char_device(),
        "{} is no longer a device",
        p.display()
    );
    m.rdev()
}

/// Names of temporary files left in `dir`.
fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp") || n.starts_with(".tmp"))
        .collect()
}

#[test]
fn every_writer_on_every_hostile_target() {
    let dir = scratch("all");
    let input = finger(&dir, "finger.urdf");
    let (null, full) = (Path::new("/dev/null"), Path::new("/dev/full"));
    let (null_dev, full_dev) = (rdev(null), rdev(full));
    let victim = dir.join("victim.txt");
    let link = dir.join("link.out");
    std::os::unix::fs::symlink("victim.txt", &link).unwrap();
    let fifo = dir.join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    let ro_out = ro.join("out");
    std::fs::write(&ro_out, "OLD").unwrap();
    std::fs::set_permissions(&ro_out, std::fs::Permissions::from_mode(0o666)).unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();

    let count = writers(&input, null).len();
    for k in 0..count {
        let at = |out: &Path| writers(&input, out).swap_remove(k);

        // a link planted at the target: the file it names is written, the
        // link stays, nothing is left beside it
        std::fs::write(&victim, "OLD").unwrap();
        let args = at(&link);
        let o = run(&args, false);
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert!(
            file_type(&link).is_symlink(),
            "{args:?}: the link was replaced"
        );
        let written = std::fs::read(&victim).unwrap();
        assert!(!written.is_empty() && written != b"OLD", "{args:?}");
        assert_eq!(leftovers(&dir), Vec::<String>::new(), "{args:?}");

        // /dev/full: written directly, so the write fails with the OS's words
        let args = at(full);
        let o = run(&args, false);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {o:?}");
        assert!(
            stderr(&o).contains("No space left on device"),
            "{args:?}: {}",
            stderr(&o)
        );
        assert_eq!(rdev(full), full_dev, "{args:?}");

        // /dev/null: written directly, never replaced by a regular file
        let args = at(null);
        let o = run(&args, false);
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert_eq!(rdev(null), null_dev, "{args:?}: /dev/null was replaced");

        // a FIFO: written directly (a reader gets the output), stays a FIFO
        let args = at(&fifo);
        let path = fifo.clone();
        let reader = std::thread::spawn(move || std::fs::read(path).unwrap());
        let o = run(&args, false);
        let got = reader.join().unwrap();
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert!(!got.is_empty(), "{args:?}: nothing came through the FIFO");
        assert!(file_type(&fifo).is_fifo(), "{args:?}");

        // a read-only folder: the run fails, the old file stays whole
        let args = at(&ro_out);
        let o = run(&args, true);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {o:?}");
        assert!(
            stderr(&o).contains("cannot write"),
            "{args:?}: {}",
            stderr(&o)
        );
        assert_eq!(std::fs::read_to_string(&ro_out).unwrap(), "OLD", "{args:?}");
        assert_eq!(leftovers(&ro), Vec::<String>::new(), "{args:?}");
    }
    assert_eq!(leftovers(&dir), Vec::<String>::new());
}

/// `--in-place` writes the file itself: through a link to it (the link
/// stays), never into a read-only folder (the file stays whole), and a
/// device or FIFO given as the file is refused as an input without
/// blocking or being replaced.
#[test]
fn in_place_on_every_hostile_target() {
    let dir = scratch("in_place");
    let real = finger(&dir, "real.urdf");
    let link = dir.join("link.urdf");
    std::os::unix::fs::symlink("real.urdf", &link).unwrap();
    let o = run(&in_place(&link), false);
    assert!(o.status.success(), "{o:?}");
    assert!(file_type(&link).is_symlink());
    assert!(
        std::fs::read_to_string(&real)
            .unwrap()
            .contains("<ros2_control")
    );
    assert_eq!(leftovers(&dir), Vec::<String>::new());

    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    let locked = finger(&ro, "locked.urdf");
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o666)).unwrap();
    let before = std::fs::read(&locked).unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    let o = run(&in_place(&locked), true);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&locked).unwrap(), before);
    assert_eq!(leftovers(&ro), Vec::<String>::new());

    let fifo = dir.join("fifo.urdf");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let null = Path::new("/dev/null");
    let null_dev = rdev(null);
    for (target, what) in [(null, "a character device"), (fifo.as_path(), "a FIFO")] {
        let start = std::time::Instant::now();
        let o = run(&in_place(target), false);
        assert_eq!(o.status.code(), Some(2), "{target:?}: {o:?}");
        assert!(stderr(&o).contains(what), "{target:?}: {}", stderr(&o));
        assert!(start.elapsed().as_secs() < 10, "{target:?} blocked");
    }
    assert_eq!(rdev(null), null_dev);
    assert!(file_type(&fifo).is_fifo());
}

/// `lint` writes its report to stdout only: onto `/dev/full` it fails with
/// the OS's words (exit 2), onto `/dev/null` it keeps its verdict.
#[test]
fn lint_reports_on_devices() {
    let dir = scratch("lint");
    let input = finger(&dir, "finger.urdf");
    for format in ["human", "json", "sarif", "github", "junit"] {
        let args = ["lint", input.to_str().unwrap(), "--format", format];
        let piped = Command::new(bin()).args(args).output().unwrap();
        if piped.stdout.is_empty() {
            // (GitHub commands for a clean file: nothing to write)
            continue;
        }
        let o = Command::new(bin())
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{format}: {o:?}");
        assert!(
            stderr(&o).contains("No space left on device"),
            "{format}: {o:?}"
        );
        let o = Command::new(bin())
            .args(args)
            .stdout(std::fs::File::create("/dev/null").unwrap())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), piped.status.code(), "{format}: {o:?}");
    }
}

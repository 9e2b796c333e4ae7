//! Output is never half-written: every write goes to a temporary file
//! beside the target and is renamed into place, so a process killed while
//! writing leaves the old file whole; the input is refused as output unless
//! `--in-place`, and `--in-place` twice changes nothing.

use crate::testgen;

use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The binary under test; `CAPSTAN_TEST_BIN` points these tests at another
/// build (the baseline, to see them fail before a fix).
fn bin() -> String {
    std::env::var("CAPSTAN_TEST_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_capstan").into())
}

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("safe_output")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn capstan(args: &[&str]) -> std::process::Output {
    Command::new(bin())
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

/// Starts `args`, waits until its temporary output file appears in `dir`
/// (the write has begun), then kills it with SIGKILL. True when it was
/// killed while writing, false when it finished first.
fn kill_while_writing(args: &[String], dir: &Path) -> bool {
    let mut child = Command::new(bin())
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let tmp_prefix = ".";
    let tmp_suffix = ".tmp";
    let start = Instant::now();
    loop {
        if let Ok(Some(_)) = child.try_wait() {
            return false;
        }
        let writing = std::fs::read_dir(dir).unwrap().any(|e| {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            n.starts_with(tmp_prefix) && n.ends_with(tmp_suffix)
        });
        if writing {
            child.kill().unwrap();
            let status = child.wait().unwrap();
            return status.code().is_none();
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no temporary file appeared"
        );
        std::thread::sleep(Duration::from_micros(200));
    }
}

fn remove_tmp_files(dir: &Path) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "tmp") {
            std::fs::remove_file(p).unwrap();
        }
    }
}

#[test]
fn killing_convert_mid_write_leaves_the_old_output() {
    let dir = scratch("kill_mjcf");
    let input = dir.join("chain.urdf");
    std::fs::write(
        &input,
        testgen::robot::urdf(&testgen::robot::Options::wide(20_000, 4)),
    )
    .unwrap();
    let out = dir.join("chain.xml");
    let args: Vec<String> = [
        "convert",
        input.to_str().unwrap(),
        "--to",
        "mjcf",
        "-o",
        out.to_str().unwrap(),
    ]
    .map(String::from)
    .to_vec();
    // The complete output, for comparison.
    assert!(Command::new(bin()).args(&args).status().unwrap().success());
    let complete = std::fs::read(&out).unwrap();
    assert!(complete.ends_with(b"</mujoco>\n"));
    let mut killed = 0;
    for _ in 0..8 {
        std::fs::write(&out, "OLD").unwrap();
        if kill_while_writing(&args, &dir) {
            killed += 1;
            assert_eq!(
                std::fs::read(&out).unwrap(),
                b"OLD",
                "killed while writing: the old file must be whole"
            );
        } else {
            assert_eq!(std::fs::read(&out).unwrap(), complete);
        }
        remove_tmp_files(&dir);
    }
    eprintln!("killed while writing: {killed} of 8");
    assert!(killed > 0, "no run was killed while writing");
}

#[test]
fn killing_an_in_place_rewrite_leaves_the_input() {
    let dir = scratch("kill_in_place");
    let input = dir.join("tendons.urdf");
    let original =
        testgen::robot::mechanism_urdf(&testgen::mechanism::chain(150), "tendon_chain_150");
    let args: Vec<String> = [
        "convert",
        input.to_str().unwrap(),
        "--to",
        "urdf",
        "--in-place",
    ]
    .map(String::from)
    .to_vec();
    let mut killed = 0;
    for _ in 0..8 {
        std::fs::write(&input, &original).unwrap();
        if kill_while_writing(&args, &dir) {
            killed += 1;
            assert_eq!(std::fs::read_to_string(&input).unwrap(), original);
        } else {
            let now = std::fs::read_to_string(&input).unwrap();
            assert!(now.contains("<ros2_control"), "finished: converted whole");
        }
        remove_tmp_files(&dir);
    }
    eprintln!("killed while writing: {killed} of 8");
    assert!(killed > 0, "no run was killed while writing");
}

#[test]
fn the_input_is_refused_as_output_unless_in_place() {
    let dir = scratch("refuse");
    let input = dir.join("finger.urdf");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tsai-lee-finger.urdf"),
        &input,
    )
    .unwrap();
    let before = std::fs::read(&input).unwrap();
    let i = input.to_str().unwrap();
    for (to, code) in [("urdf", "C004"), ("mjcf", "M0"), ("yaml", "C004")] {
        let o = capstan(&["convert", i, "--to", to, "-o", i]);
        assert_eq!(o.status.code(), Some(2), "--to {to}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(code) && err.contains("refusing"), "{err}");
        assert_eq!(std::fs::read(&input).unwrap(), before);
    }
    let o = capstan(&["convert", i, "--to", "urdf", "-o", i]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--in-place"));
    for args in [
        vec!["convert", i, "--to", "mjcf", "--in-place"],
        vec!["convert", i, "--to", "urdf", "--in-place", "-o", "x.urdf"],
        vec!["analyze", i, "--format", "json", "-o", i],
        vec!["graph", i, "-o", i],
        vec!["expand", i, "-o", i],
    ] {
        let o = capstan(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(std::fs::read(&input).unwrap(), before, "{args:?}");
    }
}

#[test]
fn in_place_rewrites_once_and_then_changes_nothing() {
    let dir = scratch("in_place");
    for name in [
        "tsai-lee-finger.urdf",
        "tsai-lee-example1.urdf",
        "tsai-lee-example3.urdf",
        "tsai-lee-fig4.urdf",
    ] {
        for ros in ["1", "2"] {
            let src = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("examples")
                .join(name);
            let input = dir.join(name);
            std::fs::copy(&src, &input).unwrap();
            let i = input.to_str().unwrap();
            let expected = capstan(&[
                "convert",
                src.to_str().unwrap(),
                "--to",
                "urdf",
                "--ros",
                ros,
            ]);
            assert!(expected.status.success(), "{name}");
            let first = capstan(&["convert", i, "--to", "urdf", "--ros", ros, "--in-place"]);
            assert!(first.status.success(), "{name}: {first:?}");
            assert!(first.stdout.is_empty());
            let once = std::fs::read(&input).unwrap();
            assert_eq!(once, expected.stdout, "{name} ros {ros}: same as stdout");
            let second = capstan(&["convert", i, "--to", "urdf", "--ros", ros, "--in-place"]);
            assert!(second.status.success(), "{name}: {second:?}");
            assert_eq!(
                std::fs::read(&input).unwrap(),
                once,
                "{name} ros {ros}: a second --in-place must change nothing"
            );
        }
    }
}

#[test]
fn output_over_a_folder_fails_and_keeps_it() {
    let dir = scratch("folder");
    let target = dir.join("out.xml");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("keep"), "K").unwrap();
    let o = capstan(&[
        "convert",
        "examples/tsai-lee-finger.urdf",
        "--to",
        "mjcf",
        "-o",
        target.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(target.join("keep")).unwrap(), "K");
    let tmp: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        })
        .collect();
    assert!(tmp.is_empty());
}

#[test]
fn dash_writes_to_stdout() {
    let a = capstan(&[
        "convert",
        "examples/tsai-lee-finger.urdf",
        "--to",
        "mjcf",
        "-o",
        "-",
    ]);
    let b = capstan(&["convert", "examples/tsai-lee-finger.urdf", "--to", "mjcf"]);
    assert!(a.status.success());
    assert!(String::from_utf8_lossy(&a.stdout).contains("<mujoco model="));
    assert_eq!(a.stdout, b.stdout);
    assert!(!Path::new(env!("CARGO_MANIFEST_DIR")).join("-").exists());
}

// ---- hostile targets (issue 17, items 1–4) --------------------------------

/// Every command that writes with `-o`, reading `input` and writing `out`.
fn writers(input: &str, out: &str) -> Vec<Vec<String>> {
    let mut all: Vec<Vec<&str>> = Vec::new();
    for to in ["mjcf", "urdf", "yaml", "json"] {
        all.push(vec!["convert", input, "--to", to, "-o", out]);
    }
    for f in ["text", "json", "yaml", "html"] {
        all.push(vec!["analyze", input, "--format", f, "-o", out]);
    }
    for f in ["dot", "svg"] {
        all.push(vec!["graph", input, "--format", f, "-o", out]);
    }
    all.push(vec!["expand", input, "-o", out]);
    all.into_iter()
        .map(|a| a.into_iter().map(String::from).collect())
        .collect()
}

fn finger(dir: &Path) -> PathBuf {
    let input = dir.join("finger.urdf");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tsai-lee-finger.urdf"),
        &input,
    )
    .unwrap();
    input
}

fn run(args: &[String]) -> std::process::Output {
    Command::new(bin())
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn tmp_files(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect()
}

fn is_link(p: &Path) -> bool {
    std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_symlink())
}

fn mknod_char(path: &Path, major: u32, minor: u32) -> bool {
    Command::new("mknod")
        .arg(path)
        .args(["c", &major.to_string(), &minor.to_string()])
        .status()
        .is_ok_and(|s| s.success())
}

fn is_char_device(p: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_char_device())
}

/// A symbolic link planted at the temporary file's name is never written
/// through. The old name was `.NAME.PID.tmp`: the shell plants the link
/// for its own PID, then `exec`s capstan, which keeps that PID.
#[test]
fn a_link_planted_at_the_temporary_name_is_not_followed() {
    let dir = scratch("planted_tmp");
    let input = finger(&dir);
    let victim = dir.join("victim.txt");
    let out = dir.join("out.xml");
    for args in writers(input.to_str().unwrap(), out.to_str().unwrap()) {
        std::fs::write(&victim, "VICTIM").unwrap();
        let _ = std::fs::remove_file(&out);
        let script = "ln -s \"$1\" \"$2/.out.xml.$$.tmp\" && shift 2 && exec \"$0\" \"$@\"";
        let o = Command::new("sh")
            .arg("-c")
            .arg(script)
            .arg(bin())
            .arg(&victim)
            .arg(&dir)
            .args(&args)
            .output()
            .unwrap();
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert_eq!(
            std::fs::read_to_string(&victim).unwrap(),
            "VICTIM",
            "{args:?}"
        );
        assert!(
            !is_link(&out),
            "{args:?}: the output is a file, not the planted link"
        );
        assert!(std::fs::metadata(&out).unwrap().len() > 0, "{args:?}");
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if is_link(&p) {
                std::fs::remove_file(p).unwrap();
            }
        }
        assert_eq!(tmp_files(&dir), Vec::<String>::new(), "{args:?}");
    }
}

/// `-o` naming a symbolic link writes the file it points at; the link stays.
#[test]
fn output_through_a_link_replaces_the_file_it_names() {
    let dir = scratch("link_out");
    let input = finger(&dir);
    let real = dir.join("real.out");
    let link = dir.join("link.out");
    std::os::unix::fs::symlink("real.out", &link).unwrap();
    for args in writers(input.to_str().unwrap(), link.to_str().unwrap()) {
        std::fs::write(&real, "OLD").unwrap();
        let o = run(&args);
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert!(is_link(&link), "{args:?}: the link must stay a link");
        assert_ne!(std::fs::read(&real).unwrap(), b"OLD", "{args:?}");
    }
    // a link to nothing is refused, and nothing is created
    let dangling = dir.join("dangling.out");
    std::os::unix::fs::symlink("nowhere/x.out", &dangling).unwrap();
    let o = run(&writers(input.to_str().unwrap(), dangling.to_str().unwrap())[0]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("does not exist"));
    assert!(!dir.join("nowhere").exists());
}

/// Devices, FIFOs and `/dev/stdout`-style links are written directly and
/// stay what they are; a device that fails the write fails the run.
#[test]
fn every_writer_writes_devices_and_fifos_directly() {
    let dir = scratch("devices");
    let input = finger(&dir);
    let i = input.to_str().unwrap();
    let null = dir.join("null");
    let full = dir.join("full");
    assert!(
        mknod_char(&null, 1, 3) && mknod_char(&full, 1, 7),
        "mknod (run as root)"
    );
    let stdout = dir.join("stdout");
    std::os::unix::fs::symlink("/proc/self/fd/1", &stdout).unwrap();
    let fifo = dir.join("fifo");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    for (k, args) in writers(i, null.to_str().unwrap()).into_iter().enumerate() {
        let o = run(&args);
        assert!(o.status.success(), "{args:?}: {o:?}");
        assert!(is_char_device(&null), "{args:?}: the device was replaced");

        let full_args = writers(i, full.to_str().unwrap()).swap_remove(k);
        let o = run(&full_args);
        assert_eq!(o.status.code(), Some(2), "{full_args:?}: {o:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains("No space left on device"),
            "{full_args:?}: {err}"
        );
        assert!(is_char_device(&full));

        let out_args = writers(i, stdout.to_str().unwrap()).swap_remove(k);
        let o = run(&out_args);
        assert!(o.status.success(), "{out_args:?}: {o:?}");
        assert!(!o.stdout.is_empty(), "{out_args:?}: written to stdout");
        assert!(is_link(&stdout));

        let fifo_args = writers(i, fifo.to_str().unwrap()).swap_remove(k);
        let path = fifo.clone();
        let reader = std::thread::spawn(move || std::fs::read(path).unwrap());
        let o = run(&fifo_args);
        let got = reader.join().unwrap();
        assert!(o.status.success(), "{fifo_args:?}: {o:?}");
        assert!(!got.is_empty(), "{fifo_args:?}: read from the FIFO");
        assert!(
            std::fs::symlink_metadata(&fifo)
                .unwrap()
                .file_type()
                .is_fifo()
        );
        assert_eq!(tmp_files(&dir), Vec::<String>::new(), "{args:?}");
    }
}

/// A folder the writer may not write into fails the run (exit 2), keeps the
/// old file and leaves no temporary file. As root the run is made as
/// `nobody`, for whom the folder's mode holds.
#[test]
fn every_writer_fails_cleanly_in_a_read_only_folder() {
    use std::os::unix::fs::PermissionsExt;
    use std::os::unix::process::CommandExt;
    let dir = scratch("read_only");
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
    let input = finger(&dir);
    std::fs::set_permissions(&input, std::fs::Permissions::from_mode(0o644)).unwrap();
    let ro = dir.join("ro");
    std::fs::create_dir(&ro).unwrap();
    let out = ro.join("out.xml");
    std::fs::write(&out, "OLD").unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    // SAFETY: geteuid has no preconditions.
    let root = unsafe { libc::geteuid() } == 0;
    let i = input.to_str().unwrap();
    for args in writers(i, out.to_str().unwrap())
        .into_iter()
        .chain(writers(i, "/proc/capstan-out.xml"))
    {
        let mut c = Command::new(bin());
        c.args(&args).stdin(Stdio::null());
        if root {
            c.uid(65534).gid(65534);
        }
        let o = c.output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {o:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("cannot write"),
            "{o:?}"
        );
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "OLD");
        assert_eq!(tmp_files(&ro), Vec::<String>::new());
    }
}

/// A file the run read — an include, a `load_yaml` file, a mesh, another
/// name (hard or symbolic link) of the input — is never an output.
#[test]
fn files_the_run_read_are_refused_as_output() {
    let dir = scratch("read_files");
    let input = finger(&dir);
    let body = std::fs::read_to_string(&input).unwrap();
    let start = body.find("<robot").unwrap();
    let inner_start = start + body[start..].find('>').unwrap() + 1;
    let inner_end = body.rfind("</robot>").unwrap();
    let root_tag = &body[start..inner_start];
    let with_ns = root_tag.replacen(
        "<robot",
        "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"",
        1,
    );
    std::fs::write(
        dir.join("inc.xacro"),
        format!("{with_ns}{}</robot>", &body[inner_start..inner_end]),
    )
    .unwrap();
    std::fs::write(dir.join("p.yaml"), "k: 1\n").unwrap();
    let main = dir.join("main.xacro");
    std::fs::write(
        &main,
        format!(
            "{with_ns}<xacro:include filename=\"inc.xacro\"/><material name=\"m${{xacro.load_yaml('p.yaml')['k']}}\"><color rgba=\"1 1 1 1\"/></material></robot>"
        ),
    )
    .unwrap();
    let m = main.to_str().unwrap();
    for read in ["inc.xacro", "p.yaml"] {
        let target = dir.join(read);
        let before = std::fs::read(&target).unwrap();
        for args in writers(m, target.to_str().unwrap()) {
            let o = run(&args);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {o:?}");
            let err = String::from_utf8_lossy(&o.stderr);
            assert!(err.contains("refusing to overwrite"), "{args:?}: {err}");
            assert_eq!(std::fs::read(&target).unwrap(), before, "{args:?}");
        }
    }
    // another name of the input
    let hard = dir.join("hard.urdf");
    std::fs::hard_link(&input, &hard).unwrap();
    let before = std::fs::read(&input).unwrap();
    for args in writers(input.to_str().unwrap(), hard.to_str().unwrap()) {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {o:?}");
        assert_eq!(std::fs::read(&input).unwrap(), before, "{args:?}");
    }
    // a mesh the MJCF refers to
    let mesh_robot = dir.join("mesh.urdf");
    std::fs::write(
        &mesh_robot,
        "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"part.obj\"/></geometry></visual></link></robot>",
    )
    .unwrap();
    std::fs::write(
        dir.join("part.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n",
    )
    .unwrap();
    let obj = dir.join("part.obj");
    let o = capstan(&[
        "convert",
        mesh_robot.to_str().unwrap(),
        "--to",
        "mjcf",
        "-o",
        obj.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(
        std::fs::read_to_string(&obj)
            .unwrap()
            .starts_with("v 0 0 0")
    );
}

/// `--in-place` refuses xacro, writes through a link to its target, and
/// keeps the file's mode and owner.
#[test]
fn in_place_refuses_xacro_follows_links_and_keeps_mode_and_owner() {
    use std::os::unix::fs::{MetadataExt, PermissionsExt};
    let dir = scratch("in_place_safe");
    let xacro = dir.join("r.urdf.xacro");
    let text = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:macro name=\"l\" params=\"n\"><link name=\"${n}\"/></xacro:macro><xacro:l n=\"a\"/></robot>\n";
    std::fs::write(&xacro, text).unwrap();
    let o = capstan(&[
        "convert",
        xacro.to_str().unwrap(),
        "--to",
        "urdf",
        "--in-place",
    ]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("C005"), "{o:?}");
    assert_eq!(std::fs::read_to_string(&xacro).unwrap(), text);

    let input = finger(&dir);
    std::fs::set_permissions(&input, std::fs::Permissions::from_mode(0o600)).unwrap();
    std::os::unix::fs::chown(&input, Some(1234), Some(2345)).unwrap();
    let link = dir.join("link.urdf");
    std::os::unix::fs::symlink("finger.urdf", &link).unwrap();
    let o = capstan(&[
        "convert",
        link.to_str().unwrap(),
        "--to",
        "urdf",
        "--in-place",
    ]);
    assert!(o.status.success(), "{o:?}");
    assert!(is_link(&link), "the link stays a link");
    assert!(
        std::fs::read_to_string(&input)
            .unwrap()
            .contains("<ros2_control")
    );
    let m = std::fs::metadata(&input).unwrap();
    assert_eq!(m.mode() & 0o7777, 0o600);
    assert_eq!((m.uid(), m.gid()), (1234, 2345));
}

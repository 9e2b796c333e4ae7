//! Issue 14 item 4: the content-hash cache of converted meshes in the mesh
//! folder (`emit::mjcf::cache`) and their parallel conversion. A second
//! `convert --to mjcf` converts and writes no mesh again and gives the same
//! bytes; a tampered or truncated cached OBJ, a changed source or a
//! tampered manifest is converted again; output is the same whatever the
//! threads did.

use capstan::driver::session::Session;
use capstan::emit::mjcf::{self, Inputs, Mjcf, Options};
use std::collections::BTreeMap;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::process::Command;

const MANIFEST: &str = ".capstan-mesh-cache";

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("capstan-mesh-cache-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch");
    d
}

/// A tetrahedron in COLLADA, its corner at `k` (so every file differs).
fn dae(k: usize) -> String {
    let s = 1.0 + k as f64 / 8.0;
    format!(
        r##"<COLLADA><library_geometries><geometry id="g"><mesh>
      <source id="p"><float_array count="12">0 0 0 {s} 0 0 0 {s} 0 0 0 {s}</float_array></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2 0 2 3 0 3 1 1 3 2</p></triangles>
      </mesh></geometry></library_geometries></COLLADA>"##
    )
}

fn ascii_stl() -> String {
    let facet = |a: &str, b: &str, c: &str| {
        format!(
            "facet normal 0 0 1\nouter loop\nvertex {a}\nvertex {b}\nvertex {c}\nendloop\nendfacet\n"
        )
    };
    let (o, x, y, z) = ("0 0 0", "1 0 0", "0 1 0", "0 0 1");
    format!(
        "solid s\n{}{}{}{}endsolid s\n",
        facet(o, x, y),
        facet(o, y, z),
        facet(o, z, x),
        facet(x, z, y)
    )
}

/// A robot of `n` links, each with a COLLADA visual of its own, and an
/// ASCII STL collision on the first; returns the URDF path.
fn robot(d: &Path, n: usize) -> PathBuf {
    std::fs::create_dir_all(d.join("meshes")).expect("dir");
    std::fs::write(d.join("meshes/part.stl"), ascii_stl()).expect("write");
    let mut urdf = String::from(r#"<robot name="m">"#);
    for k in 0..n {
        std::fs::write(d.join(format!("meshes/p{k}.dae")), dae(k)).expect("write");
        let collision = if k == 0 {
            r#"<collision><geometry><mesh filename="meshes/part.stl"/></geometry></collision>"#
        } else {
            ""
        };
        urdf += &format!(
            r#"<link name="l{k}"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>{collision}<visual><geometry><mesh filename="meshes/p{k}.dae"/></geometry></visual></link>"#
        );
        if k > 0 {
            urdf += &format!(
                r#"<joint name="j{k}" type="revolute"><parent link="l{}"/><child link="l{k}"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#,
                k - 1
            );
        }
    }
    urdf += "</robot>";
    let f = d.join("m.urdf");
    std::fs::write(&f, urdf).expect("write");
    f
}

fn convert_cli(urdf: &Path, out: &Path) -> Vec<u8> {
    let o = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["convert", "--to", "mjcf", "-o"])
        .arg(out)
        .arg(urdf)
        .output()
        .expect("run capstan");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read(out).expect("the MJCF")
}

/// The library's conversion into `mesh_dir`, its generated files written.
fn convert_lib(urdf: &Path, mesh_dir: &Path) -> Mjcf {
    let mut session = Session::default();
    let loaded = session.load_file(urdf);
    let analysis = session.analysis(&loaded);
    let lint = session.lint_with(&loaded, analysis.as_ref());
    let robot = loaded.robot.as_ref().expect("robot");
    let opts = Options {
        mesh_dir: Some(mesh_dir.to_path_buf()),
        ..Options::default()
    };
    let v = mjcf::validate(robot, &lint, &opts).expect("valid");
    let base = loaded
        .file
        .and_then(|f| session.sources.get(f))
        .and_then(|f| f.dir());
    let inputs = Inputs {
        resolver: &session.resolver,
        base_dir: base,
        fallback_name: "m",
        analysis: analysis.as_ref(),
        reader: &session.reader,
    };
    let m = mjcf::emit(&v, &inputs, &opts).expect("MJCF");
    for g in &m.generated {
        std::fs::create_dir_all(g.path.parent().unwrap()).unwrap();
        // Replace, as the CLI's atomic write does (a planted link is not
        // written through here; the CLI's policy on links is its own).
        let _ = std::fs::remove_file(&g.path);
        std::fs::write(&g.path, &g.bytes).unwrap();
    }
    m
}

/// Every file of a folder: bytes, inode and modification time.
fn snapshot(dir: &Path) -> BTreeMap<String, (Vec<u8>, u64, i64, i64)> {
    std::fs::read_dir(dir)
        .expect("mesh dir")
        .map(|e| {
            let e = e.unwrap();
            let m = std::fs::symlink_metadata(e.path()).unwrap();
            let bytes = std::fs::read(e.path()).unwrap_or_default();
            (
                e.file_name().to_string_lossy().into_owned(),
                (bytes, m.ino(), m.mtime(), m.mtime_nsec()),
            )
        })
        .collect()
}

#[test]
fn a_second_run_converts_and_writes_no_mesh_and_gives_the_same_bytes() {
    let d = scratch("second");
    let urdf = robot(&d, 6);
    let out = d.join("m.xml");
    let first = convert_cli(&urdf, &out);
    let meshes = d.join("m_meshes");
    let before = snapshot(&meshes);
    let objs = before.keys().filter(|n| n.ends_with(".obj")).count();
    assert_eq!(
        objs,
        7,
        "6 COLLADA and 1 ASCII STL converted: {:?}",
        before.keys()
    );
    assert!(before.contains_key(MANIFEST), "{:?}", before.keys());
    std::thread::sleep(std::time::Duration::from_millis(20));
    let second = convert_cli(&urdf, &out);
    assert_eq!(first, second, "the MJCF is byte-identical");
    let after = snapshot(&meshes);
    assert_eq!(
        before, after,
        "no mesh and no manifest rewritten (same bytes, inodes, mtimes)"
    );

    // The library says the same: nothing converted, everything cached.
    let m = convert_lib(&urdf, &meshes);
    assert_eq!((m.meshes_converted, m.meshes_cached), (0, 7));
    assert!(
        m.generated.is_empty(),
        "{:?}",
        m.generated.iter().map(|g| &g.path).collect::<Vec<_>>()
    );
    // And into an empty folder everything is converted, to the same bytes.
    let fresh = d.join("fresh");
    let m = convert_lib(&urdf, &fresh);
    assert_eq!((m.meshes_converted, m.meshes_cached), (7, 0));
    let a: Vec<_> = snapshot(&fresh)
        .into_iter()
        .map(|(n, f)| (n, f.0))
        .collect();
    let b: Vec<_> = after.into_iter().map(|(n, f)| (n, f.0)).collect();
    assert_eq!(a, b, "converted and cached meshes are the same bytes");
}

#[test]
fn tampered_truncated_or_replaced_cache_entries_are_converted_again() {
    let d = scratch("tamper");
    let urdf = robot(&d, 5);
    let meshes = d.join("meshes_out");
    let m = convert_lib(&urdf, &meshes);
    assert_eq!(m.meshes_converted, 6);
    let good = snapshot(&meshes);
    // p0: truncated; p1: one byte changed, same length; p2: replaced by a
    // link to a copy with the right bytes (never followed); p3: removed.
    let obj = |k: usize| meshes.join(format!("p{k}.obj"));
    let bytes = std::fs::read(obj(0)).unwrap();
    std::fs::write(obj(0), &bytes[..bytes.len() / 2]).unwrap();
    let mut b1 = std::fs::read(obj(1)).unwrap();
    let at = b1
        .iter()
        .rposition(|&c| c.is_ascii_digit() && c != b'9')
        .unwrap();
    b1[at] += 1;
    std::fs::write(obj(1), &b1).unwrap();
    let copy = d.join("copy.obj");
    std::fs::copy(obj(2), &copy).unwrap();
    std::fs::remove_file(obj(2)).unwrap();
    std::os::unix::fs::symlink(&copy, obj(2)).unwrap();
    std::fs::remove_file(obj(3)).unwrap();
    let m = convert_lib(&urdf, &meshes);
    assert_eq!(
        (m.meshes_converted, m.meshes_cached),
        (4, 2),
        "p0–p3 converted again"
    );
    let mut written: Vec<String> = m
        .generated
        .iter()
        .map(|g| g.path.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, ["p0.obj", "p1.obj", "p2.obj", "p3.obj"]);
    let now = snapshot(&meshes);
    for (name, (bytes, ..)) in &good {
        assert_eq!(&now[name].0, bytes, "{name} is whole again");
    }
}

#[test]
fn a_changed_source_or_a_tampered_manifest_is_converted_again() {
    let d = scratch("source");
    let urdf = robot(&d, 3);
    let meshes = d.join("out");
    convert_lib(&urdf, &meshes);
    let before = std::fs::read(meshes.join("p1.obj")).unwrap();
    // A changed source: its OBJ is converted again and differs.
    std::fs::write(d.join("meshes/p1.dae"), dae(40)).unwrap();
    let m = convert_lib(&urdf, &meshes);
    assert_eq!((m.meshes_converted, m.meshes_cached), (1, 3));
    let after = std::fs::read(meshes.join("p1.obj")).unwrap();
    assert_ne!(before, after);
    // Once more: cached again.
    let m = convert_lib(&urdf, &meshes);
    assert_eq!((m.meshes_converted, m.meshes_cached), (0, 4));
    // A manifest line edited to claim a wrong hash, another garbled: those
    // entries are misses; the rest still hit.
    let path = meshes.join(MANIFEST);
    let text = std::fs::read_to_string(&path).unwrap();
    let edited: Vec<String> = text
        .lines()
        .map(|l| {
            if l.starts_with("p0.obj ") {
                let mut w: Vec<&str> = l.split(' ').collect();
                w[2] = "0000000000000000";
                w.join(" ")
            } else if l.starts_with("p2.obj ") {
                "p2.obj garbage".to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(&path, edited.join("\n") + "\n").unwrap();
    let m = convert_lib(&urdf, &meshes);
    assert_eq!((m.meshes_converted, m.meshes_cached), (2, 2));
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        text,
        "the manifest is whole again"
    );
}

#[test]
fn parallel_conversion_is_deterministic() {
    let d = scratch("parallel");
    let urdf = robot(&d, 24);
    type Run = (Vec<u8>, Vec<(String, Vec<u8>)>);
    let runs: Vec<Run> = (0..3)
        .map(|i| {
            let out = d.join(format!("run{i}/m.xml"));
            std::fs::create_dir_all(out.parent().unwrap()).unwrap();
            let mjcf = convert_cli(&urdf, &out);
            let text = String::from_utf8(mjcf.clone()).unwrap();
            // The MJCF names its meshes by their folder; make runs comparable.
            let text = text.replace(&format!("run{i}/"), "run/");
            let files = snapshot(&d.join(format!("run{i}/m_meshes")))
                .into_iter()
                .map(|(n, f)| (n, f.0))
                .collect();
            (text.into_bytes(), files)
        })
        .collect();
    assert_eq!(runs[0].1.len(), 26, "24 COLLADA, 1 STL, the manifest");
    assert!(
        runs.iter().all(|r| *r == runs[0]),
        "three runs, same MJCF and meshes"
    );
    // Assets in link order: p0 … p23 as the links name them.
    let text = String::from_utf8(runs[0].0.clone()).unwrap();
    let order: Vec<usize> = (0..24)
        .map(|k| text.find(&format!("<mesh name=\"p{k}\"")).expect("asset"))
        .collect();
    assert!(order.windows(2).all(|w| w[0] < w[1]), "{order:?}");
}

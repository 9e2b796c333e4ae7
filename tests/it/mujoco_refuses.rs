//! Issue 17.14: `convert --to mjcf` never writes, with exit 0, a model
//! MuJoCo refuses. MuJoCo itself judges: what capstan writes loads, and
//! what capstan refuses is what MuJoCo refuses (its XML nesting limit, its
//! binary STL decoder, its mesh compiler). The inputs are generated here.

use crate::common;

use common::peers::*;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn capstan(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// MuJoCo's verdict on each file: (loaded, error).
fn mujoco_loads(py: &Path, files: &[PathBuf]) -> Vec<(bool, String)> {
    let mut args: Vec<std::ffi::OsString> = vec![peer_script("mujoco_load.py").into()];
    args.extend(files.iter().map(|f| f.clone().into_os_string()));
    let out = run(py, args);
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            let err = v["error"].as_str().unwrap_or_default().to_string();
            (v["ok"] == true, err)
        })
        .collect()
}

/// A serial chain of `n` links (optionally under a `world` link).
fn chain(n: usize, world: bool) -> String {
    let inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    let mut s = String::from("<robot name=\"chain\">");
    if world {
        s.push_str("<link name=\"world\"/><joint name=\"jw\" type=\"fixed\"><parent link=\"world\"/><child link=\"l0\"/></joint>");
    }
    for i in 0..n {
        s.push_str(&format!("<link name=\"l{i}\">{inertial}</link>"));
        if i > 0 {
            s.push_str(&format!(
                "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
                i - 1
            ));
        }
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn chains_past_mujocos_nesting_limit_are_refused() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mujoco_refuses_chains");
    let mut written = Vec::new();
    // 496 bodies is the deepest MuJoCo reads; a `world` link is no body
    for (n, world, ok) in [
        (496, false, true),
        (497, false, false),
        (496, true, true),
        (497, true, false),
    ] {
        let name = format!("chain{n}{}", if world { "w" } else { "" });
        std::fs::write(dir.join(format!("{name}.urdf")), chain(n, world)).unwrap();
        let out = format!("{name}.xml");
        let o = capstan(
            &dir,
            &[
                "convert",
                &format!("{name}.urdf"),
                "--to",
                "mjcf",
                "-o",
                &out,
            ],
        );
        if ok {
            assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
            written.push(dir.join(out));
        } else {
            assert_eq!(o.status.code(), Some(1), "{name}: {}", stderr(&o));
            let err = stderr(&o);
            assert!(
                err.contains("M001") && err.contains("`l496` is 497 bodies deep"),
                "{err}"
            );
            assert!(
                err.contains(&format!("--> {name}.urdf:1:")),
                "a position: {err}"
            );
            assert!(!dir.join(out).exists());
        }
    }
    for (f, (ok, err)) in written.iter().zip(mujoco_loads(&py, &written)) {
        assert!(ok, "MuJoCo refuses {}: {err}", f.display());
    }
    // and MuJoCo does refuse one more body (the limit is MuJoCo's)
    let deeper = dir.join("deeper.xml");
    let text = std::fs::read_to_string(&written[0]).unwrap().replacen(
        "<body name=\"l495\"",
        "<body name=\"extra\"><body name=\"l495\"",
        1,
    );
    let text = text.replacen("</worldbody>", "</body></worldbody>", 1);
    std::fs::write(&deeper, text).unwrap();
    let verdict = mujoco_loads(&py, &[deeper]);
    assert!(
        !verdict[0].0 && verdict[0].1.contains("DEPTH"),
        "{verdict:?}"
    );
}

/// A binary STL of `tris` (each three vertices).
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

const O: [f32; 3] = [0.0, 0.0, 0.0];
const X: [f32; 3] = [0.1, 0.0, 0.0];
const Y: [f32; 3] = [0.0, 0.1, 0.0];
const Z: [f32; 3] = [0.0, 0.0, 0.1];
const TET: [[[f32; 3]; 3]; 4] = [[O, X, Y], [O, Y, Z], [O, Z, X], [X, Z, Y]];

fn mesh_robot(file: &str, scale: &str) -> String {
    format!(
        "<robot name=\"m\"><link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><visual><geometry><mesh filename=\"{file}\" scale=\"{scale}\"/></geometry></visual></link></robot>"
    )
}

const DAE: &str = r##"<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="UNIT"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
      <technique_common><accessor source="#pa" count="4" stride="3"/></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>0 1 2 0 2 3 0 3 1 1 3 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node>TRANSFORM
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>"##;

#[test]
fn meshes_mujoco_refuses_are_refused_and_the_rest_load() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("mujoco_refuses_meshes");
    let far = [[O, [2e9, 0.0, 0.0], Y], [O, Y, Z], [O, Z, X], [X, Z, Y]];
    let inf = [
        [O, [f32::INFINITY, 0.0, 0.0], Y],
        [O, Y, Z],
        [O, Z, X],
        [X, Z, Y],
    ];
    let dae = |unit: &str, t: &str| DAE.replace("UNIT", unit).replace("TRANSFORM", t);
    // (file, its bytes, URDF scale, whether MuJoCo reads capstan's output)
    let cases: Vec<(&str, Vec<u8>, &str, bool)> = vec![
        ("tet.stl", binary_stl(&TET), "1 1 1", true),
        ("big.stl", binary_stl(&TET.repeat(50_001)), "1 1 1", true),
        ("tet0.stl", binary_stl(&TET), "0 0 0", false),
        ("tiny.stl", binary_stl(&TET), "1e-8 1e-8 1e-8", false),
        ("empty.stl", binary_stl(&[]), "1 1 1", false),
        ("flat.stl", binary_stl(&[[O, X, Y]]), "1 1 1", false),
        ("far.stl", binary_stl(&far), "1 1 1", false),
        ("inf.stl", binary_stl(&inf), "1 1 1", false),
        ("ok.dae", dae("0.1", "").into_bytes(), "1 1 1", true),
        ("unit0.dae", dae("0", "").into_bytes(), "1 1 1", false),
        ("unitnan.dae", dae("nan", "").into_bytes(), "1 1 1", false),
        (
            "scale0.dae",
            dae("1", "<scale>0 0 0</scale>").into_bytes(),
            "1 1 1",
            false,
        ),
        (
            "scalenan.dae",
            dae("1", "<scale>nan 1 1</scale>").into_bytes(),
            "1 1 1",
            false,
        ),
    ];
    let mut written = Vec::new();
    for (file, bytes, scale, ok) in &cases {
        let sub = dir.join(file.replace('.', "_"));
        std::fs::create_dir_all(&sub).unwrap();
        std::fs::write(sub.join(file), bytes).unwrap();
        std::fs::write(sub.join("r.urdf"), mesh_robot(file, scale)).unwrap();
        let o = capstan(
            &sub,
            &["convert", "r.urdf", "--to", "mjcf", "-o", "out/r.xml"],
        );
        if *ok {
            assert_eq!(o.status.code(), Some(0), "{file}: {}", stderr(&o));
            written.push(sub.join("out/r.xml"));
        } else {
            assert_eq!(o.status.code(), Some(1), "{file}: {}", stderr(&o));
            // (a zero scale is a lint error already)
            let code = if *scale == "0 0 0" { "error[" } else { "M005" };
            assert!(stderr(&o).contains(code), "{file}: {}", stderr(&o));
            assert!(!sub.join("out/r.xml").exists(), "{file}");
            // MuJoCo agrees: the mesh as MJCF refers to it does not load
            let raw = sub.join("raw.xml");
            let mesh = match *file {
                f if f.ends_with(".dae") => continue, // MuJoCo reads no COLLADA
                f => sub.join(f),
            };
            std::fs::write(
                &raw,
                format!(
                    "<mujoco><compiler inertiafromgeom=\"false\"/><default><mesh inertia=\"shell\"/></default><asset><mesh name=\"m\" file=\"{}\" scale=\"{scale}\"/></asset><worldbody><body><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/><joint/><geom type=\"mesh\" mesh=\"m\"/></body></worldbody></mujoco>",
                    mesh.display()
                ),
            )
            .unwrap();
            let v = mujoco_loads(&py, &[raw]);
            assert!(!v[0].0, "MuJoCo loads {file}, which capstan refused");
        }
    }
    // 200,004 facets: more than MuJoCo's STL decoder reads, so it is an OBJ
    let big = std::fs::read_to_string(dir.join("big_stl/out/r.xml")).unwrap();
    assert!(big.contains(".obj\""), "{big}");
    for (f, (ok, err)) in written.iter().zip(mujoco_loads(&py, &written)) {
        assert!(ok, "MuJoCo refuses {}: {err}", f.display());
    }
}

/// A chain deep enough to be refused for certain is refused without its
/// bodies being written (only built): the depth in the message is still
/// the document's own (2 + the deepest body written with an end tag; an
/// empty last body is written `<body/>`), and the writer's findings on the
/// bodies are still reported. No MuJoCo needed: the numbers follow from
/// the limit checked against MuJoCo above.
#[test]
fn chains_refused_for_certain_report_the_documents_depth_and_findings() {
    let dir = scratch_dir("mujoco_refuses_certain");
    let inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    // The last link massless and fixed to the one before: a body with
    // nothing of its own.
    let empty_leaf = |n: usize| {
        chain(n, false)
            .replace(
                &format!("<link name=\"l{}\">{inertial}</link>", n - 1),
                &format!("<link name=\"l{}\"/>", n - 1),
            )
            .replace(
                &format!("<joint name=\"j{}\" type=\"revolute\">", n - 1),
                &format!("<joint name=\"j{}\" type=\"fixed\">", n - 1),
            )
    };
    let floating = chain(600, false).replacen(
        "<joint name=\"j300\" type=\"revolute\">",
        "<joint name=\"j300\" type=\"floating\">",
        1,
    );
    for (name, text, bodies, depth) in [
        ("full600", chain(600, false), 600, 602),
        ("empty600", empty_leaf(600), 600, 601),
        // the first length whose refusal is certain before the bodies
        ("empty498", empty_leaf(498), 498, 499),
        ("floating600", floating, 600, 602),
    ] {
        std::fs::write(dir.join(format!("{name}.urdf")), text).unwrap();
        let out = format!("{name}.xml");
        let urdf = format!("{name}.urdf");
        let o = capstan(&dir, &["convert", &urdf, "--to", "mjcf", "-o", &out]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        let want = format!(
            "`l{}` is {bodies} bodies deep, and MuJoCo's XML parser refuses elements nested more than 498 deep (this model: {depth})",
            bodies - 1
        );
        assert!(err.contains(&want), "{name}: {err}");
        let approximated = err.contains("warning[M009]") && err.contains("joint `j300`");
        assert_eq!(approximated, name == "floating600", "{name}: {err}");
        assert!(!dir.join(out).exists());
    }
}

//! `capstan convert --to mjcf` without MuJoCo: the mapping, refusals,
//! repairs and the output rules (stdout, temp + rename, never the input).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(test: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("convert_mjcf")
        .join(test);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

fn capstan(args: &[&str], file: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("convert")
        .arg(file)
        .args(["--to", "mjcf", "--color", "never"])
        .args(args)
        .output()
        .expect("run capstan")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

const ROBOT: &str = r#"<robot name="r">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="world"/>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/><mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.25"/></inertial>
    <collision><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
    <visual><geometry><cylinder radius="0.1" length="0.5"/></geometry><material name="red"/></visual>
  </link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.2"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="slider">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="puck">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="weld" type="fixed"><parent link="world"/><child link="base"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="30" velocity="1"/><dynamics damping="0.5" friction="0.1"/></joint>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="slider"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.1" effort="5" velocity="1"/>
    <mimic joint="shoulder" multiplier="0.05" offset="0.01"/></joint>
  <joint name="plane" type="planar"><parent link="slider"/><child link="puck"/><axis xyz="0 0 1"/></joint>
</robot>"#;

#[test]
fn maps_links_joints_geoms_and_mimic_to_stdout() {
    let d = scratch("maps");
    let f = d.join("r.urdf");
    std::fs::write(&f, ROBOT).expect("write");
    let out = capstan(&[], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    for want in [
        r#"<mujoco model="r">"#,
        r#"<compiler angle="radian" autolimits="true" inertiafromgeom="false"/>"#,
        r#"<material name="red" rgba="1 0 0 1"/>"#,
        // `world` is not a body; the fixed joint welds base to the world
        "<worldbody>\n    <body name=\"base\">",
        // inertia rotated into the body frame (yaw 90°: ixx and iyy swap)
        r#"mass="2" diaginertia="0.2 0.1 0.25"/>"#,
        r#"<geom type="box" size="0.1 0.2 0.3"/>"#,
        r#"<geom type="cylinder" size="0.1 0.25" contype="0" conaffinity="0" group="1" density="0" material="red"/>"#,
        r#"<joint name="shoulder" type="hinge" axis="0 1 0" range="-1 2" actuatorfrcrange="-30 30" damping="0.5" frictionloss="0.1"/>"#,
        r#"<joint name="slide" type="slide" axis="0 0 1" range="0 0.1""#,
        r#"<joint name="plane_TX" type="slide" axis="1 0 0"/>"#,
        r#"<joint name="plane_TY" type="slide" axis="0 1 0"/>"#,
        r#"<joint name="plane_RZ" type="hinge" axis="0 0 1"/>"#,
        r#"<joint name="slide_mimic" joint1="slide" joint2="shoulder" polycoef="0.01 0.05 0 0 0"/>"#,
    ] {
        assert!(s.contains(want), "missing {want}\n{s}");
    }
    assert!(!s.contains("name=\"world\""), "{s}");
    // well-formed XML (found by the mjcf_write fuzz target: the banner
    // comment held `--`)
    let mut sm = capstan::source::SourceMap::new();
    let t = capstan::source::Text::from(s.as_str());
    let id = sm.add("out.xml", None, t.clone());
    let (doc, diags) = capstan::xml::parse(&t, id, &Default::default());
    assert!(
        doc.is_some(),
        "MJCF output is not well-formed: {diags:?}\n{s}"
    );
    // deterministic
    assert_eq!(text(&capstan(&[], &f).stdout), s);
    // --no-visual drops visual geoms, --floating-base frees the welded body
    let nv = text(&capstan(&["--no-visual", "--floating-base"], &f).stdout);
    assert!(!nv.contains("group=\"1\""), "{nv}");
    assert!(
        nv.contains(r#"<freejoint name="weld_free_joint"/>"#),
        "{nv}"
    );
}

#[test]
fn refuses_bad_inertia_unless_fixed() {
    let d = scratch("inertia");
    let f = d.join("bad.urdf");
    let urdf = ROBOT.replace(r#"izz="0.25""#, r#"izz="0.9""#);
    std::fs::write(&f, urdf).expect("write");
    let out = capstan(&[], &f);
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("U024") && err.contains("M001") && err.contains("--fix-inertia"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
    let out = capstan(&["--fix-inertia"], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stderr).contains("M002"));
}

#[test]
fn massless_moving_body_is_refused_or_repaired() {
    let d = scratch("massless");
    let f = d.join("m.urdf");
    let urdf = r#"<robot name="m"><link name="a"/><link name="b"/>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
    std::fs::write(&f, urdf).expect("write");
    let out = capstan(&[], &f);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    // `b` is a virtual link (no mass, no collision at or below it): a
    // warning in lint, which MJCF still needs --fix-inertia for.
    assert!(
        text(&out.stderr).contains("warning[U025]"),
        "{}",
        text(&out.stderr)
    );
    assert!(
        text(&out.stderr).contains("1 finding above"),
        "{}",
        text(&out.stderr)
    );
    let out = capstan(&["--fix-inertia"], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(
        s.contains(r#"mass="0.001" diaginertia="1e-6 1e-6 1e-6""#),
        "{s}"
    );
}

#[test]
fn a_moving_mass_with_zero_inertia_is_u033_and_repaired() {
    let d = scratch("zero_inertia");
    let f = d.join("z.urdf");
    let urdf = r#"<robot name="z"><link name="a"/><link name="b"><inertial><mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
    std::fs::write(&f, urdf).expect("write");
    let out = capstan(&[], &f);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("error[U033]"),
        "{}",
        text(&out.stderr)
    );
    let out = capstan(&["--fix-inertia"], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains(r#"mass="2" diaginertia="1e-6 1e-6 1e-6""#));
}

#[test]
fn a_colour_defined_in_an_earlier_visual_colours_later_references() {
    let d = scratch("visual_colour");
    let f = d.join("c.urdf");
    let urdf = r#"<robot name="c">
      <link name="a"><visual><geometry><box size="1 1 1"/></geometry>
        <material name="white"><color rgba="1 1 1 1"/></material></visual></link>
      <link name="b"><visual><geometry><box size="1 1 1"/></geometry><material name="white"/></visual></link>
      <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#;
    std::fs::write(&f, urdf).expect("write");
    let out = capstan(&[], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    // Both geoms white, as MuJoCo's importer colours them; no U029.
    assert_eq!(text(&out.stdout).matches(r#"rgba="1 1 1 1""#).count(), 2);
    assert!(!text(&out.stderr).contains("U029"), "{}", text(&out.stderr));
}

#[test]
fn writes_through_a_temp_file_and_never_over_the_input() {
    let d = scratch("output");
    let f = d.join("r.urdf");
    std::fs::write(&f, ROBOT).expect("write");
    let out = capstan(&["-o", f.to_str().unwrap_or("")], &f);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("M011"));
    assert_eq!(std::fs::read_to_string(&f).unwrap_or_default(), ROBOT);
    let o = d.join("r.xml");
    let out = capstan(&["-o", o.to_str().unwrap_or("")], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(out.stdout.is_empty());
    assert!(
        std::fs::read_to_string(&o)
            .unwrap_or_default()
            .contains("<mujoco")
    );
    let left: Vec<_> = std::fs::read_dir(&d)
        .expect("dir")
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn converts_collada_and_ascii_stl_meshes_and_names_assets_uniquely() {
    let d = scratch("meshes");
    std::fs::create_dir_all(d.join("a")).expect("dir");
    std::fs::create_dir_all(d.join("b")).expect("dir");
    // tetrahedra: MuJoCo refuses a mesh of fewer than 4 vertices
    let facet = |a: &str, b: &str, c: &str| {
        format!(
            "facet normal 0 0 1\nouter loop\nvertex {a}\nvertex {b}\nvertex {c}\nendloop\nendfacet\n"
        )
    };
    let (o, x, y, z) = ("0 0 0", "1 0 0", "0 1 0", "0 0 1");
    let stl = format!(
        "solid s\n{}{}{}{}endsolid s\n",
        facet(o, x, y),
        facet(o, y, z),
        facet(o, z, x),
        facet(x, z, y)
    );
    std::fs::write(d.join("a/part.stl"), stl).expect("write");
    let dae = r##"<COLLADA><library_geometries><geometry id="g"><mesh>
      <source id="p"><float_array count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2 0 2 3 0 3 1 1 3 2</p></triangles>
      </mesh></geometry></library_geometries></COLLADA>"##;
    std::fs::write(d.join("b/part.dae"), dae).expect("write");
    let urdf = r#"<robot name="m"><link name="a">
      <collision><geometry><mesh filename="a/part.stl"/></geometry></collision>
      <visual><geometry><mesh filename="b/part.dae" scale="2 2 2"/></geometry></visual>
      </link></robot>"#;
    let f = d.join("m.urdf");
    std::fs::write(&f, urdf).expect("write");
    let o = d.join("out.xml");
    let out = capstan(&["-o", o.to_str().unwrap_or("")], &f);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = std::fs::read_to_string(&o).unwrap_or_default();
    assert!(
        s.contains(r#"<mesh name="part" file=""#) && s.contains(r#"<mesh name="part_2" file=""#),
        "{s}"
    );
    assert!(s.contains(r#"scale="2 2 2""#), "{s}");
    let obj = std::fs::read_to_string(d.join("out_meshes/part_2.obj")).unwrap_or_default();
    assert!(obj.contains("f 1 2 3"), "{obj}");
    assert!(d.join("out_meshes/part.obj").is_file());
    // to stdout a conversion needs --mesh-dir
    let out = capstan(&[], &f);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("--mesh-dir"));
}

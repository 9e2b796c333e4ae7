#!/usr/bin/env python3
"""Bring the files one corpus robot needs from a fetched repository into tests/corpus/.

Usage: python tools/corpus/import.py [--mirror DIR] [--max-mesh BYTES] ROBOT.toml...
       python tools/corpus/import.py --table     the robot table of tests/corpus/README.md

Each ROBOT.toml (tests/corpus/robots/) names the repository (``source =
"owner/name"``), its ``commit``, the top-level file's ``path`` in the
repository and the xacro ``args``; the tool writes its ``file`` (where it is
installed, relative to tests/corpus). The
repository is read from the bare git snapshot that ``fetch`` brought to
``<mirror>/<owner>+<name>`` (default /work/.mirror) at that commit, file by
file (``git cat-file``), never checked out.

What is copied into tests/corpus/<folder>/ (``<folder>`` is the
repository's name), laid out as an installed ROS workspace: a file inside a
package (a folder with a package.xml) goes to ``share/<package name>/<path
in the package>``, as ament installs it; a file outside every package keeps
its path in the repository. Robots of different repositories so never see
each other's packages through capstan's upward package.xml search.
The files are:
  - the top-level file and, for xacro, every file the reference xacro
    reads (``xacro --deps``, run with the package folders of the snapshot);
  - the package.xml of every package those files and the meshes live in,
    and of every package they name with ``$(find NAME)``;
  - every file a ``filename="..."`` of the expanded URDF names (meshes,
    textures) that exists in the repository: as it is when it is at most
    --max-mesh bytes (default 65536), else a placeholder (always one when
    the robot's ``placeholder_meshes`` says why its meshes are not copied);
  - the repository's licence files (``LICENSE*``, ``COPYING*``, ``LICENCE*``
    at its root, in each package folder copied and in each folder above the
    top-level file).

A placeholder is a box with the original's bounding box (as trimesh loads
it), written in the same format (binary STL, OBJ or COLLADA) at the same
path; a mesh the snapshot does not hold (files of 4 MiB and more) becomes a
box of 5 cm (divided by the mesh's ``scale``). Placeholders are listed in
tests/corpus/<folder>/PLACEHOLDERS.txt (path, original size, why).

Run with the peer venv's interpreter (trimesh, pycollada, the reference xacro).
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(REPO, "tests", "corpus")
XACRO = os.path.join(REPO, "tools", "peers", "xacro.py")
LICENCE = re.compile(r"^(LICEN[CS]E|COPYING)[^/]*$", re.I)
FILENAME = re.compile(r"""\bfilename\s*=\s*["']([^"']+)["']""")
MESH_EXT = (".stl", ".obj", ".dae")


class Snapshot:
    """The files of one commit of a bare repository."""

    def __init__(self, git_dir, commit):
        self.git_dir, self.commit = git_dir, commit
        out = self.git("ls-tree", "-r", "-l", commit)
        self.blobs = {}
        for line in out.splitlines():
            meta, path = line.split("\t", 1)
            mode, kind, sha, size = meta.split()
            if kind == "blob" and mode != "120000":
                self.blobs[path] = (sha, size)

    def git(self, *args, binary=False):
        p = subprocess.run(["git", "--git-dir", self.git_dir, *args], capture_output=True, check=True)
        return p.stdout if binary else p.stdout.decode()

    def read(self, path):
        """The bytes of a file, or None when the snapshot lacks its content."""
        sha, _ = self.blobs[path]
        p = subprocess.run(["git", "--git-dir", self.git_dir, "cat-file", "blob", sha], capture_output=True)
        return p.stdout if p.returncode == 0 else None

    def packages(self):
        """package.xml <name> -> folder (repository-relative)."""
        out = {}
        for path in sorted(self.blobs):
            if os.path.basename(path) == "package.xml":
                data = self.read(path) or b""
                m = re.search(rb"<name>\s*([^<\s]+)\s*</name>", data)
                if m:
                    out.setdefault(m.group(1).decode(), os.path.dirname(path))
        return out


def git_dir(mirror, source):
    base = os.path.join(mirror, source.replace("/", "+"), "repo")
    return base + "/.git" if os.path.isdir(base + "/.git") else base


def materialise(snap, into):
    """Write the description files of the snapshot into a scratch folder
    (the reference xacro reads from disk)."""
    for path in snap.blobs:
        if path.endswith((".xacro", ".urdf", ".yaml", ".yml", ".xml", ".gazebo", ".transmission")):
            data = snap.read(path)
            if data is not None:
                dst = os.path.join(into, path)
                os.makedirs(os.path.dirname(dst), exist_ok=True)
                with open(dst, "wb") as fh:
                    fh.write(data)


def expand(top, args, root):
    env = dict(os.environ, CAPSTAN_PACKAGE_PATH=root)
    env.pop("ROS_PACKAGE_PATH", None)
    env.pop("AMENT_PREFIX_PATH", None)
    deps = subprocess.run([sys.executable, XACRO, "--deps", top, *args], capture_output=True, text=True, env=env)
    with tempfile.NamedTemporaryFile(suffix=".urdf") as out:
        p = subprocess.run([sys.executable, XACRO, top, *args, "-o", out.name], capture_output=True, text=True, env=env)
        text = open(out.name, encoding="utf-8", errors="replace").read() if p.returncode == 0 else None
    files = deps.stdout.split() if deps.returncode == 0 else []
    if text is None:
        print("import: reference xacro fails on %s: %s" % (top, p.stderr.strip()[-300:]), file=sys.stderr)
    return files, text


def package_of(path, pkgs):
    """The repository folder of the package holding path (the longest match)."""
    best = None
    for folder in pkgs.values():
        if folder == "" or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def referenced(text, top_rel, pkgs):
    """Repository paths named by filename="..." attributes."""
    out = set()
    for uri in FILENAME.findall(text):
        m = re.match(r"package://([^/]*)/(.*)", uri)
        if m:
            folder = pkgs.get(m.group(1))
            if folder is None and m.group(1):
                # pybullet's convention: package:// stripped, found beside the file
                rel = os.path.normpath(os.path.join(os.path.dirname(top_rel), m.group(1), m.group(2)))
            elif folder is None:
                continue
            else:
                rel = os.path.normpath(os.path.join(folder, m.group(2)))
        elif uri.startswith("file://") or os.path.isabs(uri) or "://" in uri:
            continue
        else:
            rel = os.path.normpath(os.path.join(os.path.dirname(top_rel), uri))
        out.add((rel, uri))
    return out


def mesh_scale(text, uri):
    m = re.search(r"""filename=["']%s["'][^>]*scale=["']([^"']+)["']""" % re.escape(uri), text)
    if not m:
        return 1.0
    try:
        return max(abs(float(v)) for v in m.group(1).split()) or 1.0
    except ValueError:
        return 1.0


def bounds(data, ext):
    import io

    import trimesh

    try:
        m = trimesh.load(io.BytesIO(data), file_type=ext.lstrip("."), force="mesh")
        lo, hi = m.bounds
        if all(h - l > 0 for l, h in zip(lo, hi)):
            return [float(v) for v in lo], [float(v) for v in hi]
    except Exception as e:  # a mesh trimesh cannot read gets the nominal box
        print("import: cannot read %s mesh: %s" % (ext, e), file=sys.stderr)
    return None


def box(lo, hi):
    import trimesh

    b = trimesh.creation.box(extents=[h - l for l, h in zip(lo, hi)])
    b.apply_translation([(l + h) / 2 for l, h in zip(lo, hi)])
    return b


def placeholder(ext, lo, hi):
    b = box(lo, hi)
    if ext == ".stl":
        return b.export(file_type="stl")
    if ext == ".obj":
        return b.export(file_type="obj", include_normals=False, include_texture=False).encode()
    if ext == ".dae":
        return collada_box(b)
    raise ValueError(ext)


def collada_box(b):
    """A minimal COLLADA 1.4 document with one triangle mesh (metres, Z up)."""
    pos = " ".join("%.9g" % v for v in b.vertices.flatten())
    tri = " ".join(str(int(i)) for i in b.faces.flatten())
    return (
        '<?xml version="1.0" encoding="utf-8"?>\n'
        '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">\n'
        "  <asset><unit meter=\"1\" name=\"meter\"/><up_axis>Z_UP</up_axis></asset>\n"
        "  <library_geometries><geometry id=\"box\"><mesh>\n"
        '    <source id="box-pos"><float_array id="box-pos-a" count="%d">%s</float_array>\n'
        '      <technique_common><accessor source="#box-pos-a" count="%d" stride="3">'
        '<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
        "</accessor></technique_common></source>\n"
        '    <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>\n'
        '    <triangles count="%d"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>%s</p></triangles>\n'
        "  </mesh></geometry></library_geometries>\n"
        "  <library_visual_scenes><visual_scene id=\"scene\"><node id=\"box-node\">"
        '<instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>\n'
        '  <scene><instance_visual_scene url="#scene"/></scene>\n'
        "</COLLADA>\n" % (len(b.vertices) * 3, pos, len(b.vertices), len(b.faces), tri)
    ).encode()


def installed(rel, pkgs):
    """Where a repository file goes under the folder of its repository."""
    folder = package_of(rel, pkgs)
    if folder is None:
        return rel
    name = next(n for n, f in pkgs.items() if f == folder)
    rest = rel[len(folder) + 1 :] if folder else rel
    return os.path.join("share", name, rest)


def write(dst, data):
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    with open(dst, "wb") as fh:
        fh.write(data)


def import_robot(spec_path, mirror, max_mesh):
    with open(spec_path, "rb") as fh:
        spec = tomllib.load(fh)
    folder = spec["source"].split("/", 1)[1]
    top_rel = spec["path"]
    snap = Snapshot(git_dir(mirror, spec["source"]), spec["commit"])
    pkgs = snap.packages()
    dest = os.path.join(CORPUS, folder)
    wanted = {top_rel}
    with tempfile.TemporaryDirectory() as scratch:
        materialise(snap, scratch)
        top = os.path.join(scratch, top_rel)
        if top_rel.endswith(".xacro"):
            deps, text = expand(top, spec.get("args", []), scratch)
            wanted |= {os.path.relpath(d, scratch) for d in deps}
        else:
            text = open(top, encoding="utf-8", errors="replace").read()
            if "xacro:include" in text:  # a URDF that includes files through xacro
                deps, expanded = expand(top, spec.get("args", []), scratch)
                wanted |= {os.path.relpath(d, scratch) for d in deps}
                text = expanded or text
    meshes = referenced(text or "", top_rel, pkgs)
    placeholders = []
    for rel, uri in sorted(meshes):
        if rel not in snap.blobs:
            continue  # a file the repository does not have: the robot's own defect
        data = snap.read(rel)
        ext = os.path.splitext(rel)[1].lower()
        size = int(snap.blobs[rel][1]) if snap.blobs[rel][1].isdigit() else -1
        small = data is not None and len(data) <= max_mesh and not spec.get("placeholder_meshes")
        if data is not None and (small or ext not in MESH_EXT):
            write(os.path.join(dest, installed(rel, pkgs)), data)
            continue
        if ext not in MESH_EXT:
            print("import: %s is large and not a mesh; left out" % rel, file=sys.stderr)
            continue
        b = bounds(data, ext) if data is not None else None
        why = "bounding box of the original" if b else "5 cm box (the snapshot lacks the file)"
        if spec.get("placeholder_meshes"):
            why += "; " + spec["placeholder_meshes"]
        if b is None:
            s = 0.025 / mesh_scale(text, uri)
            b = ([-s] * 3, [s] * 3)
        write(os.path.join(dest, installed(rel, pkgs)), placeholder(ext, *b))
        placeholders.append("%s\t%d\t%s" % (installed(rel, pkgs), size, why))
    for rel in sorted(wanted):
        # a package `$(find NAME)` names only as a path (a parameter file) must exist too
        for name in re.findall(rb"\$\(find\s+([^)\s]+)\)", snap.read(rel) or b"" if rel in snap.blobs else b""):
            if name.decode() in pkgs:
                wanted.add(os.path.join(pkgs[name.decode()], "package.xml"))
    for rel in sorted(wanted | {r for r, _ in meshes if r in snap.blobs}):
        folder_of = package_of(rel, pkgs)
        if folder_of is not None:
            manifest = os.path.join(folder_of, "package.xml") if folder_of else "package.xml"
            wanted.add(manifest)
    licence_dirs = {""} | {package_of(r, pkgs) or "" for r in wanted}
    d = os.path.dirname(top_rel)
    while d:
        licence_dirs.add(d)
        d = os.path.dirname(d)
    for path in snap.blobs:
        d, base = os.path.split(path)
        if d in licence_dirs and LICENCE.match(base):
            wanted.add(path)
    for rel in sorted(wanted):
        dst = os.path.join(dest, installed(rel, pkgs))
        if rel in snap.blobs and not os.path.exists(dst):
            data = snap.read(rel)
            if data is not None:
                write(dst, data)
    if placeholders:
        listing = os.path.join(dest, "PLACEHOLDERS.txt")
        old = set(open(listing).read().splitlines()) if os.path.exists(listing) else set()
        with open(listing, "w") as fh:
            fh.write("\n".join(sorted(old | set(placeholders))) + "\n")
    set_file(spec_path, "%s/%s" % (folder, installed(top_rel, pkgs)))
    print("import: %s: %d files, %d placeholders" % (spec_path, len(wanted) + len(meshes), len(placeholders)))


def set_file(spec_path, file):
    """Writes the robot's installed top-level file into its TOML."""
    text = open(spec_path, encoding="utf-8").read()
    line = 'file = "%s"' % file
    if re.search(r"(?m)^file = .*$", text):
        text = re.sub(r"(?m)^file = .*$", lambda _: line, text, count=1)
    else:
        text = re.sub(r"(?m)^(path = .*)$", lambda m: m.group(1) + "\n" + line, text, count=1)
    with open(spec_path, "w", encoding="utf-8") as fh:
        fh.write(text)


def table():
    """The README's table, one row per robot, from the expectations files."""
    rows = [
        "| robot | kind | repository | check_urdf | lint errors (real defects) "
        "| known capstan bugs (issue 12 item) | MJCF flags | MuJoCo importer loads |",
        "|---|---|---|---|---|---|---|---|",
    ]
    robots = os.path.join(CORPUS, "robots")
    for name in sorted(os.listdir(robots)):
        if not name.endswith(".toml"):
            continue
        with open(os.path.join(robots, name), "rb") as fh:
            s = tomllib.load(fh)
        errors = ", ".join("%s×%d" % (e["code"], e["count"]) for e in s.get("error", [])) or "—"
        known = ", ".join(
            "%s %s%s" % (k["item"], k.get("code") or k["what"], "×%d" % k["count"] if k.get("count") else "")
            for k in s.get("known", [])
        ) or "—"
        mjcf = s["mjcf"]
        flags = " ".join(mjcf.get("flags", [])) or "—"
        if not mjcf.get("converts", True):
            flags = "does not convert"
        rows.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name[:-5], s["kind"], s["source"], "yes" if s["check_urdf"]["accepts"] else "**no**",
            errors, known, flags, "yes" if mjcf["importer"] else "no"))
    print("\n".join(rows))


def main():
    if sys.argv[1:] == ["--table"]:
        table()
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mirror", default="/work/.mirror")
    ap.add_argument("--max-mesh", type=int, default=65536)
    ap.add_argument("robots", nargs="+")
    a = ap.parse_args()
    for r in a.robots:
        import_robot(r, a.mirror, a.max_mesh)


if __name__ == "__main__":
    main()

"""What the MuJoCo peer scripts (mjcf_check.py, mjcf_tendon_check.py) share:
the job they read, the result they print, compiling a file, setting joints
by name, and the settings of a constraint held under load."""

import json
import sys

import mujoco


def set_q(m, d, q):
    """Set the qpos of each named hinge or slide joint (other names and
    joint types are left alone)."""
    one_dof = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    for name, value in q.items():
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid >= 0 and int(m.jnt_type[jid]) in one_dof:
            d.qpos[m.jnt_qposadr[jid]] = value


def compile_model(f):
    """(model, result) for the job entry f: the model is None and the
    result's "error" says why when MuJoCo refuses the file."""
    out = {"name": f["name"], "ok": False, "error": None}
    try:
        m = mujoco.MjModel.from_xml_path(f["mjcf"])
    except Exception as e:
        out["error"] = " ".join(str(e).split())
        return None, out
    out["ok"] = True
    return m, out


def hold(m):
    """Data and step count for holding a model under load for 1 s: contacts
    off (URDF collision meshes of grippers overlap) and the implicitfast
    integrator (repaired massless bodies have tiny inertia)."""
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    m.opt.integrator = int(mujoco.mjtIntegrator.mjINT_IMPLICITFAST)
    return mujoco.MjData(m), int(round(1.0 / m.opt.timestep))


def main(doc, check):
    """Read the job file named on the command line, run check on each of
    its files, print {"mujoco": version, "files": [...]} as JSON."""
    if len(sys.argv) != 2:
        print(doc, file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as fh:
        job = json.load(fh)
    res = {"mujoco": mujoco.__version__, "files": [check(f) for f in job["files"]]}
    json.dump(res, sys.stdout, sort_keys=True)
    sys.stdout.write("\n")
    return 0

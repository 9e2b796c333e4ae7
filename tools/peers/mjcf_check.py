#!/usr/bin/env python3
"""Check capstan's MJCF output against MuJoCo, many files in one process.

Usage: python tools/peers/mjcf_check.py JOB.json  > RESULT.json

JOB: {"files": [{"name", "mjcf", "urdf",
                 "configs": [{"q": {joint: value}, "links": {link: [x y z, R row-major 9]}}]}]}
For each file:
  - compile the MJCF (``MjModel.from_xml_path``); "error" when it fails;
  - ``fk``: for each config, set the named hinge/slide qpos, ``mj_kinematics``,
    and compare every body's xpos/xmat with the given link pose (capstan's
    own FK); max position and rotation-entry error;
  - ``importer``: load the URDF with MuJoCo's own importer (it fuses
    static links, drops visuals and ignores mimic). When it loads: the joint
    name sets, the body names it keeps, the world poses of those bodies at
    the same configurations, and the mass of the bodies that move (weld
    group not the world);
  - ``mimic``: with equalities, hold the model under gravity plus a torque
    on every follower joint for 1 s of mj_step, and report the largest
    |q1 - (a0 + a1 q2)| of the last 0.5 s.
Prints one JSON object {"mujoco": version, "files": [...]} on stdout.
"""

import sys

import mujoco
import numpy as np

from mujoco_job import compile_model, hold, main, set_q


def moving_mass(m):
    return float(sum(m.body_mass[i] for i in range(m.nbody) if m.body_weldid[i] != 0))


def body_poses(m, d):
    out = {}
    for i in range(1, m.nbody):
        out[mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i)] = (d.xpos[i].copy(), d.xmat[i].copy())
    return out


def pose_error(a, b):
    """Max position and rotation-entry difference over common names."""
    ep = er = 0.0
    for name, (p, r) in a.items():
        if name in b:
            p2, r2 = b[name]
            ep = max(ep, float(np.max(np.abs(np.asarray(p) - np.asarray(p2)))))
            er = max(er, float(np.max(np.abs(np.asarray(r) - np.asarray(r2)))))
    return ep, er


def joint_names(m):
    return sorted(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, i) for i in range(m.njnt))


def body_names(m):
    return sorted(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(1, m.nbody))


def check_fk(m, configs):
    d = mujoco.MjData(m)
    ep = er = 0.0
    missing = set()
    for c in configs:
        mujoco.mj_resetData(m, d)
        set_q(m, d, c["q"])
        mujoco.mj_kinematics(m, d)
        ours = body_poses(m, d)
        want = {k: (v[:3], v[3:]) for k, v in c["links"].items()}
        missing |= {k for k in ours if k not in want}
        p, r = pose_error(ours, want)
        ep, er = max(ep, p), max(er, r)
    return {"pos": ep, "rot": er, "bodies_without_link": sorted(missing)}


def check_importer(m, urdf, configs):
    try:
        mi = mujoco.MjModel.from_xml_path(urdf)
    except Exception as e:  # the importer fails on most files
        return {"loaded": False, "error": " ".join(str(e).split())}
    d, di = mujoco.MjData(m), mujoco.MjData(mi)
    ep = er = 0.0
    for c in configs:
        for model, data in ((m, d), (mi, di)):
            mujoco.mj_resetData(model, data)
            set_q(model, data, c["q"])
            mujoco.mj_kinematics(model, data)
        p, r = pose_error(body_poses(mi, di), body_poses(m, d))
        ep, er = max(ep, p), max(er, r)
    ours_b = set(body_names(m))
    return {
        "loaded": True,
        "joints_equal": joint_names(mi) == joint_names(m),
        "joints_only_importer": sorted(set(joint_names(mi)) - set(joint_names(m))),
        "joints_only_ours": sorted(set(joint_names(m)) - set(joint_names(mi))),
        "bodies_missing": sorted(set(body_names(mi)) - ours_b),
        "nbody": int(mi.nbody),
        "pos": ep,
        "rot": er,
        "moving_mass": moving_mass(mi),
        "our_moving_mass": moving_mass(m),
    }


def inside_range(m, j, q):
    """Whether joint j is strictly inside its range (or unlimited)."""
    if not m.jnt_limited[j]:
        return True
    lo, hi = m.jnt_range[j]
    margin = 1e-3 * (hi - lo)
    return lo + margin < q < hi - margin


def check_mimic(m):
    """Equalities under load: gravity plus 0.05 N·m (or N) on every leader,
    1 s of mj_step (residual over the last 0.5 s) with contacts off (URDF collision meshes of grippers
    overlap) and the implicitfast integrator (repaired massless bodies have
    tiny inertia). The residual counts only while neither joint is at a
    limit: a limit that contradicts the mimic relation wins, as it must."""
    eqs = [i for i in range(m.neq) if int(m.eq_type[i]) == int(mujoco.mjtEq.mjEQ_JOINT)]
    if not eqs:
        return None
    d, steps = hold(m)
    worst, counted = 0.0, 0
    for s in range(steps):
        for i in eqs:
            d.qfrc_applied[m.jnt_dofadr[m.eq_obj2id[i]]] = 0.05
        mujoco.mj_step(m, d)
        if not np.all(np.isfinite(d.qpos)):
            return {"n": len(eqs), "residual": None, "unstable": True}
        if s < steps // 2:
            continue  # let the initial violation (offsets at qpos0) settle
        for i in eqs:
            j1, j2 = m.eq_obj1id[i], m.eq_obj2id[i]
            q1 = d.qpos[m.jnt_qposadr[j1]]
            q2 = d.qpos[m.jnt_qposadr[j2]]
            if not (inside_range(m, j1, q1) and inside_range(m, j2, q2)):
                continue
            a = m.eq_data[i]
            worst = max(worst, abs(q1 - (a[0] + a[1] * q2)))
            counted += 1
    return {"n": len(eqs), "residual": float(worst), "samples": counted, "unstable": False}


def check(f):
    m, out = compile_model(f)
    if m is None:
        return out
    out.update(nbody=int(m.nbody), njnt=int(m.njnt), neq=int(m.neq), nu=int(m.nu),
               ntendon=int(m.ntendon), mass=float(m.body_mass.sum()))
    out["fk"] = check_fk(m, f["configs"])
    out["importer"] = check_importer(m, f["urdf"], f["configs"])
    out["mimic"] = check_mimic(m)
    return out


if __name__ == "__main__":
    sys.exit(main(__doc__, check))

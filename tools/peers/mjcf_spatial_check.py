#!/usr/bin/env python3
"""What MuJoCo makes of capstan's spatial tendons (``convert --to mjcf
--tendons spatial``) next to the fixed ones of the same robot, many files in
one process.

Usage: python tools/peers/mjcf_spatial_check.py JOB.json > RESULT.json

JOB: {"files": [{"name", "spatial": MJCF, "fixed": MJCF,
                 "configs": [{joint: value}, ...]}]}
For each file both models are compiled ("error" when one fails); at every
configuration (named hinges, the others at qpos0), after ``mj_forward``:
  - ``tendons``: per tendon of each model, its Jacobian row by joint name
    (4.x keeps ``ten_J`` sparse: ``m.ten_J_rownnz/rowadr/colind`` +
    ``d.ten_J``), ``length`` and ``length0`` (``m.tendon_length0``), and the
    number of geoms MuJoCo wraps (``d.wrap_obj`` of the path's points: a
    geom's id twice per wrap; one that lifted off is left out);
  - ``actuators``: per actuator of each model, with ctrl = 1 on it alone
    (clamped by its ctrlrange), ``d.qfrc_actuator`` by joint name;
  - ``held``: the tendons that a tendon equality holds, per model.
Prints one JSON object {"mujoco": version, "files": [...]} on stdout.
"""

import sys

import mujoco
import numpy as np

from mujoco_job import main, set_q


def name(m, kind, i):
    return mujoco.mj_id2name(m, kind, i)


def dof_names(m):
    return [name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[i])) for i in range(m.nv)]


def tendons(m, d, dofs):
    out = {}
    for t in range(m.ntendon):
        row = {}
        for k in range(int(m.ten_J_rownnz[t])):
            at = int(m.ten_J_rowadr[t]) + k
            row[dofs[int(m.ten_J_colind[at])]] = float(d.ten_J[at])
        adr, num = int(d.ten_wrapadr[t]), int(d.ten_wrapnum[t])
        obj = np.asarray(d.wrap_obj).reshape(-1)
        geoms = sum(1 for i in range(adr, adr + num) if int(obj[i]) >= 0) // 2
        out[name(m, mujoco.mjtObj.mjOBJ_TENDON, t)] = {
            "J": row,
            "length": float(d.ten_length[t]),
            "length0": float(m.tendon_length0[t]),
            "wraps": geoms,
        }
    return out


def actuators(m, d, q, dofs):
    out = {}
    for a in range(m.nu):
        mujoco.mj_resetData(m, d)
        set_q(m, d, q)
        d.ctrl[:] = 0
        hi = m.actuator_ctrlrange[a][1] if m.actuator_ctrllimited[a] else np.inf
        d.ctrl[a] = min(1.0, hi)
        mujoco.mj_forward(m, d)
        out[name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)] = {
            dofs[i]: float(d.qfrc_actuator[i]) for i in range(m.nv)
        }
    return out


def held(m):
    return [name(m, mujoco.mjtObj.mjOBJ_TENDON, int(m.eq_obj1id[i]))
            for i in range(m.neq) if int(m.eq_type[i]) == int(mujoco.mjtEq.mjEQ_TENDON)]


def one(path, configs):
    try:
        m = mujoco.MjModel.from_xml_path(path)
    except Exception as e:
        return {"ok": False, "error": " ".join(str(e).split())}
    d = mujoco.MjData(m)
    dofs = dof_names(m)
    out = {"ok": True, "held": held(m), "configs": []}
    for q in configs:
        mujoco.mj_resetData(m, d)
        set_q(m, d, q)
        mujoco.mj_forward(m, d)
        out["configs"].append({"tendons": tendons(m, d, dofs), "actuators": actuators(m, d, q, dofs)})
    return out


def check(f):
    configs = f.get("configs", [{}])
    return {"name": f["name"], "spatial": one(f["spatial"], configs), "fixed": one(f["fixed"], configs)}


if __name__ == "__main__":
    sys.exit(main(__doc__, check))

#!/usr/bin/env python3
"""What MuJoCo makes of capstan's fixed tendons and tendon actuators, many
files in one process.

Usage: python tools/peers/mjcf_tendon_check.py JOB.json > RESULT.json

JOB: {"files": [{"name", "mjcf", "q": {joint: value}}]}
For each file, compiled with ``MjModel.from_xml_path`` ("error" when it
fails), at qpos0 and at the configuration ``q`` (named hinges/slides):
  - ``ten_J``: every tendon's Jacobian row (``mj_fwdPosition``; 4.x keeps
    it sparse: ``m.ten_J_rownnz/rowadr/colind`` + ``d.ten_J``), by joint
    name; ``length0`` its ``m.tendon_length0``;
  - ``actuators``: name, gear[0], ctrl and force ranges, the dense
    moment row (``d.actuator_moment`` through ``d.moment_rownnz/rowadr/
    colind``) and, with ctrl = 1 on that actuator alone (clamped by its
    ctrlrange) after ``mj_forward``, ``d.actuator_force`` and
    ``d.qfrc_actuator`` by joint name;
  - ``equality``: when the model has tendon equalities, hold it under
    gravity plus 0.05 N·m on every joint for 1 s of mj_step (contacts off)
    and report the largest |L - L0| of the held tendons over the last
    0.5 s, and how far the joints moved (the constraint must not freeze
    them).
  - ``pulleys``: for each {geom: {"joint", "offset"}} of the job, at ``q``
    after ``mj_kinematics``, the distance of the geom's centre from the
    joint anchor moved ``offset`` along the joint axis, and |z_geom × axis|.
Prints one JSON object {"mujoco": version, "files": [...]} on stdout.
"""

import sys

import mujoco
import numpy as np

from mujoco_job import compile_model, hold, main, set_q


def name(m, kind, i):
    return mujoco.mj_id2name(m, kind, i)


def dof_names(m):
    """Joint name of every dof (hinges and slides only have one)."""
    return [name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[i])) for i in range(m.nv)]


def sparse_rows(nrow, rownnz, rowadr, colind, values, dofs):
    out = []
    for r in range(nrow):
        row = {}
        for k in range(int(rownnz[r])):
            at = int(rowadr[r]) + k
            row[dofs[int(colind[at])]] = float(values[at])
        out.append(row)
    return out


def ten_j(m, d, dofs):
    rows = sparse_rows(m.ntendon, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind, d.ten_J, dofs)
    return {
        name(m, mujoco.mjtObj.mjOBJ_TENDON, t): {"J": rows[t], "length0": float(m.tendon_length0[t]),
                                               "length": float(d.ten_length[t])}
        for t in range(m.ntendon)
    }


def actuators(m, d, q, dofs):
    out = []
    for a in range(m.nu):
        mujoco.mj_resetData(m, d)
        set_q(m, d, q)
        d.ctrl[:] = 0
        lo, hi = m.actuator_ctrlrange[a] if m.actuator_ctrllimited[a] else (-np.inf, np.inf)
        d.ctrl[a] = min(1.0, hi)
        mujoco.mj_forward(m, d)
        moment = sparse_rows(m.nu, d.moment_rownnz, d.moment_rowadr, d.moment_colind,
                             d.actuator_moment, dofs)[a]
        out.append({
            "name": name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a),
            "gear": float(m.actuator_gear[a][0]),
            "ctrlrange": [float(x) for x in m.actuator_ctrlrange[a]] if m.actuator_ctrllimited[a] else None,
            "forcerange": [float(x) for x in m.actuator_forcerange[a]] if m.actuator_forcelimited[a] else None,
            "moment": moment,
            "force": float(d.actuator_force[a]),
            "qfrc": {dofs[i]: float(d.qfrc_actuator[i]) for i in range(m.nv) if d.qfrc_actuator[i] != 0},
        })
    return out


def equality(m):
    held = [int(m.eq_obj1id[i]) for i in range(m.neq) if int(m.eq_type[i]) == int(mujoco.mjtEq.mjEQ_TENDON)]
    if not held:
        return None
    d, steps = hold(m)
    worst, moved = 0.0, 0.0
    for s in range(steps):
        d.qfrc_applied[:] = 0.05
        mujoco.mj_step(m, d)
        if not np.all(np.isfinite(d.qpos)):
            return {"n": len(held), "residual": None, "unstable": True}
        moved = max(moved, float(np.max(np.abs(d.qpos - m.qpos0))))
        if s < steps // 2:
            continue
        for t in held:
            worst = max(worst, abs(float(d.ten_length[t] - m.tendon_length0[t])))
    return {"n": len(held), "residual": worst, "moved": moved, "unstable": False}


def pulleys(m, d, want):
    mujoco.mj_kinematics(m, d)
    out = {}
    for g, w in want.items():
        gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, g)
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, w["joint"])
        if gid < 0 or jid < 0:
            out[g] = None
            continue
        axis = d.xaxis[jid]
        z = d.geom_xmat[gid].reshape(3, 3)[:, 2]
        centre = d.xanchor[jid] + w["offset"] * axis
        out[g] = {"pos": float(np.linalg.norm(d.geom_xpos[gid] - centre)),
                  "axis": float(np.linalg.norm(np.cross(z, axis)))}
    return out


def check(f):
    m, out = compile_model(f)
    if m is None:
        return out
    d = mujoco.MjData(m)
    dofs = dof_names(m)
    mujoco.mj_fwdPosition(m, d)
    out.update(ntendon=int(m.ntendon), nu=int(m.nu), neq=int(m.neq))
    out["tendons0"] = ten_j(m, d, dofs)
    set_q(m, d, f.get("q", {}))
    mujoco.mj_fwdPosition(m, d)
    out["tendons"] = ten_j(m, d, dofs)
    out["actuators"] = actuators(m, d, f.get("q", {}), dofs)
    mujoco.mj_resetData(m, d)
    set_q(m, d, f.get("q", {}))
    out["pulleys"] = pulleys(m, d, f.get("pulleys", {}))
    out["equality"] = equality(m)
    return out


if __name__ == "__main__":
    sys.exit(main(__doc__, check))

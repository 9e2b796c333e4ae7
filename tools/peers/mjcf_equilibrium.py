#!/usr/bin/env python3
"""The posture MuJoCo comes to rest in, many files in one process: MuJoCo as
the judge of capstan's equilibrium (docs/mjcf-equilibrium.md).

Usage: python tools/peers/mjcf_equilibrium.py JOB.json > RESULT.json

JOB: {"files": [{"name", "mjcf", "ctrl": {actuator: value},
      "q0": {joint: value}, "settings": {...}}]}
``ctrl`` holds each named actuator's control for the whole run, in MuJoCo's
units (a tendon <motor>: the motor torque F = tension / gear; a tendon
<position>: the commanded actuator length, gear·s). Actuators not named get
0. ``q0`` is the starting posture (named hinges/slides; default qpos0).
A file's ``settings`` override DEFAULTS below.

For each file, compiled with ``MjModel.from_xml_path`` ("error" when it
fails): gravity off, contacts and frictionloss disabled, every dof's damping
raised to at least ``damping`` (N·m·s/rad; a dof with more keeps its own),
the integrator, timestep and solver settings below, and the equality
constraints' solref/solimp replaced by ``eq_solref``/``eq_solimp`` when
those are given (MuJoCo's equalities are soft: at rest their residual is
proportional to the load they carry). Then ``mj_step`` until rest: every
``window`` steps the largest |qvel| must be ≤ ``vtol`` and the largest
change of any qpos over the window ≤ ``qtol``; at most ``max_steps``.

Result per file: ``converged``, ``steps``, ``qpos`` (hinges and slides by
joint name), ``qvel_max``, ``dq_max`` (over the last window), ``tendons``
(length by name), ``actuators`` (name → ctrl, length, force),
``qfrc_spring`` and ``qfrc_actuator`` by joint name, ``limited`` (joints
whose range limit is active at rest), ``unstable`` (a non-finite state),
and ``settings`` (what was used).
Prints one JSON object {"mujoco": version, "files": [...]} on stdout.
"""

import math
import sys

import mujoco
import numpy as np

from mujoco_job import compile_model, main, set_q

DEFAULTS = {
    "integrator": "implicitfast",
    "timestep": 1e-3,
    "damping": 0.0,
    "tolerance": 1e-12,
    "iterations": 200,
    "ls_iterations": 100,
    "eq_solref": "auto",
    "eq_solimp": [0.9999, 0.9999, 0.001, 0.5, 2],
    "refsafe": True,
    "vtol": 1e-10,
    "qtol": 1e-11,
    "window": 100,
    "max_steps": 400000,
}

BAD = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                         mujoco.mjtWarning.mjWARN_BADQACC)]
ONE_DOF = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))


def name(m, kind, i):
    return mujoco.mj_id2name(m, kind, i)


def one_dof_joints(m):
    """(name, qpos address, dof address) of every hinge and slide."""
    return [(name(m, mujoco.mjtObj.mjOBJ_JOINT, j), int(m.jnt_qposadr[j]), int(m.jnt_dofadr[j]))
            for j in range(m.njnt) if int(m.jnt_type[j]) in ONE_DOF]


def configure(m, s):
    """Apply the settings s to the model m (in place)."""
    m.opt.gravity[:] = 0
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS)
    if not s["refsafe"]:
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_REFSAFE)
    m.opt.integrator = int(getattr(mujoco.mjtIntegrator, "mjINT_" + s["integrator"].upper()))
    m.opt.timestep = s["timestep"]
    m.opt.tolerance = s["tolerance"]
    m.opt.iterations = s["iterations"]
    m.opt.ls_iterations = s["ls_iterations"]
    if s["eq_solref"] == "auto":
        m.eq_solref[:] = [2 * s["timestep"], 0.5]
    elif s["eq_solref"] is not None:
        m.eq_solref[:] = s["eq_solref"]
    if s["eq_solimp"] is not None:
        m.eq_solimp[:] = s["eq_solimp"]


def stiffness_matrix(m, d):
    """K = -d(qfrc_spring + qfrc_actuator)/dq at the current posture (nv x
    nv, central differences of 1e-6 over hinges and slides, symmetrized),
    with the actuators' force limits lifted: a position actuator slack at
    the start still counts, for the posture it will pull into."""
    k = np.zeros((m.nv, m.nv))
    q = d.qpos.copy()
    limited = m.actuator_forcelimited.copy()
    m.actuator_forcelimited[:] = 0
    for _, qa, va in one_dof_joints(m):
        frc = []
        for step in (1e-6, -1e-6):
            d.qpos[:] = q
            d.qpos[qa] += step
            mujoco.mj_forward(m, d)
            frc.append(d.qfrc_spring + d.qfrc_actuator)
        k[:, va] = -(frc[0] - frc[1]) / 2e-6
    m.actuator_forcelimited[:] = limited
    d.qpos[:] = q
    mujoco.mj_forward(m, d)
    return (k + k.T) / 2


def equality_rows(m, d):
    """The Jacobian rows of the tendon equalities (mj_fwdPosition's ten_J;
    a second tendon enters with -polycoef[1])."""
    rows = []
    dense = np.zeros((m.ntendon, m.nv))
    for t in range(m.ntendon):
        for i in range(int(m.ten_J_rownnz[t])):
            at = int(m.ten_J_rowadr[t]) + i
            dense[t, int(m.ten_J_colind[at])] = d.ten_J[at]
    for e in range(m.neq):
        if int(m.eq_type[e]) != int(mujoco.mjtEq.mjEQ_TENDON):
            continue
        row = dense[int(m.eq_obj1id[e])].copy()
        if int(m.eq_obj2id[e]) >= 0:
            row -= m.eq_data[e][1] * dense[int(m.eq_obj2id[e])]
        rows.append(row)
    return np.array(rows).reshape(len(rows), m.nv)


def slowest_mode(k, mass, rows):
    """The lowest natural frequency (rad/s) of K x = w^2 M x over the
    motions the equalities allow (0 when nothing is stiff)."""
    basis = np.eye(k.shape[0])
    if rows.shape[0]:
        _, sv, vt = np.linalg.svd(rows)
        rank = int(np.sum(sv > 1e-10 * sv[0])) if sv.size else 0
        basis = vt[rank:].T
    if basis.shape[1] == 0:
        return 0.0
    kr, mr = basis.T @ k @ basis, basis.T @ mass @ basis
    low = np.linalg.cholesky(mr)
    inv = np.linalg.inv(low)
    lam = np.linalg.eigvalsh(inv @ kr @ inv.T)
    top = float(np.max(np.abs(lam)))
    positive = lam[lam > 1e-9 * top] if top > 0 else lam[:0]
    return float(np.sqrt(np.min(positive))) if positive.size else 0.0


def add_damping(m, d, want):
    """Raise every dof's damping to at least want: a number, or "auto":
    2·w·M_ii, w the slowest mode's natural frequency (slowest_mode): mass-
    proportional damping that brings the softest mode to rest as fast as
    critical damping would, and lets the stiffer ones ring down at the
    same rate (per-dof critical damping, 2·sqrt(M_ii K_ii), overdamps the
    soft modes of stiff tendons: measured up to 8e4 s of simulation)."""
    if want != "auto":
        m.dof_damping[:] = np.maximum(m.dof_damping, want)
        return
    mass = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, mass)
    w = slowest_mode(stiffness_matrix(m, d), mass, equality_rows(m, d))
    m.dof_damping[:] = np.maximum(m.dof_damping, 2 * w * np.diag(mass))


def set_ctrl(m, d, ctrl):
    """Set each named actuator's control; the names MuJoCo does not know."""
    unknown = []
    for a, value in ctrl.items():
        i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)
        if i < 0:
            unknown.append(a)
        else:
            d.ctrl[i] = value
    return unknown


def settle(m, d, s):
    """Step until rest or the step limit: (converged, steps, dq_max, unstable)."""
    last = d.qpos.copy()
    steps, dq = 0, math.inf
    while steps < s["max_steps"]:
        for _ in range(s["window"]):
            mujoco.mj_step(m, d)
        steps += s["window"]
        bad = sum(int(d.warning[w].number) for w in BAD)
        if bad or not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            return False, steps, None, True
        dq = float(np.max(np.abs(d.qpos - last))) if m.nq else 0.0
        last = d.qpos.copy()
        vmax = float(np.max(np.abs(d.qvel))) if m.nv else 0.0
        if vmax <= s["vtol"] and dq <= s["qtol"]:
            return True, steps, dq, False
    return False, steps, dq, False


def limited(m, d):
    """Joints whose range limit constraint is active."""
    out = set()
    for i in range(d.nefc):
        if int(d.efc_type[i]) == int(mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT) and d.efc_force[i] != 0:
            out.add(name(m, mujoco.mjtObj.mjOBJ_JOINT, int(d.efc_id[i])))
    return sorted(out)


def report(m, d, out):
    joints = one_dof_joints(m)
    out["qpos"] = {j: float(d.qpos[q]) for j, q, _ in joints}
    out["qvel_max"] = float(np.max(np.abs(d.qvel))) if m.nv else 0.0
    out["qfrc_spring"] = {j: float(d.qfrc_spring[v]) for j, _, v in joints}
    out["qfrc_actuator"] = {j: float(d.qfrc_actuator[v]) for j, _, v in joints}
    out["tendons"] = {name(m, mujoco.mjtObj.mjOBJ_TENDON, t): float(d.ten_length[t]) for t in range(m.ntendon)}
    out["actuators"] = {
        name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a): {
            "ctrl": float(d.ctrl[a]), "length": float(d.actuator_length[a]), "force": float(d.actuator_force[a]),
        }
        for a in range(m.nu)
    }
    out["limited"] = limited(m, d)


def check(f):
    m, out = compile_model(f)
    if m is None:
        return out
    s = dict(DEFAULTS)
    s.update(f.get("settings", {}))
    out["settings"] = s
    configure(m, s)
    d = mujoco.MjData(m)
    set_q(m, d, f.get("q0", {}))
    out["unknown_actuators"] = set_ctrl(m, d, f.get("ctrl", {}))
    mujoco.mj_forward(m, d)
    add_damping(m, d, s["damping"])
    out["damping"] = {j: float(m.dof_damping[v]) for j, _, v in one_dof_joints(m)}
    converged, steps, dq, unstable = settle(m, d, s)
    mujoco.mj_forward(m, d)
    out.update(converged=converged, steps=steps, dq_max=dq, unstable=unstable)
    report(m, d, out)
    return out


if __name__ == "__main__":
    sys.exit(main(__doc__, check))

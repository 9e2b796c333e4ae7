#!/usr/bin/env python3
"""Writes examples/tsai-lee-*.urdf: the mechanisms of Tsai & Lee (1988) as URDF
with the capstan tendon extension. Re-run after changing the tables below;
tests/it/examples_paper.rs checks the files against the paper's equations."""
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples")
NS = 'xmlns:capstan="urn:capstan:tendon:1"'


def link(name, length, axis_dir, base=False):
    """A link: a cylinder of radius 0.015 along `axis_dir` ('x' or 'z'), with inertial."""
    m = 0.5 if base else 0.2
    r = 0.015
    if axis_dir == "z":
        rpy, xyz = "0 0 0", f"0 0 {length/2}"
    else:
        rpy, xyz = "0 1.5707963267948966 0", f"{length/2} 0 0"
    ixx = m * (3 * r * r + length * length) / 12
    izz = m * r * r / 2
    # principal inertia in the cylinder frame (its axis is local z)
    inertia = f'ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{ixx:.6g}" iyz="0" izz="{izz:.6g}"'
    geo = f'<cylinder radius="{r}" length="{length}"/>'
    return f'''  <link name="{name}">
    <inertial>
      <origin xyz="{xyz}" rpy="{rpy}"/>
      <mass value="{m}"/>
      <inertia {inertia}/>
    </inertial>
    <visual>
      <origin xyz="{xyz}" rpy="{rpy}"/>
      <geometry>{geo}</geometry>
    </visual>
    <collision>
      <origin xyz="{xyz}" rpy="{rpy}"/>
      <geometry>{geo}</geometry>
    </collision>
  </link>
'''


def joint(name, parent, child, xyz, axis):
    return f'''  <joint name="{name}" type="revolute">
    <parent link="{parent}"/>
    <child link="{child}"/>
    <origin xyz="{xyz}" rpy="0 0 0"/>
    <axis xyz="{axis}"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
'''


def chain(joints):
    """joints: list of (axis, origin xyz in parent, link length, link direction)."""
    s = link("base", 0.05, "z", base=True)
    for k, (_, _, length, d) in enumerate(joints, start=1):
        s += link(f"link{k}", length, d)
    parent = "base"
    for k, (axis, xyz, _, _) in enumerate(joints, start=1):
        s += joint(f"j{k}", parent, f"link{k}", xyz, axis)
        parent = f"link{k}"
    return s


def pulley(name, j, r, fixed=None):
    f = f' fixed_to="{fixed}"' if fixed else ""
    return f'  <capstan:pulley name="{name}" joint="{j}" radius="{r}"{f}/>\n'


def tendon(name, kind, wraps, actuator=None):
    s = f'  <capstan:tendon name="{name}" type="{kind}">\n'
    for p, sense in wraps:
        s += f'    <capstan:wrap pulley="{p}" sense="{sense}"/>\n'
    if actuator:
        s += f"    {actuator}\n"
    return s + "  </capstan:tendon>\n"


def write(fname, robot, comment, body):
    text = f'<?xml version="1.0"?>\n<!-- {comment} -->\n<robot name="{robot}" {NS}>\n{body}</robot>\n'
    with open(os.path.join(OUT, fname), "w") as f:
        f.write(text)


# Arm-like chain: z1 vertical, z2 horizontal (perpendicular), z3 parallel to z2.
ARM3 = [("0 0 1", "0 0 0.05", 0.1, "z"), ("0 1 0", "0 0 0.1", 0.2, "x"), ("0 1 0", "0.2 0 0", 0.15, "x")]

# Fig. 4: one endless tendon over idlers j (axis a), j+1 (axis b) and pulley j+2 fixed to link 3.
body = chain(ARM3)
body += '  <capstan:drive joint="j1" name="m1"/>\n  <capstan:drive joint="j2" name="m2"/>\n'
body += pulley("pj", "j1", 0.0123) + pulley("pj1", "j2", 0.0087) + pulley("pj2", "j3", 0.0061, "link3")
body += tendon("t", "endless", [("pj", "+"), ("pj1", "+"), ("pj2", "+")], '<capstan:actuator name="m"/>')
write("tsai-lee-fig4.urdf", "fig4",
      "Tsai & Lee 1988, Fig. 4: a single endless tendon from base pulley j over idler j+1 to pulley j+2 "
      "fixed to link 3 (Eq. 7). Links 1 and 2 are also driven directly so that the mechanism is "
      "controllable and the file lints clean; the tendon's row is Eq. 7.", body)

# Example 1: 3-DOF arm, link 1 driven, endless tendons 4-2 and 5-6-3; special proportions
# R4 = R2, R5 = R6 = R3 (Eq. 13, 14).
R2, R3 = 0.0091, 0.0067
body = chain(ARM3)
body += '  <capstan:drive joint="j1" name="m1"/>\n'
body += pulley("p4", "j1", R2) + pulley("p5", "j1", R3)
body += pulley("p2", "j2", R2, "link2") + pulley("p6", "j2", R3)
body += pulley("p3", "j3", R3, "link3")
body += tendon("t4", "endless", [("p4", "+"), ("p2", "+")], '<capstan:actuator name="m4" max_torque="2"/>')
body += tendon("t5", "endless", [("p5", "+"), ("p6", "+"), ("p3", "+")], '<capstan:actuator name="m5" max_torque="2"/>')
write("tsai-lee-example1.urdf", "arm3",
      "Tsai & Lee 1988, Example 1 (Fig. 5): three-DOF arm driven by endless tendons, link 1 driven "
      "directly; radii in the special proportions R4 = R2, R5 = R6 = R3 of Eq. 13.", body)

# Example 2: the Stanford/JPL finger of spec section 4.
body = chain(ARM3)
for p in ("p4", "p5", "p6", "p7"):
    body += pulley(p, "j1", "0.010")
body += pulley("p2", "j2", "0.008", "link2") + pulley("p8", "j2", "0.008") + pulley("p3", "j3", "0.006", "link3")
act = lambda n: f'<capstan:actuator name="{n}" max_tension="40"/>'
body += tendon("t1", "open", [("p4", "+"), ("p2", "+")], act("m1"))
body += tendon("t2", "open", [("p5", "+"), ("p2", "-")], act("m2"))
body += tendon("t3", "open", [("p6", "-"), ("p8", "+"), ("p3", "+")], act("m3"))
body += tendon("t4", "open", [("p7", "-"), ("p8", "-"), ("p3", "-")], act("m4"))
write("tsai-lee-finger.urdf", "finger",
      "Tsai & Lee 1988, Example 2 (Fig. 6): the Stanford/JPL finger, four open tendons; "
      "z1 is perpendicular to z2, z2 parallel to z3 (spec section 4).", body)

# Example 3: six-DOF manipulator, link 1 driven, 20 pulleys, 5 endless tendons, equal radii per axis (Eq. 32).
SIX = [("0 0 1", "0 0 0.05", 0.1, "z"), ("0 1 0", "0 0 0.1", 0.25, "x"), ("0 1 0", "0.25 0 0", 0.2, "x"),
       ("1 0 0", "0.2 0 0", 0.05, "x"), ("0 1 0", "0.05 0 0", 0.05, "x"), ("1 0 0", "0.05 0 0", 0.03, "x")]
R = {7: 0.0131, 2: 0.0113, 3: 0.0097, 4: 0.0083, 5: 0.0071, 6: 0.0059}
for k in (8, 9, 10, 11):
    R[k] = R[7]
for k in (12, 13, 14, 15):
    R[k] = R[2]
for k in (16, 17, 18):
    R[k] = R[3]
for k in (19, 20):
    R[k] = R[4]
R[21] = R[5]
AXIS = {**{k: 1 for k in range(7, 12)}, **{k: 2 for k in range(12, 16)}, **{k: 3 for k in range(16, 19)},
        19: 4, 20: 4, 21: 5}
body = chain(SIX)
body += '  <capstan:drive joint="j1" name="m1"/>\n'
for k in range(2, 7):
    body += pulley(f"p{k}", f"j{k}", R[k], f"link{k}")
for k in range(7, 22):
    body += pulley(f"p{k}", f"j{AXIS[k]}", R[k])
routes = [
    [(7, "+"), (2, "+")],
    [(8, "+"), (12, "+"), (3, "+")],
    [(9, "+"), (13, "+"), (16, "+"), (4, "+")],
    [(10, "+"), (14, "+"), (17, "+"), (19, "-"), (5, "-")],
    [(11, "+"), (15, "+"), (18, "-"), (20, "-"), (21, "-"), (6, "+")],
]
for t, route in enumerate(routes, start=7):
    body += tendon(f"t{t}", "endless", [(f"p{k}", s) for k, s in route], f'<capstan:actuator name="m{t}"/>')
write("tsai-lee-example3.urdf", "six_dof",
      "Tsai & Lee 1988, Example 3 (Fig. 7): six-DOF manipulator, link 1 driven, pulleys 2-6 fixed to "
      "links 2-6, idlers 7-21, five endless tendons routed to reproduce the signs of Eq. 31; radii "
      "equal per axis as for Eq. 32.", body)

#!/usr/bin/env python3
"""A headless MuJoCo picture of capstan's spatial tendons (docs/mjcf.md).

Usage: MUJOCO_GL=egl python tools/peers/render_spatial.py MJCF OUT.png Q1,Q2,...
(MJCF from ``capstan convert ... --to mjcf --tendons spatial``; the joint
values in qpos order). Pulleys are drawn orange, links translucent.
Not run by the tests.
"""
import sys

import mujoco
from PIL import Image
m = mujoco.MjModel.from_xml_path(sys.argv[1])
for g in range(m.ngeom):
    nm = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
    m.geom_rgba[g] = [0.95, 0.7, 0.2, 1] if nm.startswith("pulley_") else [0.6, 0.65, 0.75, 0.25]
m.tendon_width[:] = 0.0012
m.vis.headlight.ambient[:] = [0.5, 0.5, 0.5]
m.vis.headlight.diffuse[:] = [0.6, 0.6, 0.6]
d = mujoco.MjData(m)
d.qpos[:] = [float(x) for x in sys.argv[3].split(",")]
mujoco.mj_forward(m, d)
r = mujoco.Renderer(m, 480, 640)
cam = mujoco.MjvCamera()
cam.lookat[:] = [0.07, 0.0, 0.13]; cam.distance = 0.30; cam.azimuth = 75; cam.elevation = -15
opt = mujoco.MjvOption()
r.update_scene(d, cam, opt)
scn = r.scene
img = r.render()
Image.fromarray(img).save(sys.argv[2])

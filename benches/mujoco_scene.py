"""The MuJoCo peer of our scene step: an MJCF built from the URDF's own elements, at the same step.

usage: mujoco_scene.py URDF SECONDS DT STROKE_STIFFNESS_N_PER_M SCENE_MODES_HZ
Reads the URDF with xml.etree and builds the MJCF from its elements — nothing of the geometry is
written by hand: the root link (the floor) welded to the world, the floating joint's child (the
cabinet) a free body, every other link a body on its revolute (hinge) or prismatic (slide)
joint with the link's inertial; each drake:ball_constraint closes its chain with an
<equality><connect> between two sites at the constraint's points; each drake:linear_bushing_rpy
(a coil spring, force stiffness only) is a light helper body at frame A on three slides along
A's axes with the bushing's stiffnesses, its origin connected to frame C's origin (where the
scene applies the spring force). Each damper stroke (prismatic joint) is sprung with
STROKE_STIFFNESS, the damper's zero-field stiffness, its spring relaxed at full extension (the
stroke joint's zero is the static stroke q* of its mrsim:mr_damper, so the spring carries the
rest force -k q* the scene's dampers carry). Gravity -9.80665 z (the scene's G; Drake's default
is 9.81), implicitfast, the default (Newton) solver, timestep DT, no contacts (no geometry).

Before timing, the model's six rigid-body modes are checked against SCENE_MODES_HZ (comma-
separated, what `mrsim modes --source scene` prints): Newton iterations on the step map find
the static equilibrium, mjd_transitionFD linearizes one step there, and the six lightly damped
eigenvalue pairs of the discrete A give the frequencies; both sets, sorted, must agree within
1 %. This model is undamped, while `mrsim modes` prints damped frequencies (Im lambda with the
dampers' c_po,0: 0.9 % lower on the Pyramid, 1.8 % on the Vee); the scene's undamped ones
(scene::Linearization::undamped_frequencies_hz) compare like with like. The scene's default
strut legs also leave out the rod's axial inertia, which the URDF's chain carries here (0.2-0.4 %
lower frequencies). Then SECONDS at DT
of mj_step from the URDF's pose are timed. Prints the model's size, both sets of modes, then the
wall time per step [s] on the last line (what `mrsim bench` reads).
Installed by scripts/bench only (mujoco==3.17.0).
"""
import sys
import time
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

NS = {"drake": "http://drake.mit.edu", "mrsim": "urn:mrsim:urdf:1"}
G = 9.80665  # models::units::G, the scene's gravity
# A spring's helper body rides with its seat: its mass adds to the payload's, but the lighter it is
# the softer its (soft) connect: MuJoCo's constraint stiffness scales with the effective mass it
# acts on, about m / (1 - dmax) / (2 DT)^2. 1e-3 kg lowered the softest mode by 1.6 % at 1 ms;
# 0.03 kg (7.5e7 N/m, 4500 times a spring's axial stiffness) leaves every mode within 0.03 % of
# its limit for hard constraints, and adds 0.12 kg to 544 kg. Its weight is compensated.
HELPER_KG = 0.03
TOLERANCE = 0.01

if len(sys.argv) != 6:
    sys.exit(__doc__)
urdf, seconds, dt, stiffness = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
scene_hz = sorted(float(f) for f in sys.argv[5].split(","))
if len(scene_hz) != 6:
    sys.exit(f"SCENE_MODES_HZ must list six frequencies, got {len(scene_hz)}")


def fail(message):
    sys.exit(f"mujoco_scene.py: {urdf}: {message}")


def vec(text):
    return [float(x) for x in text.split()]


def pose(el):
    """The (xyz, rpy) strings of an element's <origin>, identity if it has none."""
    o = el.find("origin")
    return ("0 0 0", "0 0 0") if o is None else (o.get("xyz", "0 0 0"), o.get("rpy", "0 0 0"))


robot = ET.parse(urdf).getroot()
links = {link.get("name"): link for link in robot.findall("link")}
joints = robot.findall("joint")
children = {}
for j in joints:
    children.setdefault(j.find("parent").get("link"), []).append(j)
roots = set(links) - {j.find("child").get("link") for j in joints}
if len(roots) != 1:
    fail(f"expected one root link, found {sorted(roots)}")
(root,) = roots
# Each stroke's spring is relaxed at full extension: stroke joint zero is q* (< 0) from there.
q_star = {d.get("stroke_joint"): float(d.get("q_star_m")) for d in robot.findall("mrsim:mr_damper", NS)}

# URDF rpy is fixed-axis roll, pitch, yaw: MuJoCo's extrinsic "XYZ" sequence.
mjcf = ET.Element("mujoco", model=robot.get("name"))
ET.SubElement(mjcf, "compiler", angle="radian", eulerseq="XYZ", autolimits="true")
ET.SubElement(mjcf, "option", timestep=repr(dt), integrator="implicitfast", gravity=f"0 0 {-G}")
world = ET.SubElement(mjcf, "worldbody")
equality = ET.SubElement(mjcf, "equality")
# MuJoCo's default equality constraints are soft enough to let the cabinet sag visibly: stiffen
# them to the fastest stable time constant (2 DT, critically damped) and nearly hard impedance.
hard = dict(solref=f"{2 * dt!r} 1", solimp="0.9999 0.9999 0.001 0.5 2")


def add_inertial(body, name):
    i = links[name].find("inertial")
    if i is None:
        fail(f"link {name} has no <inertial>")
    xyz, rpy = pose(i)
    t = {k: float(v) for k, v in i.find("inertia").attrib.items()}
    inertia = np.array([[t[f"i{a}{b}" if f"i{a}{b}" in t else f"i{b}{a}"] for b in "xyz"] for a in "xyz"])
    # MJCF's fullinertia takes no orientation: turn the tensor into the link frame (URDF rpy).
    quat, rot = np.zeros(4), np.zeros(9)
    mujoco.mju_euler2Quat(quat, np.array(vec(rpy)), "XYZ")
    mujoco.mju_quat2Mat(rot, quat)
    inertia = rot.reshape(3, 3) @ inertia @ rot.reshape(3, 3).T
    ET.SubElement(body, "inertial", pos=xyz, mass=i.find("mass").get("value"), fullinertia=" ".join(
        repr(float(inertia[a, b])) for a, b in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))))


bodies = {root: ET.SubElement(world, "body", name=root)}  # no joint: welded to the world at its origin
add_inertial(bodies[root], root)
strokes = []


def add_children(parent):
    for j in children.get(parent, []):
        child, kind, (xyz, rpy) = j.find("child").get("link"), j.get("type"), pose(j)
        if kind == "floating":
            # MuJoCo allows a free joint only on a child of the world; the root is welded at the
            # world's origin, so the joint's origin in the root's frame is its pose in the world.
            if parent != root:
                fail(f"floating joint {j.get('name')} is not on the root link")
            body = ET.SubElement(world, "body", name=child, pos=xyz, euler=rpy)
            ET.SubElement(body, "freejoint", name=j.get("name"))
        else:
            body = ET.SubElement(bodies[parent], "body", name=child, pos=xyz, euler=rpy)
            if kind in ("revolute", "continuous", "prismatic"):
                axis = j.find("axis")
                attrs = dict(name=j.get("name"), type="slide" if kind == "prismatic" else "hinge",
                             axis="1 0 0" if axis is None else axis.get("xyz"))
                limit = j.find("limit")
                if kind != "continuous" and limit is not None and "lower" in limit.attrib:
                    attrs["range"] = f"{limit.get('lower')} {limit.get('upper')}"
                if kind == "prismatic":
                    attrs.update(stiffness=repr(stiffness), springref=repr(-q_star.get(j.get("name"), 0.0)))
                    strokes.append(j.get("name"))
                if j.find("dynamics") is not None:
                    attrs["damping"] = j.find("dynamics").get("damping", "0")
                ET.SubElement(body, "joint", **attrs)
            elif kind != "fixed":
                fail(f"joint {j.get('name')} of type {kind} is not supported")
        bodies[child] = body
        add_inertial(body, child)
        add_children(child)


add_children(root)
frames = {f.get("name"): (f.get("link"), f.get("xyz", "0 0 0"), f.get("rpy", "0 0 0"))
          for f in robot.findall("frame")}
frame = lambda name: frames.get(name, (name, "0 0 0", "0 0 0"))  # noqa: E731 (a link is its own frame)


def connect(name, body_a, p_a, body_b, p_b):
    ET.SubElement(bodies[body_a], "site", name=f"{name}_a", pos=p_a)
    ET.SubElement(bodies[body_b], "site", name=f"{name}_b", pos=p_b)
    ET.SubElement(equality, "connect", name=name, site1=f"{name}_a", site2=f"{name}_b", **hard)


for n, ball in enumerate(robot.findall("drake:ball_constraint", NS)):
    get = lambda tag, attr: ball.find(f"drake:ball_constraint_{tag}", NS).get(attr)  # noqa: E731
    connect(f"ball{n + 1}", get("body_A", "name"), get("p_AP", "value"),
            get("body_B", "name"), get("p_BQ", "value"))

helpers = []
for n, bushing in enumerate(robot.findall("drake:linear_bushing_rpy", NS)):
    get = lambda tag: bushing.find(f"drake:bushing_{tag}", NS)  # noqa: E731
    if any(vec(get(t).get("value")) != [0.0] * 3 for t in ("torque_stiffness", "torque_damping")):
        fail(f"bushing {n + 1} has torque stiffness or damping; only force-only bushings are modelled")
    (link_a, xyz_a, rpy_a), (link_c, xyz_c, _) = (frame(get(f).get("name")) for f in ("frameA", "frameC"))
    # The bushing's force is K p_AoCo in A's axes (small rotations): three sprung slides along A's
    # axes from Ao, their end pinned to Co; the helper's axes stay A's (it only translates).
    name = f"bushing{n + 1}"
    helper = ET.SubElement(bodies[link_a], "body", name=name, pos=xyz_a, euler=rpy_a, gravcomp="1")
    ET.SubElement(helper, "inertial", pos="0 0 0", mass=repr(HELPER_KG), diaginertia="1e-6 1e-6 1e-6")
    k, c = vec(get("force_stiffness").get("value")), vec(get("force_damping").get("value"))
    for axis, ki, ci in zip(("1 0 0", "0 1 0", "0 0 1"), k, c):
        ET.SubElement(helper, "joint", type="slide", axis=axis, stiffness=repr(ki), damping=repr(ci))
    bodies[name] = helper
    helpers.append(name)
    connect(f"{name}_seat", name, "0 0 0", link_c, xyz_c)

model = mujoco.MjModel.from_xml_string(ET.tostring(mjcf, encoding="unicode"))
data = mujoco.MjData(model)
mujoco.mj_kinematics(model, data)
urdf_pose = model.qpos0.copy()
for h in helpers:  # the URDF's pose puts each helper on its seat: Co from Ao in A's axes
    adr, site = model.jnt_qposadr[model.body(h).jntadr[0]], lambda end: data.site(f"{h}_seat_{end}").xpos
    urdf_pose[adr:adr + 3] = data.body(h).xmat.reshape(3, 3).T @ (site("b") - site("a"))
data.qpos[:] = urdf_pose
print(f"mujoco {mujoco.__version__}: {model.nbody - 1} bodies (the world aside), {model.njnt} joints "
      f"({len(strokes)} strokes), {model.neq} equality constraints (connect), {model.nv} dofs")


def linearize(d):
    """The discrete transition matrix A of one mj_step about d's state (central differences)."""
    n = 2 * model.nv + model.na
    a = np.zeros((n, n))
    mujoco.mj_forward(model, d)
    mujoco.mjd_transitionFD(model, d, 1e-6, True, a, None, None, None)
    return a


# Static equilibrium: the fixed point of the step map x -> f(x), by Newton steps
# x <- x - (A - I)^-1 (f(x) - x) with A = df/dx from mjd_transitionFD. A's eigenvalues near 1 are
# exp(i w DT), far enough from 1 for the solve; two or three steps reach rounding.
probe = mujoco.MjData(model)
for it in range(20):
    probe.qpos[:], probe.qvel[:], probe.time = data.qpos, data.qvel, 0.0
    mujoco.mj_step(model, probe)
    dq = np.zeros(model.nv)  # f(x) - x in the tangent space
    mujoco.mj_differentiatePos(model, dq, 1.0, data.qpos, probe.qpos)
    residual = np.concatenate([dq, probe.qvel - data.qvel])
    if np.abs(residual[model.nv:]).max() < 1e-6 * dt:  # accelerations below 1e-6 m/s^2
        break
    a = linearize(data)
    step = np.linalg.solve(a - np.eye(len(a)), -residual)
    mujoco.mj_integratePos(model, data.qpos, step[:model.nv], 1.0)
    data.qvel[:] += step[model.nv:]
else:
    fail(f"no static equilibrium after {it + 1} Newton steps (residual {np.abs(residual).max():.3g})")
mujoco.mj_forward(model, data)
free = [model.jnt_qposadr[i] for i in range(model.njnt) if model.jnt_type[i] == mujoco.mjtJoint.mjJNT_FREE]
moved = max((np.linalg.norm(data.qpos[a:a + 3] - urdf_pose[a:a + 3]) for a in free), default=0.0)
print(f"static equilibrium in {it} Newton steps: free bodies {1e3 * moved:.3f} mm from the URDF's pose, "
      f"largest constraint violation {np.abs(data.efc_pos[:data.ne]).max():.1e} m")

# Modes: the discrete eigenvalues z = exp(lambda DT). The model has no damping, so the six
# rigid-body modes lie on the unit circle; the stiffened constraints' own dynamics are
# critically damped at 1 / (2 DT) and far inside it. Keep the six pairs with the smallest
# damping ratio; frequency |lambda| / 2 pi (= Im lambda / 2 pi for undamped modes).
lam = np.log(np.linalg.eigvals(linearize(data)).astype(complex)) / dt
lam = lam[lam.imag > 1e-9]
lam = lam[np.argsort(-lam.real / np.abs(lam))]
ours = sorted(np.abs(lam[:6]) / (2 * np.pi))
zeta = -lam.real / np.abs(lam)
print(f"modes, damping ratio at most {zeta[:6].max():.1e} (the next pair: {zeta[6]:.2f})")
rel = [abs(m / s - 1) for m, s in zip(ours, scene_hz)]
print("  MuJoCo [Hz], sorted: " + " ".join(f"{f:.5f}" for f in ours))
print("  scene  [Hz], sorted: " + " ".join(f"{f:.5f}" for f in scene_hz))
print("  relative difference: " + " ".join(f"{r:.2%}" for r in rel) + f" (max {max(rel):.3%})")
if max(rel) > TOLERANCE:
    fail(f"the MuJoCo model's modes {[round(float(f), 5) for f in ours]} Hz differ from the scene's "
         f"{[round(f, 5) for f in scene_hz]} Hz by more than {TOLERANCE:.0%} (sorted, compared in order)")

# Time SECONDS at DT from the URDF's pose (at rest), as drake_scene.py does.
mujoco.mj_resetData(model, data)
data.qpos[:] = urdf_pose
steps = round(seconds / dt)
start = time.perf_counter()
for _ in range(steps):
    mujoco.mj_step(model, data)
elapsed = time.perf_counter() - start
if not np.isfinite(data.qpos).all() or np.abs(data.efc_pos[:data.ne]).max() > 1e-3:
    fail("the simulation diverged or came apart at its constraints")
print(f"{steps} steps of {dt} s in {elapsed:.2f} s")
print(elapsed / steps)

"""The peer of our scene step: Drake's MultibodyPlant on the same URDF, at the same step.

usage: drake_scene.py URDF SECONDS DT STROKE_STIFFNESS_N_PER_M
Loads the configuration as Drake reads our URDF — the legs' revolute, prismatic and (through
drake:ball_constraint) ball-closed chains, the coil springs as drake:linear_bushing_rpy — welds
the floor to the world, gives each damper's stroke a prismatic spring of the damper's zero-field
stiffness (the elastic part the master's forces otherwise supply), relaxed at the damper's full
extension as in the scene (the stroke joint's zero is the equilibrium stroke q*, `q_star_m` of
its mrsim:mr_damper), as benches/mujoco_scene.py's, and simulates SECONDS at DT with the
discrete SAP solver from the URDF's pose. Prints the plant's size and how far the cabinet ends
from that pose (without damping it swings about its equilibrium, which MuJoCo finds 13 mm away:
tens of millimetres), then the wall time per step [s] on the last line (what `xtask bench`
reads). Installed by scripts/bench only.
"""
import sys
import time
import xml.etree.ElementTree as ET

from pydrake.all import (AddMultibodyPlant, DiagramBuilder, MultibodyPlantConfig, Parser, PrismaticJoint,
                         PrismaticSpring, RigidTransform, RollPitchYaw, Simulator)

if len(sys.argv) != 5:
    sys.exit(__doc__)
urdf, seconds, dt, stiffness = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
builder = DiagramBuilder()
config = MultibodyPlantConfig(time_step=dt, discrete_contact_approximation="sap")
plant, _ = AddMultibodyPlant(config, builder)
(model,) = Parser(plant).AddModels(urdf)
plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("floor", model), RigidTransform())
NS = {"mrsim": "urn:mrsim:urdf:1"}
robot = ET.parse(urdf).getroot()
q_star = {d.get("stroke_joint"): float(d.get("q_star_m")) for d in robot.findall("mrsim:mr_damper", NS)}
# Drake drops the URDF's floating joint and leaves the cabinet a free body at the world's origin:
# it starts where the joint's origin puts it (on the welded floor, whose frame is the world's).
floating = [j for j in robot.findall("joint") if j.get("type") == "floating"]
if len(floating) != 1 or floating[0].find("parent").get("link") != "floor":
    sys.exit(f"drake_scene.py: {urdf}: expected one floating joint, from the floor link")
(float_joint,) = floating
origin = float_joint.find("origin")
origin = {} if origin is None else origin.attrib
xyz = [float(x) for x in origin.get("xyz", "0 0 0").split()]
rpy = [float(x) for x in origin.get("rpy", "0 0 0").split()]
cabinet = plant.GetBodyByName(float_joint.find("child").get("link"), model)
plant.SetDefaultFloatingBaseBodyPose(cabinet, RigidTransform(RollPitchYaw(rpy), xyz))
strokes = [plant.get_joint(i) for i in plant.GetJointIndices(model)
           if isinstance(plant.get_joint(i), PrismaticJoint)]
for joint in strokes:
    if joint.name() not in q_star:
        sys.exit(f"drake_scene.py: {urdf}: the stroke {joint.name()} has no mrsim:mr_damper")
    plant.AddForceElement(PrismaticSpring(joint, -q_star[joint.name()], stiffness))
plant.Finalize()
print(f"{plant.num_bodies()} bodies, {plant.num_joints()} joints ({len(strokes)} strokes), "
      f"{plant.num_constraints()} ball constraints, {plant.num_force_elements()} force elements")
simulator = Simulator(builder.Build())
simulator.Initialize()
context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
start_m = plant.EvalBodyPoseInWorld(context, cabinet).translation()
start = time.perf_counter()
simulator.AdvanceTo(seconds)
elapsed = time.perf_counter() - start
moved_m = plant.EvalBodyPoseInWorld(context, cabinet).translation() - start_m
steps = round(seconds / dt)
print(f"the cabinet moved {1e3 * moved_m[0]:.2f}, {1e3 * moved_m[1]:.2f}, {1e3 * moved_m[2]:.2f} mm")
print(f"{steps} steps of {dt} s in {elapsed:.2f} s")
print(elapsed / steps)

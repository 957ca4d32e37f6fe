"""The peer of our scene step: Drake's MultibodyPlant on the same URDF, at the same step.

usage: drake_scene.py URDF SECONDS DT STROKE_STIFFNESS_N_PER_M
Loads the configuration as Drake reads our URDF — the legs' revolute, prismatic and (through
drake:ball_constraint) ball-closed chains, the coil springs as drake:linear_bushing_rpy — welds
the floor to the world, gives each damper's stroke a prismatic spring of the damper's zero-field
stiffness (the elastic part the master's forces otherwise supply), and simulates SECONDS at DT
with the discrete SAP solver from the URDF's pose. Prints the plant's size, then the wall time
per step [s] on the last line (what `mrsim bench` reads). Installed by scripts/bench only.
"""
import sys
import time

from pydrake.all import (AddMultibodyPlant, DiagramBuilder, MultibodyPlantConfig, Parser, PrismaticJoint,
                         PrismaticSpring, RigidTransform, Simulator)

if len(sys.argv) != 5:
    sys.exit(__doc__)
urdf, seconds, dt, stiffness = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
builder = DiagramBuilder()
config = MultibodyPlantConfig(time_step=dt, discrete_contact_approximation="sap")
plant, _ = AddMultibodyPlant(config, builder)
(model,) = Parser(plant).AddModels(urdf)
plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("floor", model), RigidTransform())
strokes = [plant.get_joint(i) for i in plant.GetJointIndices(model)
           if isinstance(plant.get_joint(i), PrismaticJoint)]
for joint in strokes:
    plant.AddForceElement(PrismaticSpring(joint, 0.0, stiffness))
plant.Finalize()
print(f"{plant.num_bodies()} bodies, {plant.num_joints()} joints ({len(strokes)} strokes), "
      f"{plant.num_constraints()} ball constraints, {plant.num_force_elements()} force elements")
simulator = Simulator(builder.Build())
simulator.Initialize()
start = time.perf_counter()
simulator.AdvanceTo(seconds)
elapsed = time.perf_counter() - start
steps = round(seconds / dt)
print(f"{steps} steps of {dt} s in {elapsed:.2f} s")
print(elapsed / steps)

"""The 4-leg co-simulation driven by an fmpy master in Python, as a user of fmpy alone would write
it: four MRDamperLeg FMU instances (Skyhook) and a small-angle rigid plant in NumPy stepped with
RK4 and the damper forces held over each 1 ms step — the same loop as `mrsim run`.

usage: fmpy_cosim.py FMU PLANT.json SECONDS   (prints wall seconds per simulated second)
PLANT.json (written by `mrsim bench`) holds the plant matrices and the floor record.
"""
import json
import sys
import tempfile
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu, plant_path, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
cfg = json.load(open(plant_path))
M, K = np.array(cfg["mass"]), np.array(cfg["stiffness"])
L, P = np.array(cfg["lambda"]), np.array(cfg["points"])
qs, fs = np.array(cfg["q_star"]), np.array(cfg["static_force"])
disp, vel, acc = (np.array(cfg["floor"][k]) for k in ("disp", "vel", "acc"))
dt = cfg["dt"]
Minv = np.linalg.inv(M)
unzip = extract(fmu, tempfile.mkdtemp())
md = read_model_description(unzip)
vr = {v.name: v.valueReference for v in md.modelVariables}
# The Skyhook value of the FMU's control_mode Integer, by its name in the variable's
# description ("control law: 1=off, 2=passive_on, 3=skyhook, ...").
mode = next(v for v in md.modelVariables if v.name == "control_mode")
skyhook = next(int(item.split("=")[0]) for item in mode.description.split(": ", 1)[1].split(", ")
               if item.split("=")[1] == "skyhook")
ins = [vr[n] for n in ["stroke_m", "stroke_velocity_mps", "stroke_acceleration_mps2", "upper_velocity_z_mps",
                       "upper_displacement_z_m", "force_command_n", "temperature_c"]]
force_vr = [vr["damper_force_n"]]
legs = []
for i in range(len(qs)):
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="MRDamperLeg", instanceName=f"leg{i}")
    s.instantiate(loggingOn=False)
    s.setReal([vr["q_star_m"]], [float(qs[i])])
    s.setInteger([vr["control_mode"]], [skyhook])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    legs.append(s)


def six(v):
    return np.array([v[0], v[1], v[2], 0.0, 0.0, 0.0])


def floor(t):
    x = min(t / dt, disp.shape[1] - 1.000001)
    i = int(x)
    f = x - i
    return [six(a[:, i] + f * (a[:, i + 1] - a[:, i])) for a in (disp, vel, acc)]


def accel(x, forces, w):
    return Minv @ (K @ (w - x) + L.T @ (forces - fs))


x, v, a = np.zeros(6), np.zeros(6), np.zeros(6)
steps = int(round(seconds / dt))
start = time.perf_counter()
for k in range(steps):
    t = k * dt
    w, wd, wdd = floor(t)
    forces = np.zeros(len(legs))
    for i, s in enumerate(legs):
        p = P[i]
        vz = v[2] + v[3] * p[1] - v[4] * p[0]
        z = x[2] + x[3] * p[1] - x[4] * p[0]
        u = [qs[i] + L[i] @ (x - w), L[i] @ (v - wd), L[i] @ (a - wdd), vz, z, 0.0, 25.0]
        s.setReal(ins, [float(c) for c in u])
        forces[i] = s.getReal(force_vr)[0]
        s.doStep(t, dt)
    wm, wn = floor(t + 0.5 * dt)[0], floor(t + dt)[0]
    k1 = (v, accel(x, forces, w))
    k2 = (v + 0.5 * dt * k1[1], accel(x + 0.5 * dt * k1[0], forces, wm))
    k3 = (v + 0.5 * dt * k2[1], accel(x + 0.5 * dt * k2[0], forces, wm))
    k4 = (v + dt * k3[1], accel(x + dt * k3[0], forces, wn))
    x = x + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
    v = v + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    a = accel(x, forces, wn)
elapsed = time.perf_counter() - start
print(elapsed / seconds)

"""Times fmpy's Python master stepping the MRDamperLeg FMU: set inputs, doStep, get outputs.

usage: fmpy_dostep.py FMU STEPS   (prints the nanoseconds per step on the last line)
"""
import math
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu, steps = sys.argv[1], int(sys.argv[2])
unzip = extract(fmu, tempfile.mkdtemp())
md = read_model_description(unzip)
vr = {v.name: v.valueReference for v in md.modelVariables}
inputs = [vr[n] for n in ["stroke_m", "stroke_velocity_mps", "upper_velocity_z_mps"]]
outputs = [vr["damper_force_n"], vr["current_a"]]
s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="MRDamperLeg", instanceName="bench")
s.instantiate(loggingOn=False)
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
h = 1e-3
start = time.perf_counter_ns()
for k in range(steps):
    t = k * h
    s.setReal(inputs, [-0.0762 + 0.006 * math.sin(12.6 * t), 0.075 * math.cos(12.6 * t), 0.06 * math.cos(21.4 * t)])
    s.doStep(t, h)
    s.getReal(outputs)
elapsed = time.perf_counter_ns() - start
s.terminate()
s.freeInstance()
print(elapsed / steps)

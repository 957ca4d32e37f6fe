"""Loads and steps the FMU in OSP's libcosim (libcosimpy), a second independent importer.

usage: fmu_libcosim.py FMU OUT.json MODE
Constant inputs and the control_mode Integer (value reference 100) are set as initial values;
after 100 steps of 1 ms the last output values are written as JSON for the Rust test to compare
with the library.
"""
import json
import sys

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

fmu, out, mode = sys.argv[1], sys.argv[2], int(sys.argv[3])
execution = CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms in nanoseconds
index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="leg1"))
observer = CosimObserver.create_last_value()
execution.add_observer(observer)
inputs = {0: -0.07, 1: 0.12, 2: 1.5, 3: 0.2, 4: 0.004, 5: 0.0, 6: 40.0}
for vr, value in inputs.items():
    execution.real_initial_value(index, vr, value)
if not execution.integer_initial_value(index, 100, mode):
    print(f"libcosim: cannot set control_mode = {mode}", file=sys.stderr)
    sys.exit(1)
if not execution.step(100):
    print("libcosim: stepping failed", file=sys.stderr)
    sys.exit(1)
values = observer.last_real_values(index, [50, 51, 52, 53, 54])
json.dump({"inputs": inputs, "mode": mode, "steps": 100, "outputs": values}, open(out, "w"))
print("libcosim: stepped 100 times")

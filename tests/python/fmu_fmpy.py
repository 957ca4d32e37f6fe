"""Validates the FMU with fmpy and simulates it, with an input table, in every control mode.

usage: fmu_fmpy.py FMU INPUTS.csv OUTDIR STEP STOP
Writes OUTDIR/outputs_MODE.csv (time_s and the five outputs, floats in full precision).
"""
import csv
import sys

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

fmu, inputs_csv, outdir, step, stop = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
problems = validate_fmu(fmu)
if problems:
    print("validate_fmu found problems:", *problems, sep="\n  ", file=sys.stderr)
    sys.exit(1)

with open(inputs_csv) as f:
    rows = list(csv.reader(f))
names = rows[0]
table = np.array([tuple(float(x) for x in r) for r in rows[1:]], dtype=[(n, np.float64) for n in names])
outputs = ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]
for mode in [1, 2, 3, 4, 5]:
    result = simulate_fmu(fmu, stop_time=stop, output_interval=step, input=table,
                          start_values={"control_mode": mode}, output=outputs)
    with open(f"{outdir}/outputs_{mode}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + outputs)
        for row in result:
            w.writerow([repr(float(x)) for x in row])
print("fmpy: validated and simulated 5 modes")

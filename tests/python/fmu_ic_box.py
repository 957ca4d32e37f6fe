"""Runs the leg FMU as the IC box with FMPy from an accelerometer signal.

usage: fmu_ic_box.py FMU INPUTS.csv OUTDIR STEP STOP
Validates the FMU, then simulates it with `sensing` = 1 (ic-box) under Skyhook (3) and Sliding Mode
(4), the input table giving the stroke, its rates, the temperature and the three accelerometer
readings but no upper-attachment velocity or displacement (the box estimates them). Writes
OUTDIR/ic_box_MODE.csv (time_s and the five outputs, floats in full precision).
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
if "upper_velocity_z_mps" in names or "accel_z_body_mps2" not in names:
    sys.exit("the input table must give the accelerometer and not the upper attachment's velocity")
table = np.array([tuple(float(x) for x in r) for r in rows[1:]], dtype=[(n, np.float64) for n in names])
outputs = ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]
for mode in [3, 4]:
    result = simulate_fmu(fmu, stop_time=stop, output_interval=step, input=table,
                          start_values={"control_mode": mode, "sensing": 1, "ic_box_seed": 7}, output=outputs)
    with open(f"{outdir}/ic_box_{mode}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + outputs)
        for row in result:
            w.writerow([repr(float(x)) for x in row])
print("fmpy: validated and simulated the IC box under Skyhook and Sliding Mode")

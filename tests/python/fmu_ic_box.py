"""Runs the leg FMU as the IC box with FMPy from an accelerometer signal.

usage: fmu_ic_box.py FMU INPUTS.csv OUTDIR STEP STOP
Validates the FMU, then simulates it with `sensing` = 1 (ic-box) under Skyhook (3) and Sliding Mode
(4), the input table giving the stroke, its rates, the temperature and the three accelerometer
readings but no upper-attachment velocity or displacement (the box estimates them). Writes
OUTDIR/ic_box_MODE.csv (time_s and the five outputs, floats in full precision).
"""
import sys

from fmpy import simulate_fmu

from fmu_checks import validated_inputs, write_outputs

fmu, inputs_csv, outdir, step, stop = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
table = validated_inputs(fmu, inputs_csv)
names = table.dtype.names
if "upper_velocity_z_mps" in names or "accel_z_body_mps2" not in names:
    sys.exit("the input table must give the accelerometer and not the upper attachment's velocity")
outputs = ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]
for mode in [3, 4]:
    result = simulate_fmu(fmu, stop_time=stop, output_interval=step, input=table,
                          start_values={"control_mode": mode, "sensing": 1, "ic_box_seed": 7}, output=outputs)
    write_outputs(f"{outdir}/ic_box_{mode}.csv", outputs, result)
print("fmpy: validated and simulated the IC box under Skyhook and Sliding Mode")

"""Validates the FMU with fmpy and simulates it, with an input table, in every control mode.

usage: fmu_fmpy.py FMU INPUTS.csv OUTDIR STEP STOP
Writes OUTDIR/outputs_MODE.csv (time_s and the five outputs, floats in full precision).
"""
import sys

from fmpy import simulate_fmu

from fmu_checks import validated_inputs, write_outputs

fmu, inputs_csv, outdir, step, stop = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
table = validated_inputs(fmu, inputs_csv)
outputs = ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]
for mode in [1, 2, 3, 4, 5]:
    result = simulate_fmu(fmu, stop_time=stop, output_interval=step, input=table,
                          start_values={"control_mode": mode}, output=outputs)
    write_outputs(f"{outdir}/outputs_{mode}.csv", outputs, result)
print("fmpy: validated and simulated 5 modes")

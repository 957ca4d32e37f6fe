# Runs the suspension SSP in FMPy and writes the top-corner response for `mrsim metrics`.
# usage: python fmpy_run.py suspension.ssp response.csv STEPS
import csv, sys, time
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

ssp, out, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
names = [f"top_corner_{q}_{a}_{unit}" for q, unit in (("acc", "mps2"), ("rel_disp", "m")) for a in "xyz"]
started = time.perf_counter()
# simulate_ssp reads the archive's .ssv parameter sets but does not apply them: hand them over.
# It cannot set String parameters; the FMUs' String defaults are the default experiment's.
bindings = ParameterSet(name="bindings")
for component in read_ssd(ssp).system.elements:
    for binding in component.parameterBindings:
        for values in binding.parameterValues:
            bindings.parameters += [Parameter(name=f"{component.name}.{p.name}", type=p.type, value=p.value)
                                    for p in values.parameters if p.type != "String"]
# simulate_ssp loops `while time < stop_time` in accumulated floats: half a step short of the
# end gives exactly `steps` steps of 1 ms. Row k holds the values after step k + 1.
result = simulate_ssp(ssp, stop_time=(steps - 0.5) * 1e-3, step_size=1e-3, parameter_set=bindings)
wall = time.perf_counter() - started
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2", "rel_disp_x_m", "rel_disp_y_m", "rel_disp_z_m"])
    for k in range(steps):
        w.writerow([repr((k + 1) * 1e-3)] + [repr(float(result[f"plant.{n}"][k])) for n in names])
print(f"fmpy: {steps} steps in {wall:.2f} s wall")

# Runs the suspension SSP in libcosim and writes the top-corner response for `mrsim metrics`.
# usage: python libcosim_run.py suspension.ssp response.csv STEPS
import csv, ctypes, sys, time
import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy._internal import libcosimc

ssp, out, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
names = [f"top_corner_{q}_{a}_{unit}" for q, unit in (("acc", "mps2"), ("rel_disp", "m")) for a in "xyz"]
log_output_level(CosimLogLevel.ERROR)
started = time.perf_counter()
# libcosim applies the archive's .ssv parameter sets and its step (the OSP annotation) itself.
execution = CosimExecution.from_ssp_file(ssp)
plant = execution.slave_index_from_instance_name("plant")
vr = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
series = CosimObserver.create_time_series(buffer_size=steps + 1)
execution.add_observer(series)
for n in names:
    series.start_time_series(plant, vr[n], CosimVariableType.REAL)
assert execution.step(steps), "libcosim: stepping failed"
wall = time.perf_counter() - started
# libcosimpy 0.0.6's own sample reader drops the last sample: call the C function directly.
get = libcosimc().cosim_observer_slave_get_real_samples
get.restype = ctypes.c_int64
get.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_size_t,
                np.ctypeslib.ndpointer(np.float64), np.ctypeslib.ndpointer(np.int64),
                np.ctypeslib.ndpointer(np.int64)]


def samples(name):
    v, k, t = np.empty(steps + 1), np.empty(steps + 1, np.int64), np.empty(steps + 1, np.int64)
    n = get(ctypes.cast(series.ptr(), ctypes.c_void_p), plant, vr[name], 0, steps + 1, v, k, t)
    return v[1:n]  # sample 0 is the initialized state, sample k the state after step k


columns = [samples(n) for n in names]
step = execution.status().current_time / steps / 1e9  # the archive's step [s], from libcosim's clock
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2", "rel_disp_x_m", "rel_disp_y_m", "rel_disp_z_m"])
    for k in range(steps):
        w.writerow([repr((k + 1) * step)] + [repr(float(c[k])) for c in columns])
print(f"libcosim: {steps} steps in {wall:.2f} s wall")

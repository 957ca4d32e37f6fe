"""Runs the suspension SSP that `mrsim ssp` writes in another co-simulation tool.

usage: ssp_run.py validate SSP
       ssp_run.py fmpy|libcosim SSP OUT.csv STEPS

validate: checks SystemStructure.ssd and every .ssv against the SSP 1.0 schemas FMPy ships.
fmpy / libcosim: runs STEPS communication steps of the archive's default step and writes the
plant's top-corner response at every step after the first as `mrsim metrics --response` reads it
(time_s, acc_{x,y,z}_mps2, rel_disp_{x,y,z}_m), plus the wall time of the run on stderr.

These are the snippets of the README's "Run the suspension in another tool".
"""
import csv
import ctypes
import os
import sys
import time
import zipfile

import numpy as np

AXES = "xyz"
ACC = [f"top_corner_acc_{a}_mps2" for a in AXES]
REL = [f"top_corner_rel_disp_{a}_m" for a in AXES]


def validate(ssp):
    import fmpy.ssp
    from lxml import etree

    schema_dir = os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema")
    schemas = {
        ".ssd": etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureDescription.xsd")),
        ".ssv": etree.XMLSchema(file=os.path.join(schema_dir, "SystemStructureParameterValues.xsd")),
    }
    checked = 0
    with zipfile.ZipFile(ssp) as z:
        for name in z.namelist():
            schema = schemas.get(os.path.splitext(name)[1])
            if schema is None:
                continue
            doc = etree.parse(z.open(name))
            if not schema.validate(doc):
                sys.exit(f"{name} is not valid SSP 1.0: {schema.error_log}")
            checked += 1
    print(f"validate: {checked} files valid against the SSP 1.0 schemas")


def run_fmpy(ssp, steps):
    """FMPy steps every component, then copies the connections (a Jacobi master). It does not
    apply the archive's parameter bindings itself: they are handed over as its parameter_set
    (String parameters it cannot set; the FMUs' defaults are the archive's)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(ssp)
    parameters = ParameterSet(name="bindings")
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    if p.type != "String":
                        parameters.parameters.append(
                            Parameter(name=f"{component.name}.{p.name}", type=p.type, value=p.value)
                        )
    step = 1e-3
    # simulate_ssp loops `while time < stop_time` in accumulated floats: half a step short of
    # the end gives exactly `steps` steps.
    result = simulate_ssp(ssp, stop_time=(steps - 0.5) * step, step_size=step, parameter_set=parameters)
    # Row k holds the values after step k + 1.
    acc = np.array([result[f"plant.{n}"] for n in ACC]).T
    rel = np.array([result[f"plant.{n}"] for n in REL]).T
    return acc, rel, step


def real_samples(observer, slave, vr, count):
    """All samples of one time series (libcosimpy 0.0.6's own reader drops the last one)."""
    from libcosimpy._internal import libcosimc

    get = libcosimc().cosim_observer_slave_get_real_samples
    get.restype = ctypes.c_int64
    get.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_size_t,
                    np.ctypeslib.ndpointer(np.float64), np.ctypeslib.ndpointer(np.int64),
                    np.ctypeslib.ndpointer(np.int64)]
    values, step, t_ns = np.empty(count), np.empty(count, np.int64), np.empty(count, np.int64)
    n = get(ctypes.cast(observer.ptr(), ctypes.c_void_p), slave, vr, 0, count, values, step, t_ns)
    return values[:n]


def run_libcosim(ssp, steps):
    """libcosim reads the archive, applies its parameter sets and its step (the OSP
    FixedStepAlgorithm annotation) itself, and steps every component with the inputs of the
    previous communication point (a Jacobi master)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp)
    plant = execution.slave_index_from_instance_name("plant")
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    series = CosimObserver.create_time_series(buffer_size=steps + 1)
    execution.add_observer(series)
    for name in ACC + REL:
        series.start_time_series(plant, vr[name], CosimVariableType.REAL)
    if not execution.step(steps):
        sys.exit("libcosim: stepping failed")
    # Sample 0 is the initialized state; sample k + 1 the state after step k + 1.
    acc = np.array([real_samples(series, plant, vr[n], steps + 1)[1:] for n in ACC]).T
    rel = np.array([real_samples(series, plant, vr[n], steps + 1)[1:] for n in REL]).T
    return acc, rel, 1e-3


def main():
    tool, ssp = sys.argv[1], sys.argv[2]
    if tool == "validate":
        return validate(ssp)
    out, steps = sys.argv[3], int(sys.argv[4])
    started = time.perf_counter()
    acc, rel, step = {"fmpy": run_fmpy, "libcosim": run_libcosim}[tool](ssp, steps)
    wall = time.perf_counter() - started
    if acc.shape != (steps, 3):
        sys.exit(f"{tool}: {acc.shape[0]} samples, expected {steps}")
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + [f"acc_{a}_mps2" for a in AXES] + [f"rel_disp_{a}_m" for a in AXES])
        for k in range(steps):
            w.writerow([repr((k + 1) * step)] + [repr(float(v)) for v in (*acc[k], *rel[k])])
    print(f"{tool}: {steps} steps in {wall:.2f} s wall", file=sys.stderr)
    print(f"wall_time_s={wall!r}")


if __name__ == "__main__":
    main()

# Runs the suspension SSP in FMPy and writes the top-corner response for `mrsim metrics`.
# usage: python fmpy_run.py suspension.ssp response.csv STEPS
import csv, io, sys, time, zipfile
import xml.etree.ElementTree as ET
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

ssp, out, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
names = [f"top_corner_{q}_{a}_{unit}" for q, unit in (("acc", "mps2"), ("rel_disp", "m")) for a in "xyz"]
archive = zipfile.ZipFile(ssp)
# The archive's step: its OSP FixedStepAlgorithm annotation (simulate_ssp does not read it).
ssd_xml = ET.fromstring(archive.read("SystemStructure.ssd"))
step = float(next(e for e in ssd_xml.iter() if e.tag.endswith("FixedStepAlgorithm")).get("baseStepSize"))


def string_start(fmu, name):
    """The start value of the String variable `name` of the FMU at `fmu` in the archive."""
    md = ET.fromstring(zipfile.ZipFile(io.BytesIO(archive.read(fmu))).read("modelDescription.xml"))
    variable = next(v for v in md.iter("ScalarVariable") if v.get("name") == name)
    return variable.find("String").get("start")


started = time.perf_counter()
# simulate_ssp reads the archive's .ssv parameter sets but does not apply them: hand them over.
# It cannot set String parameters: each must be the FMU's own start value, or the run would
# quietly be another experiment.
bindings = ParameterSet(name="bindings")
for component in read_ssd(ssp).system.elements:
    for binding in component.parameterBindings:
        for values in binding.parameterValues:
            for p in values.parameters:
                if p.type != "String":
                    bindings.parameters.append(Parameter(name=f"{component.name}.{p.name}", type=p.type, value=p.value))
                elif p.value != string_start(component.source, p.name):
                    sys.exit(f"FMPy cannot set the String {component.name}.{p.name} = {p.value!r}: run this archive in libcosim")
# simulate_ssp loops `while time < stop_time` in accumulated floats: half a step short of the
# end gives exactly `steps` steps. Row k holds the values after step k + 1.
result = simulate_ssp(ssp, stop_time=(steps - 0.5) * step, step_size=step, parameter_set=bindings)
wall = time.perf_counter() - started
with open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2", "rel_disp_x_m", "rel_disp_y_m", "rel_disp_z_m"])
    for k in range(steps):
        w.writerow([repr((k + 1) * step)] + [repr(float(result[f"plant.{n}"][k])) for n in names])
print(f"fmpy: {steps} steps in {wall:.2f} s wall")

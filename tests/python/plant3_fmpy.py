"""The FMI 3.0 SuspensionPlant FMU: FMPy's validator, FMPy's simulate_fmu equal to the FMI 2.0
FMU's to the bit (one library serves both), its misuse answered with fmi3Error and a logged
message, and FMU state save/restore and serialization.

usage: plant3_fmpy.py PLANT3.fmu PLANT2.fmu
"""
import ctypes
import math
import sys
import tempfile

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Error
from fmpy.validation import validate_fmu

from fmu_checks import Checks, state_round_trip

fmu3, fmu2 = sys.argv[1], sys.argv[2]
checks = Checks("FMI 3.0 plant suite")
problems = validate_fmu(fmu3)
checks.check("fmpy.validation.validate_fmu finds no problem" + (f": {problems}" if problems else ""), not problems)

# The plant on the reference engine, a damper force on leg 1 from an input table.
t = np.arange(0.0, 1.0, 1e-3)
legs = [f"leg{n}_damper_force_n" for n in range(1, 9)]
table = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in legs])
table["time"], table["leg1_damper_force_n"] = t, 300.0 * np.sin(11 * t)
names = ["cabinet_z_m", "top_corner_acc_x_mps2", "leg1_stroke_m", "leg2_stroke_velocity_mps"]
runs = [simulate_fmu(f, stop_time=1.0, output_interval=1e-3, input=table,
                     start_values={"engine": "reference", "duration_s": 2.0}, output=names) for f in (fmu3, fmu2)]
same = len(runs[0]) == len(runs[1]) and all(np.array_equal(runs[0][n], runs[1][n]) for n in names)
moved = float(np.max(np.abs(runs[0]["leg1_stroke_m"] - runs[0]["leg1_stroke_m"][0]))) > 0.0
checks.check("FMPy simulates the FMI 3.0 plant to the bit of the FMI 2.0 one", same and moved)

unzipdir = str(extract(fmu3, tempfile.mkdtemp()))
md = read_model_description(unzipdir)
VR = {v.name: v.valueReference for v in md.modelVariables}
logged = []


def slave(token=None, engine="reference"):
    x = FMU3Slave(guid=token or md.guid, unzipDirectory=unzipdir, modelIdentifier="SuspensionPlant",
                  instanceName="plant")
    x.instantiate(logMessage=lambda env, status, category, message: logged.append(message.decode()))
    x.setString([VR["engine"]], [engine])
    x.setFloat64([VR["duration_s"]], [2.0])
    return x


def ready(x):
    x.enterInitializationMode(startTime=0.0)
    x.exitInitializationMode()
    return x


def misuse(name, fn, prepare=lambda x: x):
    before = len(logged)
    try:
        fn(prepare(slave()))
    except FMICallException as e:
        said = " / ".join(logged[before:])
        checks.check(f"{name} returns fmi3Error with a logged message ({said})", e.status == fmi3Error and bool(said))
        return
    except Exception as e:
        checks.check(f"{name} ({type(e).__name__}: {e})", "instantiate" in str(e).lower())
        return
    checks.check(name + " (no error returned)", False)


force1 = VR["leg1_damper_force_n"]
misuse("a wrong instantiation token", lambda x: x, lambda x: slave(token="{00000000-0000-0000-0000-000000000000}"))
misuse("doStep before initialization", lambda x: x.doStep(0.0, 1e-3))
misuse("a NaN damper force", lambda x: x.setFloat64([force1], [float("nan")]), ready)
misuse("a parameter after initialization", lambda x: x.setFloat64([VR["mass_kg"]], [300.0]), ready)
misuse("a step past the floor's end", lambda x: x.doStep(0.0, 2.5), ready)
misuse("an unknown configuration", lambda x: (x.setString([VR["config"]], ["tripod"]), ready(x)))
x = ready(slave())
checks.check("fmi3DoStep on a null instance returns fmi3Error",
             x.dll.fmi3DoStep(None, ctypes.c_double(0.0), ctypes.c_double(1e-3), ctypes.c_bool(True), None, None,
                              None, None) == fmi3Error)
x.freeInstance()

s = slave(engine="scene")
ready(s)
forces = [VR[f"leg{n}_damper_force_n"] for n in range(1, 5)]
outputs = [VR[n] for n in names]


def drive(x, k):
    x.setFloat64(forces, [200.0 * math.sin(0.05 * (k + n)) for n in range(4)])
    x.doStep(1e-3 * k, 1e-3)
    return x.getFloat64(outputs)


state_round_trip(checks, s, drive, "scene's outputs")
checks.finish()

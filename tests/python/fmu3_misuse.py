"""The FMI 3.0 leg FMU: FMPy's validator, a simulation equal to the FMI 2.0 FMU's (one library
serves both), and the misuse suite through fmpy's FMU3Slave and ctypes.

usage: fmu3_misuse.py LEG3.fmu LEG2.fmu
Every misuse must return fmi3Error with a logged message (never crash the process): wrong state,
null arguments, NaN inputs, non-positive steps, a foreign FMU state, a wrong instantiation token;
two instances on two threads must agree with one alone; FMU state save/restore and serialization
must reproduce outputs bit for bit; 2000 instantiate/free cycles must not grow the memory.
"""
import ctypes
import math
import sys
import tempfile
import threading

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3Error
from fmpy.validation import validate_fmu

from fmu_checks import Checks, leak_check, state_round_trip

fmu3, fmu2 = sys.argv[1], sys.argv[2]
checks = Checks("FMI 3.0 leg suite")
check = checks.check
problems = validate_fmu(fmu3)
check("fmpy.validation.validate_fmu finds no problem" + (f": {problems}" if problems else ""), not problems)

unzipdir = str(extract(fmu3, tempfile.mkdtemp()))
md = read_model_description(unzipdir)
check("the model description is FMI 3.0 with an instantiation token", md.fmiVersion == "3.0" and md.guid)
VR = {v.name: v.valueReference for v in md.modelVariables}
inputs = [VR[n] for n in ["stroke_m", "stroke_velocity_mps", "stroke_acceleration_mps2", "upper_velocity_z_mps",
                          "upper_displacement_z_m", "force_command_n", "temperature_c"]]
outputs = [VR[n] for n in ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]]
logged = []


def log_message(env, status, category, message):
    logged.append((status, message.decode() if message else ""))


def slave(name="leg", token=None):
    s = FMU3Slave(guid=token or md.guid, unzipDirectory=unzipdir, modelIdentifier="MRDamperLeg",
                  instanceName=name)
    s.instantiate(logMessage=log_message)
    return s


def ready(s):
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    return s


def drive(s, k):
    t = 1e-3 * k
    s.setFloat64(inputs, [-0.0762 + 0.005 * math.sin(9 * t), 0.045 * math.cos(9 * t), -0.4 * math.sin(9 * t),
                          0.05 * math.cos(7 * t), 0.004 * math.sin(7 * t), -200.0 * math.cos(5 * t), 30.0])
    s.doStep(t, 1e-3)
    return s.getFloat64(outputs)


# The same simulation through both versions: FMPy's simulate_fmu with an input table, every law.
t = np.arange(0.0, 0.5, 1e-3)
signals = ["stroke_m", "stroke_velocity_mps", "stroke_acceleration_mps2", "upper_velocity_z_mps",
           "upper_displacement_z_m", "force_command_n", "temperature_c"]
table = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in signals])
table["time"], table["stroke_m"], table["temperature_c"] = t, -0.0762 + 0.004 * np.sin(9 * t), 30.0
table["stroke_velocity_mps"], table["upper_velocity_z_mps"] = 0.036 * np.cos(9 * t), 0.04 * np.cos(7 * t)
table["force_command_n"] = -150.0 * np.sin(5 * t)
names = ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]
same = True
for mode in [1, 2, 3, 4, 5]:
    runs = [simulate_fmu(f, stop_time=0.5, output_interval=1e-3, input=table, start_values={"control_mode": mode},
                         output=names) for f in (fmu3, fmu2)]
    same = same and all(np.array_equal(runs[0][n], runs[1][n]) for n in names) and len(runs[0]) == len(runs[1])
check("FMPy simulates the FMI 3.0 FMU to the bit of the FMI 2.0 one in every law", same)


def expect_error(name, fn, says=None):
    before = len(logged)
    try:
        fn()
    except FMICallException as e:
        message = " / ".join(m for _, m in logged[before:])
        ok = e.status == fmi3Error and bool(message) and (says is None or says in message)
        check(f"{name} returns fmi3Error with a logged message ({message})", ok)
        return
    except Exception as e:  # fmpy raises plain exceptions when instantiation returns NULL
        check(f"{name} ({type(e).__name__}: {e})", "instantiate" in str(e).lower())
        return
    check(name + " (no error returned)", False)


def misuse(name, fn, prepare=lambda s: s, says=None):
    s = prepare(slave())
    expect_error(name, lambda: fn(s), says)
    s.freeInstance()


expect_error("a wrong instantiation token", lambda: slave(token="{00000000-0000-0000-0000-000000000000}"))
check("... and the token mismatch is logged", any("instantiationToken" in m for _, m in logged))
misuse("doStep before initialization", lambda s: s.doStep(0.0, 1e-3), says="not allowed in state Instantiated")
misuse("getFloat64 before initialization", lambda s: s.getFloat64(outputs))
misuse("a NaN input", lambda s: s.setFloat64([VR["stroke_m"]], [float("nan")]), says="not a finite number")
misuse("an unknown value reference", lambda s: s.setFloat64([999], [1.0]))
misuse("setting an output", lambda s: s.setFloat64([VR["damper_force_n"]], [1.0]))
misuse("setting time", lambda s: s.setFloat64([VR["time"]], [1.0]), ready, says="independent")
misuse("a parameter after initialization", lambda s: s.setFloat64([VR["skyhook_gain_n_s_per_m"]], [1.0]), ready,
       says="not allowed in state Step Mode")
misuse("an Int32 out of its range", lambda s: s.setInt32([VR["control_mode"]], [9]))
misuse("a negative step", lambda s: s.doStep(0.0, -1e-3), ready)
misuse("a zero step", lambda s: s.doStep(0.0, 0.0), ready)
misuse("a step away from the instance's time", lambda s: s.doStep(0.5, 1e-3), ready)
misuse("enterStepMode without event mode", lambda s: s.enterStepMode(), ready, says="no event mode")
misuse("an unsupported type", lambda s: s.getFloat32([VR["stroke_m"]]), ready, says="not supported")

# Straight into the C API: null arguments, a foreign FMU state, nValues not matching.
s = ready(slave())
lib = s.dll
check("fmi3GetFloat64 with a null value-reference array returns fmi3Error",
      lib.fmi3GetFloat64(s.component, None, ctypes.c_size_t(2), None, ctypes.c_size_t(2)) == fmi3Error)
check("fmi3DoStep on a null instance returns fmi3Error",
      lib.fmi3DoStep(None, ctypes.c_double(0.0), ctypes.c_double(1e-3), ctypes.c_bool(True), None, None, None, None)
      == fmi3Error)
flag = ctypes.c_bool()
check("fmi3DoStep with null flag pointers returns fmi3Error",
      lib.fmi3DoStep(s.component, ctypes.c_double(0.0), ctypes.c_double(1e-3), ctypes.c_bool(True),
                     ctypes.byref(flag), None, None, None) == fmi3Error)
s.freeInstance()
s = ready(slave())
vrs = (ctypes.c_uint32 * 2)(outputs[0], outputs[1])
values = (ctypes.c_double * 3)()
check("fmi3GetFloat64 with nValues unlike the scalars' count returns fmi3Error",
      lib.fmi3GetFloat64(s.component, vrs, ctypes.c_size_t(2), values, ctypes.c_size_t(3)) == fmi3Error)
s.freeInstance()
s = ready(slave())
foreign = ctypes.create_string_buffer(256)
check("a foreign FMU state returns fmi3Error",
      lib.fmi3SetFMUState(s.component, ctypes.cast(foreign, ctypes.c_void_p)) == fmi3Error)
s.freeInstance()

# After an error a state saved before restores the instance; fmi3Reset gives a working one.
s = ready(slave("clock"))
s.doStep(0.0, 1e-3)
saved = s.getFMUState()
expect_error("a step away from the time", lambda: s.doStep(0.5, 1e-3))
s.setFMUState(saved)
s.doStep(1e-3, 1e-3)
check("a state saved before the error restores the instance, which steps on", True)
s.freeFMUState(saved)
s.reset()
ready(s)
_, _, early, reached = s.doStep(0.0, 1e-3)
check("after fmi3Reset the instance steps; no early return, lastSuccessfulTime is t + h", not early and reached == 1e-3)
s.freeInstance()

# Time: the independent variable reads the instance's time.
s = ready(slave())
for k in range(5):
    drive(s, k)
check("`time` reads the instance's time", s.getFloat64([VR["time"]]) == [5e-3])
s.freeInstance()

# Two instances on two threads give what one alone gives.
alone = ready(slave("alone"))
ref = [drive(alone, k) for k in range(300)]
alone.freeInstance()
results = {}


def run(name):
    x = ready(slave(name))
    results[name] = [drive(x, k) for k in range(300)]
    x.freeInstance()


threads = [threading.Thread(target=run, args=(f"thread{i}",)) for i in range(2)]
for th in threads:
    th.start()
for th in threads:
    th.join()
check("two instances on two threads give the results of one alone", all(r == ref for r in results.values()))

state_round_trip(checks, ready(slave("state")), drive)


def cycle():
    x = slave("cycle")
    ready(x)
    drive(x, 0)
    x.freeInstance()


leak_check(checks, cycle, warm=200, cycles=2000, limit_kib=4096)
checks.finish()

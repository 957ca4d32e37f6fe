"""Misuse suite for the SuspensionPlant FMU, driven through fmpy's FMU2Slave and ctypes.

usage: plant_misuse.py FMU
fmpy's validator finds nothing; every misuse returns fmi2Error with a logged reason (never a
crash); two interleaved instances agree with one alone; FMU state save/restore and serialization
reproduce the outputs bit for bit; 300 instantiate/initialize/free cycles do not grow the
resident memory.
"""
import math
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from ctypes import byref

from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Error)
from fmpy.logging import addLoggerProxy
from fmpy.fmi1 import calloc, free
from fmpy.validation import validate_fmu

from fmu_checks import Checks, leak_check, state_round_trip

fmu_path = sys.argv[1]
problems = validate_fmu(fmu_path)
unzipdir = str(extract(fmu_path, tempfile.mkdtemp()))
md = read_model_description(unzipdir)
VR = {v.name: v.valueReference for v in md.modelVariables}
checks = Checks("plant misuse suite")
check = checks.check
logged = []

check("fmpy validate_fmu finds no problem " + repr(problems), not problems)


def logger(component, instance, status, category, message):
    logged.append(message.decode())


# The FMU logs through "%s" with the message as argument; fmpy's proxy formats it before calling
# the Python logger.
callbacks = fmi2CallbackFunctions()
callbacks.logger = fmi2CallbackLoggerTYPE(logger)
callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(byref(callbacks))


def slave(name="plant", guid=None):
    s = FMU2Slave(guid=guid or md.guid, unzipDirectory=unzipdir, modelIdentifier="SuspensionPlant",
                  instanceName=name)
    s.instantiate(callbacks=callbacks)
    return s


def expect_error(name, fn, reason, instantiate=False):
    """`fn` must return fmi2Error and log `reason`; fmpy raises a plain Exception instead when
    fmi2Instantiate returns NULL, which counts only for `instantiate`."""
    logged.clear()
    try:
        fn()
    except FMICallException as e:
        said = any(reason in m for m in logged)
        check(f"{name} (logged: {logged[-1:] if logged else 'nothing'})", e.status == fmi2Error and said)
        return
    except Exception as e:
        said = any(reason in m for m in logged)
        check(f"{name} ({type(e).__name__}, logged: {logged[-1:]})", instantiate and said)
        return
    check(name + " (no error returned)", False)


def ready(s, engine=None):
    """Initialized on the reference plant with a short floor (cheap), or on the scene."""
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([VR["duration_s"]], [2.0])
    if engine:
        s.setString([VR["engine"]], [engine])
    s.exitInitializationMode()
    return s


forces = [VR[f"leg{n}_damper_force_n"] for n in range(1, 5)]
outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def drive(s, k):
    t = 1e-3 * k
    s.setReal(forces, [250.0 * math.sin(9 * t + n) for n in range(4)])
    s.doStep(t, 1e-3)
    return s.getReal(outputs)


expect_error("instantiate with a wrong GUID fails", lambda: slave(guid="{00000000-0000-0000-0000-000000000000}"), "GUID",
             instantiate=True)


def misuse(name, fn, reason, prepare=lambda s: ready(s, "reference")):
    s = prepare(slave())
    expect_error(name, lambda: fn(s), reason)
    s.freeInstance()


misuse("NaN on a damper force", lambda s: s.setReal([forces[0]], [math.nan]), "not a finite number")
misuse("a parameter after initialization", lambda s: s.setReal([VR["mass_kg"]], [300.0]), "not allowed in state")
misuse("an output set", lambda s: s.setReal([VR["top_corner_acc_x_mps2"]], [1.0]), "is an output")
misuse("a step past the floor's end", lambda s: s.doStep(0.0, 3.0), "past the floor's end")
misuse("a step not starting at the instance's time", lambda s: s.doStep(0.5, 1e-3), "is not the instance's time")
misuse("doStep before initialization", lambda s: s.doStep(0.0, 1e-3), "not allowed in state", prepare=lambda s: s)
misuse("an unknown value reference", lambda s: s.getReal([99999]), "value reference 99999")
misuse("a negative seed", lambda s: s.setInteger([VR["floor_seed"]], [-3]), "outside", prepare=lambda s: s)


def bad_parameter(vr, value):
    def prepare(s):
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setString([vr], [value]) if isinstance(value, str) else s.setReal([vr], [value])
        return s
    return prepare


misuse("an unknown configuration", lambda s: s.exitInitializationMode(), "neither a built-in",
       prepare=bad_parameter(VR["config"], "tripod"))
misuse("an unknown floor kind", lambda s: s.exitInitializationMode(), "floor_kind",
       prepare=bad_parameter(VR["floor_kind"], "earthquake"))
misuse("an unknown engine", lambda s: s.exitInitializationMode(), "engine",
       prepare=bad_parameter(VR["engine"], "bullet"))
misuse("a negative payload", lambda s: s.exitInitializationMode(), "mass_kg",
       prepare=bad_parameter(VR["mass_kg"], -5.0))

# Independence: two interleaved instances equal one alone.
alone = ready(slave("alone"), "reference")
ref = [drive(alone, k) for k in range(300)]
alone.freeInstance()
a, b = ready(slave("a"), "reference"), ready(slave("b"), "reference")
got = []
for k in range(300):
    got.append(drive(a, k))
    b.setReal(forces, [-900.0] * 4)
    b.doStep(1e-3 * k, 1e-3)
check("two interleaved instances give the same results as one alone", got == ref)
a.freeInstance()
b.freeInstance()

# State on the Rapier scene: save, continue, restore, continue again -> bit-identical;
# serialization too.
state_round_trip(checks, ready(slave("state"), "scene"), drive, "scene's outputs")


def cycle():
    x = ready(slave("cycle"), "reference")
    drive(x, 0)
    x.freeInstance()


leak_check(checks, cycle, warm=30, cycles=300, limit_kib=8192)
checks.finish()

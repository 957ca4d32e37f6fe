"""Misuse suite for the FMU, driven through fmpy's low-level FMU2Slave and ctypes.

usage: fmu_misuse.py FMU
Every misuse must return an error status (never crash the process); two interleaved instances
must agree with one alone; FMU state save/restore and serialization must reproduce outputs bit
for bit; 2000 instantiate/free cycles must not grow the resident memory.
"""
import ctypes
import math
import shutil
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Error, fmi2OK
from fmpy.fmi1 import FMICallException

from fmu_checks import Checks, leak_check, state_round_trip

fmu_path = sys.argv[1]
unzipdir = str(extract(fmu_path, tempfile.mkdtemp()))
md = read_model_description(unzipdir)
VR = {v.name: v.valueReference for v in md.modelVariables}
checks = Checks("misuse suite")
check = checks.check


def slave(name="leg", guid=None, unzip=unzipdir):
    s = FMU2Slave(guid=guid or md.guid, unzipDirectory=unzip, modelIdentifier="MRDamperLeg", instanceName=name)
    s.instantiate()
    return s


def expect_error(name, fn):
    try:
        fn()
    except FMICallException as e:
        check(name, e.status == fmi2Error)
        return
    except Exception as e:  # fmpy raises plain exceptions for instantiate failures
        check(name + f" ({type(e).__name__})", True)
        return
    check(name + " (no error returned)", False)


def ready(s):
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


inputs = [VR[n] for n in ["stroke_m", "stroke_velocity_mps", "stroke_acceleration_mps2", "upper_velocity_z_mps",
                          "upper_displacement_z_m", "force_command_n", "temperature_c"]]
outputs = [VR[n] for n in ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"]]


def drive(s, k):
    t = 1e-3 * k
    s.setReal(inputs, [-0.0762 + 0.005 * math.sin(9 * t), 0.045 * math.cos(9 * t), -0.4 * math.sin(9 * t),
                       0.05 * math.cos(7 * t), 0.004 * math.sin(7 * t), -200.0 * math.cos(5 * t), 30.0])
    s.doStep(t, 1e-3)
    return s.getReal(outputs)


# Wrong GUID, wrong state, bad values, bad parameters. An fmi2Error ends the instance (FMI 2.0,
# 2.1.3), so each misuse gets an instance of its own.
expect_error("instantiate with a wrong GUID fails", lambda: slave(guid="{00000000-0000-0000-0000-000000000000}"))


def misuse(name, fn, prepare=lambda s: s):
    s = prepare(slave())
    expect_error(name, lambda: fn(s))
    s.freeInstance()


misuse("doStep before initialization", lambda s: s.doStep(0.0, 1e-3))
misuse("getReal before initialization", lambda s: s.getReal(outputs))
misuse("unknown control mode", lambda s: s.setInteger([VR["control_mode"]], [9]))
misuse("NaN input", lambda s: s.setReal([VR["stroke_m"]], [float("nan")]))
misuse("infinite input", lambda s: s.setReal([VR["temperature_c"]], [float("inf")]))
misuse("unknown value reference", lambda s: s.setReal([999], [1.0]))
misuse("setting an output", lambda s: s.setReal([VR["damper_force_n"]], [1.0]))


def negative_coil_lag(s):
    s.setReal([VR["coil_lag_s"]], [-0.01])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    return s


misuse("negative coil lag rejected when initialization ends", lambda s: s.exitInitializationMode(), negative_coil_lag)
misuse("parameter set after initialization", lambda s: s.setReal([VR["skyhook_gain_n_s_per_m"]], [1.0]), ready)
misuse("mode set after initialization", lambda s: s.setInteger([VR["control_mode"]], [1]), ready)
misuse("temperature outside the data set's range",
       lambda s: (s.setReal([VR["temperature_c"]], [150.0]), s.doStep(0.0, 1e-3)), ready)
misuse("negative step size", lambda s: s.doStep(0.0, -1e-3), ready)
misuse("terminate before initialization ends", lambda s: s.terminate(), lambda s: (s.enterInitializationMode(), s)[1])

# The IC box (sensing = ic-box): its parameters checked, its accelerometer inputs refused when not
# finite, a step holding more samples than one step may refused, and its state restored bit for bit.
ACCEL = [VR[f"accel_{a}_body_mps2"] for a in "xyz"]


def ic_box(s):
    s.setInteger([VR["sensing"]], [1])
    return s


def ic_box_ready(s):
    return ready(ic_box(s))


def ic_box_parameter(name, value):
    def prepare(s):
        ic_box(s).setReal([VR[name]], [value])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        return s
    return prepare


misuse("unknown sensing", lambda s: s.setInteger([VR["sensing"]], [7]))
misuse("negative IC box seed", lambda s: s.setInteger([VR["ic_box_seed"]], [-1]))
misuse("zero IC box sample rate rejected when initialization ends", lambda s: s.exitInitializationMode(),
       ic_box_parameter("ic_box_sample_rate_hz", 0.0))
misuse("IC box high-pass above half the sample rate rejected", lambda s: s.exitInitializationMode(),
       ic_box_parameter("ic_box_highpass_hz", 400.0))
misuse("negative IC box noise scale rejected", lambda s: s.exitInitializationMode(),
       ic_box_parameter("ic_box_noise_scale", -1.0))
misuse("NaN accelerometer input", lambda s: s.setReal([ACCEL[2]], [float("nan")]), ic_box_ready)
misuse("a step of 1e5 IC box samples", lambda s: s.doStep(0.0, 200.0), ic_box_ready)
misuse("sensing set after initialization", lambda s: s.setInteger([VR["sensing"]], [0]), ready)


def drive_ic_box(s, k):
    t = 1e-3 * k
    s.setReal(ACCEL, [0.1 * math.sin(3 * t), 0.0, 9.80665 + 0.5 * math.cos(7 * t)])
    return drive(s, k)


state_round_trip(checks, ic_box_ready(slave("ic-box state")), drive_ic_box, what="IC box outputs")

# Null pointers through ctypes, straight into the C API.
s = ready(slave())
lib = s.dll
st = lib.fmi2SetReal(s.component, None, ctypes.c_size_t(2), None)
check("null value-reference array returns fmi2Error", st == fmi2Error)
st = lib.fmi2DoStep(None, ctypes.c_double(0.0), ctypes.c_double(1e-3), 0)
check("null component returns fmi2Error", st == fmi2Error)
st = lib.fmi2GetFMUstate(s.component, None)
check("null FMUstate pointer returns fmi2Error", st == fmi2Error)
# FMI 2.0 rules an importer relies on: a state the instance never issued is refused.
foreign = ctypes.create_string_buffer(256)
st = lib.fmi2SetFMUstate(s.component, ctypes.cast(foreign, ctypes.c_void_p))
check("a foreign FMUstate pointer returns fmi2Error", st == fmi2Error)
s.freeInstance()

# doStep only at the instance's communication point and with a positive step. After the error the
# instance refuses to step until it is restored to a state saved before, or reset (FMI 2.0, 2.1.3).
s = ready(slave("clock"))
s.doStep(0.0, 1e-3)
saved = s.getFMUstate()
expect_error("doStep away from the instance's time", lambda: s.doStep(0.5, 1e-3))
expect_error("after an error, a correct doStep is refused too", lambda: s.doStep(1e-3, 1e-3))
s.setFMUstate(saved)
s.doStep(1e-3, 1e-3)
check("a state saved before the error restores the instance, which steps on", True)
s.freeFMUstate(saved)
expect_error("zero step size", lambda: s.doStep(2e-3, 0.0))
s.reset()
ready(s)
s.doStep(0.0, 1e-3)
check("fmi2Reset after an error gives a working instance", True)
s.freeInstance()

# fmi2Instantiate without callback functions, or without their logger, is refused (NULL).
resource_uri = ("file://" + unzipdir + "/resources").encode()
null_functions = lib.fmi2Instantiate(b"nocb", 1, md.guid.encode(), resource_uri, None, 0, 0)
check("fmi2Instantiate with NULL callback functions returns NULL", not null_functions)
no_logger = fmi2CallbackFunctions()
no_logger.logger = fmi2CallbackLoggerTYPE(0)
null_logger = lib.fmi2Instantiate(b"nolog", 1, md.guid.encode(), resource_uri, ctypes.byref(no_logger), 0, 0)
check("fmi2Instantiate without a logger returns NULL", not null_logger)

# Missing or broken resources location: the data set cannot be read.
broken = tempfile.mkdtemp()
shutil.copytree(unzipdir, broken, dirs_exist_ok=True)
shutil.rmtree(broken + "/resources")
s = slave(unzip=broken)
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
expect_error("missing resources folder", lambda: s.exitInitializationMode())
s.freeInstance()
with open(unzipdir + "/resources/broken.toml", "w") as f:
    f.write("name = 3\n")
s = slave()
s.setString([VR["dataset"]], ["broken"])
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
expect_error("broken data set file", lambda: s.exitInitializationMode())
s.freeInstance()

# Independence: two interleaved instances equal one alone.
alone = ready(slave("alone"))
ref = [drive(alone, k) for k in range(300)]
alone.freeInstance()
a, b = ready(slave("a")), ready(slave("b"))
b.setReal([VR["temperature_c"]], [80.0])
got = []
for k in range(300):
    got.append(drive(a, k))
    b.setReal(inputs[:2], [-0.05, -0.3])
    b.doStep(1e-3 * k, 1e-3)
check("two interleaved instances give the same results as one alone", got == ref)
a.freeInstance()
b.freeInstance()

# State: save, continue, restore, continue again -> bit-identical; serialization too.
state_round_trip(checks, ready(slave("state")), drive)


def cycle():
    x = slave("cycle")
    ready(x)
    drive(x, 0)
    x.freeInstance()


leak_check(checks, cycle, warm=200, cycles=2000, limit_kib=4096)
checks.finish()

"""Checks shared by the FMU misuse suites (fmu_misuse.py for the leg, plant_misuse.py for the
plant): a named pass/fail list, FMU state round trips, and the instantiate/free leak check; and
the start and end the FMPy simulation scripts share (`validated_inputs`, `write_outputs`)."""
import sys


class Checks:
    """Named checks; `finish` exits non-zero if any failed."""

    def __init__(self, suite):
        self.suite, self.failures, self.count = suite, [], 0

    def check(self, name, ok):
        self.count += 1
        print(("ok   " if ok else "FAIL ") + name)
        if not ok:
            self.failures.append(name)

    def finish(self):
        if self.failures:
            print(f"{self.suite}: {len(self.failures)} of {self.count} checks failed", file=sys.stderr)
            sys.exit(1)
        print(f"{self.suite}: all {self.count} checks passed")


def state_calls(s):
    """The FMU-state methods of an fmpy FMU2Slave or FMU3Slave: get, set, free, serialize,
    deserialize."""
    if hasattr(s, "getFMUstate"):
        return s.getFMUstate, s.setFMUstate, s.freeFMUstate, s.serializeFMUstate, s.deSerializeFMUstate
    return s.getFMUState, s.setFMUState, s.freeFMUState, s.serializeFMUState, s.deserializeFMUState


def state_round_trip(checks, s, drive, what="outputs"):
    """Save the state of `s` after 100 steps of `drive`, run 100 more, restore, run them again:
    bit-identical; a serialized and deserialized state too (FMI 2.0 or FMI 3.0)."""
    get, put, free, serialize, deserialize = state_calls(s)
    for k in range(100):
        drive(s, k)
    state = get()
    first = [drive(s, k) for k in range(100, 200)]
    put(state)
    second = [drive(s, k) for k in range(100, 200)]
    checks.check(f"restoring the FMU state reproduces the {what} bit for bit", first == second)
    blob = serialize(state)
    free(state)
    restored = deserialize(blob)
    put(restored)
    third = [drive(s, k) for k in range(100, 200)]
    checks.check("a deserialized FMU state reproduces the outputs bit for bit", first == third)
    free(restored)
    s.freeInstance()


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def leak_check(checks, cycle, warm, cycles, limit_kib):
    """`cycles` runs of `cycle` (instantiate, use, free) after `warm` warm-up ones must not grow
    the resident memory by `limit_kib` or more."""
    for _ in range(warm):
        cycle()
    before = rss_kib()
    for _ in range(cycles):
        cycle()
    after = rss_kib()
    checks.check(f"{cycles} instantiate/free cycles leak no memory (RSS {before} -> {after} KiB)",
                 after - before < limit_kib)


def validated_inputs(fmu, inputs_csv):
    """Validates `fmu` with FMPy (exiting with its problems) and reads the input table
    `inputs_csv` (a header of names, then floats) as FMPy's structured array."""
    import csv

    import numpy as np
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmu)
    if problems:
        print("validate_fmu found problems:", *problems, sep="\n  ", file=sys.stderr)
        sys.exit(1)
    with open(inputs_csv) as f:
        rows = list(csv.reader(f))
    return np.array([tuple(float(x) for x in r) for r in rows[1:]], dtype=[(n, np.float64) for n in rows[0]])


def write_outputs(path, outputs, result):
    """Writes FMPy's `result` as CSV at `path`: time_s and the `outputs`, floats in full
    precision."""
    import csv

    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + outputs)
        for row in result:
            w.writerow([repr(float(x)) for x in row])

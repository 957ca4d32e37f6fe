#!/usr/bin/env python3
"""Identifies the five configurations' unstated parameters from the dissertation's model outputs.

The dissertation states the cabinet, the dampers and the springs' nominal values, but not every
number its model used. This script fits what the text leaves open (urdf/generate.py's PARAMETERS,
each with bounds argued from the text) to the outputs of the dissertation's own *model*:

- (6.1): the Pyramid's six damped frequencies {0.58, 0.45, 2.79, 2.78, 1.93, 1.88} Hz and its
  mode-shape ratios (1st rocking x theta/x = 0.854, 2nd rocking x x/theta = -0.336, 1st rocking y
  phi/y = -0.909, 2nd rocking y y/phi = 0.356);
- table 6.1: the effectiveness factors eps1-eps6 of all five configurations.

One model only: every evaluation writes the candidate URDFs with generate.py and asks the project's
reference model for the modes (`mrsim modes --config FILE --json OUT`: zero current, no gravity
stiffness, the form of (6.1)). The five layouts share their hardware (springs, damper brackets), so
they are fitted together. Residuals are weighted so that frequencies and eps count comparably:
frequency errors relative to 5 %, eps errors to 0.05, shape-ratio errors to 0.1. SciPy's
`least_squares` (trust-region reflective, bounds on every parameter, scaled to [0, 1]).

Identifiability: at the optimum a parameter on a bound says that constraint binds; for the
others the central-difference Jacobian's singular values, its condition number and each
parameter's standard deviation (from (J^T J)^-1 with the residuals in units of their tolerances,
in units of the parameter's bound width) say what the data determine. A parameter whose standard
deviation exceeds its whole bound width is undetermined: the least determined one is held at its
documented value and the others refitted from where they are, until none is left.

Held out, never used: table 5.4, tables 6.2-6.6, fig. 6.8, the measured frequencies of 5.6.1.

Checking a committed identification (--check). The fit is deterministic on one machine, but
SciPy's trust-region steps go through the LAPACK/BLAS kernels OpenBLAS picks for the processor, so
another CPU takes another path (another number of model evaluations) to the same optimum and
writes parameters that differ in their sixth or seventh digit. The check therefore asks whether
the committed file is *a solution of the fit on this machine*, not whether this machine writes
the same text:
1. The file's own data are exact: its parameters, bounds and held values are generate.py's, and
   the values lie within their bounds (our data, no numerics).
2. The targets it records are what the model gives at its values, within 2e-6 (the file rounds
   them to 6 decimals; the model is this project's Rust reference model, whose last digits may
   differ with the libm it runs on), and its cost within a relative 1e-6.
3. A refit started away from the committed point (every free parameter moved by --start-offset
   of its bound width, alternating in sign) returns to it: every parameter within PARAMETER_TOL
   (1e-3) of its bound width, the cost within a relative COST_TOL (1e-6). Why these: the fit stops
   when a step improves the cost by less than ftol = 1e-10 of it; along a direction whose
   standard deviation is sigma (<= 1 bound width for every fitted parameter, else it would be
   held) that leaves the parameter within sigma * sqrt(2 * 1e-10 * cost) ~ 5e-5 of the optimum,
   20x inside PARAMETER_TOL, and the cost within a relative 1e-10, 1e4x inside COST_TOL. Across
   CPUs the committed parameters were seen to move by about 1e-5 of their bound width and the
   cost by 1e-9. A parameter moved by 1 % of its bound width fails (tests/urdf_tools.rs).
4. The identifiability verdicts hold at the committed point: the same parameters sit on their
   bounds, and every fitted interior parameter's standard deviation is within a relative 1e-2 of
   the recorded one and at most UNDETERMINED_STD (no further parameter would be held). The
   standard deviations come from a central-difference Jacobian whose interior condition number
   is about 7, so LAPACK's rounding moves them far less than 1e-2. Which parameters were held is
   a decision the fit took on its way (at its own optimum with the parameter still free), so the
   check takes the held set from the file, with their documented values (check 1); a full refit
   (identify.py without --check) re-derives it.
--start-offset and --x-scale change the refit's path (as another CPU's kernels do); the committed
file must pass under any of them.

Usage: identify.py [--check [--file PATH] [--start-offset F] [--x-scale jac|1]]
  writes urdf/identified.json (then run urdf/generate.py to write the URDFs); --check verifies
  urdf/identified.json (or PATH) as above and fails naming every check that does not hold.
Environment: MRSIM (the mrsim binary; default $CARGO_TARGET_DIR/debug/mrsim or target/debug/mrsim).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import generate  # noqa: E402

OUT = HERE / "identified.json"
MODE_NAMES = ["1st rocking x", "1st rocking y", "2nd rocking x", "2nd rocking y",
              "vertical translation", "yaw"]

# (6.1) and table 6.1: the dissertation's model outputs.
FREQUENCIES_HZ = {"pyramid": [0.58, 0.45, 2.79, 2.78, 1.93, 1.88]}
SHAPE_RATIOS = {"pyramid": [  # (mode index, numerator component, denominator component, value)
    (0, 4, 0, 0.854), (2, 0, 4, -0.336), (1, 3, 1, -0.909), (3, 1, 3, 0.356)]}
EFFECTIVENESS = {
    "pyramid": [0.20, 0.33, 0.64, 0.64, 0.74, 0.01],
    "vertical": [0.66, 0.82, 0.20, 0.25, 1.00, 0.00],
    "trapezoid": [0.61, 0.76, 0.36, 0.30, 0.99, 0.05],
    "vee": [0.23, 0.70, 0.72, 0.21, 0.84, 0.39],
    "hexapod": [0.41, 0.39, 0.57, 0.59, 0.57, 0.71],
}
TOLERANCE = {"frequency": 0.05, "effectiveness": 0.05, "shape": 0.1}
UNDETERMINED_STD = 1.0  # of the bound width: the targets do not pin it even to its range
# --check's tolerances (argued in the module doc).
TARGET_TOL = 2e-6  # recorded model values: 6 decimals plus the model's last digits
PARAMETER_TOL = 1e-3  # of the bound width: the refit's distance from the committed point
COST_TOL = 1e-6  # relative
STD_TOL = 1e-2  # relative, on the recorded standard deviations


def mrsim_binary():
    if "MRSIM" in os.environ:
        return os.environ["MRSIM"]
    target = os.environ.get("CARGO_TARGET_DIR", str(HERE.parent / "target"))
    return str(Path(target) / "debug" / "mrsim")


class Model:
    """The reference model of the candidate URDFs, through `mrsim modes`."""

    def __init__(self):
        self.binary = mrsim_binary()
        if not Path(self.binary).exists():
            sys.exit(f"identify.py: no mrsim binary at {self.binary} (build it, or set MRSIM)")
        self.tmp = tempfile.TemporaryDirectory(prefix="mrsim-identify-")
        self.calls = 0

    def modes(self, values):
        texts = generate.urdf_texts(values)

        def one(name):
            urdf = Path(self.tmp.name) / f"{name}.urdf"
            out = Path(self.tmp.name) / f"{name}.json"
            urdf.write_text(texts[name])
            run = subprocess.run([self.binary, "modes", "--config", str(urdf), "--json", str(out)],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                raise RuntimeError(f"mrsim modes failed on {name}: {run.stderr.strip()}")
            return name, json.loads(out.read_text())["modes"]

        self.calls += len(texts)
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
            return dict(pool.map(one, EFFECTIVENESS))


def by_name(modes):
    found = {m["name"]: m for m in modes}
    return [found.get(n) for n in MODE_NAMES]


def targets_of(modes):
    """(config, quantity, index, model value, target, tolerance kind) for every target."""
    rows = []
    for config, eps in EFFECTIVENESS.items():
        named = by_name(modes[config])
        for j, (mode, target) in enumerate(zip(named, eps)):
            value = mode["effectiveness"] if mode else float("nan")
            rows.append((config, f"eps{j + 1}", value, target, "effectiveness"))
        for j, target in enumerate(FREQUENCIES_HZ.get(config, [])):
            value = named[j]["frequency_hz"] if named[j] else float("nan")
            rows.append((config, f"f{j + 1}_hz", value, target, "frequency"))
        for j, num, den, target in SHAPE_RATIOS.get(config, []):
            shape = named[j]["shape"] if named[j] else None
            value = shape[num] / shape[den] if shape and shape[den] != 0 else float("nan")
            rows.append((config, f"shape{j + 1}_{num}/{den}", value, target, "shape"))
    return rows


def weighted(row):
    _, _, value, target, kind = row
    if not math.isfinite(value):
        return 1e3
    if kind == "frequency":
        return (value / target - 1.0) / TOLERANCE[kind]
    return (value - target) / TOLERANCE[kind]


class Problem:
    """The parameters scaled to [0, 1] by their bounds; `free` names those fitted."""

    def __init__(self, model, free, held):
        self.model, self.free, self.held = model, free, held
        spec = {p[0]: p for p in generate.PARAMETERS}
        self.lower = np.array([spec[n][3] for n in free])
        self.upper = np.array([spec[n][4] for n in free])

    def values(self, x):
        v = dict(self.held)
        v.update({n: float(lo + xi * (hi - lo))
                  for n, xi, lo, hi in zip(self.free, x, self.lower, self.upper)})
        return v

    def scaled(self, values):
        return np.array([(values[n] - lo) / (hi - lo)
                         for n, lo, hi in zip(self.free, self.lower, self.upper)])

    def residuals(self, x):
        return np.array([weighted(r) for r in targets_of(self.model.modes(self.values(x)))])

    def fit(self, start, x_scale=1.0):
        x0 = np.clip(self.scaled(start), 0.0, 1.0)
        return least_squares(self.residuals, x0, bounds=(0.0, 1.0), method="trf",
                             diff_step=1e-4, x_scale=x_scale, xtol=1e-8, ftol=1e-10, max_nfev=200)


def jacobian(problem, x, step=1e-4):
    """d residual / d x at x by central differences (one-sided, inward, on a bound)."""
    base = problem.residuals(x)
    cols = []
    for k in range(len(x)):
        up, down = x.copy(), x.copy()
        up[k], down[k] = min(x[k] + step, 1.0), max(x[k] - step, 0.0)
        cols.append((problem.residuals(up) - problem.residuals(down)) / (up[k] - down[k]))
    return base, np.array(cols).T


def identifiability(problem, x):
    """At the optimum x: which parameters sit on a bound (the constraint binds), the interior
    parameters' Jacobian singular values and condition number, and each interior parameter's
    standard deviation from (J^T J)^-1 in units of its bound width (residuals are scaled to their
    tolerances, so 1 means the targets pin the parameter only to its whole range)."""
    _, jac = jacobian(problem, x)
    on_bound = [k for k, xi in enumerate(x) if xi < 1e-3 or xi > 1 - 1e-3]
    interior = [k for k in range(len(x)) if k not in on_bound]
    j = jac[:, interior]
    s = np.linalg.svd(j, compute_uv=False) if interior else np.array([])
    cov = np.linalg.pinv(j.T @ j, rcond=1e-12) if interior else np.zeros((0, 0))
    std = {problem.free[k]: float(np.sqrt(max(cov[i, i], 0.0))) for i, k in enumerate(interior)}
    cond = float(s[0] / s[-1]) if len(s) and s[-1] > 0 else math.inf
    return [problem.free[k] for k in on_bound], s, cond, std


def identify():
    model = Model()
    documented = generate.documented_values()
    names = [p[0] for p in generate.PARAMETERS]
    free, held, start = list(names), {}, dict(documented)
    for _ in names:
        problem = Problem(model, free, held)
        # From where the parameters are and from their documented values: the better optimum.
        result = min((problem.fit(x0) for x0 in (start, documented)), key=lambda r: r.cost)
        on_bound, s, cond, std = identifiability(problem, result.x)
        loose = [n for n, sd in std.items() if sd > UNDETERMINED_STD]
        if not loose:
            break
        # Hold the least determined parameter at its documented value and fit the rest again,
        # from where they are.
        worst = max(loose, key=lambda n: std[n])
        held[worst] = documented[worst]
        free.remove(worst)
        start = problem.values(result.x)
        start[worst] = documented[worst]
    # A parameter on a bound is reported on it exactly (the trust region stays just inside).
    x = np.array([0.0 if problem.free[k] in on_bound and xi < 0.5 else
                  1.0 if problem.free[k] in on_bound else xi for k, xi in enumerate(result.x)])
    values = problem.values(x)
    rows = targets_of(model.modes(values))
    spec = {p[0]: p for p in generate.PARAMETERS}
    parameters = {}
    for n in names:
        _, config, _, lo, hi, unit, source = spec[n]
        entry = {"value": round(values[n], 10), "lower": lo, "upper": hi, "unit": unit,
                 "configuration": config, "source": source, "documented": documented[n]}
        if n in held:
            entry["status"] = "held at its documented value: the targets do not determine it"
        elif n in on_bound:
            side = "lower" if values[n] - lo < 0.5 * (hi - lo) else "upper"
            entry["status"] = f"fitted; on its {side} bound: the constraint binds"
        else:
            entry["status"] = "fitted"
            entry["std_of_bound_width"] = round(std[n], 6)
        parameters[n] = entry
    report = {
        "generated_by": "urdf/identify.py (SciPy least_squares, trf, bounds scaled to [0, 1])",
        "model": "mrsim modes: the reference model, zero current, no gravity stiffness (6.1)",
        "tolerances": TOLERANCE,
        "cost": round(float(0.5 * np.sum(np.array([weighted(r) for r in rows]) ** 2)), 8),
        "model_evaluations": model.calls,
        "parameters": parameters,
        "targets": [{"configuration": c, "quantity": q, "target": t, "model": round(v, 6),
                     "weighted_residual": round(weighted((c, q, v, t, k)), 6), "tolerance": k}
                    for c, q, v, t, k in rows],
        "identifiability": {
            "free": free,
            "on_bound": on_bound,
            "interior_singular_values": [round(float(x), 8) for x in s],
            "interior_condition_number": round(cond, 4) if math.isfinite(cond) else None,
            "held": sorted(held),
            "undetermined_above_std_of_bound_width": UNDETERMINED_STD,
        },
    }
    return report


def check_data(committed):
    """Check 1 (module doc): the file's parameters, bounds and held values are generate.py's."""
    failures = []
    spec = {p[0]: p for p in generate.PARAMETERS}
    documented = generate.documented_values()
    entries = committed["parameters"]
    if sorted(entries) != sorted(spec):
        failures.append(f"parameters {sorted(entries)} are not generate.py's {sorted(spec)}")
        return failures
    for n, entry in entries.items():
        lo, hi = spec[n][3], spec[n][4]
        if (entry["lower"], entry["upper"]) != (lo, hi):
            failures.append(f"{n}: bounds [{entry['lower']}, {entry['upper']}] are not "
                            f"generate.py's [{lo}, {hi}]")
        if not lo <= entry["value"] <= hi:
            failures.append(f"{n} = {entry['value']} lies outside its bounds [{lo}, {hi}]")
    for n in committed["identifiability"]["held"]:
        if entries[n]["value"] != round(documented[n], 10):  # as identify() writes it
            failures.append(f"{n} is held but {entries[n]['value']} is not its documented "
                            f"{documented[n]}")
    return failures


def check_targets(model, committed, values):
    """Check 2: the recorded targets and cost are what the model gives at the values."""
    failures = []
    rows = targets_of(model.modes(values))
    recorded = {(t["configuration"], t["quantity"]): t["model"] for t in committed["targets"]}
    for c, q, v, _, _ in rows:
        old = recorded.get((c, q))
        if old is None or not abs(v - old) <= TARGET_TOL:
            failures.append(f"{c} {q}: the model gives {v:.8g}, the file records {old}")
    cost = float(0.5 * np.sum(np.array([weighted(r) for r in rows]) ** 2))
    if not abs(cost - committed["cost"]) <= COST_TOL * committed["cost"]:
        failures.append(f"cost: the model gives {cost:.10g}, the file records {committed['cost']}")
    return failures


def check_refit(problem, committed, values, start_offset, x_scale):
    """Check 3: a refit started start_offset (of each bound width) away returns to the file."""
    failures = []
    x_c = problem.scaled(values)
    signs = np.array([1.0 if k % 2 == 0 else -1.0 for k in range(len(x_c))])
    x0 = np.clip(x_c + start_offset * signs, 0.0, 1.0)
    result = problem.fit(problem.values(x0), x_scale=x_scale)
    for n, xr, xc in zip(problem.free, result.x, x_c):
        if not abs(xr - xc) <= PARAMETER_TOL:
            failures.append(f"{n}: the refit ends at {problem.values(result.x)[n]:.10g}, "
                            f"{abs(xr - xc):.2g} of its bound width from the file's {values[n]} "
                            f"(allowed {PARAMETER_TOL})")
    cost = float(result.cost)  # least_squares: 0.5 * sum(r^2), as the file records it
    if not abs(cost - committed["cost"]) <= COST_TOL * committed["cost"]:
        failures.append(f"cost: the refit ends at {cost:.10g}, the file records "
                        f"{committed['cost']} (allowed relative {COST_TOL})")
    return failures


def check_identifiability(problem, committed, values):
    """Check 4: bounds that bind and standard deviations as recorded, at the committed point."""
    failures = []
    recorded_bound = committed["identifiability"]["on_bound"]
    on_bound, _, _, std = identifiability(problem, problem.scaled(values))
    if sorted(on_bound) != sorted(recorded_bound):
        failures.append(f"on their bounds: {sorted(on_bound)}, the file says {sorted(recorded_bound)}")
    for n, sd in std.items():
        old = committed["parameters"][n].get("std_of_bound_width")
        if sd > UNDETERMINED_STD:
            failures.append(f"{n}: standard deviation {sd:.4g} of its bound width exceeds "
                            f"{UNDETERMINED_STD}: the fit would hold it")
        if old is None or not abs(sd - old) <= STD_TOL * old:
            failures.append(f"{n}: standard deviation {sd:.6g}, the file records {old}")
    return failures


def check(path, start_offset, x_scale):
    """--check: the failures of checks 1-4 (module doc) for the identification at path."""
    committed = json.loads(path.read_text())
    failures = check_data(committed)
    if failures:
        return failures
    model = Model()
    values = {n: e["value"] for n, e in committed["parameters"].items()}
    ident = committed["identifiability"]
    problem = Problem(model, ident["free"], {n: values[n] for n in ident["held"]})
    failures += check_targets(model, committed, values)
    failures += check_refit(problem, committed, values, start_offset, x_scale)
    failures += check_identifiability(problem, committed, values)
    return failures


def arguments():
    parser = argparse.ArgumentParser(description="Identifies the configurations' unstated "
                                     "parameters (see the module doc).")
    parser.add_argument("--check", action="store_true",
                        help="verify a committed identification instead of writing one")
    parser.add_argument("--file", type=Path, default=OUT,
                        help="with --check: the identification to verify (urdf/identified.json)")
    parser.add_argument("--start-offset", type=float, default=0.01,
                        help="with --check: the refit's start, off the committed point, in bound "
                        "widths (0.01)")
    parser.add_argument("--x-scale", choices=["1", "jac"], default="1",
                        help="with --check: least_squares' x_scale for the refit (1)")
    args = parser.parse_args()
    if not 0.0 <= args.start_offset <= 0.2:
        parser.error(f"--start-offset {args.start_offset} is outside [0, 0.2]")
    return args


def main():
    args = arguments()
    if args.check:
        if not args.file.exists():
            sys.exit(f"identify.py --check: {args.file} does not exist: run urdf/identify.py")
        x_scale = 1.0 if args.x_scale == "1" else "jac"
        failures = check(args.file, args.start_offset, x_scale)
        if failures:
            sys.exit(f"{args.file} is not a solution of the fit on this machine:\n  "
                     + "\n  ".join(failures) + "\nrun urdf/identify.py to refit")
        print(f"{args.file} is a solution of the fit on this machine")
        return
    report = identify()
    text = json.dumps(report, indent=2, ensure_ascii=False) + "\n"
    OUT.write_text(text)
    free = report["identifiability"]["free"]
    print(f"wrote {OUT} (cost {report['cost']:.4g}, {len(free)} fitted, "
          f"{len(report['identifiability']['held'])} held, {report['model_evaluations']} model runs)")


if __name__ == "__main__":
    main()

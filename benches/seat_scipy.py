"""The 1-DOF seat of chapter 3 with SciPy's solve_ivp, as a user of SciPy alone would write it:
the same lumped damper (3.4) with its quadratic-in-current parameters, Skyhook with the inverse
model, the coil lag as a state, steady state detected by repeating cycle RMS acceleration.

usage: seat_scipy.py COEFFS.json FREQS   (prints the seconds per (case, frequency) on the last line)
The coefficients (plant and controller models, mass, spring) come from `mrsim bench`, so both
implementations integrate the same model.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

cfg = json.load(open(sys.argv[1]))
freqs = [float(f) for f in sys.argv[2].split(",")]
P = np.array(cfg["plant"])  # 7 x 3, [p0, p1, p2]
C = np.array(cfg["controller"])
m, ka, qs, tau, gain, phimax, rest = (cfg[k] for k in ["mass", "k_a", "q_star", "tau", "gain", "phi_max", "rest_force"])


def params(Q, phi):
    return Q[:, 0] + phi * (Q[:, 1] + phi * Q[:, 2])


def force(Q, q, qd, qdd, phi, l1=None, l2=None):
    f0, kd, c, mf, fy, a1, a2 = params(Q, phi)
    if l1 is None:
        l1, l2 = a1, a2
    return f0 - kd * q - c * qd - mf * qdd - fy * math.tanh((qd + l1 * (q - qs)) * l2)


def command(v, q, qd, lam):
    nu = -gain * v if qd * v >= 0 else 0.0
    want = nu + rest
    sh = math.tanh((qd + lam[0] * (q - qs)) * lam[1])
    a, b, c = [C[0, p] - C[1, p] * q - C[2, p] * qd - C[4, p] * sh for p in (2, 1, 0)]
    c -= want
    d = b * b - 4 * a * c
    if abs(a) < 1e-15 * max(abs(b), abs(c), 1e-300):
        phi = -c / b if b != 0 else 0.0
    elif d < 0:
        return 0.0
    else:
        phi = -2 * c / (b + math.copysign(math.sqrt(d), b)) if b != 0 else math.sqrt(d) / (2 * a)
    return min(max(phi, 0.0), phimax)


def response(f):
    w = 2 * math.pi * f
    amp = 0.5 / w
    period = 1 / f
    state = [0.0, 0.0, 0.0]
    lam = (params(C, 0.0)[5], params(C, 0.0)[6])
    last, agree, t0 = float("nan"), 0, 0.0
    steps = 400
    h = period / steps
    for cycle in range(400):
        acc = []
        for k in range(steps):
            t = t0 + k * h
            x, v, phi = state
            wd, wv = amp * math.sin(w * t), amp * w * math.cos(w * t)
            cmd = command(v, qs + x - wd, v - wv, lam)
            p = params(C, cmd)
            lam = (p[5], p[6])

            def rhs(tt, y):
                x, v, phi = y
                wd, wv, wa = amp * math.sin(w * tt), amp * w * math.cos(w * tt), -amp * w * w * math.sin(w * tt)
                mf = params(P, phi)[3]
                fd = force(P, qs + x - wd, v - wv, 0.0, phi) - rest
                a = (-ka * (x - wd) + fd + mf * wa) / (m + mf)
                return [v, a, (cmd - phi) / tau]

            sol = solve_ivp(rhs, (t, t + h), state, method="LSODA", rtol=1e-6, atol=1e-9)
            state = list(sol.y[:, -1])
            acc.append(rhs(t + h, state)[1])
        t0 += period
        rms = math.sqrt(sum(a * a for a in acc) / len(acc))
        if abs(rms - last) <= 1e-3 * rms:
            agree += 1
            if agree >= 2:
                break
        else:
            agree = 0
        last = rms
    return max(abs(a) for a in acc) / (0.5 * w)


start = time.perf_counter()
for f in freqs:
    response(f)
print((time.perf_counter() - start) / len(freqs))

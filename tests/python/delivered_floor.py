"""Cross-checks mrsim's Welch band metrics of a floor record with SciPy's Welch estimate.

Usage: delivered_floor.py FLOOR.csv METRICS.json
FLOOR.csv is written by `mrsim disturbance`; METRICS.json by `mrsim metrics` for that floor taken
as a rigid path with the (6.1) band centres. SciPy's estimator (Hann, 20 s segments, 50 %
overlap, mean detrend: the settings of models::signals::WelchOptions::default) integrated over
the same 0.4 Hz bands, with the edge bins weighted by their fraction inside the band, must give
m1-m7 within 1 % of ours, and m8 equals the time-domain RMS.
"""
import csv
import json
import sys

import numpy as np
from scipy.signal import welch

G = 9.80665
BANDS = {  # metric: (centre [Hz], axes)
    "m1": (0.58, [0]), "m2": (0.45, [1]), "m3": (2.79, [0]), "m4": (2.78, [1]),
    "m5": (1.93, [2]), "m6": (1.88, [0, 1]), "m7": (8.0, [0, 1, 2]),
}


def band_power(f, p, lo, hi):
    df = f[1] - f[0]
    a = np.clip(f - 0.5 * df, lo, None)
    b = np.clip(f + 0.5 * df, None, hi)
    return float(np.sum(p * np.clip(b - a, 0.0, None)))


def main():
    floor, metrics = sys.argv[1], sys.argv[2]
    with open(floor) as fh:
        rows = list(csv.DictReader(fh))
    t = np.array([float(r["time_s"]) for r in rows])
    acc = [np.array([float(r[f"acc_{a}_mps2"]) for r in rows]) for a in "xyz"]
    fs = 1.0 / (t[1] - t[0])
    seg = int(round(fs / 0.05))
    spectra = [welch(x, fs=fs, window="hann", nperseg=seg, noverlap=seg // 2,
                     detrend="constant", scaling="density") for x in acc]
    ours = json.load(open(metrics))["metrics"]
    worst = 0.0
    for name, (centre, axes) in BANDS.items():
        theirs = np.sqrt(sum(band_power(*spectra[a], centre - 0.2, centre + 0.2) for a in axes))
        rel = abs(theirs / ours[name] - 1.0)
        worst = max(worst, rel)
        print(f"{name}: SciPy {theirs / G:.5f} g, mrsim {ours[name] / G:.5f} g ({100 * rel:.2f} %)")
        if rel > 0.01:
            sys.exit(f"{name} differs by {100 * rel:.2f} %")
    m8 = np.sqrt(sum(np.mean(x * x) for x in acc))
    if abs(m8 / ours["m8"] - 1.0) > 1e-9:
        sys.exit(f"m8 {m8} against {ours['m8']}")
    print(f"SciPy agrees: largest band difference {100 * worst:.2f} %")


if __name__ == "__main__":
    main()

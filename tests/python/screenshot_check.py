"""Checks that a screenshot of the Rerun web viewer shows a drawn 3D scene, not an empty view.

usage: screenshot_check.py SHOT.png X0 X1 Y0 Y1 MIN_SHARE
The region (fractions of the width and height) holds 3D views, whose background is a smooth
vertical gradient: nearly one colour along each row. A pixel that differs from its row's median
colour by more than 60 (sum over R, G, B) belongs to something drawn. The check passes when at
least MIN_SHARE of the region's pixels do, and prints the share.
"""
import subprocess
import sys

import numpy as np


def read_png(path):
    # ImageMagick (or the machine's stand-in) writes binary PPM: P6, width, height, 255, RGB.
    data = subprocess.run(["convert", path, "ppm:-"], check=True, capture_output=True).stdout
    parts = data.split(maxsplit=4)
    if parts[0] != b"P6":
        sys.exit(f"FAIL: {path} did not convert to PPM")
    w, h = int(parts[1]), int(parts[2])
    return np.frombuffer(parts[4][: w * h * 3], dtype=np.uint8).reshape(h, w, 3).astype(int)


def main():
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    img = read_png(sys.argv[1])
    x0, x1, y0, y1, need = (float(v) for v in sys.argv[2:])
    h, w, _ = img.shape
    region = img[int(y0 * h):int(y1 * h), int(x0 * w):int(x1 * w)]
    median = np.median(region, axis=1, keepdims=True)
    drawn = np.abs(region - median).sum(axis=2) > 60
    share = drawn.mean()
    print(f"{share:.3%} of the 3D region drawn")
    if share < need:
        sys.exit(f"FAIL: only {share:.3%} of the 3D region differs from the background (need {need:.1%})")
    print("ok: the 3D views are drawn")


main()

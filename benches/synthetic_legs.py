"""A synthetic N-leg configuration for the cost-scaling benchmark of `mrsim bench`.

usage: synthetic_legs.py N OUT.urdf
The Pyramid's leg (its elevation, floor radius and mid-stroke length, urdf/identified.json)
repeated N times around the vertical axis at equal angles, on the Pyramid's cabinet and four coil
springs, written by urdf/generate.py's own writer so that it is a configuration like the
built-in ones (static equilibrium, every element mrsim reads). Not a design: a load for timing.
"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "urdf"))
import generate  # noqa: E402

if len(sys.argv) != 3 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 3:
    sys.exit(__doc__)
n, out = int(sys.argv[1]), Path(sys.argv[2])
p = generate.parameter_values()
el = math.radians(p["pyramid_elevation"])
r_f, horizontal = p["pyramid_floor_radius"], generate.L_MID * math.cos(el)
top_z = generate.gap(p) + p["top_height"]
legs = []
for k in range(n):
    a = math.pi / 4 + 2 * math.pi * k / n
    top = ((r_f + horizontal) * math.cos(a), (r_f + horizontal) * math.sin(a), top_z)
    floor = (r_f * math.cos(a), r_f * math.sin(a), top_z - generate.L_MID * math.sin(el))
    legs.append((floor, top))
text = f"Synthetic: the Pyramid's leg repeated {n} times around the vertical axis (benchmark load)."
out.write_text(generate.write(f"synthetic{n}", text, legs, p))
print(out)

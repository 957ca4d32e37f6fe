#!/usr/bin/env python3
"""Writes the five GSE cabinet suspension configurations of chapters 5-6 as URDF files.

The URDF files in this folder are the single source of geometry; this script documents,
executably, how their numbers follow from the dissertation (sections and equations cited
inline), and `generate.py --check` fails if a file differs from what it would write (the test
suite runs that check).

Conventions: SI units; x along the cabinet's 1.00 m depth, y along its 0.70 m width, z up; the
floor (shake table) is the root link with its frame on the floor surface below the cabinet centre;
the cabinet hangs on a floating joint whose origin is the centre of the cabinet bottom at static
equilibrium. Every file is written in its static equilibrium: springs preloaded and dampers at
mid-stroke (5.8-5.10).
"""
import json
import math
import os
import sys
from pathlib import Path

IN = 0.0254
G = 9.81

# Cabinet (5.5.2): Hoffman ENC21710S, 84.05 x 27.55 x 39.37 in. Axis assignment reconstructed:
# Izz = m (Lx^2 + Ly^2) / 12 = 67.6 kg m^2 matches the stated 68 only with the 39.37 x 27.55 in
# footprint, and Iyy > Ixx puts the longer side along x.
LX, LY, LZ = 39.37 * IN, 27.55 * IN, 84.05 * IN
MASS = 544.0  # kg, 5.5.2
CG_FRACTION = 1.0 / 3.0  # 5.5.2: CG at 1/3 of the height from the bottom
INERTIA = (200.0, 214.0, 68.0)  # kg m^2, 5.5.2

# Damper (5.2.1.1): l_d = 23.5 in fully extended (taken pin to pin), 6 in stroke, resting at
# mid-stroke q* = -3 in (5.2.2).
L_D = 23.5 * IN
Q_STAR = -3.0 * IN
L_MID = L_D + Q_STAR
K_D = 10e3  # N/m, fig. 5.7(a): gse damper stiffness, used for the static balance (5.8)
F_DAMPER = -K_D * Q_STAR  # N: axial gas-spring force of one damper at mid-stroke (4.22, f0 = 0)

# Coil spring (5.2.2): free length l_o = 10.9 in; outer diameter 5.68 in (5.5.3: d_w + D = 0.5 +
# 5.18 in). Its stiffnesses and position are parameters (below).
L_O = 10.9 * IN
SPRING_OD = 5.68 * IN

# Leg hardware (reconstructed, only the physics engine uses them): steel cylinder of the 51.5 mm
# bore damper (5.2.1.1), piston rod, universal-joint cross.
M_CYLINDER, M_ROD, M_CROSS = 2.5, 0.8, 0.05


# The parameters the text leaves open, each with its documented value (the reconstruction before
# any fit), the bounds the text allows and the source of both. `urdf/identify.py` fits them to
# the dissertation's model outputs ((6.1) and table 6.1) and writes urdf/identified.json, whose
# values this script then uses; without that file the documented values stand.
PARAMETERS = [
    # name, configuration ("all": shared hardware), documented value, lower, upper, unit, source
    ("k_a", "all", 19.6e3, 16.7e3, 19.6e3, "N/m",
     "5.2.2: axial stiffness between the theoretical 16.7 and the measured 19.6 kN/m"),
    ("k_l", "all", 8.9e3, 8.0e3, 9.8e3, "N/m",
     "5.2.2.1: lateral stiffness measured near 8.9 kN/m (bounds +-10 %)"),
    ("spring_inset", "all", SPRING_OD / 2, SPRING_OD / 2, 0.20, "m",
     "reconstructed: springs under the footprint corners, inset at least half the coil diameter"),
    ("spring_seat_height", "all", 0.0, -0.15, 0.0, "m",
     "reconstructed: the spring seats on the cabinet bottom or on brackets up to 0.15 m below it "
     "(fig. 5.18)"),
    ("top_height", "all", 0.0, -0.10, 0.10, "m",
     "reconstructed: damper tops on brackets within 0.1 m of the cabinet bottom (figs. 5.18, 6.1)"),
    ("pyramid_elevation", "pyramid", 45.0, 40.0, 50.0, "deg",
     "5.5.1: 45 degrees to the horizon (bounds +-5 degrees: the stated angle, as built)"),
    ("pyramid_floor_radius", "pyramid", None, 0.0, 0.15, "m",
     "5.5.1, 6.2: the floor points 'nearly share' one point: within 0.15 m of the centre"),
    ("pyramid_plan_offset", "pyramid", 0.0, -10.0, 10.0, "deg",
     "reconstructed: the floor points' plan angle off the diagonals (a small asymmetry: table "
     "6.1's nonzero yaw factor)"),
    ("vertical_top_radius", "vertical", None, 0.30, 0.60, "m",
     "6.2.2, fig. 6.2: tops under the cabinet, within its 0.61 m half-diagonal"),
    ("trapezoid_top_radius", "trapezoid", None, 0.30, 0.60, "m",
     "6.2.2, fig. 6.3: tops under the cabinet, within its 0.61 m half-diagonal"),
    ("trapezoid_floor_fraction", "trapezoid", 0.9, 0.3, 1.0, "-",
     "6.2.2: floor points toward the centre but apart, a fraction of the top radius"),
    ("vee_elevation", "vee", 45.0, 40.0, 50.0, "deg",
     "6.2.2: the Pyramid's inclination kept (bounds +-5 degrees)"),
    ("vee_plane_offset", "vee", None, 0.20, 0.35, "m",
     "6.2.2, fig. 6.4: the damper planes along the two long sides, within the 0.35 m half width"),
]

# The documented top radius: on the diagonals at 0.419 m (inside the 0.70 m side); the Pyramid's
# floor points then sit 2 in from the centre, the Vee's planes at the same inset as the tops.
_BODY_R = 0.419
_DOCUMENTED = {
    "pyramid_floor_radius": _BODY_R - L_MID * math.cos(math.radians(45)),
    "vertical_top_radius": _BODY_R,
    "trapezoid_top_radius": _BODY_R,
    "vee_plane_offset": _BODY_R / math.sqrt(2),
}


def documented_values():
    """The reconstruction's values before any fit."""
    return {name: (_DOCUMENTED[name] if value is None else value)
            for name, _, value, *_ in PARAMETERS}


def parameter_values(path=Path(__file__).resolve().parent / "identified.json"):
    """The identified values where urdf/identified.json holds them, else the documented ones."""
    values = documented_values()
    if path.exists():
        fitted = json.loads(path.read_text())["parameters"]
        values.update({name: entry["value"] for name, entry in fitted.items()})
    return values


def gap(p):
    """Height of the cabinet bottom above the floor: the Pyramid's damper at mid-stroke stands on
    the floor surface (5.9)."""
    return L_MID * math.sin(math.radians(p["pyramid_elevation"])) - p["top_height"]


def spring_xy(p):
    return (LX / 2 - p["spring_inset"], LY / 2 - p["spring_inset"])


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


CORNERS = [(1, 1), (-1, 1), (-1, -1), (1, -1)]


def pyramid_legs(p):
    """Tops on the diagonals, floor points at radius r_f turned by the plan offset, the dampers
    rising at the elevation: the top radius follows from the mid-stroke length."""
    el, off = math.radians(p["pyramid_elevation"]), math.radians(p["pyramid_plan_offset"])
    r_f, horizontal = p["pyramid_floor_radius"], L_MID * math.cos(el)
    r_t = r_f * math.cos(off) + math.sqrt(horizontal ** 2 - (r_f * math.sin(off)) ** 2)
    top_z = gap(p) + p["top_height"]
    legs = []
    for sx, sy in CORNERS:
        a = math.atan2(sy, sx)
        top = (r_t * math.cos(a), r_t * math.sin(a), top_z)
        floor = (r_f * math.cos(a + off), r_f * math.sin(a + off), top_z - L_MID * math.sin(el))
        legs.append((floor, top))
    return legs


def diagonal_legs(p, top_radius, floor_radius):
    """Tops on the diagonals at `top_radius`, floor points on them at `floor_radius`, recessed
    below (or raised above) the floor surface as the mid-stroke length requires."""
    top_z = gap(p) + p["top_height"]
    legs = []
    for sx, sy in CORNERS:
        a = math.atan2(sy, sx)
        top = (top_radius * math.cos(a), top_radius * math.sin(a), top_z)
        floor_xy = (floor_radius * math.cos(a), floor_radius * math.sin(a))
        horizontal = math.dist(top[:2], floor_xy)
        legs.append(((*floor_xy, top_z - math.sqrt(L_MID ** 2 - horizontal ** 2)), top))
    return legs


def vee_legs(p):
    """Dampers in the planes y = +-offset, each pair sharing a floor point below the middle of its
    side, rising at the elevation."""
    el = math.radians(p["vee_elevation"])
    top_z = gap(p) + p["top_height"]
    legs = []
    for sy in (1, -1):
        for sx in (1, -1):
            y = sy * p["vee_plane_offset"]
            top = (sx * L_MID * math.cos(el), y, top_z)
            legs.append(((0.0, y, top_z - L_MID * math.sin(el)), top))
    return legs


def hexapod_legs(p):
    """Cubic Gough-Stewart arrangement: the six legs are the zig-zag edges of a cube of edge
    L_MID standing on a vertex (adjacent legs orthogonal, 5.5.1 and [36]); upper vertices at
    0, 120, 240 degrees, lower ones rotated by 60 degrees."""
    r = L_MID * math.sqrt(2.0 / 3.0)
    drop = L_MID / math.sqrt(3.0)
    top_z = gap(p) + p["top_height"]
    legs = []
    for k in range(3):
        a = math.radians(120 * k)
        top = (r * math.cos(a), r * math.sin(a), top_z)
        for s in (-1, 1):
            b = a + s * math.radians(60)
            legs.append(((r * math.cos(b), r * math.sin(b), top_z - drop), top))
    return legs


def lean_deg(legs):
    """Mean angle of the dampers from vertical at mid-stroke."""
    return sum(math.degrees(math.acos((t[2] - b[2]) / L_MID)) for b, t in legs) / len(legs)


def configs(p):
    """The five configurations for parameter values `p`: (description, legs)."""
    pyr = pyramid_legs(p)
    trap = diagonal_legs(p, p["trapezoid_top_radius"],
                         p["trapezoid_floor_fraction"] * p["trapezoid_top_radius"])
    return {
        "pyramid": (
            "Pyramid (5.5.1, figs. 5.18, 6.1): four dampers inclined at "
            f"{p['pyramid_elevation']:.1f} degrees to the horizontal, at right angles to one "
            "another in plan, from nearly one floor point toward the cabinet corners; floor points "
            f"{p['pyramid_floor_radius'] * 1000:.0f} mm from the centre, turned "
            f"{p['pyramid_plan_offset']:.1f} degrees off the diagonals.",
            pyr,
        ),
        "vertical": (
            "Vertical (6.2.2, fig. 6.2): the four dampers vertical under tops on the diagonals at "
            f"{p['vertical_top_radius']:.3f} m; the 20.5 in mid-stroke length exceeds the gap, so "
            "the floor points are recessed below the floor surface.",
            diagonal_legs(p, p["vertical_top_radius"], p["vertical_top_radius"]),
        ),
        "trapezoid": (
            "Trapezoid (6.2.2, fig. 6.3): a truncated pyramid whose floor points are moved toward "
            "the centre like the Pyramid's but kept apart: tops on the diagonals at "
            f"{p['trapezoid_top_radius']:.3f} m, floor points at "
            f"{p['trapezoid_floor_fraction']:.2f} of that radius; the dampers lean "
            f"{lean_deg(trap):.1f} degrees from vertical.",
            trap,
        ),
        "vee": (
            "Vee (6.2.2, fig. 6.4): dampers inclined at "
            f"{p['vee_elevation']:.1f} degrees in the planes y = +-{p['vee_plane_offset']:.3f} m "
            "along the two long sides, each pair sharing a floor point below the middle of its side.",
            vee_legs(p),
        ),
        "hexapod": (
            "Hexapod (6.2.2, fig. 6.5): six dampers in a cubic Gough-Stewart arrangement whose "
            "cube edge is the damper's mid-stroke length, so the legs rise at 35.3 degrees; two "
            "top attachments sit 18 mm outside the 0.70 m side, on brackets.",
            hexapod_legs(p),
        ),
    }


def rpy_for_axis(u):
    """URDF rpy (roll = 0) whose frame has its z axis along u."""
    yaw = math.atan2(u[1], u[0])
    pitch = math.atan2(math.hypot(u[0], u[1]), u[2])
    return (0.0, pitch, yaw)


def f(*xs):
    return " ".join(f"{x:.10g}" if abs(x) > 1e-12 else "0" for x in xs)


def box_inertia(m, a, b, c):
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def write(name, text, legs, p):
    h_cg = CG_FRACTION * LZ
    vertical_damper_force = sum(F_DAMPER * (t[2] - fl[2]) / L_MID for fl, t in legs)
    # (5.8) for the whole cabinet: springs carry what the dampers' gas force does not.
    spring_force = (MASS * G - vertical_damper_force) / 4
    k_a, k_l, spring_x_y, seat = p["k_a"], p["k_l"], spring_xy(p), p["spring_seat_height"]
    delta_s = spring_force / k_a
    free_top = gap(p) + delta_s  # (5.9)-(5.10): mounting height l_b + l_o of the spring's free end
    out = [f"""<?xml version="1.0"?>
<!-- GSE cabinet suspension, {name} configuration: generated by urdf/generate.py; edit that script.
     {text}
     Cabinet 84.05 x 27.55 x 39.37 in, 544 kg, CG at 1/3 height, inertia diag(200, 214, 68) kg m^2
     (5.5.2); four vertical corner springs k_a = {k_a / 1e3:.2f} kN/m, k_l = {k_l / 1e3:.2f} kN/m (5.2.2); gse dampers
     l_d = 23.5 in resting at mid-stroke q* = -3 in (5.2.1.1, 5.2.2). Static equilibrium (5.8):
     each spring compressed {delta_s * 1000:.1f} mm, its free end at {free_top:.4f} m ((5.9)-(5.10)).
     Payload variants (mass, CG height) are set by scenario overrides, not by copies of this file. -->
<robot name="gse_{name}" xmlns:drake="http://drake.mit.edu" xmlns:mrsim="urn:mrsim:urdf:1">
  <link name="floor">
    <inertial><origin xyz="0 0 -0.05"/><mass value="1000"/><inertia ixx="100" ixy="0" ixz="0" iyy="100" iyz="0" izz="100"/></inertial>
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="3.048 3.048 0.1"/></geometry></visual>
  </link>
  <link name="cabinet">
    <inertial>
      <origin xyz="0 0 {h_cg:.10g}"/>
      <mass value="{MASS:g}"/>
      <inertia ixx="{INERTIA[0]:g}" ixy="0" ixz="0" iyy="{INERTIA[1]:g}" iyz="0" izz="{INERTIA[2]:g}"/>
    </inertial>
    <visual><origin xyz="0 0 {LZ / 2:.6g}"/><geometry><box size="{f(LX, LY, LZ)}"/></geometry></visual>
    <collision><origin xyz="0 0 {LZ / 2:.6g}"/><geometry><box size="{f(LX, LY, LZ)}"/></geometry></collision>
  </link>
  <joint name="cabinet_float" type="floating">
    <parent link="floor"/><child link="cabinet"/>
    <origin xyz="0 0 {gap(p):.10g}"/>
  </joint>
  <!-- 5.3, 5.5.2: the top left rear corner carries the accelerometer of table 5.1. -->
  <mrsim:accelerometer name="top_corner" link="cabinet" xyz="{f(-LX / 2, LY / 2, LZ)}"/>
  <mrsim:accelerometer name="cg" link="cabinet" xyz="0 0 {h_cg:.10g}"/>
"""]
    for i, (sx, sy) in enumerate([(1, 1), (-1, 1), (-1, -1), (1, -1)], start=1):
        x, y = sx * spring_x_y[0], sy * spring_x_y[1]
        out.append(f"""
  <!-- Coil spring {i}: vertical, clamped ends; a three-axis linear spring (4.12) between its free
       end on the floor mount (frame A) and its seat under the cabinet (frame C). -->
  <frame name="spring{i}_free_end" link="floor" xyz="{f(x, y, free_top + seat)}" rpy="0 0 0"/>
  <frame name="spring{i}_seat" link="cabinet" xyz="{f(x, y, seat)}" rpy="0 0 0"/>
  <drake:linear_bushing_rpy>
    <drake:bushing_frameA name="spring{i}_free_end"/>
    <drake:bushing_frameC name="spring{i}_seat"/>
    <drake:bushing_torque_stiffness value="0 0 0"/>
    <drake:bushing_torque_damping value="0 0 0"/>
    <drake:bushing_force_stiffness value="{f(k_l, k_l, k_a)}"/>
    <drake:bushing_force_damping value="0 0 0"/>
  </drake:linear_bushing_rpy>
""")
    for i, (floor, top) in enumerate(legs, start=1):
        u = unit(tuple(t - b for t, b in zip(top, floor)))
        rpy = rpy_for_axis(u)
        cyl = box_inertia(M_CYLINDER, 0.06, 0.06, 0.35)
        rod = box_inertia(M_ROD, 0.02, 0.02, 0.25)
        body_point = (top[0], top[1], top[2] - gap(p))
        out.append(f"""
  <!-- Damper leg {i}: universal joint at the floor (two revolutes), cylinder, prismatic stroke
       (zero at mid-stroke), rod; the loop closes at the cabinet with a ball constraint. -->
  <link name="leg{i}_cross">
    <inertial><mass value="{M_CROSS:g}"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <link name="leg{i}_cylinder">
    <inertial><origin xyz="0 0 0.175"/><mass value="{M_CYLINDER:g}"/><inertia ixx="{cyl[0]:.6g}" ixy="0" ixz="0" iyy="{cyl[1]:.6g}" iyz="0" izz="{cyl[2]:.6g}"/></inertial>
    <visual><origin xyz="0 0 0.175"/><geometry><cylinder radius="0.03" length="0.35"/></geometry></visual>
  </link>
  <link name="leg{i}_rod">
    <inertial><origin xyz="0 0 -0.125"/><mass value="{M_ROD:g}"/><inertia ixx="{rod[0]:.6g}" ixy="0" ixz="0" iyy="{rod[1]:.6g}" iyz="0" izz="{rod[2]:.6g}"/></inertial>
    <visual><origin xyz="0 0 -0.125"/><geometry><cylinder radius="0.01" length="0.25"/></geometry></visual>
  </link>
  <joint name="leg{i}_u1" type="revolute">
    <parent link="floor"/><child link="leg{i}_cross"/>
    <origin xyz="{f(*floor)}" rpy="{f(*rpy)}"/>
    <axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="0" velocity="10"/>
  </joint>
  <joint name="leg{i}_u2" type="revolute">
    <parent link="leg{i}_cross"/><child link="leg{i}_cylinder"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="0" velocity="10"/>
  </joint>
  <joint name="leg{i}_stroke" type="prismatic">
    <parent link="leg{i}_cylinder"/><child link="leg{i}_rod"/>
    <origin xyz="0 0 {L_MID:.10g}"/>
    <axis xyz="0 0 1"/><limit lower="{Q_STAR:.6g}" upper="{-Q_STAR:.6g}" effort="0" velocity="5"/>
  </joint>
  <drake:ball_constraint>
    <drake:ball_constraint_body_A name="leg{i}_rod"/>
    <drake:ball_constraint_p_AP value="0 0 0"/>
    <drake:ball_constraint_body_B name="cabinet"/>
    <drake:ball_constraint_p_BQ value="{f(*body_point)}"/>
  </drake:ball_constraint>
  <mrsim:mr_damper name="leg{i}" stroke_joint="leg{i}_stroke" dataset="gse" q_star_m="{Q_STAR:.6g}" extended_length_m="{L_D:.6g}" control="decentralized"/>
""")
    out.append("</robot>\n")
    return "".join(out)


def urdf_texts(p):
    """Every configuration's URDF for parameter values `p` (a dict like documented_values())."""
    return {name: write(name, text, legs, p) for name, (text, legs) in configs(p).items()}


# glibc's libm picks FMA builds of sin, cos, atan2, ... by the CPU, whose last bits differ from its
# baseline (SSE2) builds; the files print 10 significant digits, so that shows only at a rounding
# midpoint, but this script runs on the baseline builds, which every x86-64 CPU executes alike, so
# that its output is the same on every machine (as mrsim report does; glibc reads its tunables at
# start-up, hence the re-execution).
BASELINE_LIBM = "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4,-AVX512F"


def on_baseline_libm():
    if os.environ.get("GLIBC_TUNABLES") != BASELINE_LIBM:
        os.execve(sys.executable, [sys.executable, *sys.argv],
                  dict(os.environ, GLIBC_TUNABLES=BASELINE_LIBM))


def main():
    on_baseline_libm()
    check = "--check" in sys.argv[1:]
    here = Path(__file__).resolve().parent
    stale = []
    for name, content in urdf_texts(parameter_values()).items():
        path = here / f"{name}.urdf"
        if check:
            if not path.exists() or path.read_text() != content:
                stale.append(path.name)
        else:
            path.write_text(content)
    if stale:
        print("out of date (run urdf/generate.py): " + ", ".join(stale), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()

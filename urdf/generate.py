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
import math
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

# Coil spring (5.2.2): measured k_a = 19.6 kN/m, k_l = 8.9 kN/m (5.2.2.1); free length
# l_o = 10.9 in; outer diameter 5.68 in (5.5.3: d_w + D = 0.5 + 5.18 in).
K_A, K_L = 19.6e3, 8.9e3
L_O = 10.9 * IN
SPRING_OD = 5.68 * IN
# Reconstructed: springs at the footprint corners, inset by half the coil's outer diameter.
SPRING_XY = (LX / 2 - SPRING_OD / 2, LY / 2 - SPRING_OD / 2)

# Gap between floor and cabinet bottom: the height of a 45-degree damper at mid-stroke (5.9).
GAP = L_MID * math.sin(math.radians(45))
# Reconstructed: damper top attachments on the cabinet diagonals, inset like the springs.
BODY_R = 0.419  # m, plan radius of the upper attachments (inside the 0.70 m side)
BODY_DIAG = BODY_R / math.sqrt(2)

# Reconstructed (6.2.2, quantified by table 6.1): the Trapezoid's floor points on the diagonals at
# this fraction of the top radius, where its 1st rocking effectiveness factors come to about the
# Trapezoid/Vertical ratios of table 6.1 (0.92, 0.93), the text's "nearly match". Revised from
# 0.5, which gave 0.48 and 0.62 of our Vertical layout's, against the text.
TRAPEZOID_FLOOR_FRACTION = 0.9


def trapezoid_lean_deg():
    """Angle of the Trapezoid's dampers from vertical at mid-stroke."""
    horizontal = BODY_R * (1.0 - TRAPEZOID_FLOOR_FRACTION)
    return math.degrees(math.asin(horizontal / L_MID))

# Leg hardware (reconstructed, only the physics engine uses them): steel cylinder of the 51.5 mm
# bore damper (5.2.1.1), piston rod, universal-joint cross.
M_CYLINDER, M_ROD, M_CROSS = 2.5, 0.8, 0.05


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def leg_from_body(body_xy, plan_dir, elevation_deg, length=L_MID):
    """A damper whose top sits at body_xy on the cabinet bottom (height GAP) and which descends
    at `elevation_deg` to the horizon along -plan_dir; the floor point may lie below the floor
    surface (a recessed mount) where the geometry requires it."""
    el = math.radians(elevation_deg)
    dx, dy = unit(plan_dir + (0.0,))[:2]
    top = (body_xy[0], body_xy[1], GAP)
    floor = (top[0] - length * math.cos(el) * dx, top[1] - length * math.cos(el) * dy,
             GAP - length * math.sin(el))
    return floor, top


def diagonal_legs(elevation_deg, floor_radius=None):
    legs = []
    for sx, sy in [(1, 1), (-1, 1), (-1, -1), (1, -1)]:
        body = (sx * BODY_DIAG, sy * BODY_DIAG)
        if floor_radius is None:
            legs.append(leg_from_body(body, (sx, sy), elevation_deg))
        else:
            fr = floor_radius / math.sqrt(2)
            floor_xy = (sx * fr, sy * fr)
            horizontal = math.dist(body, floor_xy)
            vertical = math.sqrt(L_MID ** 2 - horizontal ** 2)
            legs.append(((floor_xy[0], floor_xy[1], GAP - vertical), (body[0], body[1], GAP)))
    return legs


def hexapod_legs():
    """Cubic Gough-Stewart arrangement: the six legs are the zig-zag edges of a cube of edge
    L_MID standing on a vertex (adjacent legs orthogonal, 5.5.1 and [36]); upper vertices at
    0, 120, 240 degrees, lower ones rotated by 60 degrees."""
    r = L_MID * math.sqrt(2.0 / 3.0)
    drop = L_MID / math.sqrt(3.0)
    legs = []
    for k in range(3):
        a = math.radians(120 * k)
        top = (r * math.cos(a), r * math.sin(a), GAP)
        for s in (-1, 1):
            b = a + s * math.radians(60)
            legs.append(((r * math.cos(b), r * math.sin(b), GAP - drop), top))
    return legs


CONFIGS = {
    "pyramid": (
        "Pyramid (5.5.1, figs. 5.18, 6.1): four dampers at 45 degrees to the horizontal, at right "
        "angles to one another in plan, from nearly one floor point toward the cabinet corners. "
        "Reconstructed: tops on the diagonals at 0.419 m from the centre; the floor points, which "
        "'nearly share' a point, sit 2 in apart from the centre.",
        diagonal_legs(45.0),
    ),
    "vertical": (
        "Vertical (6.2.2, fig. 6.2): the four dampers vertical under the same top attachments. "
        "Reconstructed: the 20.5 in mid-stroke length exceeds the 14.5 in gap, so the floor "
        "points are recessed below the floor surface.",
        [leg_from_body((sx * BODY_DIAG, sy * BODY_DIAG), (sx, sy), 90.0)
         for sx, sy in [(1, 1), (-1, 1), (-1, -1), (1, -1)]],
    ),
    "trapezoid": (
        "Trapezoid (6.2.2, fig. 6.3): a truncated pyramid whose floor points are moved toward "
        "the centre like the Pyramid's but kept apart. Reconstructed, and revised once: 6.2.2 "
        "says its 1st rocking and vertical effectiveness factors 'nearly match' the Vertical "
        "layout's while its 2nd rocking ones are higher; the floor points sit on the diagonals "
        f"at {TRAPEZOID_FLOOR_FRACTION} of the top radius, where the 1st rocking factors come to "
        "about the Trapezoid/Vertical ratios of table 6.1 (docs/validation.md computes them). "
        f"The dampers lean {trapezoid_lean_deg():.1f} degrees from vertical and the floor points "
        "are recessed.",
        diagonal_legs(None, floor_radius=TRAPEZOID_FLOOR_FRACTION * BODY_R),
    ),
    "vee": (
        "Vee (6.2.2, fig. 6.4): dampers at 45 degrees in the planes of the two long sides, each "
        "pair sharing a floor point below the middle of its side (reconstructed: planes at "
        "y = +-0.296 m, like the other layouts' inset).",
        [leg_from_body((sx * L_MID * math.cos(math.radians(45)), sy * BODY_DIAG), (sx, 0.0), 45.0)
         for sy in (1, -1) for sx in (1, -1)],
    ),
    "hexapod": (
        "Hexapod (6.2.2, fig. 6.5): six dampers in a cubic Gough-Stewart arrangement. "
        "Reconstructed: the cube edge is the damper's mid-stroke length, so the legs rise at "
        "35.3 degrees and the floor points stand on 68 mm pedestals; two top attachments sit "
        "18 mm outside the 0.70 m side, on brackets.",
        hexapod_legs(),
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


def write(name, text, legs):
    h_cg = CG_FRACTION * LZ
    vertical_damper_force = sum(F_DAMPER * (t[2] - fl[2]) / L_MID for fl, t in legs)
    # (5.8) for the whole cabinet: springs carry what the dampers' gas force does not.
    spring_force = (MASS * G - vertical_damper_force) / 4
    delta_s = spring_force / K_A
    free_top = GAP + delta_s  # (5.9)-(5.10): mounting height l_b + l_o of the spring's free end
    out = [f"""<?xml version="1.0"?>
<!-- GSE cabinet suspension, {name} configuration: generated by urdf/generate.py; edit that script.
     {text}
     Cabinet 84.05 x 27.55 x 39.37 in, 544 kg, CG at 1/3 height, inertia diag(200, 214, 68) kg m^2
     (5.5.2); four vertical corner springs k_a = 19.6 kN/m, k_l = 8.9 kN/m (5.2.2.1); gse dampers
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
    <origin xyz="0 0 {GAP:.10g}"/>
  </joint>
  <!-- 5.3, 5.5.2: the top left rear corner carries the accelerometer of table 5.1. -->
  <mrsim:accelerometer name="top_corner" link="cabinet" xyz="{f(-LX / 2, LY / 2, LZ)}"/>
  <mrsim:accelerometer name="cg" link="cabinet" xyz="0 0 {h_cg:.10g}"/>
"""]
    for i, (sx, sy) in enumerate([(1, 1), (-1, 1), (-1, -1), (1, -1)], start=1):
        x, y = sx * SPRING_XY[0], sy * SPRING_XY[1]
        out.append(f"""
  <!-- Coil spring {i}: vertical, clamped ends; a three-axis linear spring (4.12) between its free
       end on the floor mount (frame A) and its seat under the cabinet (frame C). -->
  <frame name="spring{i}_free_end" link="floor" xyz="{f(x, y, free_top)}" rpy="0 0 0"/>
  <frame name="spring{i}_seat" link="cabinet" xyz="{f(x, y, 0.0)}" rpy="0 0 0"/>
  <drake:linear_bushing_rpy>
    <drake:bushing_frameA name="spring{i}_free_end"/>
    <drake:bushing_frameC name="spring{i}_seat"/>
    <drake:bushing_torque_stiffness value="0 0 0"/>
    <drake:bushing_torque_damping value="0 0 0"/>
    <drake:bushing_force_stiffness value="{f(K_L, K_L, K_A)}"/>
    <drake:bushing_force_damping value="0 0 0"/>
  </drake:linear_bushing_rpy>
""")
    for i, (floor, top) in enumerate(legs, start=1):
        u = unit(tuple(t - b for t, b in zip(top, floor)))
        rpy = rpy_for_axis(u)
        cyl = box_inertia(M_CYLINDER, 0.06, 0.06, 0.35)
        rod = box_inertia(M_ROD, 0.02, 0.02, 0.25)
        body_point = (top[0], top[1], 0.0)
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


def main():
    check = "--check" in sys.argv[1:]
    here = Path(__file__).resolve().parent
    stale = []
    for name, (text, legs) in CONFIGS.items():
        path = here / f"{name}.urdf"
        content = write(name, text, legs)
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

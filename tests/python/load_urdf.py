"""Loads every URDF file given on the command line with yourdfpy and validates it.

Exits non-zero, naming the file, if yourdfpy rejects one. Used by tests/urdf_tools.rs.
"""
import sys

import yourdfpy

failed = False
for path in sys.argv[1:]:
    robot = yourdfpy.URDF.load(path, load_meshes=False, build_scene_graph=True)
    if not robot.validate():
        print(f"{path}: yourdfpy validation failed", file=sys.stderr)
        failed = True
    else:
        print(f"{path}: {len(robot.robot.links)} links, {len(robot.robot.joints)} joints")
sys.exit(1 if failed else 0)

"""Reads mrsim's Rerun recordings back with the Python rerun-sdk of the same version.

    python read_rrd.py run RUN.rrd RUN.json   -- a co-simulation recording against its JSON
    python read_rrd.py modes MODES.rrd N      -- a mode-shape recording with N animated modes

Prints one line per check; exits non-zero with the reason on the first failure.
"""

import json
import sys

import numpy as np
from rerun.experimental import RrdReader


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def chunks_by_entity(reader, store):
    out = {}
    for c in reader.stream(store=store).to_chunks():
        out.setdefault(c.entity_path, []).append(c.to_record_batch())
    return out


def column(batches, name):
    vals = []
    for b in batches:
        if name in b.schema.names:
            vals.extend(b.column(name).to_pylist())
    return vals


def times_ns(batches, timeline):
    t = []
    for b in batches:
        if timeline in b.schema.names:
            t.extend(b.column(timeline).cast("int64").to_pylist())
    return t


def blueprint_views(reader):
    bps = reader.blueprints()
    if len(bps) != 1:
        fail(f"expected one blueprint store, found {len(bps)}")
    views = {}
    panel = None
    for path, batches in chunks_by_entity(reader, bps[0]).items():
        cls = column(batches, "ViewBlueprint:class_identifier")
        if cls:
            views[path] = (cls[0][0] if isinstance(cls[0], list) else cls[0],
                           column(batches, "ViewBlueprint:display_name")[0],
                           column(batches, "ViewBlueprint:space_origin")[0])
        if path == "/time_panel":
            panel = batches
    return views, panel


def flat(v):
    return v[0] if isinstance(v, list) and len(v) == 1 else v


def check_run(rrd, json_path):
    with open(json_path) as f:
        run = json.load(f)
    reader = RrdReader(rrd)
    recs = reader.recordings()
    if len(recs) != 1:
        fail(f"expected one recording, found {len(recs)}")
    ents = chunks_by_entity(reader, recs[0])
    legs = sorted(p.split("/")[-1] for p in ents if p.startswith("/plots/stroke/"))
    if not legs:
        fail(f"no damper series in {sorted(ents)}")
    expected = ["/world/cabinet", "/world/cabinet/box", "/world/floor", "/world/floor/slab",
                "/world/legs", "/world/springs", "/world/forces", "/world/top_corner_trail",
                "/metrics"]
    expected += [f"/plots/top_corner_accel/{a}" for a in "xyz"]
    for leg in legs:
        expected += [f"/plots/stroke/{leg}", f"/plots/force/{leg}", f"/plots/current/{leg}"]
    missing = [e for e in expected if e not in ents]
    if missing:
        fail(f"missing entities {missing}")
    strips = column(ents["/world/legs"], "LineStrips3D:strips")
    if len(strips[0]) != len(legs):
        fail(f"{len(strips[0])} leg lines for {len(legs)} legs")
    print(f"ok: entities ({len(legs)} legs)")

    traj = run["trajectory"]
    cab = ents["/world/cabinet"]
    t = np.array(times_ns(cab, "sim_time")) * 1e-9
    trans = np.array([flat(v) for v in column(cab, "Transform3D:translation")])
    quat = np.array([flat(v) for v in column(cab, "Transform3D:quaternion")])
    order = np.argsort(t, kind="stable")
    t, trans, quat = t[order], trans[order], quat[order]
    if len(t) != len(traj):
        fail(f"{len(t)} cabinet frames in the recording, {len(traj)} in the JSON trajectory")
    expected_frames = int(round(run["sim_time_s"] * run["scenario"]["record_hz"])) + 1
    if len(t) != expected_frames:
        fail(f"{len(t)} frames, expected {expected_frames} at {run['scenario']['record_hz']} Hz")
    jt = np.array([p["time_s"] for p in traj])
    jp = np.array([p["position_m"] for p in traj])
    jq = np.array([p["quaternion_xyzw"] for p in traj])
    if np.max(np.abs(t - jt)) > 1e-9:
        fail("frame times differ from the JSON trajectory")
    # The recording stores f32: agreement to f32 rounding.
    dp = np.max(np.abs(trans - jp))
    dq = np.max(np.abs(quat - jq))
    if dp > 1e-6 * max(1.0, np.max(np.abs(jp))) or dq > 1e-6:
        fail(f"cabinet poses differ from the JSON trajectory by {dp} m, {dq} (quaternion)")
    if np.max(np.abs(jp)) <= 0.0:
        fail("the cabinet never moved")
    print(f"ok: {len(t)} cabinet poses match the JSON trajectory (max diff {dp:.2e} m, {dq:.2e})")

    n_scalar = len(times_ns(ents["/plots/top_corner_accel/x"], "sim_time"))
    if n_scalar != len(t):
        fail(f"{n_scalar} acceleration samples vs {len(t)} frames")
    md = column(ents["/metrics"], "TextDocument:text")
    if not md or "m10" not in str(md[0]):
        fail("the metrics document lacks the metrics")
    print("ok: time series and metrics document")

    views, panel = blueprint_views(reader)
    classes = sorted(v[0] for v in views.values())
    if classes.count("3D") != 1 or classes.count("TimeSeries") != 4 or classes.count("TextDocument") != 1:
        fail(f"blueprint views {classes}")
    if panel is None or "sim_time" not in str(column(panel, "TimePanelBlueprint:timeline")):
        fail("the blueprint's time panel is not on sim_time")
    print(f"ok: blueprint with views {classes}")


def check_modes(rrd, n):
    reader = RrdReader(rrd)
    ents = chunks_by_entity(reader, reader.recordings()[0])
    modes = sorted({p.split("/")[2] for p in ents if p.startswith("/modes/")})
    if len(modes) != n:
        fail(f"{len(modes)} modes in the recording, expected {n}: {modes}")
    frames = None
    for m in modes:
        cab = ents.get(f"/modes/{m}/cabinet")
        if cab is None or f"/modes/{m}/undeformed" not in ents:
            fail(f"{m}: no animated cabinet or undeformed box")
        ph = times_ns(cab, "phase")
        if not ph:
            fail(f"{m}: not on the phase timeline")
        trans = np.array([flat(v) for v in column(cab, "Transform3D:translation")])
        quat = np.array([flat(v) for v in column(cab, "Transform3D:quaternion")])
        spread = np.ptp(trans, axis=0).max() + np.ptp(quat, axis=0).max()
        if spread <= 1e-4:
            fail(f"{m}: the cabinet does not move")
        if frames is None:
            frames = sorted(ph)
        elif sorted(ph) != frames:
            fail(f"{m}: a different phase grid")
    print(f"ok: {n} animated modes over {len(frames)} phase frames")
    views, panel = blueprint_views(reader)
    titles = sorted(v[1] for v in views.values() if v[0] == "3D")
    if len(titles) != n or not all("Hz" in str(t) and "ε" in str(t) for t in titles):
        fail(f"views {titles}")
    if panel is None or "phase" not in str(column(panel, "TimePanelBlueprint:timeline")):
        fail("the time panel does not drive the phase timeline")
    if "All" not in str(column(panel, "TimePanelBlueprint:loop_mode")) and \
            not column(panel, "TimePanelBlueprint:loop_mode"):
        fail("the phase timeline does not loop")
    print(f"ok: {n} 3D views titled with frequency and ε, looping phase timeline")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "run":
        check_run(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "modes":
        check_modes(sys.argv[2], int(sys.argv[3]))
    else:
        fail(__doc__)

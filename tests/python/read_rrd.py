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
    entities = chunks_by_entity(reader, bps[0])
    for path, batches in entities.items():
        cls = column(batches, "ViewBlueprint:class_identifier")
        if cls:
            views[path] = (cls[0][0] if isinstance(cls[0], list) else cls[0],
                           column(batches, "ViewBlueprint:display_name")[0],
                           column(batches, "ViewBlueprint:space_origin")[0])
        if path == "/time_panel":
            panel = batches
    return views, panel


def eyes(reader):
    """Each 3D view's camera: {view path: (position, look target)}."""
    out = {}
    for path, batches in chunks_by_entity(reader, reader.blueprints()[0]).items():
        if path.endswith("/EyeControls3D"):
            pos = column(batches, "EyeControls3D:position")
            target = column(batches, "EyeControls3D:look_target")
            if pos and target:
                out[path.rsplit("/", 1)[0]] = (np.array(flat(pos[0])), np.array(flat(target[0])))
    return out


def frames_box(eye, center, half):
    """Whether the camera sees the whole box of `half` sizes at `center`: it looks at the box and
    stands far enough that the box's bounding sphere fits a 50° field of view."""
    pos, target = eye
    radius = float(np.linalg.norm(half))
    return (np.linalg.norm(target - center) < 0.5 * radius
            and np.linalg.norm(pos - target) >= radius / np.sin(np.radians(25)))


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
    for part in ["cylinders", "rods"]:
        lengths = column(ents.get(f"/world/legs/{part}", []), "Capsules3D:lengths")
        if not lengths or len(lengths[0]) != len(legs) or min(lengths[0]) <= 0.0:
            fail(f"the legs' {part} are not drawn as {len(legs)} capsules")
    labels = column(ents.get("/world/legs/labels", []), "Points3D:labels")
    if not labels or sorted(flat(labels[0]) if len(legs) == 1 else labels[0]) != legs:
        fail(f"leg labels {labels[:1]} are not one per leg")
    print(f"ok: entities ({len(legs)} legs as cylinder and rod capsules, one label each)")
    events = run["events"]
    logged = column(ents.get("/events", []), "TextLog:text")
    if len(logged) != len(events):
        fail(f"{len(logged)} events in the recording's log, {len(events)} in the JSON")
    for e in events:
        if f"/world/events/{e['element']}" not in ents:
            fail(f"no marker for the event of {e['element']}")
    print(f"ok: {len(events)} limit events logged on sim_time, each with a marker")
    for src in ["top_corner", "floor"]:
        for a in "xyz":
            strips = column(ents.get(f"/spectra/{src}/{a}", []), "LineStrips2D:strips")
            if not strips or len(flat(strips[0])) < 50:
                fail(f"no PSD curve of the {src} {a} acceleration")
    bands = column(ents.get("/spectra/bands", []), "Boxes2D:labels")
    if not bands or [str(b) for b in bands[0]] != [f"m{k}" for k in range(1, 8)]:
        fail(f"the PSD plot does not mark the bands of m1–m7: {bands[:1]}")
    print("ok: top-corner and floor PSDs per axis with the bands of m1–m7")
    radar = column(ents.get("/radar/labels", []), "Points2D:labels")
    if not radar or len(radar[0]) != 7 or not all(str(l).startswith(f"m̂{k + 1} ") for k, l in enumerate(radar[0])):
        fail(f"the m̂ radar does not label its seven bands: {radar[:1]}")
    print("ok: the m̂ radar relative to a rigid mount")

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
    box = ents["/world/cabinet/box"]
    center = np.array(flat(column(box, "Boxes3D:centers")[0]))
    half = np.array(flat(column(box, "Boxes3D:half_sizes")[0]))
    scene_eyes = list(eyes(reader).values())
    if len(scene_eyes) != 1 or not frames_box(scene_eyes[0], center, half):
        fail(f"the 3D view's camera {scene_eyes} does not frame the cabinet {center} ± {half}")
    print("ok: the 3D view's camera frames the cabinet")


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
    cams = eyes(reader)
    for path, (_, name, origin) in views.items():
        box = ents[f"{flat(origin)}/undeformed"]
        center = np.array(flat(column(box, "Boxes3D:centers")[0]))
        half = np.array(flat(column(box, "Boxes3D:half_sizes")[0]))
        if path not in cams or not frames_box(cams[path], center, half):
            fail(f"{name}: the camera {cams.get(path)} does not frame the cabinet {center} ± {half}")
    print("ok: every mode view's camera frames the whole cabinet")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "run":
        check_run(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "modes":
        check_modes(sys.argv[2], int(sys.argv[3]))
    else:
        fail(__doc__)

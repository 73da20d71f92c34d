"""Blender's cloth on Toile's garment: the peer half of issue 4's side-by-side benchmark.

Run headless, after peer_export has written OUT_DIR:

    blender -b --factory-startup --python-exit-code 1 -t 2 \
        --python bench/blender_drape.py -- OUT_DIR [--max-frames N] [--seam-stiffness N_PER_M]

--max-frames caps the frames (default: Toile's settle cap); --seam-stiffness
sets the sewing springs' constant (N/m; default: the fabric's stretch
stiffness). Reads OUT_DIR/body.obj, OUT_DIR/garment.obj (the placed, unsewn garment; each
`l a b` line is a seam pair) and OUT_DIR/setup.json (docs/benchmarks.md,
"Blender cloth (peer)"; docs/formats/peer-benchmark.md), drapes the garment on the body with Blender's cloth
(sewing springs, pinned constraint points, the body as a collision object)
until it is at rest by Toile's rule, and writes OUT_DIR/blender.json and
OUT_DIR/blender_garment.obj (the draped garment, Toile's frame).

Units. Blender's cloth solver does not run in seconds. Its gravity is the
scene's times 0.001 (cloth_calc_force in SIM_mass_spring.cc) and one frame
advances `time_scale` solver time units whatever the scene's frame rate
(SIM_cloth_solve; checked here: a free particle falls 17.7 m in 60 frames at
24 and at 60 fps). With lengths in metres and masses in kg, a solver time
unit is therefore TAU = sqrt(0.001) s = 31.6 ms, a force unit is 1000 N and a
spring constant k_blender = tension / average spring length (same file,
cloth_calc_spring_force) is 1000 N/m per unit. Every Toile number below is
converted with these factors, so both simulators get the same fabric in SI.
"""

import json
import math
import os
import sys
import time

import bpy
import numpy as np
from mathutils import Vector
from mathutils.bvhtree import BVHTree

TAU = math.sqrt(1e-3)  # s per Blender cloth time unit
FORCE_UNIT = 1e3  # N per Blender cloth force unit (kg·m/TAU²)
DAMPING_UNIT = 1.0 / TAU  # N·s/m per Blender damping unit (kg/TAU)
SEWING_SPEED = 0.6  # m/s at which open seams close (1 mm per 1/600 s substep)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
    if not argv:
        raise SystemExit("usage: blender -b --python blender_drape.py -- OUT_DIR "
                         "[--max-frames N] [--seam-stiffness N_PER_M]")
    out_dir, max_frames, seam_stiffness = argv[0], None, None
    rest = argv[1:]
    while rest:
        flag = rest.pop(0)
        if flag == "--max-frames" and rest:
            max_frames = int(rest.pop(0))
        elif flag == "--seam-stiffness" and rest:
            seam_stiffness = float(rest.pop(0))
        else:
            raise SystemExit(f"blender_drape.py: unknown argument '{flag}'")
    return out_dir, max_frames, seam_stiffness


def read_obj(path):
    """Vertices, faces and line elements (0-based) of an OBJ file, to check
    what Blender's importer made of it."""
    vertices, faces, lines = [], [], []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if not fields:
                continue
            try:
                if fields[0] == "v":
                    vertices.append(tuple(float(x) for x in fields[1:4]))
                elif fields[0] == "f":
                    faces.append(tuple(int(x.split("/")[0]) - 1 for x in fields[1:]))
                elif fields[0] == "l":
                    lines.append(tuple(int(x.split("/")[0]) - 1 for x in fields[1:]))
            except ValueError:
                raise SystemExit(f"{path}:{number}: cannot read '{line.strip()}'")
    return np.array(vertices), faces, lines


def import_obj(path):
    """Imports an OBJ written in Toile's frame (y up, facing +z). The importer
    keeps the file's coordinates in the mesh and turns the object (−z
    forward, y up: Blender's z up, facing −y), so mesh-local coordinates stay
    Toile's and the world is Blender's."""
    before = set(bpy.data.objects)
    bpy.ops.wm.obj_import(filepath=path, forward_axis="NEGATIVE_Z", up_axis="Y")
    new = [o for o in bpy.data.objects if o not in before]
    if len(new) != 1:
        raise SystemExit(f"{path}: expected one object, the importer made {len(new)}")
    return new[0]


def local_positions(obj, depsgraph):
    """The evaluated mesh's vertex positions in the object's (Toile's) frame."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    positions = np.empty(len(mesh.vertices) * 3)
    mesh.vertices.foreach_get("co", positions)
    evaluated.to_mesh_clear()
    return positions.reshape(-1, 3)


def max_seam_gap(positions, seams):
    if len(seams) == 0:
        return 0.0
    return float(np.max(np.linalg.norm(positions[seams[:, 0]] - positions[seams[:, 1]], axis=1)))


def inside_by_parity(tree, point):
    """Whether `point` is inside a closed mesh: the parity of ray crossings,
    voted over three skew directions so that a ray grazing an edge cannot
    decide alone."""
    votes = 0
    for direction in (Vector((0.577, 0.621, 0.530)), Vector((-0.713, 0.301, -0.633)),
                      Vector((0.212, -0.899, 0.383))):
        direction.normalize()
        origin, crossings = Vector(point), 0
        while True:
            hit, _, _, distance = tree.ray_cast(origin, direction)
            if hit is None:
                break
            crossings += 1
            origin = hit + direction * 1e-5  # m: past the hit, beyond float round-off
            if crossings > 1000:
                break
        votes += crossings % 2
    return votes >= 2


def measure_penetration(body_tree, positions, search=0.05):
    """Garment vertices inside the body (within `search` m of its surface,
    as Toile measures): their count and the deepest one's depth (m)."""
    count, deepest = 0, 0.0
    for p in positions:
        nearest = body_tree.find_nearest(Vector(p), search)
        if nearest[0] is None:
            continue
        if inside_by_parity(body_tree, p):
            count += 1
            deepest = max(deepest, nearest[3])
    return count, deepest


def write_obj(path, positions, faces):
    with open(path + ".tmp", "w") as f:
        f.write("o garment_blender\n")
        for p in positions:
            f.write("v %.9g %.9g %.9g\n" % tuple(p))
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")
    os.replace(path + ".tmp", path)


def main():
    started = time.perf_counter()
    out_dir, max_frames, seam_stiffness = parse_args()
    with open(os.path.join(out_dir, "setup.json")) as f:
        setup = json.load(f)
    fabric, solver, collider, rest = (setup["fabric"], setup["solver"], setup["collider"],
                                      setup["rest"])
    if max_frames is None:
        max_frames = rest["max_settle_steps"]

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    body = import_obj(os.path.join(out_dir, "body.obj"))
    garment_path = os.path.join(out_dir, "garment.obj")
    garment = import_obj(garment_path)

    # The importer must keep every particle, in order, and every seam as a
    # loose edge (an edge of no face: Blender's sewing spring).
    file_vertices, faces, lines = read_obj(garment_path)
    mesh = garment.data
    n = len(mesh.vertices)
    if n != setup["particles"] or n != len(file_vertices):
        raise SystemExit(f"garment: {n} vertices imported, {setup['particles']} particles exported")
    imported = np.empty(n * 3)
    mesh.vertices.foreach_get("co", imported)
    if np.max(np.abs(imported.reshape(-1, 3) - file_vertices)) > 1e-6:
        raise SystemExit("garment: the importer reordered or moved vertices")
    face_edges = {tuple(sorted(k)) for p in mesh.polygons for k in p.edge_keys}
    loose = [e for e in mesh.edges if tuple(sorted(e.vertices)) not in face_edges]
    seams = np.array(lines, dtype=int).reshape(-1, 2)
    if len(loose) != len(seams) or len(seams) != setup["seams"]:
        raise SystemExit(f"garment: {len(loose)} loose edges imported for {len(seams)} seam pairs")

    # Rest shape: each piece flat, as Toile's rest state is the flat pattern
    # (uv in cm). Pieces are laid apart along x; only seam springs join them
    # and those have rest length 0.
    uv = np.array(setup["uv_cm"]) / 100.0
    piece = np.array(setup["piece"])
    rest_positions = np.zeros((n, 3))
    rest_positions[:, 0] = uv[:, 0] + 10.0 * piece
    rest_positions[:, 1] = uv[:, 1]
    # Pinned vertices hold the position the cloth modifier receives, so a
    # shape key moves each constraint particle onto its target (m).
    garment.shape_key_add(name="Basis", from_mix=False)
    rest_key = garment.shape_key_add(name="rest", from_mix=False)
    rest_key.data.foreach_set("co", rest_positions.ravel())
    rest_key.value = 0.0
    hold_key = garment.shape_key_add(name="hold", from_mix=False)
    pins = garment.vertex_groups.new(name="pin")
    for c in setup["constraints"]:
        hold_key.data[c["particle"]].co = Vector(c["target"])
        pins.add([c["particle"]], 1.0, "REPLACE")
    hold_key.value = 1.0

    # Average structural spring length: Blender scales every stiffness by it.
    edge_lengths = [np.linalg.norm(rest_positions[a] - rest_positions[b]) for a, b in face_edges]
    spring_length = float(np.mean(edge_lengths))

    # Fabric in Blender's units (module docstring). Toile's membrane
    # stiffnesses (N/m) become per-spring constants k = E, as in Toile's
    # spring_stiffness(); Blender's k is tension / spring_length.
    stretch = 0.5 * (fabric["stretch_warp_N_m"] + fabric["stretch_weft_N_m"])
    mass = 1e-3 * fabric["areal_density_g_m2"] * setup["rest_area_m2"] / n  # kg per vertex
    tension = stretch * spring_length / FORCE_UNIT
    shear = fabric["shear_N_m"] * spring_length / FORCE_UNIT
    # Angular bending (Blender's default model): the moment about an edge of
    # length e is 0.1·bending·e·θ force units times the lever arm, one grid
    # spacing L for a quad; a plate of rigidity B bent by θ over one spacing
    # carries B·e·θ/L. So bending = B / (0.1 · L² · FORCE_UNIT).
    bending = fabric["bending_N_m"] / (0.1 * spring_length**2 * FORCE_UNIT)
    # Toile damps each spring with stiffness × damping time (Rayleigh).
    tension_damping = fabric["damping_s"] * stretch / DAMPING_UNIT
    shear_damping = fabric["damping_s"] * fabric["shear_N_m"] / DAMPING_UNIT
    # Air drag: Blender's force is −0.01·air_damping·v per vertex (not per
    # mass); Toile's drag d (1/s) is −m·d·v.
    drag = solver["drag_1_s"]
    air_damping = 100.0 * mass * drag / DAMPING_UNIT
    offset = collider["skin_offset_m"] + 0.5 * fabric["thickness_m"]
    friction = math.sqrt(fabric["friction"] * collider["body_friction"])

    body.modifiers.new("Collision", "COLLISION")
    # Blender keeps cloth (distance_min) + body (thickness_outer) apart:
    # their sum is Toile's offset, skin offset + half the cloth's thickness.
    distance_min = 0.001  # m, the smallest Blender allows
    body.collision.thickness_outer = offset - distance_min
    body.collision.thickness_inner = 0.05  # m: as deep as Toile searches for the inside
    body.collision.cloth_friction = 100.0 * friction  # Blender's is the coefficient × 100
    body.collision.damping = 0.0

    cloth = garment.modifiers.new("Cloth", "CLOTH")
    s = cloth.settings
    s.quality = solver["substeps"]
    s.time_scale = solver["time_step_s"] / TAU  # one frame = one Toile step
    s.mass = mass
    s.tension_stiffness = s.compression_stiffness = tension
    s.shear_stiffness = shear
    s.bending_model = "ANGULAR"
    s.bending_stiffness = bending
    s.tension_damping = s.compression_damping = tension_damping
    s.shear_damping = shear_damping
    s.bending_damping = 0.0  # Toile's bending damping (1e-4 s × k) is negligible
    s.air_damping = air_damping
    s.use_sewing_springs = True
    # A sewing spring's constant is tension_stiffness_max / spring length
    # (its stiffness factor is 1: cloth_build_springs); by default as stiff
    # as the fabric, so a closed seam holds like the cloth around it. An
    # open seam's pull is clamped (sewing_force_max), as Blender intends it
    # against tunnelling. The clamp caps the force but not the stiffness
    # in the implicit solve, so a clamped seam closes at about
    # force / (substep · k): the clamp below makes that SEWING_SPEED, one
    # third of the collision distance per substep.
    if seam_stiffness is None:
        seam_stiffness = stretch
    substep = solver["time_step_s"] / solver["substeps"]
    s.tension_stiffness_max = seam_stiffness * spring_length / FORCE_UNIT
    s.sewing_force_max = SEWING_SPEED * substep * seam_stiffness / FORCE_UNIT
    s.vertex_group_mass = "pin"
    s.pin_stiffness = 1.0
    s.rest_shape_key = rest_key
    s.shrink_min = 0.0
    s.use_internal_springs = False
    s.use_pressure = False
    s.use_dynamic_mesh = False
    s.effector_weights.gravity = 1.0
    c = cloth.collision_settings
    c.use_collision = True
    c.distance_min = distance_min
    c.use_self_collision = False  # Toile has no self collision yet
    c.collision_quality = 2
    cloth.point_cache.frame_start = 1
    cloth.point_cache.frame_end = max_frames + 1
    scene.gravity = (0.0, 0.0, -9.81)
    scene.render.fps = 60  # for viewers of the scene; the cloth ignores it (docstring)
    scene.frame_start, scene.frame_end = 1, max_frames + 1

    # Frame 1 is the start state; each later frame is one step. At rest, as
    # Toile's drape(): after at least min_settle_steps, every particle
    # slower than rest_speed (displacement over the frame / the step).
    # The clock starts before frame 1, whose evaluation builds the cloth's
    # springs and the body's collision tree, as Toile's seconds_total
    # includes its collider and cloth set-up (not the OBJ import, as Toile's
    # excludes loading the body).
    setup_seconds = time.perf_counter() - started
    loop_start = time.perf_counter()
    depsgraph = bpy.context.evaluated_depsgraph_get()
    scene.frame_set(1)
    previous = local_positions(garment, depsgraph)
    start_gap = max_seam_gap(previous, seams)
    frames, at_rest, speed, sewn_frame = 0, False, float("inf"), None
    for frame in range(2, max_frames + 2):
        scene.frame_set(frame)
        positions = local_positions(garment, depsgraph)
        frames += 1
        speeds = np.linalg.norm(positions - previous, axis=1) / solver["time_step_s"]
        fastest = int(np.argmax(speeds))
        speed = float(speeds[fastest])
        previous = positions
        if sewn_frame is None and max_seam_gap(positions, seams) < 1e-3:
            sewn_frame = frames
        if frames % 30 == 0:
            print(f"frame {frames}: max speed {speed:.3f} m/s at vertex {fastest} "
                  f"(99th percentile {np.percentile(speeds, 99):.3f} m/s), seam gap "
                  f"{1e3 * max_seam_gap(positions, seams):.1f} mm", flush=True)
        if frames >= rest["min_settle_steps"] and speed < rest["rest_speed_m_s"]:
            at_rest = True
            break
    loop_seconds = time.perf_counter() - loop_start

    # Measured in the body's (Toile's) frame, on the evaluated body.
    body_tree = BVHTree.FromObject(body, depsgraph, deform=True, cage=False)
    penetrating, deepest = measure_penetration(body_tree, previous)
    write_obj(os.path.join(out_dir, "blender_garment.obj"), previous, faces)
    report = {
        "blender": bpy.app.version_string,
        "threads": scene.render.threads,
        "particles": n,
        "seams": len(seams),
        "body_triangles": sum(len(p.vertices) - 2 for p in body.data.polygons),
        "frames": frames,
        "at_rest": at_rest,
        "max_speed": speed,
        "speed_p99": float(np.percentile(speeds, 99)),
        "sewn_frame": sewn_frame,
        "seam_gap_start_mm": 1e3 * start_gap,
        "seam_gap_max_mm": 1e3 * max_seam_gap(previous, seams),
        "penetrating_particles": penetrating,
        "penetration_max_mm": 1e3 * deepest,
        "seconds_simulation": loop_seconds,
        "seconds_setup": setup_seconds,
        "seconds_total": time.perf_counter() - started,
        "seconds_per_frame": loop_seconds / max(frames, 1),
        "settings": {
            "quality": s.quality, "time_scale": s.time_scale, "mass_kg": s.mass,
            "tension_stiffness": s.tension_stiffness, "shear_stiffness": s.shear_stiffness,
            "bending_stiffness": s.bending_stiffness, "tension_damping": s.tension_damping,
            "shear_damping": s.shear_damping, "air_damping": s.air_damping,
            "sewing_force_max": s.sewing_force_max, "average_spring_length_m": spring_length,
            "distance_min_m": c.distance_min, "thickness_outer_m": body.collision.thickness_outer,
            "cloth_friction": body.collision.cloth_friction,
        },
    }
    path = os.path.join(out_dir, "blender.json")
    with open(path + ".tmp", "w") as f:
        json.dump(report, f, indent=2)
    os.replace(path + ".tmp", path)
    print(json.dumps({k: v for k, v in report.items() if k != "settings"}, indent=2))


main()

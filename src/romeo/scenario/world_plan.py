"""A world's obstacles in plan (m, map), for the report's pictures: read from the scene file an OctoMap was
built from (maps/campus.yaml for maps/campus.bt: scene_to_bt's format, src/core/world/scene.cpp), the
file of the same name ending .yaml next to the world. Each obstacle is (polygon [(x, y), ...], overhead):
overhead for what starts above a vehicle's height (a canopy, a crown), drawn lighter. A world without a
scene file has no plan here: the report draws what `obstacles` it is handed."""
import math
import os

import yaml

VEHICLE_HEIGHT = 2.0  # m: what starts higher is drawn as overhead (ROMEO-4R is about 1.8 m high)


def _repeat(item):
    r = item.get("repeat") or {}
    step = r.get("step", [0.0, 0.0])
    return [(k * step[0], k * step[1]) for k in range(int(r.get("count", 1)))]


def _box(cx, cy, sx, sy, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]


def _circle(cx, cy, r, n=16):
    return [(cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n)) for k in range(n)]


def scene_obstacles(scene):
    """[(polygon, overhead)] of a scene (the parsed YAML of a scene file)."""
    out = []
    for b in scene.get("boxes") or []:
        for ox, oy in _repeat(b):
            out.append((_box(b["center"][0] + ox, b["center"][1] + oy, b["size"][0], b["size"][1], b.get("yaw", 0.0)),
                        b.get("base", 0.0) > VEHICLE_HEIGHT))
    for c in scene.get("cylinders") or []:
        for ox, oy in _repeat(c):
            out.append((_circle(c["center"][0] + ox, c["center"][1] + oy, c["radius"]),
                        c.get("base", 0.0) > VEHICLE_HEIGHT))
    for w in scene.get("walls") or []:
        (x0, y0), (x1, y1) = w["start"][:2], w["end"][:2]
        out.append((_box((x0 + x1) / 2, (y0 + y1) / 2, math.hypot(x1 - x0, y1 - y0), w["thickness"],
                         math.atan2(y1 - y0, x1 - x0)), w.get("base", 0.0) > VEHICLE_HEIGHT))
    for r in scene.get("ramps") or []:
        (x0, y0), (x1, y1) = r["start"][:2], r["end"][:2]
        out.append((_box((x0 + x1) / 2, (y0 + y1) / 2, math.hypot(x1 - x0, y1 - y0), r["width"],
                         math.atan2(y1 - y0, x1 - x0)), False))
    for t in scene.get("trees") or []:
        for ox, oy in _repeat(t):
            x, y = t["position"][0] + ox, t["position"][1] + oy
            out.append((_circle(x, y, t["crown_radius"]), True))
            out.append((_circle(x, y, t["trunk_radius"], 8), False))
    return out


def world_obstacles(world):
    """[(polygon, overhead)] of the scene file next to the world file (world.bt -> world.yaml); [] if none."""
    scene = os.path.splitext(world)[0] + ".yaml"
    if not os.path.isfile(scene):
        return []
    with open(scene) as f:
        return scene_obstacles(yaml.safe_load(f) or {})

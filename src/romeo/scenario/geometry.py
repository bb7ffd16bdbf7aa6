"""Plane geometry for the criteria (m, map frame): distance to a polyline, point in polygon, signed distance
to a polygon's boundary. Written here: a few lines each, and Debian's shapely would be a new dependency."""
import math


def segment_distance(px, py, ax, ay, bx, by):
    """Distance from (px, py) to the segment a-b."""
    dx, dy = bx - ax, by - ay
    n = dx * dx + dy * dy
    u = 0.0 if n == 0.0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / n))
    return math.hypot(px - ax - u * dx, py - ay - u * dy)


def polyline_distance(px, py, line):
    """Distance from (px, py) to the polyline [(x, y), ...] (at least two points)."""
    return min(segment_distance(px, py, *line[i], *line[i + 1]) for i in range(len(line) - 1))


def inside(px, py, polygon):
    """True if (px, py) is inside the polygon [(x, y), ...] (even-odd rule; either orientation)."""
    result = False
    j = len(polygon) - 1
    for i in range(len(polygon)):
        (xi, yi), (xj, yj) = polygon[i], polygon[j]
        if (yi > py) != (yj > py) and px < (xj - xi) * (py - yi) / (yj - yi) + xi:
            result = not result
        j = i
    return result


def signed_distance(px, py, polygon):
    """Distance to the polygon's boundary, negative inside, positive outside."""
    ring = list(polygon) + [polygon[0]]
    d = polyline_distance(px, py, ring)
    return -d if inside(px, py, polygon) else d

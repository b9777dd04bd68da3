"""A closed sphere as an ASCII STL, for the validation report and the command's tests.

Radius 1, the front point at the origin and the axis along +x; `rings` latitude bands from the
front to the rear point and `around` meridians; outward normals (counter-clockwise seen from
outside), no base.
"""
import math
from pathlib import Path


def write_sphere_stl(path, rings, around):
    def point(i, j):
        t, f = math.pi * i / rings, 2 * math.pi * j / around
        return (1 - math.cos(t), math.sin(t) * math.cos(f), math.sin(t) * math.sin(f))
    facets = []
    for i in range(rings):
        for j in range(around):
            a, b, c, e = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            if i > 0:  # the bands at the poles have one triangle per meridian
                facets.append((a, e, b))
            if i < rings - 1:
                facets.append((e, c, b))
    Path(path).write_text("solid sphere\n" + "".join(
        " facet normal 0 0 0\n  outer loop\n" + "".join(f"   vertex {x!r} {y!r} {z!r}\n" for x, y, z in t) +
        "  endloop\n endfacet\n" for t in facets) + "endsolid sphere\n")

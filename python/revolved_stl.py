"""A closed body of revolution as an ASCII STL: the profile r(x) turned about the x axis.

`xs` increasing with `rs[0] == 0` (a pointed tip on the axis) and `rs[i] > 0` after it; `around`
meridians. Two solids: "body" (the surface of revolution) and "base" (the flat disc closing it
at xs[-1], which hypan treats as the parametric bodies' base). Outward normals.
"""
import math
from pathlib import Path


def _solid(name, facets):
    return (f"solid {name}\n" + "".join(
        " facet normal 0 0 0\n  outer loop\n" + "".join(f"   vertex {x!r} {y!r} {z!r}\n" for x, y, z in t) +
        "  endloop\n endfacet\n" for t in facets) + f"endsolid {name}\n")


def write_revolved_stl(path, xs, rs, around):
    if rs[0] != 0 or any(r <= 0 for r in rs[1:]) or any(b <= a for a, b in zip(xs, xs[1:])):
        raise ValueError("the profile needs r = 0 at the tip, r > 0 after it and x increasing")

    def point(i, j):
        f = 2 * math.pi * j / around
        return (xs[i], rs[i] * math.cos(f), rs[i] * math.sin(f))
    body = []
    for i in range(len(xs) - 1):
        for j in range(around):
            a, b, c, e = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            if i > 0:  # the first band is a fan from the tip
                body.append((a, e, b))
            body.append((e, c, b))
    centre = (xs[-1], 0.0, 0.0)
    n = len(xs) - 1
    base = [(centre, point(n, j), point(n, j + 1)) for j in range(around)]
    Path(path).write_text(_solid("body", body) + _solid("base", base))

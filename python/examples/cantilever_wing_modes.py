#!/usr/bin/env python3
"""Writes the mode files of jobs/wing-elastic-modes.toml: the first bending and first torsion modes
of a uniform rectangular wing (chord 1, semi-span 2) clamped at its root, as a structural model
would give them, at grid points on both halves (the job's wing is the two-sided planar wing, so
the symmetric modes are given on y < 0 too). Per unit generalized coordinate:
  bending   h = φ(η) ẑ, φ the clamped-free beam's first mode (β L = 1.8751...), 1 at the tip;
  torsion   a nose-up twist θ(η) = sin(πη/2) about the elastic axis x = 0.4 (1 rad at the tip),
            h = θ ŷ × (X − X_ea) = θ (z, 0, −(x − 0.4)).
η = |y|/2. Rows "x, y, z, dx, dy, dz".

    /usr/bin/python3 python/examples/cantilever_wing_modes.py [FOLDER]   (default jobs/modes)
"""
import math
import sys
from pathlib import Path

SEMI_SPAN, ELASTIC_AXIS = 2.0, 0.4
BETA_L = 1.8751040687119611  # the first root of cos(b) cosh(b) = -1
SIGMA = (math.cosh(BETA_L) + math.cos(BETA_L)) / (math.sinh(BETA_L) + math.sin(BETA_L))


def beam(eta):
    b = BETA_L * eta
    return math.cosh(b) - math.cos(b) - SIGMA * (math.sinh(b) - math.sin(b))


def points():
    for i in range(11):  # every 0.1 chord
        for j in range(17):  # every 0.25 chord of span, both halves
            yield 0.1 * i, -SEMI_SPAN + 0.25 * j, 0.0


def write(path, field):
    with open(path, "w") as f:
        f.write(f"# {path.name}: written by python/examples/cantilever_wing_modes.py\nx,y,z,dx,dy,dz\n")
        for x, y, z in points():
            f.write(",".join(f"{v:.10g}" for v in (x, y, z, *field(x, y, z))) + "\n")


def main():
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "jobs" / "modes"
    folder.mkdir(parents=True, exist_ok=True)
    tip = beam(1.0)
    write(folder / "cantilever-bending.csv", lambda x, y, z: (0.0, 0.0, beam(abs(y) / SEMI_SPAN) / tip))

    def torsion(x, y, z):
        theta = math.sin(0.5 * math.pi * abs(y) / SEMI_SPAN)
        return theta * z, 0.0, -theta * (x - ELASTIC_AXIS)
    write(folder / "cantilever-torsion.csv", torsion)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The analysis API from Python: a small design study without re-running jobs. For tangent-ogive
noses of 2, 3 and 4 calibers on a 5-caliber cylinder, one steady model per Mach number
(hypan.analysis(...).at(M)) gives CN_alpha and x_cp, the CN(alpha) curve from the kept model,
and the panel pressures as numpy arrays (the windward meridian's Cp at the largest alpha).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/nose_length_study.py
"""
import numpy as np

import hypan

JOB = """[body]
kind = "ogive-cylinder"
nose_length = {nose}
diameter = 1
cylinder_length = 5
axial_panels = 40
circumferential_panels = 16
symmetry = "half"
[flow]
mach = 2  # a job's [flow] is required; the analysis takes the Mach numbers and angles as arguments
[reference]
moment_center = [{mc}, 0, 0]
"""


def main():
    print(f"{'nose':>5} {'M':>4} {'CN_alpha':>9} {'x_cp/L':>7} {'CN(4 deg)':>10} {'CN lin':>8}  "
          f"{'windward Cp max':>15}")
    for nose in (2, 3, 4):
        a = hypan.analysis(JOB.format(nose=nose, mc=(nose + 5) / 2))
        z = a.panels["centroid"][:, 2]
        windward = z < -0.9 * np.abs(z).max()  # the panels nearest the windward meridian
        for mach in (2, 4):
            p = a.at(mach)  # assembled and factored once: every alpha below reuses it
            cn = [p.solve(alpha)["CN"] for alpha in (0, 2, 4)]
            cp = p.solve(4.0)["cp"]
            assert abs(cn[0]) < 1e-12 and all(np.isfinite(cp))
            print(f"{nose:>5} {mach:>4} {p.CN_alpha:9.4f} {p.xcp:7.4f} {cn[2]:10.5f} "
                  f"{p.CN_alpha * np.radians(4):8.5f}  {cp[windward].max():15.4f}")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""A slender body's normal force at incidence to 21 deg against wind-tunnel measurements, with and
without the viscous crossflow (docs/validation/crossflow.md):

    python/crossflow_validation.py [--hypan build/bin/hypan] [--out docs/validation] [--quick]

The measurements are Babb & Fuller's (NASA TN D-4014, 1967; python/data/tn_d_4014_arcas_fins_off.json,
second-hand: see its "transcription"): the fins-off normal force of two Arcas sounding-rocket models
(an ogive nose given as a table, fineness 4.2, 13.2 or 18.8 calibers of cylinder, a 15 deg boattail)
at M 1.5-4.63 and alpha 6-21 deg. hypan runs each body as an STL of its profile (a monotone cubic
through the nose table) twice: inviscid with no [method] keys, and at the tunnel's Reynolds number
with no [method] keys, which brings in friction, the base-pressure correlation and Jorgensen's
viscous crossflow (issue 19's "CN vs alpha of an ogive-cylinder to 20 deg: within 10 %").

--quick runs the short model at three Mach numbers (the CTest smoke run).
"""
import json
import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.interpolate import PchipInterpolator

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from revolved_stl import write_revolved_stl  # noqa: E402
from unified_validation import report_arguments, run_job  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "python" / "data" / "tn_d_4014_arcas_fins_off.json"
REYNOLDS_PER_METRE = 9.8e6  # the tunnel's (the data file's source)
INCH = 0.0254
STAGNATION_K = 339.0  # the Unitary Plan tunnel's usual 150 F; it enters only the viscosity law
MESHES = [(1.0, 24), (2.0, 48)]  # (axial density, meridians of the full body): the second the finer


def profile(g, cylinder_end, density):
    """Stations x, r in calibers: the nose table's monotone cubic, the cylinder, the boattail and lip."""
    d = g["diameter"]
    nx, nr = np.array(g["nose_x"]) / d, np.array(g["nose_r"]) / d
    nose = PchipInterpolator(nx, nr)
    # cosine-clustered towards the tip, where the nose curves most
    t = np.linspace(0, 1, int(40 * density) + 1)
    xs = list(nx[-1] * (1 - np.cos(0.5 * math.pi * t)))
    rs = [0.0] + [float(nose(x)) for x in xs[1:]]
    end = cylinder_end / d
    n_cyl = int(math.ceil(4 * density * (end - nx[-1])))
    for x in np.linspace(nx[-1], end, n_cyl + 1)[1:]:
        xs.append(float(x)), rs.append(0.5)
    boattail_end = end + g["boattail_length"] / d
    for x in np.linspace(end, boattail_end, int(6 * density) + 1)[1:]:
        xs.append(float(x)), rs.append(0.5 + (x - end) / (boattail_end - end) * (0.5 * g["boattail_aft_diameter"] / d - 0.5))
    xs.append(boattail_end + g["lip_length"] / d), rs.append(0.5 * g["lip_aft_diameter"] / d)
    return xs, rs


def run_model(hypan, tmp, g, model, cylinder_end, points, mesh, viscous):
    density, around = mesh
    stl = Path(tmp) / f"{model}-{density}.stl"
    if not stl.exists():
        write_revolved_stl(stl, *profile(g, cylinder_end, density), around)
    machs = sorted(points, key=float)
    flow = f"reynolds_number = {REYNOLDS_PER_METRE * g['diameter'] * INCH!r}\n" if viscous else ""
    out = {}
    for m in machs:  # each Mach number's own static temperature
        t_static = STAGNATION_K / (1 + 0.2 * float(m) ** 2)
        job = Path(tmp) / f"{model}-{density}-{m}-{int(viscous)}.toml"
        job.write_text(f'[body]\nkind = "mesh"\nfile = "{stl}"\n[flow]\nmach = {float(m)!r}\n'
                       f'alpha_deg = [{", ".join(repr(a) for a, _ in points[m])}]\n'
                       + (flow + f"temperature_k = {t_static!r}\n" if viscous else "") +
                       f'[reference]\narea = {math.pi / 4!r}\nlength = 1.0\nmoment_center = [0.0, 0.0, 0.0]\n')
        for c in run_job(hypan, job)["cases"]:
            out[(m, round(c["alpha_deg"], 6))] = c if c["status"] == "ok" else None
    return out


def main():
    a, out = report_arguments(__doc__, "the short model at M 1.5, 2.96 and 4.63 only")
    data = json.loads(DATA.read_text())
    g = data["geometry_in"]
    sets = data["cn_fins_off"]
    if a.quick:
        sets = {"short": {m: sets["short"][m] for m in ("1.5", "2.96", "4.63")}}
    fine = MESHES[-1]
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for model, points in sets.items():
            end = g["cylinder_end"][model]
            for viscous in (False, True):
                runs[(model, viscous, fine)] = run_model(a.hypan, tmp, g, model, end, points, fine, viscous)
            runs[(model, True, MESHES[0])] = run_model(a.hypan, tmp, g, model, end, points, MESHES[0], True)

    lines = ["| model | M | alpha | CN measured | inviscid | with the flight condition | crossflow part | mesh |",
             "|---|---|---|---|---|---|---|---|"]
    counts = {False: [0, 0], True: [0, 0]}  # within 10 %, within max(10 %, 0.03)
    total = 0
    worst = {False: 0.0, True: 0.0}
    fig, axes = plt.subplots(1, len(sets), figsize=(6.5 * len(sets), 4.8), squeeze=False)
    for ax, (model, points) in zip(axes[0], sets.items()):
        for m, pts in points.items():
            al = [p[0] for p in pts]
            line = ax.plot(al, [p[1] for p in pts], "o", label=f"M {m} measured")[0]
            for viscous, style in ((False, ":"), (True, "-")):
                cs = [runs[(model, viscous, fine)].get((m, round(x, 6))) for x in al]
                ax.plot([x for x, c in zip(al, cs) if c], [c["CN"] for c in cs if c], style, color=line.get_color())
            for alpha, cn in pts:
                cells = []
                total += 1
                for viscous in (False, True):
                    c = runs[(model, viscous, fine)].get((m, round(alpha, 6)))
                    if c is None:
                        cells.append("failed")
                        continue
                    err = c["CN"] / cn - 1
                    worst[viscous] = max(worst[viscous], abs(err))
                    counts[viscous][0] += abs(err) <= 0.10
                    counts[viscous][1] += abs(c["CN"] - cn) <= max(0.10 * cn, 0.03)
                    cells.append(f"{c['CN']:.3f} ({100 * err:+.1f} %)")
                c, coarse = runs[(model, True, fine)].get((m, round(alpha, 6))), runs[(model, True, MESHES[0])].get(
                    (m, round(alpha, 6)))
                part = f"{c['CN_crossflow']:.3f}" if c else ""
                mesh = f"{100 * (coarse['CN'] / c['CN'] - 1):+.1f} %" if c and coarse else ""
                lines.append(f"| {model} | {m} | {alpha:g} | {cn:.3f} | {cells[0]} | {cells[1]} | {part} | {mesh} |")
        ax.set_title(f"Arcas {model} model, fins off (TN D-4014)")
        ax.set_xlabel("alpha [deg]")
        ax.set_ylabel("CN (on the body's cross-section)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("hypan: dotted inviscid, solid with the tunnel's flight condition (friction, base, viscous crossflow)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "crossflow_arcas.png", dpi=110)

    md = ["# Normal force at incidence: the viscous crossflow", "",
          "Generated by `python/crossflow_validation.py`" + (" (--quick)" if a.quick else "") +
          ". Reference: **independent**, published measurements: " + data["source"] + " " + data["transcription"],
          "",
          f"hypan: each model as an STL of its profile (the nose table's monotone cubic, pointed: the "
          f"{g['nose_tip_radius']} in tip radius is left out; the cylinder; the boattail and its lip; a flat base), "
          f"{fine[1]} meridians, no `[method]` keys; *inviscid* without a flight condition, *with the flight "
          f"condition* at the tunnel's {REYNOLDS_PER_METRE:.3g} per metre (Reynolds number "
          f"{REYNOLDS_PER_METRE * g['diameter'] * INCH:.3g} on the diameter, static temperature from a stagnation "
          f"temperature of {STAGNATION_K:g} K), which adds skin friction, the base-pressure correlation and "
          "Jorgensen's viscous crossflow (docs/viscous.md, \"Viscous crossflow\"). CN on the body's cross-section. "
          f"*mesh*: the {MESHES[0][1]}-meridian mesh at half the axial density against this one (coarse / fine - 1).", "",
          f"Within 10 % of the measurement: inviscid {counts[False][0]} of {total}, with the flight condition "
          f"{counts[True][0]} of {total}; within 10 % or the readings' 0.03: {counts[False][1]} and "
          f"{counts[True][1]}. Largest error: inviscid {100 * worst[False]:.0f} %, with the flight condition "
          f"{100 * worst[True]:.0f} %. Issue 19's target: within 10 %.", "",
          "![CN against alpha](crossflow_arcas.png)", ""] + lines + [""]
    (out / "crossflow.md").write_text("\n".join(md))
    print(md[6])
    print(f"wrote {out / 'crossflow.md'}")
    failed = sum(c is None for r in runs.values() for c in r.values())
    if failed:
        sys.exit(f"{failed} cases failed")


if __name__ == "__main__":
    main()

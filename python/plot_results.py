#!/usr/bin/python3
"""Plots of a hypan result file (`hypan run JOB.toml --out FILE.h5`; schema docs/results-hdf5.md):
static derivatives against Mach number, and the panel Cp of one case along the windward and
leeward meridians (panels within a few degrees of the x-z plane).

    python/plot_results.py FILE.h5 [--out DIR] [--case N]

Writes derivatives.png and, when the file holds panel pressures, cp_meridians.png in --out.
"""
import argparse
import math
import os
import sys
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def derivatives_plot(f, out):
    d = f["derivatives"][...]
    ok = d["status"] == b"ok"
    if not ok.any():
        sys.exit("no successful derivatives rows to plot")
    keys = ["CN_alpha", "Cm_alpha", "xcp"]
    names = [r"$C_{N\alpha}$ [1/rad]", r"$C_{m\alpha}$ [1/rad]", r"$x_{cp}/L_{ref}$"]
    if "Cmq_plus_Cmalphadot" in d.dtype.names:  # pitch damping, from the harmonic problem
        keys.append("Cmq_plus_Cmalphadot")
        names.append(r"$C_{mq} + C_{m\dot\alpha}$")
    fig, axes = plt.subplots(1, len(keys), figsize=(4 * len(keys), 3.6))
    for ax, key, axis_label in zip(axes, keys, names):
        # One curve per k and per body of a [body] sweep (columns body_<key>).
        body_cols = [n for n in d.dtype.names if n.startswith("body_")]
        curves = {}
        for i in np.flatnonzero(ok):
            tag = (d["k"][i],) + tuple(d[c][i] for c in body_cols)
            curves.setdefault(tag, []).append(i)
        for tag, rows in curves.items():
            rows = np.array(rows)[np.argsort(d["mach"][rows])]
            label = ", ".join([f"k = {tag[0]:g}"] + [f"{c[5:]} = {v:g}" for c, v in zip(body_cols, tag[1:])])
            ax.plot(d["mach"][rows], d[key][rows], "o-", ms=3, label=label)
        ax.set_xlabel("Mach number")
        ax.set_ylabel(axis_label)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle(f"{f['meta'].attrs.get('job_path', '')} ({f['meta'].attrs.get('model', '')})", fontsize=9)
    fig.tight_layout()
    path = out / "derivatives.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def cp_plot(f, out, case):
    if "geometry" not in f or "vertices" not in f["geometry"] or len(f["cp"]) == 0:
        return None
    cases = f["cases"][...]
    # The group holding the case.
    for name in f["cp"]:
        g = f["cp"][name]
        first = int(g.attrs["first_case"])
        if first <= case < first + g.shape[0]:
            cp = g[case - first]
            break
    else:
        sys.exit(f"case {case}: no panel pressures stored")
    v = f["geometry/vertices"][...]
    tri = f["geometry/panels"][...]
    c = v[tri].mean(axis=1)  # centroids
    phi = np.degrees(np.arctan2(c[:, 1], c[:, 2]))  # 0 on top (leeward), ±180 below (windward)
    fig, ax = plt.subplots(figsize=(7, 4))
    for sel, label in [(np.abs(np.abs(phi) - 180) < 15, "windward (z < 0)"), (np.abs(phi) < 15, "leeward (z > 0)")]:
        order = np.argsort(c[sel, 0])
        ax.plot(c[sel, 0][order], cp[sel][order], ".", ms=3, label=label)
    row = cases[case]
    ax.set_title(f"Cp, M = {row['mach']:g}, alpha = {row['alpha_deg']:g} deg, beta = {row['beta_deg']:g} deg")
    ax.set_xlabel("x (body axis)")
    ax.set_ylabel("Cp")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    path = out / "cp_meridians.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--out", default=".")
    ap.add_argument("--case", type=int, default=-1, help="case row for the Cp plot (default: the last)")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        f = h5py.File(a.file, "r")
    except OSError as e:
        sys.exit(f"{a.file}: {e}")
    with f:
        n = len(f["cases"])
        case = a.case if a.case >= 0 else n - 1
        if not 0 <= case < n:
            sys.exit(f"--case {a.case}: the file has {n} cases")
        for p in [derivatives_plot(f, out), cp_plot(f, out, case)]:
            if p:
                print(f"wrote {p}")


if __name__ == "__main__":
    main()

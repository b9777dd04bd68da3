#!/usr/bin/python3
"""Cone- and ogive-cylinders against wind-tunnel measurements (docs/validation/wind_tunnel.md):

    python/wind_tunnel_validation.py [--hypan build/bin/hypan] [--out docs/validation] [--quick]

The measurements are Syvertson & Dennis's (NACA TN 3527, 1956, Tables I and II; python/data/
tn3527_bodies.json, second-hand: see its "transcription"): CN_alpha and the centre of pressure at
alpha = 0 of cones and tangent ogives of fineness 3, 5 and 7 with 0-10 calibers of cylinder at
M 3, 4.24, 5.05 and 6.28, each Mach number with its estimated maximum error. hypan runs each body
with no [method] keys (inviscid), and at the tunnel's Reynolds number with friction and the
boundary layer's displacement (`displacement = "effective-body"`), laminar and turbulent (the
transcription does not say where the layers were turbulent: the two bracket it). The report's own
second-order shock-expansion theory (inviscid) is shown beside them. Counts the points within the
measurement's estimated maximum error (issue 19's target: 80 % of them).

A sphere-capped cone's CN and Cm at alpha 4-12 deg, M 1.5-4.63, against Jackson, Sawyer & Smith's
integrated surface pressures (NASA TN D-4865, 1968; python/data/tn_d_4865_sphere_cone.json,
second-hand), on two meshes (issue 17's target: within 10 %).

--quick runs the fineness-3 bodies only (the CTest smoke run).
"""
import json
import math
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from unified_validation import report_arguments, run_job  # noqa: E402  (hypan run --json, failed cases kept)

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "python" / "data" / "tn3527_bodies.json"
SPHERE_CONE = ROOT / "python" / "data" / "tn_d_4865_sphere_cone.json"
EULER_TABLE = ROOT / "python" / "data" / "euler_incidence.json"  # python/space_marching_euler.py
SPHERE_CONE_MESHES = [(60, 48), (120, 64)]  # half bodies
AXIAL, AROUND = 100, 24  # half bodies; panels along the whole body and around the half
# The tunnel's static temperature is not in the transcription: from an assumed stagnation
# temperature of 300 K (it enters only the viscosity law's temperature dependence).
STAGNATION_K = 300.0
VARIANTS = [  # (label, extra [flow] keys, [method] table)
    ("inviscid", "", ""),
    ("laminar", 'transition = "laminar"\n', '[method]\ndisplacement = "effective-body"\n'),
    ("turbulent", 'transition = "turbulent"\n', '[method]\ndisplacement = "effective-body"\n'),
]


def body_job(nose, fineness, mach, afterbodies, reynolds, flow_extra, method):
    t_static = STAGNATION_K / (1 + 0.2 * mach * mach)
    flight = (f"reynolds_number = {reynolds!r}\ntemperature_k = {t_static!r}\n{flow_extra}" if flow_extra else "")
    return (f'[body]\nkind = "{nose}-cylinder"\nnose_length = {float(fineness)!r}\ndiameter = 1.0\n'
            f'cylinder_length = [{", ".join(repr(float(a)) for a in afterbodies)}]\n'
            f'axial_panels = {AXIAL}\ncircumferential_panels = {AROUND}\nsymmetry = "half"\n'
            f'[flow]\nmach = {mach!r}\n{flight}'
            f'[reference]\narea = {math.pi / 4!r}\nlength = 1.0\nmoment_center = [0.0, 0.0, 0.0]\n{method}')


def sphere_cone(hypan, tmp):
    """Model 1 of TN D-4865 (nose radius 0.175 d, 11.5 deg cone to the base, d = 1; the length from the
    radius and angle), CN and Cm about the tip on l = 1.764 d, on each mesh. Returns the report's lines
    and (points within 10 % in CN, in Cm, of how many)."""
    data = json.loads(SPHERE_CONE.read_text())
    col = {c: i for i, c in enumerate(data["columns"])}
    sigma, rn, rb = math.radians(11.5), 0.175, 0.5
    # the cap is tangent to the cone: the sharp cone's apex lies rn/sin(sigma) ahead of the sphere's centre
    length = rb / math.tan(sigma) - (rn / math.sin(sigma) - rn)
    machs = sorted({r[col["mach"]] for r in data["rows"]})
    alphas = sorted({r[col["alpha_deg"]] for r in data["rows"]})
    runs = []
    for axial, around in SPHERE_CONE_MESHES:
        job = Path(tmp) / f"sphere-cone-{axial}.toml"
        job.write_text(f'[body]\nkind = "blunted-cone"\nhalf_angle_deg = 11.5\nnose_radius = {rn!r}\n'
                       f'length = {length!r}\naxial_panels = {axial}\ncircumferential_panels = {around}\n'
                       f'symmetry = "half"\n[flow]\nmach = [{", ".join(repr(m) for m in machs)}]\n'
                       f'alpha_deg = [{", ".join(repr(float(x)) for x in alphas)}]\n'
                       f'[reference]\narea = {math.pi * rb * rb!r}\nlength = 1.764\nmoment_center = [0.0, 0.0, 0.0]\n')
        runs.append({(c["mach"], round(c["alpha_deg"], 6)): c for c in run_job(hypan, job)["cases"]})
    fine = SPHERE_CONE_MESHES[-1]
    lines = ["## A sphere-capped cone (issue 17)", "",
             f"Reference: **independent**, published measurements: {data['source']}; {data['transcription']}. "
             f"{data['model']}; {data['measurement']}. {data['reference']}. hypan: `kind = \"blunted-cone\"`, "
             f"length {length:.4f} d from the tip, no `[method]` keys, on {SPHERE_CONE_MESHES[0][0]} x "
             f"{SPHERE_CONE_MESHES[0][1]} and {fine[0]} x {fine[1]} half bodies (mesh: the change between them). "
             "The report's own method (its theory line) is shown beside it. Issue 17's target: within 10 %.", "",
             "| M | alpha | CN measured | hypan | mesh | report's theory | Cm measured | hypan | mesh | report's theory |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    n_cn = n_cm = count = 0
    for r in data["rows"]:
        m, al = r[col["mach"]], r[col["alpha_deg"]]
        coarse, c = runs[0].get((m, float(al))), runs[-1].get((m, float(al)))
        if c is None or c["status"] != "ok" or coarse is None or coarse["status"] != "ok":
            lines.append(f"| {m:g} | {al:g} | {r[col['cn_measured']]:.4f} | failed | | | | | | |")
            count += 1
            continue
        dcn = 100 * (c["CN"] / r[col["cn_measured"]] - 1)
        dcm = 100 * (c["Cm"] / r[col["cm_measured"]] - 1)
        count += 1
        n_cn += abs(dcn) <= 10
        n_cm += abs(dcm) <= 10
        lines.append(f"| {m:g} | {al:g} | {r[col['cn_measured']]:.4f} | {c['CN']:.4f} ({dcn:+.1f} %) | "
                     f"{100 * (coarse['CN'] / c['CN'] - 1):+.1f} % | {r[col['cn_report_theory']]:.4f} | "
                     f"{r[col['cm_measured']]:.4f} | {c['Cm']:.4f} ({dcm:+.1f} %) | "
                     f"{100 * (coarse['Cm'] / c['Cm'] - 1):+.1f} % | {r[col['cm_report_theory']]:.4f} |")
    lines += ["", f"Within 10 % of the measurement: CN {n_cn} of {count}, Cm {n_cm} of {count}.", ""]
    return lines, (n_cn, n_cm, count)


def main():
    a, out = report_arguments(__doc__, "the fineness-3 bodies only")
    data = json.loads(DATA.read_text())
    col = {c: i for i, c in enumerate(data["columns"])}
    groups = {}
    for r in data["rows"]:
        if a.quick and r[col["fineness"]] != 3:
            continue
        groups.setdefault((r[col["nose"]], r[col["fineness"]], r[col["mach"]]), []).append(r)

    results = {}  # (nose, f, mach, afterbody, variant) -> (CN_alpha, x_cp) or None
    with tempfile.TemporaryDirectory() as tmp:
        capped, capped_counts = sphere_cone(a.hypan, tmp)
        for (nose, f, mach), rows in groups.items():
            afterbodies = [r[col["afterbody"]] for r in rows]
            reynolds = float(data["reynolds_number_on_diameter"][f"{mach:.2f}"])
            for label, flow_extra, method in VARIANTS:
                job = Path(tmp) / f"{nose}-{f}-{mach}-{label}.toml"
                job.write_text(body_job(nose, f, mach, afterbodies, reynolds, flow_extra, method))
                for d in run_job(a.hypan, job)["derivatives"]:
                    key = (nose, f, mach, round(d["body"]["cylinder_length"]), label)
                    results[key] = (d["CN_alpha"], d["xcp"]) if d["status"] == "ok" else None

    # The in-project 3-D Euler reference where it has the same body and Mach number.
    euler = {}
    for case in json.loads(EULER_TABLE.read_text())["cases"]:
        for row in case["rows"]:
            euler[(case["nose"], round(case["fineness"]), round(case["mach"], 2), round(row["cylinder"], 6))] = (
                row["cn_alpha"], row["xcp_calibers"])
    names = [v[0] for v in VARIANTS] + ["second-order shock-expansion"]
    euler_within, euler_total = [0, 0, 0], 0
    within = {n: [0, 0, 0] for n in names}  # CN_alpha, x_cp, both
    total = 0
    table = ["| nose | M | L_cyl/D | CN_alpha measured (± error) | inviscid | laminar | turbulent | SOSE | Euler | "
             "x_cp measured (± error) | inviscid | laminar | turbulent | SOSE | Euler |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (nose, f, mach), rows in groups.items():
        e_cn, e_x = data["max_error"][f"{mach:.2f}"]
        for r in rows:
            ab = r[col["afterbody"]]
            cn_m, x_m = r[col["cn_alpha_measured"]], r[col["xcp_measured"]]
            sose = (r[col["cn_alpha_second_order"]], r[col["xcp_second_order"]])
            vals = [results.get((nose, f, mach, ab, v[0])) for v in VARIANTS] + [sose]
            e = euler.get((nose, f, round(mach, 2), float(ab)))
            total += 1
            if e is not None:
                euler_total += 1
                ok = (abs(e[0] - cn_m) <= e_cn + 1e-9, abs(e[1] - x_m) <= e_x + 1e-9)
                euler_within = [euler_within[0] + ok[0], euler_within[1] + ok[1], euler_within[2] + (ok[0] and ok[1])]
            for n, v in zip(names, vals):
                if v is None:
                    continue
                ok_cn, ok_x = abs(v[0] - cn_m) <= e_cn + 1e-9, abs(v[1] - x_m) <= e_x + 1e-9
                within[n][0] += ok_cn
                within[n][1] += ok_x
                within[n][2] += ok_cn and ok_x

            def cells(i, err, digits):
                return " | ".join("failed" if v is None else
                                  f"{v[i]:.{digits}f}{'' if abs(v[i] - (cn_m, x_m)[i]) <= err + 1e-9 else ' *'}"
                                  for v in vals)
            def euler_cell(i, err, digits):
                if e is None:
                    return ""
                return f"{e[i]:.{digits}f}{'' if abs(e[i] - (cn_m, x_m)[i]) <= err + 1e-9 else ' *'}"
            table.append(f"| {nose} {f} | {mach:g} | {ab} | {cn_m:.2f} (± {e_cn:g}) | {cells(0, e_cn, 3)} | "
                         f"{euler_cell(0, e_cn, 3)} | {x_m:.2f} (± {e_x:g}) | {cells(1, e_x, 2)} | "
                         f"{euler_cell(1, e_x, 2)} |")

    md = ["# Bodies against wind-tunnel measurements", "",
          "Generated by `python/wind_tunnel_validation.py`. Cone- and ogive-cylinders (issues 15 and 19). Reference: "
          "**independent**, published measurements: "
          f"{data['source']}; {data['transcription']}. {data['tests']}. CN_alpha per radian on the base area, x_cp "
          "in calibers from the tip. Each Mach number's estimated maximum error (the report's p. 14) is the "
          "tolerance: a value outside it is marked *.", "",
          f"hypan: {AXIAL} x {AROUND} half bodies; *inviscid* with no `[method]` keys; *laminar* and *turbulent* at "
          "the tunnel's Reynolds number on the diameter (" +
          ", ".join(f"{float(v):.3g} at M {k}" for k, v in data["reynolds_number_on_diameter"].items()) +
          f"), static temperature from an assumed stagnation temperature of {STAGNATION_K:g} K, adiabatic wall, with "
          "`displacement = \"effective-body\"` (friction and the displacement body, docs/viscous.md). Where the "
          "models' layers were turbulent the transcription does not say: the two bracket it. SOSE: the report's own "
          "second-order shock-expansion theory (inviscid, as printed); Euler: the in-project 3-D space-marching Euler "
          "solution where it has the body at that Mach number (M 3 and 4.24).", "",
          "## Summary", "",
          f"Points within the measurement's estimated maximum error, of {total} (issue 19's target: 80 %):", "",
          "| model | CN_alpha | x_cp | both |", "|---|---|---|---|"]
    for n in names:
        w = within[n]
        md.append(f"| {n} | {w[0]} ({100 * w[0] / total:.0f} %) | {w[1]} ({100 * w[1] / total:.0f} %) | "
                  f"{w[2]} ({100 * w[2] / total:.0f} %) |")
    if euler_total:
        md += ["", f"The in-project 3-D space-marching Euler reference (python/space_marching_euler.py, inviscid; "
               "docs/validation/euler-incidence.md), on the points where it has the same body and Mach number "
               f"({euler_total}): CN_alpha {euler_within[0]}, x_cp {euler_within[1]}, both {euler_within[2]} within "
               "the measurement's error."]
    md += ["", f"A sphere-capped cone (below), CN and Cm within 10 % of the measurement (issue 17's target): CN "
           f"{capped_counts[0]} of {capped_counts[2]}, Cm {capped_counts[1]} of {capped_counts[2]}.", "",
           "## Cone- and ogive-cylinders, every point", ""] + table + [""]

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for k, (nose, f, mach) in enumerate(g for g in groups if g[2] in (3.0, 6.28)):
        rows = groups[(nose, f, mach)]
        ax = axes[0 if mach == 3.0 else 1]
        color = f"C{k % 6}"
        ab = [r[col["afterbody"]] for r in rows]
        for i, (axis, mcol) in enumerate(((ax[0], "cn_alpha_measured"), (ax[1], "xcp_measured"))):
            axis.plot(ab, [r[col[mcol]] for r in rows], "o", color=color, label=f"{nose} {f}, measured" if i == 0 else None)
            for label, style in (("inviscid", "-"), ("turbulent", "--")):
                v = [results.get((nose, f, mach, b, label)) for b in ab]
                pts = [(b, x[i]) for b, x in zip(ab, v) if x is not None]
                axis.plot([p[0] for p in pts], [p[1] for p in pts], style, color=color,
                          label=f"hypan {label}" if (i == 0 and k == 0) else None)
    for row, mach in enumerate((3.0, 6.28)):
        axes[row][0].set_ylabel(f"CN_alpha per rad, M {mach:g}")
        axes[row][1].set_ylabel(f"x_cp [calibers], M {mach:g}")
        for axis in axes[row]:
            axis.set_xlabel("cylinder length [calibers]")
            axis.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("NACA TN 3527 measurements (points) against hypan: inviscid (solid), turbulent with displacement (dashed)")
    fig.tight_layout()
    fig.savefig(out / "wind_tunnel_bodies.png", dpi=110)
    md += ["![against the measurements](wind_tunnel_bodies.png)", ""] + capped
    (out / "wind_tunnel.md").write_text("\n".join(md))
    for n in names:
        print(f"{n}: CN_alpha {within[n][0]}/{total}, x_cp {within[n][1]}/{total}, both {within[n][2]}/{total}")
    print(f"sphere-capped cone within 10 %: CN {capped_counts[0]}/{capped_counts[2]}, Cm {capped_counts[1]}/{capped_counts[2]}")
    print(f"wrote {out / 'wind_tunnel.md'}")


if __name__ == "__main__":
    main()

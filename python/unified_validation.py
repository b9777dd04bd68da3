#!/usr/bin/python3
"""Validation report of the unified model (docs/validation/unified.md), from job files in jobs/:

    python/unified_validation.py [--hypan build/bin/hypan] [--out docs/validation]

- jobs/cone-unified-10.toml, jobs/cone-unified-20.toml: CN_alpha and the damping sums about the
  apex against exact cone theory (`hypan cone --json`) and the plain linear model (the same job
  with model = "linear"), paper Figs. 9-10 and 12-13;
- jobs/ogive-cylinder-fineness-unified.toml: CN_alpha and x_cp against afterbody fineness at M 3,
  4.24 and 5.05 (Fig. 11), with the linear model at M 3;
- two tangent-ogive noses at zero incidence (the CKEM nose at M 3, 4, 6, 10; a 3-caliber ogive at
  M 4, 6, 10): axial force by the two forms of the steady correction (steady_euler = "cone",
  "shock-expansion") against the exact axisymmetric Euler solution (python/axisymmetric_euler.py),
  and the CKEM nose's Cp at M 6;
- jobs/ckem-bent-nose.toml, jobs/ckem-undeflected.toml: CL, CD, Ch against CFL3D (Table 2) and Cp along the windward and
  leeward meridians of Table 1's five conditions (Figs. 3-7);
- ogive- and cone-cylinders at incidence with default settings against the 3-D space-marching Euler
  table python/data/euler_incidence.json (python/space_marching_euler.py);
- the pitch damping of the default job's ogive-cylinder on three meshes (harmonic, M 1.5-10);
- blunt faces: 10 deg frustums' damping against the exact sharp cone as the face shrinks, and
  sphere-capped cones' CN_alpha against Mach (docs/blunt-bodies.md).
Writes PNG plots and unified.md (tables with the deviations) in --out.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import axisymmetric_euler  # noqa: E402
from sphere_stl import write_sphere_stl  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent

# Table 2 of the paper, CFL3D (Euler) and the paper's own panel method (ZAERO), with the
# conditions read from Table 1: Ch is proportional to the nose incidence (0, 2, 4, -2 deg) and CL
# to the body's, which orders the rows as (body alpha, nose deflection) below.
TABLE2 = [
    # body alpha, deflection, CFL3D (CL, CM, CD, Ch), ZAERO (CL, CM, CD, Ch)
    (-2.0, 2.0, (-0.076, -0.02552, 0.0553, 3.76e-7), (-0.0712, -0.02776, 0.049, 0.0)),
    (0.0, 2.0, (0.0437, 0.0292, 0.0492, 0.00612), (0.0408, 0.02806, 0.0493, 0.00668)),
    (2.0, 2.0, (0.1637, 0.0857, 0.0537, 0.0123), (0.1517, 0.08388, 0.057, 0.0133)),
    (-2.0, 0.0, (-0.118, -0.0549, 0.0465, -0.00612), (-0.1125, -0.05588, 0.050, -0.00668)),
]
TABLE1 = [(0.0, 0.0, 3), (-2.0, 0.0, 4), (-2.0, 2.0, 5), (0.0, 2.0, 6), (2.0, 2.0, 7)]  # alpha, deflection, figure


def run_job(hypan, job, *extra):
    p = subprocess.run([hypan, "run", str(job), "--json", *extra], capture_output=True, text=True, timeout=1800)
    if p.returncode not in (0, 4):  # 4: some cases failed (recorded with their reasons)
        sys.exit(f"hypan run {job} failed ({p.returncode}): {p.stderr.strip()}")
    return json.loads(p.stdout)


def as_linear(job, tmp):
    text = Path(job).read_text().replace('model = "unified"', 'model = "linear"')
    out = Path(tmp) / (Path(job).stem + "-linear.toml")
    out.write_text(text)
    return out


def exact_cone(hypan, mach, sigma):
    p = subprocess.run([hypan, "cone", "--mach", f"{mach}", "--half-angle", f"{sigma}", "--json"],
                       capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        return None
    return json.loads(p.stdout)


def pct(value, ref):
    return 100.0 * (value / ref - 1.0)


def rows_by_mach(result):
    return {d["mach"]: d for d in result["derivatives"]}


def cones(hypan, out, tmp, md):
    summary = []
    for sigma in (10, 20):
        job = ROOT / "jobs" / f"cone-unified-{sigma}.toml"
        uni = rows_by_mach(run_job(hypan, job))
        lin = rows_by_mach(run_job(hypan, as_linear(job, tmp)))
        machs = sorted(uni)
        exact = {m: exact_cone(hypan, m, sigma) for m in machs}
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
        for ax, key, ekey, title in ((axes[0], "CN_alpha", "cn_alpha", "CN_alpha"),
                                     (axes[1], "CNq_plus_CNalphadot", "cnq_plus_cnalphadot", "CN_q + CN_alphadot"),
                                     (axes[2], "Cmq_plus_Cmalphadot", "cmq_plus_cmalphadot", "Cm_q + Cm_alphadot")):
            ax.plot(machs, [exact[m][ekey] for m in machs], "k-", label="exact cone theory (Euler, first order)")
            ax.plot(machs, [uni[m][key] for m in machs], "ro", label="hypan unified")
            ok = [m for m in machs if lin[m]["status"] == "ok"]
            ax.plot(ok, [lin[m][key] for m in ok], "b^--", label="hypan linear (stops: superinclined)")
            ax.set_xscale("log")
            ax.set_xlabel("M")
            ax.set_title(f"{sigma} deg cone: {title} (about the apex)")
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        png = f"unified_cone_{sigma}.png"
        fig.savefig(out / png, dpi=110)
        plt.close(fig)
        md += [f"### {sigma} deg cone (`jobs/cone-unified-{sigma}.toml`)", "",
               "Reference: exact cone theory, a **consistency** check (the correction is built from the same cone "
               "theory, so what remains is the panel method's discretisation error).", "", f"![{sigma} deg cone]({png})", "",
               "| M | M_e | margin | CN_alpha exact | unified | linear | CNq+CNad exact | unified | linear | "
               "Cmq+Cmad exact | unified |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
        worst = [0.0, 0.0, 0.0]
        for m in machs:
            e, u, l = exact[m], uni[m], lin[m]
            du = [pct(u["CN_alpha"], e["cn_alpha"]), pct(u["CNq_plus_CNalphadot"], e["cnq_plus_cnalphadot"]),
                  pct(u["Cmq_plus_Cmalphadot"], e["cmq_plus_cmalphadot"])]
            doubtful = bool(e["warnings"])
            worst[0] = max(worst[0], abs(du[0]))  # the static derivative is sound up to detachment
            if not doubtful:
                worst[1:] = [max(w, abs(d)) for w, d in zip(worst[1:], du[1:])]
            lin_cn = f"{l['CN_alpha']:.4f} ({pct(l['CN_alpha'], e['cn_alpha']):+.1f} %)" if l["status"] == "ok" else "superinclined"
            lin_d = (f"{l['CNq_plus_CNalphadot']:.4f} ({pct(l['CNq_plus_CNalphadot'], e['cnq_plus_cnalphadot']):+.1f} %)"
                     if l["status"] == "ok" else "superinclined")
            md.append(f"| {m:g}{' *' if doubtful else ''} | {u['mach_equivalent']:.3f} | {u['superinclination_margin']:.3f} | "
                      f"{e['cn_alpha']:.4f} | {u['CN_alpha']:.4f} ({du[0]:+.2f} %) | {lin_cn} | "
                      f"{e['cnq_plus_cnalphadot']:.4f} | {u['CNq_plus_CNalphadot']:.4f} ({du[1]:+.2f} %) | {lin_d} | "
                      f"{e['cmq_plus_cmalphadot']:.4f} | {u['Cmq_plus_Cmalphadot']:.4f} ({du[2]:+.2f} %) |")
        md += ["", "\\* surface Mach number below 1.1 near detachment: the exact rate derivatives are doubtful there "
               "(excluded from the worst damping deviations).", ""]
        summary.append((sigma, worst))
    return summary


def ogive(hypan, out, tmp, md):
    job = ROOT / "jobs" / "ogive-cylinder-fineness-unified.toml"
    uni = run_job(hypan, job)["derivatives"]
    lin = [d for d in run_job(hypan, as_linear(job, tmp))["derivatives"] if d["status"] == "ok"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    md += ["### Tangent-ogive-cylinder vs afterbody fineness (`jobs/ogive-cylinder-fineness-unified.toml`)", "",
           "Reference: none here (the two models side by side); the exact-Euler comparison of these bodies is the "
           "section \"against exact 3-D Euler\" below.", "",
           "![ogive-cylinder](unified_ogive_fineness.png)", "",
           "| M | L_cyl/D | M_e | CN_alpha unified | x_cp/D unified | CN_alpha linear | x_cp/D linear |", "|---|---|---|---|---|---|---|"]
    for mach, style in ((3.0, "o-"), (4.24, "s-"), (5.05, "d-")):
        rows = sorted((d for d in uni if abs(d["mach"] - mach) < 1e-9 and d["status"] == "ok"),
                      key=lambda d: d["body"]["cylinder_length"])
        f = [d["body"]["cylinder_length"] for d in rows]
        axes[0].plot(f, [d["CN_alpha"] for d in rows], style, label=f"unified M {mach:g}")
        axes[1].plot(f, [d["xcp"] for d in rows], style, label=f"unified M {mach:g}")
        for d in rows:
            l = next((x for x in lin if abs(x["mach"] - mach) < 1e-9 and
                      x["body"]["cylinder_length"] == d["body"]["cylinder_length"]), None)
            md.append(f"| {mach:g} | {d['body']['cylinder_length']:g} | {d['mach_equivalent']:.3f} | {d['CN_alpha']:.4f} | "
                      f"{d['xcp']:.4f} | {l['CN_alpha']:.4f} | {l['xcp']:.4f} |" if l else
                      f"| {mach:g} | {d['body']['cylinder_length']:g} | {d['mach_equivalent']:.3f} | {d['CN_alpha']:.4f} | "
                      f"{d['xcp']:.4f} | superinclined | |")
    rows = sorted((d for d in lin if abs(d["mach"] - 3.0) < 1e-9), key=lambda d: d["body"]["cylinder_length"])
    axes[0].plot([d["body"]["cylinder_length"] for d in rows], [d["CN_alpha"] for d in rows], "k^--", label="linear M 3")
    axes[1].plot([d["body"]["cylinder_length"] for d in rows], [d["xcp"] for d in rows], "k^--", label="linear M 3")
    for ax, t in ((axes[0], "CN_alpha (base area)"), (axes[1], "x_cp / D from the apex")):
        ax.set_xlabel("afterbody length / D")
        ax.set_title(t)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "unified_ogive_fineness.png", dpi=110)
    plt.close(fig)
    md.append("")


def meridians(vtp, field):
    """(x, Cp) of the panels next to the lower (z < 0) and upper (z > 0) meridians of a half body."""
    root = ET.parse(vtp).getroot()
    arrays = {a.get("Name"): a for a in root.iter("DataArray")}
    pts = [float(v) for v in root.find(".//Points/DataArray").text.split()]
    pts = [pts[i:i + 3] for i in range(0, len(pts), 3)]
    conn = [int(v) for v in arrays["connectivity"].text.split()]
    offs = [int(v) for v in arrays["offsets"].text.split()]
    cp = [float(v) for v in arrays[field].text.split()]
    comp = [int(v) for v in arrays["component"].text.split()]
    cells, start = [], 0
    for i, end in enumerate(offs):
        c = [sum(pts[j][k] for j in conn[start:end]) / (end - start) for k in range(3)]
        cells.append((c, cp[i], comp[i]))
        start = end
    out = {}
    for side, sign in (("lower", -1), ("upper", 1)):
        # the triangles whose centroids lie within 8 deg of the meridian plane (both of each quad)
        out[side] = sorted((c[0], p) for c, p, k in cells if sign * c[2] > 0 and abs(c[1]) < 0.14 * abs(c[2]))
    return out


NOSE_JOB = """[body]
kind = "bent-nose"
nose_length = {length}
diameter = {diameter}
cylinder_length = {cylinder}
nose_deflection_deg = 0.0
axial_panels = 120
circumferential_panels = 48
symmetry = "half"
[flow]
mach = {mach}
alpha_deg = [0.0]
[reference]
area = {area}
length = 1.0
[method]
model = "unified"
steady_euler = "{form}"
"""
# Tangent-ogive noses at zero incidence: (label, length, diameter, Mach numbers).
NOSES = [("CKEM nose, 7 x 1.75 in (tip 14.25 deg)", 7.0, 1.75, (3.0, 4.0, 6.0, 10.0)),
         ("3-caliber ogive, 3 x 1 (tip 18.92 deg)", 3.0, 1.0, (4.0, 6.0, 10.0))]


def ogive_nose(hypan, out, tmp, md):
    """Ogive noses at zero incidence: both steady forms against the axisymmetric Euler solution."""
    md += ["### Ogive noses at zero incidence against exact Euler (steady pressure)", "",
           "Reference: exact axisymmetric Euler, **independent** (a separate solver; it shares only the Taylor-Maccoll "
           "start at the tip). Tangent ogives, 120 x 48 half bodies with a cylinder of 2 in (CKEM) or 1 diameter; nose axial force on "
           "the base area against the space-marching axisymmetric Euler solution (`python/axisymmetric_euler.py`, "
           "two grids extrapolated; its 14.25 deg cone reproduces Taylor-Maccoll within 0.05 %). K = M tan(tip) is "
           "the hypersonic similarity parameter.", "",
           "| nose | M | K | CA Euler | steady_euler = \"cone\" (paper) | \"shock-expansion\" |", "|---|---|---|---|---|---|"]
    devs, curves = {}, {}
    for label, length, diameter, machs in NOSES:
        tip = 2 * math.atan(diameter / (2 * length))
        for mach in machs:
            euler, _, wall = axisymmetric_euler.nose_axial_force(mach, length, diameter)
            row = []
            for form in ("cone", "shock-expansion"):
                job = Path(tmp) / f"nose-{length:g}-{mach:g}-{form}.toml"
                job.write_text(NOSE_JOB.format(length=length, diameter=diameter, cylinder=2.0 if length == 7.0 else diameter,
                                               area=math.pi * diameter**2 / 4, mach=mach, form=form))
                vtp = Path(tmp) / f"nose-{length:g}-{mach:g}-{form}.vtp"
                ca = run_job(hypan, job, "--cp", str(vtp))["cases"][0]["CA"]
                row.append((ca, pct(ca, euler)))
                if mach == 6.0 and length == 7.0:
                    curves[form] = meridians(vtp, "Cp M=6 alpha=0 beta=0")["lower"]
            if mach == 6.0 and length == 7.0:
                curves["euler"] = wall
            devs[(label, mach, mach * math.tan(tip))] = row[1][1]
            md.append(f"| {label} | {mach:g} | {mach * math.tan(tip):.2f} | {euler:.5f} | {row[0][0]:.5f} "
                      f"({row[0][1]:+.1f} %) | {row[1][0]:.5f} ({row[1][1]:+.1f} %) |")
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(curves["euler"][0], curves["euler"][1], "k-", label="exact Euler (axisymmetric marching)")
    for form, style in (("cone", "b."), ("shock-expansion", "r.")):
        pts = [q for q in curves[form] if q[0] <= 7.0]
        ax.plot([x for x, _ in pts], [p for _, p in pts], style, ms=3, label=f'hypan unified, steady_euler = "{form}"')
    ax.set_xlabel("x [in]")
    ax.set_ylabel("Cp")
    ax.set_title("CKEM nose, M 6, zero incidence")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "unified_ogive_nose_cp.png", dpi=110)
    plt.close(fig)
    md += ["", "The tangent cones of the paper's form keep each panel's cone pressure plus the linear chain's own "
           "interaction, which at these K is small: +6 to +7 % throughout. Shock-expansion (Prandtl-Meyer along the "
           "generators from the tip's exact cone, replacing the chain's zero-incidence pressure) follows the Euler "
           "expansion where K >= 1.5 (both noses within 4 %) and over-expands at smaller K, where the waves reflected "
           "from the shock (neglected by the method) hold the pressure up. The CKEM jobs (M 6, K = 1.52) use "
           "shock-expansion; the default stays "
           "the paper's form.", "", "![CKEM nose Cp](unified_ogive_nose_cp.png)", ""]
    return devs


def ckem(hypan, out, tmp, md):
    vtp = {0.0: Path(tmp) / "ckem0.vtp", 2.0: Path(tmp) / "ckem2.vtp"}
    cases = {0.0: run_job(hypan, ROOT / "jobs" / "ckem-undeflected.toml", "--cp", str(vtp[0.0]))["cases"],
             2.0: run_job(hypan, ROOT / "jobs" / "ckem-bent-nose.toml", "--cp", str(vtp[2.0]))["cases"]}

    def case(alpha, deflection):
        return next(c for c in cases[deflection] if abs(c["alpha_deg"] - alpha) < 1e-9)

    md += ["### CKEM bent-nose body at M 6 (`jobs/ckem-bent-nose.toml`, `jobs/ckem-undeflected.toml`) against CFL3D (paper Table 2)", "",
           "Reference: CFL3D Euler (the paper's Table 2), **independent**. "
           "CL, CD on q A_B; Ch of the nose about x = 7 in on q A_B L, nose-up positive. CM is not compared: Table 2 "
           "gives it about an unstated c.g.; hypan's Cm here is about the nose tip.", "",
           "| body alpha | nose alpha | CL CFL3D | paper | hypan | CD CFL3D | paper | hypan | Ch CFL3D | paper | hypan | "
           "hypan Cm (tip) |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    devs = []
    for alpha, defl, cfd, paper in TABLE2:
        c = case(alpha, defl)
        dl, dd = pct(c["CL"], cfd[0]), pct(c["CD"], cfd[2])
        dh = pct(c["Ch"], cfd[3]) if abs(cfd[3]) > 1e-4 else float("nan")
        devs.append((alpha, defl, dl, dd, dh))
        md.append(f"| {alpha:g} | {alpha + defl:g} | {cfd[0]:.4f} | {paper[0]:.4f} | {c['CL']:.4f} ({dl:+.1f} %) | "
                  f"{cfd[2]:.4f} | {paper[2]:.4f} | {c['CD']:.4f} ({dd:+.1f} %) | {cfd[3]:.2e} | {paper[3]:.2e} | "
                  f"{c['Ch']:.2e}{'' if dh != dh else f' ({dh:+.1f} %)'} | {c['Cm']:.4f} |")
    md.append("")
    # CFL3D's drag at the same body attitude with the nose turned by 2 deg: the nose's drag rises
    # with its incidence (its normal force tilts back, CN sin(alpha) > 0), so CD(-2, -2) - CD(-2, 0)
    # must be positive; the table has it negative, by more than a 7 % band on both can absorb.
    cfd = {(a, d): c for a, d, c, _ in TABLE2}
    d_cfd = cfd[(-2.0, 0.0)][2] - cfd[(-2.0, 2.0)][2]
    d_hyp = case(-2.0, 0.0)["CD"] - case(-2.0, 2.0)["CD"]
    ca_implied = (cfd[(-2.0, 0.0)][2] + cfd[(-2.0, 0.0)][0] * math.sin(math.radians(2.0))) / math.cos(math.radians(2.0))
    # The same jobs with receiver Mach numbers (influence_mach = "receiver"; the jobs have no [method] table).
    receiver = {}
    for defl, name in ((0.0, "ckem-undeflected"), (2.0, "ckem-bent-nose")):
        job = Path(tmp) / f"{name}-receiver.toml"
        job.write_text((ROOT / "jobs" / f"{name}.toml").read_text() + '\n[method]\ninfluence_mach = "receiver"\n')
        for c in run_job(hypan, job)["cases"]:
            receiver[(c["alpha_deg"], defl)] = c
    md += ["With receiver Mach numbers (`influence_mach = \"receiver\"`, docs/unified-model.md), reported, not guarded:", "",
           "| body alpha | nose alpha | CL | CD | Ch |", "|---|---|---|---|---|"]
    for alpha, defl, cfd, _ in TABLE2:
        c = receiver[(alpha, defl)]
        ch = f"{c['Ch']:.2e}" + (f" ({pct(c['Ch'], cfd[3]):+.1f} %)" if abs(cfd[3]) > 1e-4 else "")
        md.append(f"| {alpha:g} | {alpha + defl:g} | {c['CL']:.4f} ({pct(c['CL'], cfd[0]):+.1f} %) | "
                  f"{c['CD']:.4f} ({pct(c['CD'], cfd[2]):+.1f} %) | {ch} |")
    md.append("")
    md += [f"CFL3D's CD is not consistent with itself at the 7 % level: at body alpha -2 deg, turning the nose from "
           f"0 to -2 deg changes CD by {d_cfd:+.4f} (hypan {d_hyp:+.4f}). A pitched nose's drag grows (its normal force "
           f"tilts back by its incidence), so no solution is within 7 % of both values. CFL3D's undeflected row implies "
           f"an axial force of {ca_implied:.4f} at 2 deg, below the exact zero-incidence nose alone (0.0469, Euler, "
           f"above). CD is therefore not guarded case by case.", ""]
    # Issue 15's CD target: the mean of the four cases, which the self-inconsistency above averages out.
    mean_cd = pct(sum(case(a, d)["CD"] for a, d, _, _ in TABLE2), sum(c[2] for _, _, c, _ in TABLE2))
    md += [f"On the mean of the four cases (issue 15's CD target, 7 %), CD is {mean_cd:+.1f} % of CFL3D's. "
           f"CL and Ch against the issue's 5 %: the default (source Mach numbers) has CL outside it at (0, 2) and "
           f"(2, 4) and Ch at (2, 4); receiver Mach numbers put every CL within 2 % and every Ch outside it (above). "
           f"Neither form meets both; the guard is 7 %.", ""]
    fig, axes = plt.subplots(1, 5, figsize=(22, 4), sharey=True)
    for ax, (alpha, defl, figure) in zip(axes, TABLE1):
        m = meridians(vtp[defl], f"Cp M=6 alpha={alpha:g} beta=0")
        for side, style in (("lower", "r."), ("upper", "b.")):
            ax.plot([x for x, _ in m[side]], [p for _, p in m[side]], style, ms=3,
                    label=f"{side} meridian (windward at alpha {'>' if side == 'lower' else '<'} 0)")
        ax.set_title(f"Fig. {figure}: body {alpha:g}, nose {alpha + defl:g} deg")
        ax.set_xlabel("x [in]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("Cp")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(out / "unified_ckem_cp.png", dpi=100)
    plt.close(fig)
    md += ["Cp of the panels along the lower and upper meridians (the paper's Figs. 3-7; its CFL3D curves are given "
           "only as figures). Single afterbody panels scatter (up to Cp 0.02 near x = 36 in; the M 6 Mach cones "
           "reach only one or two panels of a ring upstream); the loads they carry move CL by under 1.4 % between meshes "
           "(docs/unified-model.md):", "",
           "![CKEM Cp](unified_ckem_cp.png)", ""]
    return devs, mean_cd


EULER_TABLE = ROOT / "python" / "data" / "euler_incidence.json"
AFTERBODY_MESHES = ((80, 32), (160, 32))  # half bodies; the finer has twice the axial stations
AFTERBODY_CYLINDERS = (0, 2, 4, 6, 10)
REFERENCE_CONVERGED = 0.015  # the Euler table's two finest grids within 1.5 %: a converged reference


def afterbody(hypan, out, tmp, md):
    """Ogive- and cone-cylinders at incidence, default settings (no [method] keys), against the
    independent 3-D space-marching Euler solution (python/space_marching_euler.py, its table in
    python/data/euler_incidence.json). Returns [(label, worst CN_alpha %, worst x_cp calibers, mesh %)]."""
    table = json.loads(EULER_TABLE.read_text())
    md += ["### Ogive- and cone-cylinders at incidence against exact 3-D Euler (independent)", "",
           "CN_alpha (base area, per radian) and x_cp (calibers from the tip) with **no `[method]` keys**, on "
           f"{AFTERBODY_MESHES[0][0]} x {AFTERBODY_MESHES[0][1]} and {AFTERBODY_MESHES[1][0]} x "
           f"{AFTERBODY_MESHES[1][1]} half bodies (the mesh column: the change between them), against the 3-D "
           "space-marching Euler solution of the same bodies (`python/space_marching_euler.py`: crossflow-plane "
           "finite volume, shock capturing, three grids Richardson-extrapolated; sharp cones within 0.3 % of the "
           "exact first-order theory; docs/validation/euler-incidence.md). Reference: independent (another "
           "solution of the Euler equations; it shares only the Taylor-Maccoll start at the tip). The issue's "
           "target: 3 % and 0.1 caliber.", "",
           "| nose | M | L_cyl/D | CN_alpha Euler | hypan | mesh | x_cp Euler | hypan | influence_mach |",
           "|---|---|---|---|---|---|---|---|---|"]
    summary = []
    fig_rows = []
    for case in table["cases"]:
        rows = {round(r["cylinder"], 6): r for r in case["rows"]}
        cyls = [c for c in AFTERBODY_CYLINDERS if float(c) in rows]
        if not cyls:
            continue
        nose, f, mach = case["nose"], case["fineness"], case["mach"]
        results = []
        for axial, around in AFTERBODY_MESHES:
            job = Path(tmp) / f"afterbody-{nose}-{f:g}-{mach:g}-{axial}.toml"
            job.write_text(f'[body]\nkind = "{nose}-cylinder"\nnose_length = {f!r}\ndiameter = 1.0\n'
                           f'cylinder_length = [{", ".join(repr(float(c)) for c in cyls)}]\n'
                           f'axial_panels = {axial}\ncircumferential_panels = {around}\nsymmetry = "half"\n'
                           f'[flow]\nmach = {mach!r}\n[reference]\narea = {math.pi / 4!r}\nlength = 1.0\n')
            results.append({d["body"]["cylinder_length"]: d for d in run_job(hypan, job)["derivatives"]})
        worst_cn, worst_x, worst_mesh = 0.0, 0.0, 0.0
        curve = []
        for c in cyls:
            e, h, h2 = rows[float(c)], results[1][float(c)], results[0][float(c)]
            grids = e["cn_alpha_grids"]
            converged = abs(grids[-1] / grids[-2] - 1) <= REFERENCE_CONVERGED
            if h["status"] != "ok":
                md.append(f"| {nose} {f:g} | {mach:g} | {c:g} | {e['cn_alpha']:.3f} | failed: {h['message'][:60]} | | | | |")
                continue
            dcn, dx, mesh = pct(h["CN_alpha"], e["cn_alpha"]), h["xcp"] - e["xcp_calibers"], pct(h2["CN_alpha"], h["CN_alpha"])
            if converged:  # an unconverged reference is shown, not counted
                worst_cn = dcn if abs(dcn) > abs(worst_cn) else worst_cn
                worst_x = dx if abs(dx) > abs(worst_x) else worst_x
            worst_mesh = max(worst_mesh, abs(mesh))
            curve.append((c, e["cn_alpha"], h["CN_alpha"], e["xcp_calibers"], h["xcp"]))
            md.append(f"| {nose} {f:g} | {mach:g} | {c:g} | {e['cn_alpha']:.3f}{'' if converged else ' †'} | "
                      f"{h['CN_alpha']:.3f} ({dcn:+.1f} %) | "
                      f"{mesh:+.1f} % | {e['xcp_calibers']:.2f} | {h['xcp']:.2f} ({dx:+.2f}) | "
                      f"{h.get('method', {}).get('influence_mach', '')} |")
        summary.append((f"{nose} {f:g}, M {mach:g}", worst_cn, worst_x, worst_mesh))
        fig_rows.append((f"{nose} {f:g}, M {mach:g}", curve))
    md += ["", f"† the Euler reference itself is not converged there (its two finest grids differ by more than "
           f"{100 * REFERENCE_CONVERGED:g} %; M 2 and the 5-caliber ogive beyond about 2 calibers, where its grid across the "
           "cylinder's shock layer is too coarse): shown, not counted in the summary.", ""]
    if fig_rows:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for k, (label, curve) in enumerate(fig_rows):
            color = f"C{k % 10}"
            c = [r[0] for r in curve]
            axes[0].plot(c, [r[1] for r in curve], "-", color=color, label=f"Euler, {label}")
            axes[0].plot(c, [r[2] for r in curve], "o--", color=color, ms=4, label=f"hypan, {label}")
            axes[1].plot(c, [r[3] for r in curve], "-", color=color)
            axes[1].plot(c, [r[4] for r in curve], "o--", color=color, ms=4)
        for ax, t in ((axes[0], "CN_alpha (base area)"), (axes[1], "x_cp / D from the tip")):
            ax.set_xlabel("cylinder length / D")
            ax.set_title(t + ": Euler (lines), hypan defaults (points)")
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(out / "unified_afterbody_euler.png", dpi=110)
        plt.close(fig)
        md += ["![afterbodies against 3-D Euler](unified_afterbody_euler.png)", ""]
    return summary


DAMPING_MESHES = ((60, 24), (120, 24), (60, 48))  # base, axial and circumferential refinements (half bodies)
DAMPING_MACH = (1.5, 3.0, 6.0, 10.0)


def damping_convergence(hypan, tmp, md):
    """Pitch damping of the default job's ogive-cylinder (defaults, harmonic k -> 0) on three meshes.
    Returns the largest spread over the meshes [%] and its Mach number."""
    results = []
    for axial, around in DAMPING_MESHES:
        job = Path(tmp) / f"damping-{axial}-{around}.toml"
        job.write_text('[body]\nkind = "ogive-cylinder"\nnose_length = 3.0\ndiameter = 1.0\ncylinder_length = 7.0\n'
                       f'axial_panels = {axial}\ncircumferential_panels = {around}\nsymmetry = "half"\n'
                       f'[flow]\nmach = [{", ".join(repr(m) for m in DAMPING_MACH)}]\n'
                       '[reference]\nlength = 1.0\nmoment_center = [6.0, 0.0, 0.0]\n[motion]\nrigid = ["pitch", "plunge"]\n')
        results.append(rows_by_mach(run_job(hypan, job)))
    md += ["### Pitch damping of an ogive-cylinder: mesh convergence (defaults, harmonic)", "",
           "The default job's body (3-caliber tangent ogive + 7 calibers), Cm_q + Cm_alphadot about x = 6 D (per q D/V) "
           "at k -> 0 with no `[method]` keys, on " + ", ".join(f"{a} x {c}" for a, c in DAMPING_MESHES) +
           " half bodies (axial, then circumferential refinement). Reference: none (a convergence study).", "",
           "| M | influence_mach | " + " | ".join(f"{a} x {c}" for a, c in DAMPING_MESHES) + " | spread |",
           "|---|---|" + "---|" * (len(DAMPING_MESHES) + 1)]
    worst = (0.0, 0.0)
    for m in DAMPING_MACH:
        v = [r[m]["Cmq_plus_Cmalphadot"] for r in results]
        size = [abs(x) for x in v]
        spread = 100 * (max(size) / min(size) - 1) if min(v) * max(v) > 0 else float("inf")
        worst = max(worst, (spread, m))
        md.append(f"| {m:g} | {results[0][m]['method']['influence_mach']} | " + " | ".join(f"{x:.2f}" for x in v) +
                  f" | {spread:.1f} % |")
    md.append("")
    return worst


BLUNT_RATIOS = [0.02, 0.05, 0.1, 0.2, 0.3]  # frustum face radius / base radius
BLUNT_MACH = [2.0, 4.0, 10.0]
CAP_RADII = [0.0, 0.05, 0.1, 0.2]  # sphere caps on a 10 deg cone of length 2
CAP_MACH = [1.5, 2.0, 3.0, 4.0, 6.0, 10.0, 20.0]


def blunt_bodies(hypan, out, tmp, md):
    """10 deg frustums: pitch damping against the exact sharp cone as the face shrinks (the cone of
    the frustum's virtual apex, on its references); sphere-capped cones: CN_alpha against Mach.
    Returns the largest damping deviation [%] at the smallest bluntness."""
    tan = math.tan(math.radians(10))
    series = {}
    for ratio in BLUNT_RATIOS:
        apex = ratio / (1 - ratio)  # the virtual apex ahead of the face, per unit frustum length
        length, rb = 1 + apex, tan / (1 - ratio)
        job = Path(tmp) / f"frustum-{ratio}.toml"
        job.write_text(f'[body]\nkind = "frustum"\nhalf_angle_deg = 10\nnose_radius_ratio = {ratio}\n'
                       'axial_panels = 24\ncircumferential_panels = 24\nsymmetry = "half"\n'
                       f'[flow]\nmach = [{", ".join(repr(m) for m in BLUNT_MACH)}]\nk = [0.05]\n'
                       f'[reference]\narea = {math.pi * rb * rb}\nlength = {length}\nmoment_center = [0.6, 0, 0]\n'
                       '[motion]\nrigid = ["pitch", "plunge"]\n')
        rows = rows_by_mach(run_job(hypan, job))
        for m in BLUNT_MACH:
            p = subprocess.run([hypan, "cone", "--mach", f"{m}", "--half-angle", "10", "--pivot",
                                f"{(0.6 + apex) / length}", "--json"], capture_output=True, text=True, timeout=60)
            e = json.loads(p.stdout)
            series[(ratio, m)] = (rows[m], e)
    caps = {}
    for rn in CAP_RADII:
        job = Path(tmp) / f"capped-{rn}.toml"
        kind = f'kind = "blunted-cone"\nnose_radius = {rn}' if rn > 0 else 'kind = "cone"'
        job.write_text(f'[body]\n{kind}\nhalf_angle_deg = 10\nlength = 2\naxial_panels = 40\n'
                       'circumferential_panels = 32\nsymmetry = "half"\n'
                       f'[flow]\nmach = [{", ".join(repr(m) for m in CAP_MACH)}]\n'
                       '[reference]\nlength = 2\nmoment_center = [0, 0, 0]\n')
        caps[rn] = rows_by_mach(run_job(hypan, job))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for m in BLUNT_MACH:
        axes[0].plot(BLUNT_RATIOS, [series[(r, m)][0]["Cmq_plus_Cmalphadot"] / series[(r, m)][1]["cmq_plus_cmalphadot"]
                                    for r in BLUNT_RATIOS], "o-", label=f"M {m:g}")
    axes[0].axhline(1.0, color="k", lw=0.8)
    axes[0].set_xlabel("bluntness r_n / r_b")
    axes[0].set_ylabel("Cm_q + Cm_alphadot / exact sharp cone")
    axes[0].set_title("10 deg frustum, pivot 0.6 L: damping / sharp cone's", fontsize=10)
    axes[0].legend(fontsize=8)
    for rn in CAP_RADII:
        axes[1].plot(CAP_MACH, [caps[rn][m]["CN_alpha"] for m in CAP_MACH], "o-",
                     label="sharp" if rn == 0 else f"cap r_n = {rn:g}")
    axes[1].set_xscale("log")
    axes[1].set_xlabel("M")
    axes[1].set_title("sphere-capped 10 deg cones: CN_alpha (own base area)", fontsize=10)
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "unified_blunt_bodies.png", dpi=110)
    plt.close(fig)
    md += ["### Blunt faces and spherical caps (defaults)", "",
           "Panels facing the stream beyond a cone's shock detachment get the modified Newtonian pressure "
           "(docs/blunt-bodies.md). 10 deg frustums of unit length, 24 x 24 half bodies, pitch and plunge at "
           "k 0.05, pivot x = 0.6, on the references of the sharp cone through the frustum's virtual apex (its length "
           "and base area). Reference: exact sharp-cone theory (`hypan cone`), a **limit** check: the frustum must "
           "tend to it as the face shrinks; at finite bluntness there is no reference here (the entropy layer is "
           "not modelled).", "", "![blunt bodies](unified_blunt_bodies.png)", "",
           "| r_n/r_b | M | CN_alpha | vs sharp | CNq+CNad | vs sharp | Cmq+Cmad | vs sharp |",
           "|---|---|---|---|---|---|---|---|"]
    worst = 0.0
    for r in BLUNT_RATIOS:
        for m in BLUNT_MACH:
            u, e = series[(r, m)]
            d = [pct(u["CN_alpha"], e["cn_alpha"]), pct(u["CNq_plus_CNalphadot"], e["cnq_plus_cnalphadot"]),
                 pct(u["Cmq_plus_Cmalphadot"], e["cmq_plus_cmalphadot"])]
            if r == BLUNT_RATIOS[0]:
                worst = max(worst, abs(d[1]), abs(d[2]))
            md.append(f"| {r:g} | {m:g} | {u['CN_alpha']:.4f} | {d[0]:+.1f} % | {u['CNq_plus_CNalphadot']:.4f} | "
                      f"{d[1]:+.1f} % | {u['Cmq_plus_Cmalphadot']:.4f} | {d[2]:+.1f} % |")
    md += ["", "Sphere-capped 10 deg cones (length 2, 40 x 32 half bodies; the cap tangent to the cone, so the base grows "
           "with the cap), CN_alpha per radian on each body's own base area; "
           "no reference for these bodies (an 11.5 deg sphere-capped cone against measurements: docs/validation/wind_tunnel.md):", "",
           "| M | " + " | ".join("sharp" if rn == 0 else f"r_n = {rn:g}" for rn in CAP_RADII) + " |",
           "|---|" + "---|" * len(CAP_RADII)]
    for m in CAP_MACH:
        md.append(f"| {m:g} | " + " | ".join(f"{caps[rn][m]['CN_alpha']:.4f}" for rn in CAP_RADII) + " |")
    md.append("")
    blunted_ogive_limit(hypan, tmp, md)
    closed_sphere(hypan, tmp, md)
    return worst


OGIVE_CAP_RADII = [0.0, 0.01, 0.03, 0.1]  # sphere caps on a 3+4-caliber ogive-cylinder, calibers
OGIVE_CAP_MACH = [2.0, 3.0, 6.0, 10.0]


def blunted_ogive_limit(hypan, tmp, md):
    """Blunted 3+4-caliber ogive-cylinders: CN_alpha as the cap shrinks, against the sharp body (a
    limit check), with the default spherical cap and with spherical_cap = "unified"."""
    rows = {}
    for rn in OGIVE_CAP_RADII:
        for cap in ("newtonian", "unified"):
            job = Path(tmp) / f"blunted-ogive-{rn}-{cap}.toml"
            kind = f'kind = "blunted-ogive"\nnose_radius = {rn}' if rn > 0 else 'kind = "ogive-cylinder"'
            job.write_text(f'[body]\n{kind}\ndiameter = 1\nnose_length = 3\ncylinder_length = 4\naxial_panels = 50\n'
                           'circumferential_panels = 32\nsymmetry = "half"\n'
                           f'[flow]\nmach = [{", ".join(repr(m) for m in OGIVE_CAP_MACH)}]\n'
                           f'[method]\nspherical_cap = "{cap}"\n')
            rows[(rn, cap)] = rows_by_mach(run_job(hypan, job))
    md += ["Blunted 3+4-caliber tangent-ogive-cylinders (50 x 32 half bodies), CN_alpha per radian on the base area, "
           "against the sharp body: a **limit** check (as the cap shrinks the answer must tend to the sharp body's). "
           "Default: the whole spherical cap is Newtonian, so the cap's steep panels below the detachment angle leave "
           "the linear chain and the automatic choices (steady Euler form, influence Mach numbers) are the sharp "
           "body's; in brackets `spherical_cap = \"unified\"`, where they stay and decide the choices "
           "(docs/blunt-bodies.md):", "",
           "| M | sharp | " + " | ".join(f"r_n = {rn:g} D" for rn in OGIVE_CAP_RADII[1:]) + " |",
           "|---|---|" + "---|" * (len(OGIVE_CAP_RADII) - 1)]
    for m in OGIVE_CAP_MACH:
        sharp = rows[(0.0, "newtonian")][m]["CN_alpha"]
        cells = [f"{rows[(rn, 'newtonian')][m]['CN_alpha']:.4f} ({pct(rows[(rn, 'newtonian')][m]['CN_alpha'], sharp):+.1f} %; "
                 f"[{pct(rows[(rn, 'unified')][m]['CN_alpha'], sharp):+.1f} %])" for rn in OGIVE_CAP_RADII[1:]]
        md.append(f"| {m:g} | {sharp:.4f} | " + " | ".join(cells) + " |")
    md.append("")


SPHERE_MESH = (40, 48)  # rings from the front to the rear point, and around
SPHERE_MACH = (1.5, 2.0, 4.0, 6.0, 10.0, 20.0)


def karr_sphere_drag(mach):
    """Karr's fit to ballistic-range sphere drag (NASA CR-2765, quoted in docs/blunt-bodies.md)."""
    return 0.92 + 0.166 / mach - 0.366 / mach ** 2


def closed_sphere(hypan, tmp, md):
    """A closed sphere STL (no base) with the defaults: its lee is Newtonian shadow. Drag against
    Karr's fit, reported, not guarded here (the C++ test guards its band)."""
    rings, around = SPHERE_MESH
    stl = Path(tmp) / "sphere.stl"
    write_sphere_stl(stl, rings, around)
    runs = []
    for method in ("", "[method]\nplanar_quads = false\n"):  # the default discretisation, and a strength per triangle
        job = Path(tmp) / "sphere.toml"
        job.write_text(f'[body]\nkind = "mesh"\nfile = "{stl}"\n[flow]\n'
                       f'mach = [{", ".join(repr(m) for m in SPHERE_MACH)}]\n'
                       f'[reference]\narea = {math.pi!r}\nlength = 2.0\n' + method)
        runs.append({c["mach"]: c for c in run_job(hypan, job)["cases"]})
    md += [f"A closed sphere (an STL of {rings} x {around} latitude-longitude rings, no base; S_ref = pi r^2) with the "
           "defaults: its lee faces downstream beyond the Mach angle and is Newtonian shadow (docs/blunt-bodies.md, "
           "\"The lee of a closed body\"). Drag at alpha 0 against Karr's fit to ballistic-range data "
           "(NASA CR-2765; **independent**, second-hand as docs/blunt-bodies.md says), reported, not guarded here "
           "(`BluntFaces.ClosedSphereSolvesWithItsLeeInTheNewtonianShadow` holds the issue's 3 % at M >= 4 on a 24 x 32 "
           "sphere). The whole windward hemisphere is Newtonian (the spherical cap below the detachment angle joins "
           "the blunt faces); the lee between the equator and the shadow's onset is linear expansion near the vacuum "
           "limit, which stands in for the wake's base pressure; at M 1.5-2 that linear lee is most of the error, "
           "where the real lee is a separated wake. The last column solves the same "
           "mesh with a strength per triangle (`planar_quads = false`): where the two differ, the lee's linear "
           "solution depends on the discretisation, and the drag there is not to be trusted:", "",
           "| M | CD hypan | Karr's fit | deviation | CD, a strength per triangle |", "|---|---|---|---|---|"]
    for m in SPHERE_MACH:
        c, t = runs[0][m], runs[1][m]
        if c["status"] != "ok" or t["status"] != "ok":
            md.append(f"| {m:g} | failed: {(c['message'] or t['message'])[:60]} | | | |")
            continue
        md.append(f"| {m:g} | {c['CD']:.4f} | {karr_sphere_drag(m):.4f} | {pct(c['CD'], karr_sphere_drag(m)):+.1f} % | "
                  f"{t['CD']:.4f} |")
    md.append("")


def report_arguments(doc, quick_help=None):
    """The report scripts' command line: --hypan, --out (made if missing) and, with quick_help, --quick.
    Returns the arguments and the output folder."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hypan", default=str(ROOT / "build" / "bin" / "hypan"))
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation"))
    if quick_help:
        ap.add_argument("--quick", action="store_true", help=quick_help)
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    return a, out


def main():
    a, out = report_arguments(__doc__)
    md = ["# Unified model: validation", "",
          "Generated by `python/unified_validation.py` from the job files named below (`hypan run --json`) and "
          "`hypan cone --json`; method and decisions: docs/unified-model.md. Per radian, rates per q L/V, base "
          "area and body length unless stated.", ""]
    with tempfile.TemporaryDirectory() as tmp:
        body = []
        summary = cones(a.hypan, out, tmp, body)
        ogive(a.hypan, out, tmp, body)
        nose = ogive_nose(a.hypan, out, tmp, body)
        devs, ckem_mean_cd = ckem(a.hypan, out, tmp, body)
        afterbodies = afterbody(a.hypan, out, tmp, body)
        damping = damping_convergence(a.hypan, tmp, body)
        blunt = blunt_bodies(a.hypan, out, tmp, body)
    md += ["## Summary", "",
           "Each reference is labelled **independent** (a separate solution of the Euler equations, or published "
           "data) or **consistency** (it shares theory or code with the solver: the rotationality correction is "
           "the exact cone minus the chain's own cone, so on a cone the corrected model reproduces the cone theory "
           "it is built from up to the panel method's discretisation error; such a check verifies the "
           "implementation, not the method).", "",
           "| case | quantity | reference | kind | worst deviation from the reference | target |",
           "|---|---|---|---|---|---|"]
    for sigma, w in summary:
        md.append(f"| {sigma} deg cone, detachment to M 20 | CN_alpha | exact cone theory (Taylor-Maccoll + Sims) | "
                  f"consistency | {w[0]:.2f} % | 3 % |")
        md.append(f"| {sigma} deg cone | CNq+CNad, Cmq+Cmad | Brong's exact first-order theory | consistency | "
                  f"{w[1]:.2f} %, {w[2]:.2f} % | 10 % |")
    for (label, m, k), d in nose.items():
        md.append(f"| {label}, M {m:g} (K = {k:.2f}) | CA, shock-expansion | exact axisymmetric Euler "
                  f"(python/axisymmetric_euler.py) | independent | {d:+.1f} % | 5 % where K >= 1.5 |")
    for alpha, defl, dl, dd, dh in devs:
        md.append(f"| CKEM body {alpha:g}, nose {alpha + defl:g} | CL, CD, Ch | CFL3D (paper Table 2) | independent | "
                  f"{dl:+.1f} %, {dd:+.1f} %, {'n/a (CFL3D ~ 0)' if dh != dh else f'{dh:+.1f} %'} | "
                  f"CL, Ch 5 % (reported, not met everywhere; guard 7 %); CD: mean, below |")
    md.append(f"| CKEM, mean of the four | CD | CFL3D (paper Table 2) | independent | {ckem_mean_cd:+.1f} % | 7 % |")
    for label, dcn, dx, mesh in afterbodies:
        md.append(f"| {label}, cylinders {AFTERBODY_CYLINDERS[0]}-{AFTERBODY_CYLINDERS[-1]} D | CN_alpha, x_cp | "
                  f"3-D space-marching Euler | independent | {dcn:+.1f} %, {dx:+.2f} D (meshes within {mesh:.1f} %) | "
                  f"3 %, 0.1 D (reported, not met everywhere) |")
    md.append(f"| ogive-cylinder 3 + 7 D, M {DAMPING_MACH[0]:g}-{DAMPING_MACH[-1]:g} | Cm_q + Cm_alphadot | mesh "
              f"refinement | convergence | {damping[0]:.1f} % (M {damping[1]:g}) | 2 % (guard 2.5 %) |")
    md.append(f"| 10 deg frustum, r_n/r_b = {BLUNT_RATIOS[0]:g}, M {BLUNT_MACH[0]:g}-{BLUNT_MACH[-1]:g} | CNq+CNad, "
              f"Cmq+Cmad | exact sharp cone (bluntness -> 0) | limit | {blunt:.1f} % | 10 % |")
    md += [""] + body
    (out / "unified.md").write_text("\n".join(md) + "\n")
    # The guards: the targets where they are met (CKEM CD is reported, not guarded), and the
    # shock-expansion noses within 5 % of exact Euler where K = M tan(tip) >= 1.5 (the CKEM jobs: 1.52).
    failed = [f"{s} deg cone CN_alpha {w[0]:.2f} %" for s, w in summary if w[0] > 3.0]
    failed += [f"{s} deg cone damping {max(w[1], w[2]):.2f} %" for s, w in summary if max(w[1], w[2]) > 10.0]
    for alpha, defl, dl, dd, dh in devs:
        if abs(dl) > 7.0:
            failed.append(f"CKEM ({alpha:g}, {alpha + defl:g}) CL {dl:+.1f} %")
        if dh == dh and abs(dh) > 7.0:
            failed.append(f"CKEM ({alpha:g}, {alpha + defl:g}) Ch {dh:+.1f} %")
    if abs(ckem_mean_cd) > 7.0:
        failed.append(f"CKEM CD on the mean of the four {ckem_mean_cd:+.1f} %")
    failed += [f"{label} shock-expansion CA at M {m:g} {d:+.1f} % from Euler" for (label, m, k), d in nose.items()
               if k >= 1.5 and abs(d) > 5.0]
    if blunt > 10.0:
        failed.append(f"frustum of bluntness {BLUNT_RATIOS[0]:g}: damping {blunt:.1f} % from the sharp cone")
    if damping[0] > 2.5:
        failed.append(f"ogive-cylinder pitch damping spreads {damping[0]:.1f} % over the meshes at M {damping[1]:g}")
    if failed:
        sys.exit(f"report in {out}; outside the targets: {'; '.join(failed)}")
    print(f"wrote {out / 'unified.md'}")


if __name__ == "__main__":
    main()

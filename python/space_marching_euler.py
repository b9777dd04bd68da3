#!/usr/bin/python3
"""Exact-inviscid reference at small incidence: 3-D space-marching Euler for pointed bodies of
revolution (tangent-ogive or cone nose + cylinder), docs/validation/euler-incidence.md.

    python/space_marching_euler.py --nose ogive --fineness 3 --cylinder 10 --mach 3 --cells 80 48
    python/space_marching_euler.py --cone-check [--json]        # sharp cones vs `hypan cone`
    python/space_marching_euler.py --self-test                  # coarse cone check, < 60 s
    python/space_marching_euler.py --table python/data/euler_incidence.json

Method. Steady Euler equations, supersonic along the body axis x, marched in x as a finite volume
in physical space with Cartesian velocity components (no source terms):
    d/dx (A E) + sum_faces L (G_n - sigma E) = 0,
    E = (rho u, rho u^2 + p, rho u v_y, rho u v_z),  G_n = (rho V_n, rho u V_n, rho v_y V_n + p n_y,
    rho v_z V_n + p n_z),  total enthalpy constant (closes E -> primitives: supersonic root),
on a crossflow grid (eta, phi), r = r_b(x) + g(eta) (r_o(x) - r_b(x)), y = r sin(phi), z = r cos(phi),
phi in [0, pi] (phi = 0 leeward top, pi windward bottom; mirror ghost cells at phi = 0 and pi).
A is the cell's cross-section area, L the face length (chord 2 r sin(dphi/2) on eta faces, so the
discrete metrics close exactly and the free stream is preserved), sigma the face's normal speed
dn/dx. Rusanov fluxes on MUSCL states of (rho, u, v_r, v_phi, p) (cylindrical components are
reconstructed, so the zero-incidence part is exactly phi-independent; minmod in eta, MC in phi);
second-order slip wall (one-sided wall-cell slope, wall face = interior extrapolation and its
mirror); Heun steps in x, CFL 0.4, landing on the nose-cylinder junction (for a cone nose an
expansion corner: the wall slope switches there) and on every station. The outer boundary r_o(x)
(free stream outside) follows the captured shock (8-16 % of the gap kept free stream); on the
cylinder eta is clustered to the wall (g = expm1(beta eta)/expm1(beta), beta keeping the wall cell
at its shoulder size). Start at x0 = 1e-3 nose lengths from the tip cone's zero-incidence
Taylor-Maccoll field (axisymmetric_euler.taylor_maccoll) with the free stream u = cos(alpha),
w = sin(alpha) outside. Free stream rho = 1, |V| = 1, p = 1/(gamma M^2). CN_alpha = CN(alpha)/alpha
at alpha = 0.5 deg, base area, pressure only, no base; x_cp = -Cm/CN about the tip in calibers (Cm
includes the axial pressure force's moment, as `hypan cone` does). Values: second-order Richardson
extrapolation of the grids cells/2 and cells.

Validation (docs/validation/euler-incidence.md, python/data/euler_incidence.json):
- sharp cones vs `hypan cone --json` cn_alpha (10 deg at M 2, 3, 6; 15 and 20 deg at M 4):
  80x24 grid -0.42 .. -0.88 %, Richardson 40x12/80x24 -0.10 .. -0.28 %; 10 deg M 3 on three grids
  -1.38 / -0.42 / -0.11 %, Richardson 80/160 -0.007 %; x_cp/L within 0.05 %.
- 3-cal ogive + cylinder at M 3, grids 40x12 / 80x24 / 160x48: CN_alpha 2.306 / 2.319 / 2.322
  (nose alone), 3.132 / 3.174 / 3.190 (+4 cal), 2.821 / 2.858 / 2.886 (+10 cal): the two finest
  within 0.1 / 0.5 / 1.0 %; a 320x48 march gives 2.323 / 3.193 / 2.892 (Richardson 2.324 / 3.195 /
  2.896), x_cp at +10 cal 1.538 (Richardson 1.543). M 4.24, 6, 10 and the cone nose converge as
  well; M 2 and the 5-cal ogive do NOT beyond ~2 cal of cylinder (2-4 % per grid doubling).
- alpha 0.5 -> 1 deg changes CN/alpha by <= 0.3 %; x0 1e-2 -> 1e-3 -> 1e-4 by 0.08 % / 0.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from axisymmetric_euler import GAMMA, conical_state, taylor_maccoll  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HYPAN = os.path.join(REPO, "build", "bin", "hypan")


class Body:
    """Tangent-ogive or cone nose of fineness f (nose length / diameter), diameter 1, cylinder behind."""

    def __init__(self, nose, fineness, cylinder):
        self.nose, self.f, self.cyl = nose, float(fineness), float(cylinder)
        self.rad, self.ln = 0.5, float(fineness)
        self.length = self.ln + self.cyl
        self.rho_o = (self.rad**2 + self.ln**2) / (2 * self.rad)
        # stations: sixths of the nose, then every caliber of cylinder
        self.breaks = [self.ln * k / 6 for k in range(1, 6)] + [self.ln + k for k in range(int(round(self.cyl)) + 1)]

    def rb(self, x):
        if x >= self.ln:
            return self.rad
        if self.nose == "cone":
            return x * self.rad / self.ln
        return np.sqrt(self.rho_o**2 - (self.ln - x)**2) - (self.rho_o - self.rad)

    def drb(self, x, side=1):
        """Wall slope; at the junction side=+1 gives the downstream value, -1 the upstream one."""
        if x > self.ln or (x == self.ln and side > 0):
            return 0.0
        if self.nose == "cone":
            return self.rad / self.ln
        return (self.ln - x) / np.sqrt(self.rho_o**2 - (self.ln - x)**2)


def minmod(a, b):
    return np.where(a * b > 0, np.sign(a) * np.minimum(abs(a), abs(b)), 0.0)


def mc(a, b):
    """Monotonized-central limiter."""
    return np.where(a * b > 0, np.sign(a) * np.minimum(np.minimum(2 * abs(a), 2 * abs(b)), 0.5 * abs(a + b)), 0.0)


def march(mach, body, alpha_deg, neta, nphi, x0_fraction=1e-3, cfl=0.4, g=GAMMA, x_end=None, wall="cell", wall_order=2,
          stretch_cylinder=True, limiter_phi="mc"):
    """March from x0 to the body end. Returns dict with the running integrals at every break station
    and the (x, dCN/dx) distribution."""
    al = np.radians(alpha_deg)
    ca, sa = np.cos(al), np.sin(al)
    h0 = 0.5 + 1 / ((g - 1) * mach * mach)
    pinf = 1 / (g * mach * mach)
    qs = 0.5 * np.pi * (2 * body.rad)**2 / 4
    ts, tm = taylor_maccoll(mach, np.arctan(body.drb(0.0)))
    mu = np.arcsin(1 / mach)
    slope_hi = np.tan(ts + 3 * al + np.radians(2.0))
    slope_lo = np.tan(mu)
    x_end = body.length if x_end is None else x_end
    eta = np.linspace(0.0, 1.0, neta + 1)

    def stretch(beta):
        """Face positions g(eta) in [0, 1] clustered to the wall, and dg/dbeta."""
        if beta < 1e-4:
            return eta, 0.5 * (eta * eta - eta)
        em = np.expm1(beta)
        ex = np.expm1(beta * eta)
        return ex / em, (eta * (ex + 1) * em - ex * (em + 1)) / (em * em)
    btab = np.linspace(0.0, 10.0, 2001)
    ctab = np.r_[1.0, btab[1:] / np.expm1(btab[1:])]  # wall-cell size / uniform size

    ge, _ = stretch(0.0)
    dg = np.diff(ge)
    gc = 0.5 * (ge[1:] + ge[:-1])
    dphi = np.pi / nphi
    chord = 2 * np.sin(dphi / 2)
    phic = (np.arange(nphi) + 0.5) * dphi
    phif = np.arange(nphi + 1) * dphi
    sc, cc = np.sin(phic)[None, :], np.cos(phic)[None, :]
    sf, cf = np.sin(phif)[None, :], np.cos(phif)[None, :]
    wcos = 2 * chord * np.cos(phic)  # both halves, exact integral of cos over each cell

    def pwall(W, dg):
        """[first Fourier moment of] the wall pressure: the wall cell's value, and its linear
        extrapolation from the first two cells to the wall."""
        pe = W[4, 0] - (W[4, 1] - W[4, 0]) * dg[0] / (dg[0] + dg[1])
        return np.array([W[4, 0] @ wcos, pe @ wcos])

    # start: the tip cone's zero-incidence conical flow inside its shock, the free stream at alpha outside
    x0 = x0_fraction * body.ln
    rb0 = body.rb(x0)
    ro = rb0 + (x0 * np.tan(ts) - rb0) / 0.85
    rc = rb0 + gc * (ro - rb0)
    th = np.arctan2(rc, x0)
    rho1, u1, v1, p1 = np.ones(neta), np.full(neta, ca), np.zeros(neta), np.full(neta, pinf)
    inside, u1[inside], v1[inside], rho1[inside], p1[inside] = conical_state(mach, ts, tm, th, g)
    rho = np.repeat(rho1[:, None], nphi, 1)
    u = np.repeat(u1[:, None], nphi, 1)
    p = np.repeat(p1[:, None], nphi, 1)
    vy = np.where(inside[:, None], v1[:, None] * sc, 0.0)
    vz = np.where(inside[:, None], v1[:, None] * cc, sa)
    E = np.array([rho * u, rho * u * u + p, rho * u * vy, rho * u * vz])

    def prim(E):
        vy_, vz_ = E[2] / E[0], E[3] / E[0]
        a, b, c = -(g + 1) / (2 * (g - 1)), g / (g - 1) * E[1] / E[0], 0.5 * (vy_**2 + vz_**2) - h0
        uu = (-b - np.sqrt(np.maximum(b * b - 4 * a * c, 0))) / (2 * a)
        return E[0] / uu, uu, vy_, vz_, E[1] - E[0] * uu

    def cyl(E):
        r_, u_, vy_, vz_, p_ = prim(E)
        return np.array([r_, u_, vy_ * sc + vz_ * cc, vy_ * cc - vz_ * sc, p_])

    free = np.array([np.ones(nphi), np.full(nphi, ca), sa * cc[0], -sa * sc[0], np.full(nphi, pinf)])  # (5, nphi) in cylindrical components

    def face_flux(wl, wr, s_, c_, normal, sigma, length):
        """L (G_n - sigma E) Rusanov flux; states in (rho, u, v_r, v_phi, p) at face angle (s_, c_)."""
        out, speeds, fluxes = [], [], []
        for w in (wl, wr):
            r_, u_, vr, vp, p_ = w
            vy_, vz_ = vr * s_ + vp * c_, vr * c_ - vp * s_
            if normal == "eta":
                vn, ny, nz = vr, s_, c_
            else:
                vn, ny, nz = vp, c_, -s_
            m = r_ * u_
            e = np.array([m, m * u_ + p_, m * vy_, m * vz_])
            gn = np.array([r_ * vn, r_ * u_ * vn, r_ * vy_ * vn + p_ * ny, r_ * vz_ * vn + p_ * nz])
            a2 = g * p_ / r_
            sq = np.sqrt(np.maximum(u_**2 + vn**2 - a2, 0) * a2)
            den = u_**2 - a2
            speeds.append(np.maximum(abs((u_ * vn + sq) / den - sigma), abs((u_ * vn - sq) / den - sigma)))
            fluxes.append(gn - sigma * e)
            out.append(e)
        smax = np.maximum(*speeds)
        return length * (0.5 * (fluxes[0] + fluxes[1]) - 0.5 * smax * (out[1] - out[0])), smax

    def geometry(x, ro, dro, beta, dbeta, side):
        rb, drb = body.rb(x), body.drb(x, side)
        h, dh = ro - rb, dro - drb
        ge, gb = stretch(beta)
        return rb, drb, h, rb + ge * h, drb + ge * dh + h * gb * dbeta, ge

    def area(x, ro, beta):
        rf = body.rb(x) + stretch(beta)[0] * (ro - body.rb(x))
        return (0.5 * (rf[1:]**2 - rf[:-1]**2) * dphi)[:, None]

    def rhs(x, E, ro, dro, beta, dbeta, side):
        rb, drb, h, rf, drf, ge = geometry(x, ro, dro, beta, dbeta, side)
        dg = np.diff(ge)
        gc = 0.5 * (ge[1:] + ge[:-1])
        W = cyl(E)
        nrm = np.hypot(drb, 1.0)
        nx, nr = -drb / nrm, 1 / nrm

        def reflect(w):
            vn = w[1] * nx + w[2] * nr
            return np.array([w[0], w[1] - 2 * vn * nx, w[2] - 2 * vn * nr, w[3], w[4]])
        mirror = reflect(W[:, 0])
        wg = np.concatenate([mirror[:, None], mirror[:, None], W, free[:, None], free[:, None]], axis=1)
        d = minmod(wg[:, 2:] - wg[:, 1:-1], wg[:, 1:-1] - wg[:, :-2])
        if wall_order == 2:
            # the wall cell's slope one-sided (limited by the next one), the wall face's states the
            # interior extrapolation and its mirror
            d[:, 1] = minmod(W[:, 1] - W[:, 0], W[:, 2] - W[:, 1])
        wl, wr = wg[:, 1:-2] + 0.5 * d[:, :-1], wg[:, 2:-1] - 0.5 * d[:, 1:]
        if wall_order == 2:
            wl[:, 0] = reflect(wr[:, 0])
        else:
            wl[:, 0], wr[:, 0] = mirror, W[:, 0]
        fe, se = face_flux(wl, wr, sc, cc, "eta", (drf * dphi / chord)[:, None], (rf * chord)[:, None])
        # phi direction: mirror ghosts (v_phi -> -v_phi) at phi = 0 and pi
        mir = W.copy()
        mir[3] *= -1
        wg = np.concatenate([mir[:, :, 1::-1], W, mir[:, :, :-3:-1]], axis=2)
        d = (mc if limiter_phi == "mc" else minmod)(wg[:, :, 2:] - wg[:, :, 1:-1], wg[:, :, 1:-1] - wg[:, :, :-2])
        wl, wr = wg[:, :, 1:-2] + 0.5 * d[:, :, :-1], wg[:, :, 2:-1] - 0.5 * d[:, :, 1:]
        fp, sp = face_flux(wl, wr, sf, cf, "phi", 0.0, (h * dg)[:, None])
        k = -(fe[:, 1:] - fe[:, :-1]) - (fp[:, :, 1:] - fp[:, :, :-1])
        rcen = (rb + gc * h)[:, None]
        dxmax = cfl * min((h * dg[:, None] / np.maximum(se[1:], se[:-1])).min(),
                          (rcen * chord / np.maximum(sp[:, 1:], sp[:, :-1])).min())
        return k, dxmax, W

    x, t0 = x0, time.time()
    stations = [b for b in body.breaks if b <= x_end + 1e-12]
    if not stations or stations[-1] < x_end - 1e-12:
        stations.append(x_end)
    W = cyl(E)
    p1m = pwall(W, dg)
    beta, h_ref = 0.0, None  # first Fourier moment of the wall pressure
    i_n, i_m = np.zeros(2), np.zeros(2)
    iw = 0 if wall == "cell" else 1
    rec, dist, nsteps, si = [], [(x, 0.0)], 0, 0
    while x < x_end - 1e-13:
        # outer boundary control: keep 8-16 % of the gap free stream beyond the shock's foot
        disturbed = np.abs(W[4] / pinf - 1) > 1e-3
        jmax = np.nonzero(disturbed.any(1))[0]
        jmax = jmax[-1] if jmax.size else 0
        ge, _ = stretch(beta)
        free_frac = 1 - ge[jmax + 1]
        dro = slope_lo + (slope_hi - slope_lo) * np.clip((0.16 - free_frac) / 0.08, 0, 1)
        # on the cylinder the wall cells keep the size they had at the shoulder: the grid's wall
        # clustering beta relaxes (over 0.5 calibers) to the value that does it
        if x >= body.ln and stretch_cylinder:
            h = ro - body.rb(x)
            h_ref = h if h_ref is None else h_ref
            beta_target = float(np.interp(min(1.0, h_ref / h), ctab[::-1], btab[::-1]))
            dbeta = (beta_target - beta) / 0.5
        else:
            dbeta = 0.0
        k1, dxmax, _ = rhs(x, E, ro, dro, beta, dbeta, +1)
        while stations[si] <= x + 1e-13:
            si += 1
        dx = min(dxmax, stations[si] - x)
        q = area(x, ro, beta) * E
        q1 = q + dx * k1
        xn, ron, betan = x + dx, ro + dro * dx, beta + dbeta * dx
        if abs(xn - stations[si]) < 1e-12:
            xn = stations[si]
        e1 = q1 / area(xn, ron, betan)
        k2, _, _ = rhs(xn, e1, ron, dro, betan, dbeta, -1)
        E = 0.5 * (q + q1 + dx * k2) / area(xn, ron, betan)
        # running integrals (trapezoid per step, each end with its own side's wall slope)
        rb_a, drb_a = body.rb(x), body.drb(x, +1)
        W = cyl(E)
        p1n = pwall(W, np.diff(stretch(betan)[0]))
        rb_b, drb_b = body.rb(xn), body.drb(xn, -1)
        fa, fb = -rb_a * p1m, -rb_b * p1n
        i_n += 0.5 * dx * (fa + fb)
        i_m += 0.5 * dx * (fa * (x + rb_a * drb_a) + fb * (xn + rb_b * drb_b))
        x, ro, beta, p1m = xn, ron, betan, p1n
        nsteps += 1
        dist.append((x, fb[iw] / qs))
        if x == stations[si]:
            rec.append(dict(x=x, ro=ro, beta=beta, steps=nsteps, cn=i_n[iw] / qs, xcp=i_m[iw] / i_n[iw], dcn_dx=fb[iw] / qs,
                            cn_other=i_n[1 - iw] / qs, xcp_other=i_m[1 - iw] / i_n[1 - iw], dcn_dx_other=fb[1 - iw] / qs))
    if not np.all(np.isfinite(E)):
        raise FloatingPointError("march diverged")
    return dict(stations=rec, dist=np.array(dist), steps=nsteps, seconds=time.time() - t0,
                alpha=alpha_deg, cells=(neta, nphi))


ALPHA = 0.5  # deg


def body_run(mach, nose, fineness, cylinder, cells, alpha=ALPHA, x0_fraction=1e-3, **kw):
    """CN_alpha [1/rad] and x_cp [calibers] at every station (sixths of the nose, every caliber of
    cylinder), one march."""
    body = Body(nose, fineness, cylinder)
    o = march(mach, body, alpha, cells[0], cells[1], x0_fraction, **kw)
    a = np.radians(alpha)
    rows = [dict(x=round(s["x"], 9), cylinder=round(s["x"] - body.ln, 9), cn_alpha=s["cn"] / a, xcp_calibers=s["xcp"],
                 dcn_dx_per_rad=s["dcn_dx"] / a) for s in o["stations"]]
    return dict(rows=rows, steps=o["steps"], seconds=o["seconds"], cells=list(cells), alpha=alpha)


def richardson(runs, keys=("cn_alpha", "xcp_calibers", "dcn_dx_per_rad"), order=2):
    """Rows of the finest run with the two finest grids extrapolated (cell ratio 2, given order) and
    every grid's value beside it."""
    fac = 2.0**order
    out = []
    for rs in zip(*[r["rows"] for r in runs]):
        r = dict(x=rs[-1]["x"], cylinder=rs[-1]["cylinder"])
        for k in keys:
            r[k] = (fac * rs[-1][k] - rs[-2][k]) / (fac - 1) if len(rs) > 1 else rs[-1][k]
            r[k + "_grids"] = [q[k] for q in rs]
        out.append(r)
    return out


def hypan_cone(mach, half_angle, hypan=HYPAN):
    out = subprocess.run([hypan, "cone", "--mach", f"{mach:g}", "--half-angle", f"{half_angle:.10g}", "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def cone_local(mach, half_angle, cells, alpha=ALPHA, x0_fraction=1e-2, **kw):
    """Sharp cone of the given half-angle (base diameter 1): CN_alpha from the conical loading at the
    base (dN/dx at L times L/2; the march's start error has washed out there) and from the integral
    over x0..L; x_cp/L from the integral."""
    t = np.radians(half_angle)
    body = Body("cone", 0.5 / np.tan(t), 0.0)
    o = march(mach, body, alpha, cells[0], cells[1], x0_fraction, **kw)
    s, a = o["stations"][-1], np.radians(alpha)
    return dict(cells=list(cells), cn_alpha_local=s["dcn_dx"] * body.length / 2 / a, cn_alpha_integral=s["cn"] / a,
                xcp_over_length=s["xcp"] / body.length, steps=o["steps"], seconds=o["seconds"])


CONES = [(2.0, 10.0), (3.0, 10.0), (6.0, 10.0), (4.0, 15.0), (4.0, 20.0)]


def cone_check(grids, cones=CONES, hypan=HYPAN, alpha=ALPHA, log=print):
    res = []
    for mach, th in cones:
        ex = hypan_cone(mach, th, hypan)
        runs = [cone_local(mach, th, c, alpha) for c in grids]
        r = dict(mach=mach, half_angle=th, alpha_deg=alpha, exact_cn_alpha=ex["cn_alpha"],
                 exact_xcp_over_length=ex["xcp_over_length"], grids=runs)
        for g in runs:
            g["error_pct"] = 100 * (g["cn_alpha_local"] / ex["cn_alpha"] - 1)
        if len(runs) >= 2:
            r["richardson_cn_alpha"] = (4 * runs[-1]["cn_alpha_local"] - runs[-2]["cn_alpha_local"]) / 3
            r["richardson_error_pct"] = 100 * (r["richardson_cn_alpha"] / ex["cn_alpha"] - 1)
        log(f"cone {th:g} deg M {mach:g}: exact {ex['cn_alpha']:.5f}; " + ", ".join(
            f"{g['cells'][0]}x{g['cells'][1]} {g['cn_alpha_local']:.5f} ({g['error_pct']:+.2f} %, {g['seconds']:.0f} s)"
            for g in runs)
            + (f"; Richardson {r['richardson_cn_alpha']:.5f} ({r['richardson_error_pct']:+.2f} %)" if len(runs) >= 2 else "")
            + f"; xcp/L {runs[-1]['xcp_over_length']:.4f} (exact {ex['xcp_over_length']:.4f})")
        res.append(r)
    return res


def grid_family(cells, levels=3):
    return [(max(4, cells[0] >> k), max(4, cells[1] >> k)) for k in range(levels - 1, -1, -1)]


def print_body(res, label, file=sys.stdout):
    print(f"{label}\n  x [cal]  cylinder [cal]  CN_alpha [1/rad]  x_cp [cal]  dCN/dx [1/rad/cal]   (grids coarse..fine)",
          file=file)
    for r in res:
        g = r.get("cn_alpha_grids")
        print(f"  {r['x']:6.2f}  {r['cylinder']:6.2f}  {r['cn_alpha']:.4f}  {r['xcp_calibers']:.4f}  "
              f"{r['dcn_dx_per_rad']:+.4f}" + (
                  "   (" + " ".join(f"{v:.4f}" for v in g) + " | " + " ".join(f"{v:.4f}" for v in r["xcp_calibers_grids"])
                  + ")" if g and len(g) > 1 else ""), file=file)


PRODUCTION = [("ogive", 3.0, 10, 3.0), ("ogive", 3.0, 10, 2.0), ("ogive", 3.0, 10, 6.0),
              ("ogive", 5.0, 10, 3.0), ("cone", 3.0, 10, 3.0), ("ogive", 3.0, 10, 4.24), ("ogive", 3.0, 10, 10.0)]


def table(out_path, cells, hypan=HYPAN, log=print, parts=("production", "cones", "studies")):
    """Everything in docs/validation/euler-incidence.md, written to out_path after each piece (a rerun
    with the same cells resumes)."""
    fam = grid_family(cells)
    data = dict(description="3-D space-marching Euler (python/space_marching_euler.py): CN_alpha [1/rad, base area] "
                            "= CN/alpha at alpha = %g deg, pressure only, no base; x_cp from the tip in calibers "
                            "(-Cm/CN about the tip); value = second-order Richardson extrapolation of the two finest "
                            "grids, every grid's value in *_grids (coarse to fine)" % ALPHA,
                grids=[list(c) for c in fam], alpha_deg=ALPHA, cases=[])
    if os.path.exists(out_path):
        with open(out_path) as fh:
            old = json.load(fh)
        if old.get("grids") == data["grids"]:
            data.update({k: v for k, v in old.items() if k not in ("description",)})

    def save():
        with open(out_path, "w") as fh:
            json.dump(data, fh, indent=1)

    def production(case):
        nose, f, cyl, mach = case
        if any((c["nose"], c["fineness"], c["mach"]) == (nose, f, mach) for c in data["cases"]):
            return
        runs = [body_run(mach, nose, f, cyl, c) for c in fam]
        rows = richardson(runs)
        data["cases"].append(dict(nose=nose, fineness=f, mach=mach, rows=rows, steps=[r["steps"] for r in runs],
                                  seconds=[round(r["seconds"], 1) for r in runs]))
        log(f"{nose} f={f:g} M={mach:g}: " + ", ".join(
            f"+{r['cylinder']:g}: {r['cn_alpha']:.4f} {r['xcp_calibers']:.3f}" for r in rows if r["cylinder"] in (0, 2, 4, 6, 10))
            + " (" + "+".join(f"{r['seconds']:.0f}" for r in runs) + " s)")
        save()

    if "production" in parts:
        production(PRODUCTION[0])
    if "cones" in parts and "cone_check" not in data:
        data["cone_check"] = cone_check(fam[:2], hypan=hypan, log=log)
        save()
    if "cones" in parts and "cone_check_fine" not in data:
        data["cone_check_fine"] = cone_check(fam, cones=[(3.0, 10.0)], hypan=hypan, log=log)
        save()
    if "studies" in parts and "alpha_study" not in data:
        c = fam[1]
        data["alpha_study"] = dict(cells=list(c), body="ogive f=3 + 10 cal, M 3", runs={
            str(a): body_run(3.0, "ogive", 3.0, 10, c, alpha=a)["rows"] for a in (0.5, 1.0, 2.0)})
        data["x0_study"] = dict(cells=list(c), body="ogive f=3 + 10 cal, M 3", runs={
            str(x0): body_run(3.0, "ogive", 3.0, 10, c, x0_fraction=x0)["rows"] for x0 in (1e-2, 1e-3, 1e-4)})
        data["phi_study"] = dict(body="ogive f=3 + 10 cal, M 3", runs={
            f"{c[0]}x{n}": body_run(3.0, "ogive", 3.0, 10, (c[0], n))["rows"] for n in (c[1] // 2, c[1], 2 * c[1])})
        log("alpha, x0, phi studies done")
        save()
    if "production" in parts:
        for case in PRODUCTION[1:]:
            production(case)
    return data


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nose", choices=("ogive", "cone"), default="ogive")
    ap.add_argument("--fineness", type=float, default=3.0)
    ap.add_argument("--cylinder", type=float, default=10.0)
    ap.add_argument("--mach", type=float, default=3.0)
    ap.add_argument("--alpha", type=float, default=ALPHA, help="incidence [deg] (CN_alpha = CN/alpha)")
    ap.add_argument("--cells", type=int, nargs=2, default=(160, 48), metavar=("NETA", "NPHI"),
                    help="finest grid; with --levels L the march is repeated on L grids halving both")
    ap.add_argument("--levels", type=int, default=2, help="number of grids (1: no extrapolation)")
    ap.add_argument("--x0", type=float, default=1e-3, help="start station / nose length")
    ap.add_argument("--cone-check", action="store_true", help="sharp cones vs `hypan cone` (grids from --cells/--levels)")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--table", metavar="OUT.json", help="the validation + production runs of the report")
    ap.add_argument("--parts", nargs="+", default=("production", "cones", "studies"))
    ap.add_argument("--hypan", default=HYPAN)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    log = (lambda s: print(s, file=sys.stderr)) if a.json else print
    if a.self_test:
        t0 = time.time()
        ex = hypan_cone(3.0, 10.0, a.hypan)["cn_alpha"]
        r1, r2 = cone_local(3.0, 10.0, (40, 12)), cone_local(3.0, 10.0, (80, 24))
        cn = (4 * r2["cn_alpha_local"] - r1["cn_alpha_local"]) / 3
        err = 100 * (cn / ex - 1)
        print(f"self-test: 10 deg cone M 3 CN_alpha {cn:.4f} (grids 40x12 {r1['cn_alpha_local']:.4f}, 80x24 "
              f"{r2['cn_alpha_local']:.4f}, extrapolated) vs exact {ex:.4f}: {err:+.2f} % ({time.time() - t0:.0f} s)")
        sys.exit(0 if abs(err) < 2.0 else 1)
    fam = grid_family(a.cells, a.levels)
    if a.cone_check:
        res = cone_check(fam, hypan=a.hypan, alpha=a.alpha, log=log)
        if a.json:
            print(json.dumps(res, indent=1))
        return
    if a.table:
        table(a.table, a.cells, a.hypan, log, tuple(a.parts))
        return
    runs = [body_run(a.mach, a.nose, a.fineness, a.cylinder, c, a.alpha, a.x0) for c in fam]
    res = richardson(runs)
    if a.json:
        print(json.dumps(dict(nose=a.nose, fineness=a.fineness, mach=a.mach, alpha_deg=a.alpha, grids=[list(c) for c in fam],
                              rows=res, seconds=[r["seconds"] for r in runs]), indent=1))
    else:
        print_body(res, f"{a.nose} f={a.fineness:g} + {a.cylinder:g} cal, M {a.mach:g}, alpha {a.alpha:g} deg, grids "
                        + ", ".join(f"{c[0]}x{c[1]}" for c in fam) + " (" + ", ".join(f"{r['steps']} steps {r['seconds']:.0f} s"
                                                                                  for r in runs) + ")"
                        + ("; value: 2nd-order Richardson of the two finest" if len(runs) > 1 else ""))


if __name__ == "__main__":
    main()

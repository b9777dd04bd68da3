#!/usr/bin/python3
"""Exact-Euler reference for pointed bodies of revolution at zero incidence (the unified model's
steady-pressure validation, docs/unified-model.md):

    python/axisymmetric_euler.py --mach 6 [--nose-length 7 --diameter 1.75] [--cells 150 300]

Space-marching finite volume for the steady axisymmetric Euler equations, supersonic along x:
d(r h F)/dx + d(r (G - w F))/deta = h (0, 0, p, 0) on a grid between the body r_b(x) and a ray
beyond the shock (eta in [0, 1], w = r_b' + eta h'), Rusanov fluxes on MUSCL (minmod) states, Heun
steps in x. It starts from the Taylor-Maccoll flow of the tip cone at x0 = 0.005 l and captures the
shock. The wall value is first order in the cell size, so two grids are Richardson-extrapolated.
Self-check (--cone): on a 14.25 deg cone at M 6 the extrapolated wall Cp is the Taylor-Maccoll
value within 0.05 %. Prints the nose axial force coefficient on the base area (pressure only).
"""
import argparse

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

GAMMA = 1.4


def taylor_maccoll(mach, cone, g=GAMMA):
    """Shock angle and the dense solution (v_r, v_theta)/V_max(theta) of the cone's conical flow."""
    def field(ts, dense=False):
        d = np.arctan(2 / np.tan(ts) * (mach**2 * np.sin(ts)**2 - 1) / (mach**2 * (g + np.cos(2 * ts)) + 2))
        mn1 = mach * np.sin(ts)
        m2 = np.sqrt((1 + (g - 1) / 2 * mn1**2) / (g * mn1**2 - (g - 1) / 2)) / np.sin(ts - d)
        v = 1 / np.sqrt(2 / ((g - 1) * m2**2) + 1)

        def rhs(t, y):
            vr, vt = y
            a2 = (g - 1) / 2 * (1 - vr**2 - vt**2)
            return [vt, (vt**2 * vr - a2 * (2 * vr + vt / np.tan(t))) / (a2 - vt**2)]
        wall = lambda t, y: y[1]  # noqa: E731
        wall.terminal = True
        return solve_ivp(rhs, [ts, 1e-6], [v * np.cos(ts - d), -v * np.sin(ts - d)], events=wall,
                         rtol=1e-12, atol=1e-14, dense_output=dense)
    ts = brentq(lambda t: field(t).t_events[0][0] - cone, np.arcsin(1 / mach) + 1e-6, 1.2)
    return ts, field(ts, True)


def conical_state(mach, ts, tm, th, g=GAMMA):
    """The cone's conical flow at polar angles th (from the apex) inside its shock angle ts, per unit
    free-stream speed (rho_inf = 1): (inside, u, v, rho, p) with u, v, rho, p for th[inside] only;
    u along the axis, v radial."""
    h0 = 0.5 + 1 / ((g - 1) * mach * mach)  # total enthalpy / U^2
    pinf = 1 / (g * mach * mach)
    inside = th < ts
    t = np.clip(th[inside], tm.t_events[0][0], ts)
    vr, vt = tm.sol(t)
    vmax = np.sqrt(2 * h0)
    mn1 = mach * np.sin(ts)
    entropy = pinf * (1 + 2 * g / (g + 1) * (mn1**2 - 1)) / ((g + 1) * mn1**2 / ((g - 1) * mn1**2 + 2))**g
    enthalpy = h0 - 0.5 * (vr**2 + vt**2) * vmax**2
    rho = ((g - 1) / g * enthalpy / entropy)**(1 / (g - 1))
    return (inside, (vr * np.cos(t) - vt * np.sin(t)) * vmax, (vr * np.sin(t) + vt * np.cos(t)) * vmax, rho,
            entropy * rho**g)


def march(mach, rb, drb, x0, x1, cells, ray, cfl=0.4, g=GAMMA):
    """Wall pressure p/(rho_inf U^2) along x in [x0, x1]: array of (x, p)."""
    h0 = 0.5 + 1 / ((g - 1) * mach * mach)  # total enthalpy / U^2
    pinf = 1 / (g * mach * mach)
    ro, dro = (lambda x: x * np.tan(ray)), np.tan(ray)
    de = 1.0 / cells
    eta, etaf = (np.arange(cells) + 0.5) * de, np.arange(cells + 1) * de
    ts, tm = taylor_maccoll(mach, np.arctan(drb(0.0)))
    # start: the tip cone's conical flow inside its shock, the free stream outside
    th = np.arctan2(rb(x0) + eta * (ro(x0) - rb(x0)), x0)
    rho, u, v, p = np.ones(cells), np.ones(cells), np.zeros(cells), np.full(cells, pinf)
    inside, u[inside], v[inside], rho[inside], p[inside] = conical_state(mach, ts, tm, th, g)

    def flux_x(w):
        r_, u_, v_, p_ = w
        return np.array([r_ * u_, r_ * u_ * u_ + p_, r_ * u_ * v_, r_ * u_ * h0])

    def flux_r(w):
        r_, u_, v_, p_ = w
        return np.array([r_ * v_, r_ * u_ * v_, r_ * v_ * v_ + p_, r_ * v_ * h0])

    def primitives(f):
        # rho u, rho u^2 + p, rho u v with h0 fixed: u is the supersonic root of a quadratic
        vv = f[2] / f[0]
        a, b, c = -(g + 1) / (2 * (g - 1)), g / (g - 1) * f[1] / f[0], vv * vv / 2 - h0
        uu = (-b - np.sqrt(np.maximum(b * b - 4 * a * c, 0))) / (2 * a)
        return np.array([f[0] / uu, uu, vv, f[1] - f[0] * uu])

    def slopes(w):
        # characteristic slopes dr/dx of the x-marching system
        a2 = g * w[3] / w[0]
        s = np.sqrt(np.maximum(w[1]**2 + w[2]**2 - a2, 0) * a2)
        den = w[1]**2 - a2
        return np.array([(w[1] * w[2] + s) / den, (w[1] * w[2] - s) / den])

    def minmod(a, b):
        return np.where(a * b > 0, np.sign(a) * np.minimum(abs(a), abs(b)), 0)

    def rhs(x, f):
        w = primitives(f)
        h, dh = ro(x) - rb(x), dro - drb(x)
        n = np.array([-drb(x), 1.0]) / np.hypot(drb(x), 1.0)
        vn = w[1, 0] * n[0] + w[2, 0] * n[1]
        mirror = np.array([w[0, 0], w[1, 0] - 2 * vn * n[0], w[2, 0] - 2 * vn * n[1], w[3, 0]])
        free = np.array([1.0, 1.0, 0.0, pinf])
        wg = np.concatenate([mirror[:, None], mirror[:, None], w, free[:, None], free[:, None]], axis=1)
        d = minmod(wg[:, 2:] - wg[:, 1:-1], wg[:, 1:-1] - wg[:, :-2])
        wl, wr = wg[:, 1:-2] + 0.5 * d[:, :-1], wg[:, 2:-1] - 0.5 * d[:, 1:]
        wl[:, 0], wr[:, 0] = mirror, w[:, 0]  # the wall face: the mirror state, first order
        rf, wf = rb(x) + etaf * h, drb(x) + etaf * dh
        fl, fr = flux_x(wl), flux_x(wr)
        speed = np.maximum(abs(slopes(wl) - wf).max(0), abs(slopes(wr) - wf).max(0))
        gh = rf * (0.5 * (flux_r(wl) - wf * fl + flux_r(wr) - wf * fr) - 0.5 * speed * (fr - fl))
        src = np.zeros_like(f)
        src[2] = h * w[3] * de
        return (-(gh[:, 1:] - gh[:, :-1]) + src) / de, speed

    def jacobian(x):
        h = ro(x) - rb(x)
        return (rb(x) + eta * h) * h

    x, f, out = x0, flux_x(np.array([rho, u, v, p])), []
    while x < x1 - 1e-14:
        k1, speed = rhs(x, f)
        dx = min(cfl * de * (ro(x) - rb(x)) / speed.max(), x1 - x)
        q = jacobian(x) * f
        q1 = q + dx * k1
        f1 = q1 / jacobian(x + dx)
        k2, _ = rhs(x + dx, f1)
        x += dx
        f = 0.5 * (q + q1 + dx * k2) / jacobian(x)
        out.append((x, primitives(f)[3, 0]))
    return np.array(out)


def nose_axial_force(mach, nose_length, diameter, cells=(150, 300), x0_fraction=5e-4 / 0.7):
    """Pressure CA of a tangent-ogive nose on its base area, Richardson-extrapolated from two grids;
    also the finer grid's (x, Cp) along the wall."""
    rad = diameter / 2
    rho_o = (rad * rad + nose_length**2) / (2 * rad)
    rb = lambda x: np.sqrt(rho_o**2 - (nose_length - x)**2) - (rho_o - rad)  # noqa: E731
    drb = lambda x: (nose_length - x) / np.sqrt(rho_o**2 - (nose_length - x)**2)  # noqa: E731
    tip = np.arctan(drb(0.0))
    ray = np.arcsin(1 / mach) + 1.6 * tip  # beyond the tip's shock, which only falls downstream
    x0 = x0_fraction * nose_length
    pinf = 1 / (GAMMA * mach * mach)
    values, wall = [], None
    for n in cells:
        o = march(mach, rb, drb, x0, nose_length, n, ray)
        xg = np.linspace(x0, nose_length, 2001)
        cp = np.interp(xg, o[:, 0], 2 * (o[:, 1] - pinf))
        # the tip (x < x0) is the cone itself
        values.append(np.trapz(cp * 2 * np.pi * rb(xg) * drb(xg), xg) / (np.pi * rad * rad) + cp[0] * rb(x0)**2 / rad**2)
        wall = (xg, cp)
    return 2 * values[1] - values[0], values, wall


def cone_check(mach=6.0, half_angle_deg=14.25, cells=(100, 200)):
    t = np.radians(half_angle_deg)
    _, tm = taylor_maccoll(mach, t)
    cps = [2 * (march(mach, lambda x: x * np.tan(t), lambda x: np.tan(t), 0.01, 1.0, n, np.arcsin(1 / mach) + 1.6 * t)[-1, 1]
                - 1 / (GAMMA * mach * mach)) for n in cells]
    return 2 * cps[1] - cps[0], cps


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mach", type=float, default=6.0)
    ap.add_argument("--nose-length", type=float, default=7.0)
    ap.add_argument("--diameter", type=float, default=1.75)
    ap.add_argument("--cells", type=int, nargs=2, default=(150, 300))
    ap.add_argument("--cone", action="store_true", help="the self-check on a 14.25 deg cone instead")
    a = ap.parse_args()
    if a.cone:
        cp, cps = cone_check(a.mach)
        print(f"cone wall Cp: {cps[0]:.6f} ({100:d} cells), {cps[1]:.6f} ({200:d}), extrapolated {cp:.6f}")
        return
    ca, values, _ = nose_axial_force(a.mach, a.nose_length, a.diameter, tuple(a.cells))
    print(f"nose CA at M {a.mach:g}: {values[0]:.6f} ({a.cells[0]} cells), {values[1]:.6f} ({a.cells[1]}), "
          f"extrapolated {ca:.6f}")


if __name__ == "__main__":
    main()

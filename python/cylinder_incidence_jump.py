#!/usr/bin/env python3
"""Exact linear supersonic theory of a circular cylinder whose incidence jumps from 0 to alpha.

The reference of SteadyLinear.IncidenceJumpOnACylinderFollowsExactLinearTheory
(tests/validation/steady_linear_test.cpp; docs/steady-linear.md, "Compressibility axis").

Cylinder radius a, Mach M, B = sqrt(M^2 - 1); behind the jump at x = 0 the normal wash is
alpha cos(theta). The cos(theta) mode of the perturbation potential solves
B^2 phi_xx = phi_rr + phi_r / r - phi / r^2; Laplace-transformed in x (variable s, p = B a s) the
solution decaying outward is A K1(p r / a), and with Cp = -2 phi_x the normal force per length,
in units of the slender-body impulse 2 q S alpha (S = pi a^2) per B a, is the inverse transform of

    F(p) = -K1(p) / (p K1'(p))          (F -> 1 as p -> oo: Ackeret's 2 alpha / B at the jump;
                                         F(0) = 1: the whole impulse is 2 q S alpha),

in X = x / (B a). The cumulative normal force is the inverse transform of F(p) / p, evaluated
here by Talbot's contour (mpmath.invertlaplace).

Usage: python3 python/cylinder_incidence_jump.py X [X ...]
"""
import sys

import mpmath as mp


def transfer(p):
    k1 = mp.besselk(1, p)
    k1_prime = -(mp.besselk(0, p) + mp.besselk(2, p)) / 2
    return -k1 / (p * k1_prime)


def cumulative(x):
    """Normal force from the jump to X, over 2 q S alpha."""
    return mp.invertlaplace(lambda p: transfer(p) / p, x, method="talbot")


if __name__ == "__main__":
    mp.mp.dps = 30
    for arg in sys.argv[1:]:
        print(f"X = {float(arg):g}: cumulative normal force / (2 q S alpha) = {float(cumulative(float(arg))):.6f}")

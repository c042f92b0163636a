#!/usr/bin/python3
"""Quasi-static estimate of the breathing frequency from a static branch.

Usage: resonance_static_estimate.py branch.csv eps_start eps_step [R0_um] [rho]

The static branch gives the volume stiffness with every shape mode relaxed
(the Schur complement of the Hessian onto the volume): dP_inf/dV. With the
liquid's added mass of a pulsating sphere of the same volume, rho/(4 pi R0)
per unit volume, the breathing frequency is
  f = (1/2pi) sqrt(3 P_st |d eps / d(V/V0)| / (rho R0^2)).
Printed for the secant over [eps_start, eps_step] (what a step response of
that size sees) and for the tangent at eps_start, both taken on the first
stretch of the branch that starts at the lowest eps (the pre-buckled part).
It ignores the shell's viscosity and the non-spherical flow: a cross-check
for a nearly spherical state, not a replacement for the step response.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results


def main():
    path, e0, e1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    R0 = float(sys.argv[4]) * 1e-6 if len(sys.argv) > 4 else 3.996e-6
    rho = float(sys.argv[5]) if len(sys.argv) > 5 else 1000.
    rows = results.rows(path)
    eps = [float(r["eps"]) for r in rows]
    v = [float(r["V_over_V0"]) for r in rows]
    P_st = float(rows[0]["P_inf_Pa"]) / (1. + eps[0])
    # The first monotonic stretch in eps (up to the first fold).
    n = 1
    while n < len(eps) and eps[n] > eps[n - 1]:
        n += 1
    eps, v = eps[:n], v[:n]

    def v_at(e):
        for i in range(1, len(eps)):
            if eps[i - 1] <= e <= eps[i]:
                w = (e - eps[i - 1]) / (eps[i] - eps[i - 1])
                return (1 - w) * v[i - 1] + w * v[i]
        raise SystemExit(f"eps = {e} is not on the first stretch "
                         f"[{eps[0]}, {eps[-1]}] of {path}")

    def f_MHz(slope):
        return math.sqrt(3. * P_st * abs(slope) / (rho * R0 * R0)) / (2 * math.pi) / 1e6

    h = 1e-3
    secant = (e1 - e0) / (v_at(e1) - v_at(e0))
    tangent = 2 * h / (v_at(e0 + h) - v_at(e0 - h)) if e0 - h >= eps[0] else \
        h / (v_at(e0 + h) - v_at(e0))
    print(f"{path}: V/V0 {v_at(e0):.5f} -> {v_at(e1):.5f}; "
          f"secant f = {f_MHz(secant):.4f} MHz, tangent at {e0:g}: "
          f"{f_MHz(tangent):.4f} MHz")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Growth per step of a damped linear mode under BDF1-3 with a fixed step.

A mode of frequency f0 and damping ratio zeta, x' = lam x with
lam = 2 pi f0 (-zeta + i sqrt(1 - zeta^2)), integrated at N steps per period
of the drive frequency f: z = lam dt, dt = 1 / (N f). The step's
amplification is the largest root of the BDF characteristic polynomial;
above 1 the scheme amplifies a mode that physically decays (BDF3 is not
A-stable: near the imaginary axis its stability boundary lies in the left
half-plane).

    contrib/benchmarks/bdf_mode_growth.py F0_MHZ ZETA F_MHZ N [N ...]
"""
import cmath
import math
import sys

import numpy as np

# BDF-k: sum_j alpha_j x_{n+1-j} = dt lam x_{n+1}, alpha in powers of the
# root from the highest.
ALPHA = {1: [1., -1.], 2: [1.5, -2., 0.5], 3: [11 / 6, -3., 1.5, -1 / 3]}


def amplification(order, z):
    a = list(ALPHA[order])
    a[0] -= z
    return max(abs(r) for r in np.roots(a))


def main():
    if len(sys.argv) < 5:
        raise SystemExit(__doc__)
    f0, zeta, f = (float(x) for x in sys.argv[1:4])
    lam = 2 * math.pi * f0 * complex(-zeta, math.sqrt(1 - zeta * zeta))
    exact = lambda dt: abs(cmath.exp(lam * dt))
    print("| steps per period | f0 dt | exact | BDF1 | BDF2 | BDF3 | BDF3 growth over a drive period |")
    print("|---|---|---|---|---|---|---|")
    for n in (int(x) for x in sys.argv[4:]):
        dt = 1 / (n * f)
        g = [amplification(k, lam * dt) for k in (1, 2, 3)]
        print("| %d | %.4f | %.5f | %.5f | %.5f | %.5f | %.3g |" % (
            n, f0 * dt, exact(dt), g[0], g[1], g[2], g[2] ** n))


if __name__ == "__main__":
    main()

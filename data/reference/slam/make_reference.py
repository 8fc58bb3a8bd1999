#!/usr/bin/env python3
"""Reference values for src/slam (shock.rs and modes.rs), computed independently of the Rust code.

* Free-free beam eigenvalues beta_n*L: roots of cos(x)*cosh(x) = 1 by scipy.optimize.brentq,
  bracketed in [n*pi, (n+1)*pi] (one root per bracket), written as cos(x) - 1/cosh(x) so that
  large x neither overflows nor loses the root to cancellation.
* Half-sine maximax shock response spectrum (max |x| / x_static over all time) of an SDOF of
  natural period T = 1 s: x'' + 2 zeta w x' + w^2 x = w^2 sin(pi t / tau) on [0, tau], free
  vibration afterwards; integrated with scipy.integrate.solve_ivp (DOP853, rtol 1e-12), the
  extrema located as events where x' = 0, three natural periods past the pulse.

Run:  python3 data/reference/slam/make_reference.py   (writes reference.csv beside this file)
"""
import math
import os

import numpy as np
import scipy
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

HERE = os.path.dirname(os.path.abspath(__file__))
OMEGA = 2.0 * math.pi  # natural period 1 s


def beta_l_roots(count):
    f = lambda x: math.cos(x) - 1.0 / math.cosh(x)
    return [brentq(f, n * math.pi, (n + 1) * math.pi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=500)
            for n in range(1, count + 1)]


def half_sine_maximax(tau, zeta):
    def rhs(forced):
        def f(t, y):
            p = math.sin(math.pi * t / tau) if forced else 0.0
            return [y[1], OMEGA**2 * (p - y[0]) - 2.0 * zeta * OMEGA * y[1]]
        return f

    def v_zero(t, y):
        return y[1]

    opts = dict(method="DOP853", rtol=1e-12, atol=1e-14, events=v_zero, dense_output=False)
    # max_step keeps the integrator from stepping over closely spaced extrema.
    step = min(1.0, 2.0 * tau) / 50.0
    a = solve_ivp(rhs(True), (0.0, tau), [0.0, 0.0], max_step=step, **opts)
    peak = np.max(np.abs(a.y[0]))
    if len(a.y_events[0]):
        peak = max(peak, np.max(np.abs(a.y_events[0][:, 0])))
    b = solve_ivp(rhs(False), (tau, tau + 3.0), a.y[:, -1], max_step=0.02, **opts)
    peak = max(peak, np.max(np.abs(b.y[0])))
    if len(b.y_events[0]):
        peak = max(peak, np.max(np.abs(b.y_events[0][:, 0])))
    return peak


def main():
    rows = []
    for n, x in enumerate(beta_l_roots(12), start=1):
        rows.append(f"beta_l,{n},,{x:.17e}")
    for zeta in (0.0, 0.05):
        for r in (0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0):
            rows.append(f"half_sine_maximax,{r},{zeta},{half_sine_maximax(r, zeta):.17e}")
    with open(os.path.join(HERE, "reference.csv"), "w") as out:
        out.write("# python3 data/reference/slam/make_reference.py"
                  f"  (numpy {np.__version__}, scipy {scipy.__version__})\n")
        out.write("# beta_l: n-th root of cos(x)cosh(x)=1 (brentq); half_sine_maximax: max|x|/x_static,"
                  " param = tau/T (solve_ivp DOP853 rtol 1e-12)\n")
        out.write("kind,param,zeta,value\n")
        out.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()

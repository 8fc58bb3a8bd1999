#!/usr/bin/env python3
"""Reference values for src/environment/sea.rs, computed independently of the Rust code.

Command (run from the repository root; needs numpy, scipy, wavespectra from PyPI):
    python3 data/reference/environment/make_spectra.py

Writes data/reference/environment/spectra.csv with rows `kind,family,hs_m,tp_s,gamma,omega_rad_s,value`:
  density      textbook S(w) in m^2 s/rad; JONSWAP normalised to m0 = Hs^2/16 by scipy.integrate.quad
  wavespectra  wavespectra.construct.frequency E(f)/(2 pi) at f = w/(2 pi): absolute for PM and
               Bretschneider (passed as PM with the matching alpha), raw alpha = 0.0081 shape for
               JONSWAP, whose hs scaling uses the discrete grid's m0 (so only ratios compare)
  m0           scipy.integrate.quad of the textbook density over (0, inf)
  t1_over_tp, tz_over_tp   from quad moments m0, m1, m2 of the Bretschneider shape
"""
import math
import os
import sys

import numpy as np
import scipy
import scipy.constants
from scipy.integrate import quad
import wavespectra
from wavespectra.construct.frequency import jonswap, pierson_moskowitz

G = 9.80665
assert scipy.constants.g == G
QUAD = dict(epsabs=0.0, epsrel=1e-13, limit=500)


def base(w, wp):
    """w^-5 exp(-1.25 (wp/w)^4)."""
    return w**-5 * math.exp(-1.25 * (wp / w) ** 4) if w > 0.02 * wp else 0.0


def pm_textbook(hs, w):
    a = 8.1e-3 * G**2
    b = 4.0 * a / hs**2
    return a / w**5 * math.exp(-b / w**4) if w > 0.0 else 0.0


def pm_peak(hs):
    a = 8.1e-3 * G**2
    return (0.8 * 4.0 * a / hs**2) ** 0.25


def bretschneider_textbook(hs, tp, w):
    wp = 2.0 * math.pi / tp
    return 5.0 / 16.0 * hs**2 * wp**4 * base(w, wp)


def jonswap_raw(tp, gamma, w):
    wp = 2.0 * math.pi / tp
    sigma = 0.07 if w <= wp else 0.09
    r = math.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return 8.1e-3 * G**2 * base(w, wp) * gamma**r


def integral(f, wp):
    # Split at the peak (sigma switch) and integrate the w^-5 tail to infinity.
    return sum(quad(f, lo, hi, **QUAD)[0] for lo, hi in [(0.02 * wp, wp), (wp, 4 * wp), (4 * wp, np.inf)])


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "spectra.csv")
    rows = []
    factors = [0.5, 0.7, 0.85, 0.95, 1.0, 1.05, 1.2, 1.5, 2.0, 3.5, 6.0]

    for hs in [1.0, 3.0]:
        wp = pm_peak(hs)
        tp = 2 * math.pi / wp
        m0 = integral(lambda w: pm_textbook(hs, w), wp)
        rows.append(("m0", "pierson_moskowitz", hs, tp, 1.0, 0.0, m0))
        ws = [f * wp for f in factors]
        lib = pierson_moskowitz(np.array(ws) / (2 * math.pi), fp=wp / (2 * math.pi), alpha=0.0081)
        for w, e in zip(ws, np.asarray(lib.values)):
            rows.append(("density", "pierson_moskowitz", hs, tp, 1.0, w, pm_textbook(hs, w)))
            rows.append(("wavespectra", "pierson_moskowitz", hs, tp, 1.0, w, float(e) / (2 * math.pi)))

    for hs, tp in [(2.5, 8.0), (1.0, 5.0)]:
        wp = 2 * math.pi / tp
        m0 = integral(lambda w: bretschneider_textbook(hs, tp, w), wp)
        rows.append(("m0", "bretschneider", hs, tp, 1.0, 0.0, m0))
        # Bretschneider is PM with alpha g^2 = (5/16) Hs^2 wp^4.
        alpha = 5.0 / 16.0 * hs**2 * wp**4 / G**2
        ws = [f * wp for f in factors]
        lib = pierson_moskowitz(np.array(ws) / (2 * math.pi), fp=wp / (2 * math.pi), alpha=alpha)
        for w, e in zip(ws, np.asarray(lib.values)):
            rows.append(("density", "bretschneider", hs, tp, 1.0, w, bretschneider_textbook(hs, tp, w)))
            rows.append(("wavespectra", "bretschneider", hs, tp, 1.0, w, float(e) / (2 * math.pi)))

    # Moments of the Bretschneider shape with tp = 1 s.
    wp = 2 * math.pi
    mom = [integral(lambda w, n=n: w**n * base(w, wp), wp) for n in range(3)]
    rows.append(("t1_over_tp", "bretschneider", 1.0, 1.0, 1.0, 0.0, 2 * math.pi * mom[0] / mom[1]))
    rows.append(("tz_over_tp", "bretschneider", 1.0, 1.0, 1.0, 0.0, 2 * math.pi * math.sqrt(mom[0] / mom[2])))

    for hs, tp, gamma in [(3.0, 9.0, 3.3), (1.5, 6.0, 7.0), (2.0, 10.0, 1.0)]:
        wp = 2 * math.pi / tp
        norm = hs**2 / 16.0 / integral(lambda w: jonswap_raw(tp, gamma, w), wp)
        m0 = integral(lambda w: norm * jonswap_raw(tp, gamma, w), wp)
        rows.append(("m0", "jonswap", hs, tp, gamma, 0.0, m0))
        ws = [f * wp for f in factors]
        lib = jonswap(np.array(ws) / (2 * math.pi), fp=wp / (2 * math.pi), alpha=0.0081, gamma=gamma)
        for w, e in zip(ws, np.asarray(lib.values)):
            rows.append(("density", "jonswap", hs, tp, gamma, w, norm * jonswap_raw(tp, gamma, w)))
            rows.append(("wavespectra", "jonswap", hs, tp, gamma, w, float(e) / (2 * math.pi)))

    with open(out, "w") as f:
        f.write("# python3 data/reference/environment/make_spectra.py\n")
        f.write(
            f"# python {sys.version.split()[0]}, numpy {np.__version__}, scipy {scipy.__version__}, "
            f"wavespectra {wavespectra.__version__}\n"
        )
        f.write("kind,family,hs_m,tp_s,gamma,omega_rad_s,value\n")
        for r in rows:
            f.write(",".join([r[0], r[1]] + [repr(float(v)) for v in r[2:]]) + "\n")


if __name__ == "__main__":
    main()

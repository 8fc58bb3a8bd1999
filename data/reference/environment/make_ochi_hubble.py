#!/usr/bin/env python3
"""Reference values for src/environment/ochi_hubble.rs, computed independently of the Rust code.

Command (run from the repository root; needs numpy and scipy from PyPI):
    python3 data/reference/environment/make_ochi_hubble.py

The Ochi & Hubble (1976) six-parameter spectrum
    S(w) = 1/4 sum_j ((4 l_j + 1)/4 wm_j^4)^l_j / Gamma(l_j) * Hs_j^2 / w^(4 l_j + 1)
                 * exp(-(4 l_j + 1)/4 (wm_j / w)^4)
with the eleven members' parameter relations (Hs in m; most probable first, then the ten
0.95-confidence members in the order of WAFO's mkochihubble def = 2..11).

Writes data/reference/environment/ochi_hubble.csv with rows `kind,member,hs_m,x,value`:
  density     S(w) in m^2 s/rad at w = x rad/s, evaluated directly (no logs) with scipy.special.gamma
  m0, m2      scipy.integrate.quad of S and w^2 S over (0, inf), x unused
  peak_omega  the modal frequency of component x (0 swell, 1 wind sea), rad/s
"""
import math
import os
import sys

import numpy as np
import scipy
from scipy.integrate import quad
from scipy.special import gamma

# (h1, h2), (a1, a2), (b1, b2), lambda1, (c, d): Hs_j = h_j Hs, wm_j = a_j exp(-b_j Hs),
# lambda2 = c exp(-d Hs)
TABLE = [
    ("most_probable", (0.84, 0.54), (0.70, 1.15), (0.046, 0.039), 3.00, (1.54, 0.062)),
    ("bounding_1", (0.84, 0.54), (0.93, 1.50), (0.056, 0.046), 3.00, (2.77, 0.112)),
    ("bounding_2", (0.84, 0.54), (0.41, 0.88), (0.016, 0.026), 2.55, (1.82, 0.089)),
    ("bounding_3", (0.84, 0.54), (0.74, 1.30), (0.052, 0.039), 2.65, (3.90, 0.085)),
    ("bounding_4", (0.84, 0.54), (0.62, 1.03), (0.039, 0.030), 2.60, (0.53, 0.069)),
    ("bounding_5", (0.95, 0.31), (0.70, 1.50), (0.046, 0.046), 1.35, (2.48, 0.102)),
    ("bounding_6", (0.65, 0.76), (0.61, 0.94), (0.039, 0.036), 4.95, (2.48, 0.102)),
    ("bounding_7", (0.90, 0.44), (0.81, 1.60), (0.052, 0.033), 1.80, (2.95, 0.105)),
    ("bounding_8", (0.77, 0.64), (0.54, 0.61), (0.039, 0.000), 4.50, (1.95, 0.082)),
    ("bounding_9", (0.73, 0.68), (0.70, 0.99), (0.046, 0.039), 6.40, (1.78, 0.069)),
    ("bounding_10", (0.92, 0.39), (0.70, 1.37), (0.046, 0.039), 0.70, (1.78, 0.069)),
]


def components(row, hs):
    _, h, a, b, l1, (c, d) = row
    lam = (l1, c * math.exp(-d * hs))
    return [(h[j] * hs, a[j] * math.exp(-b[j] * hs), lam[j]) for j in range(2)]


def density(comps, w):
    total = 0.0
    for hsj, wm, lam in comps:
        q = (4.0 * lam + 1.0) / 4.0
        expo = q * (wm / w) ** 4
        if expo > 700.0:
            continue
        total += 0.25 * (q * wm**4) ** lam / float(gamma(lam)) * hsj**2 / w ** (4.0 * lam + 1.0) * math.exp(-expo)
    return total


def moment(comps, n):
    # Split at each modal frequency so quad sees both peaks.
    peaks = sorted(wm for _, wm, _ in comps)
    edges = [1e-6] + [p * f for p in peaks for f in (0.5, 1.0, 2.0)]
    edges = sorted(set(edges))
    total = 0.0
    for lo, hi in zip(edges, edges[1:]):
        total += quad(lambda w: w**n * density(comps, w), lo, hi, epsabs=0.0, epsrel=1e-13, limit=500)[0]
    total += quad(lambda w: w**n * density(comps, w), edges[-1], np.inf, epsabs=0.0, epsrel=1e-13, limit=500)[0]
    return total


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ochi_hubble.csv")
    lines = [
        "# python3 data/reference/environment/make_ochi_hubble.py",
        f"# python {sys.version.split()[0]}, numpy {np.__version__}, scipy {scipy.__version__}",
        "kind,member,hs_m,x,value",
    ]
    for row in TABLE:
        for hs in (1.0, 3.0, 6.0, 10.0):
            comps = components(row, hs)
            for w in (0.3, 0.45, 0.6, 0.8, 1.0, 1.4, 2.0):
                lines.append(f"density,{row[0]},{hs!r},{w!r},{density(comps, w)!r}")
            lines.append(f"m0,{row[0]},{hs!r},0,{moment(comps, 0)!r}")
            # m2 exists only where every component has 4 lambda > 2.
            if all(4.0 * lam > 2.0 for _, _, lam in comps):
                lines.append(f"m2,{row[0]},{hs!r},0,{moment(comps, 2)!r}")
            for j in range(2):
                lines.append(f"peak_omega,{row[0]},{hs!r},{j},{comps[j][1]!r}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Independent Keplerian orbits (numpy + scipy) written as a LISA Orbits v2 layout file.

test_lisa_orbits_file.cpp runs this and compares ttlsim's KeplerianOrbits and LisaOrbitsFile
reader with it. Formulas of the LISA Orbits KeplerianOrbits model; light travel times by scipy's brentq on the
light cone, their derivatives by central differences of that root (not by ttlsim's formula).

  keplerian_reference.py OUT.h5 [T0 DT SIZE]
"""
import sys

import h5py
import numpy as np
from scipy.optimize import brentq

C = 299792458.0
GM = 1.32712440e20
AU = 149597870700.0
L = 2.5e9
FILE_LINKS = [(1, 2), (2, 3), (3, 1), (1, 3), (3, 2), (2, 1)]  # [12, 23, 31, 13, 32, 21]

alpha = L / (2 * AU)
nu = np.pi / 3 + 5 * alpha / 8
e = np.sqrt(1 + 4 * alpha * np.cos(nu) / np.sqrt(3) + 4 * alpha**2 / 3) - 1
inc = np.arctan(alpha * np.sin(nu) / (np.sqrt(3) / 2 + alpha * np.cos(nu)))
n = np.sqrt(GM / AU**3)


def state(k, t):
    """Position, velocity, acceleration of spacecraft k (1..3) at time t."""
    theta = 2 * np.pi * (k - 1) / 3
    m = -theta + n * t
    psi = brentq(lambda E: E - e * np.sin(E) - m, m - 1, m + 1, xtol=1e-15, rtol=8.9e-16)
    a = AU
    r = np.array([a * np.cos(inc) * (np.cos(psi) - e), a * np.sqrt(1 - e**2) * np.sin(psi),
                  -a * np.sin(inc) * (np.cos(psi) - e)])
    rot = np.array([[np.cos(theta), -np.sin(theta), 0], [np.sin(theta), np.cos(theta), 0], [0, 0, 1]])
    x = rot @ r
    # Velocity and acceleration of the exact Kepler ellipse: v from the vis-viva geometry, a Newtonian.
    dpsi = n / (1 - e * np.cos(psi))
    v = rot @ (np.array([-a * np.cos(inc) * np.sin(psi), a * np.sqrt(1 - e**2) * np.cos(psi),
                         a * np.sin(inc) * np.sin(psi)]) * dpsi)
    acc = -GM * x / np.linalg.norm(x)**3
    return x, v, acc


def ltt(i, j, t):
    xi = state(i, t)[0]
    return brentq(lambda tau: C * tau - np.linalg.norm(xi - state(j, t - tau)[0]), 8.0, 9.0, xtol=1e-15, rtol=8.9e-16)


def main(path, t0=0.0, dt=1e4, size=20):
    ts = t0 + dt * np.arange(size)
    x = np.zeros((size, 3, 3))
    v = np.zeros((size, 3, 3))
    a = np.zeros((size, 3, 3))
    tau = np.zeros((size, 6))
    dtau = np.zeros((size, 6))
    for q, t in enumerate(ts):
        for k in range(3):
            x[q, k], v[q, k], a[q, k] = state(k + 1, t)
        for f, (i, j) in enumerate(FILE_LINKS):
            tau[q, f] = ltt(i, j, t)
            h = 20.0
            dtau[q, f] = (ltt(i, j, t + h) - ltt(i, j, t - h)) / (2 * h)
    with h5py.File(path, "w") as f:
        f.attrs["t0"] = float(t0)
        f.attrs["dt"] = float(dt)
        f.attrs["size"] = int(size)
        f.attrs["version"] = "2.0"
        f.attrs["generator"] = "tests/orbits/keplerian_reference.py"
        f["tcb/x"] = x
        f["tcb/v"] = v
        f["tcb/a"] = a
        f["tcb/ltt"] = tau
        f["tcb/d_ltt"] = dtau


if __name__ == "__main__":
    args = sys.argv[1:]
    main(args[0], *(float(s) for s in args[1:3]), *(int(s) for s in args[3:4]))

"""`ttlsim orbits` over one year (App. G, Fig. long-term-changes), checked against geometry computed
here from the exported positions alone: the breathing angle of the ESA trailing orbits stays within
about ±1° of 60°, the three angles of the triangle sum to 180°, the orbital frame O_i turns at
|ω_O/J| = 2π/yr with the component along the constellation normal half of it (the plane is inclined
by 60° to the ecliptic: Ω cos 60°), and ω_O/J equals ½ Σ e_k × ė_k of the frame built from the
positions by central differences. Usage: cli_orbits.py TTLSIM WORK_DIR"""
import os
import subprocess
import sys

import h5py
import numpy as np

ttlsim, work = sys.argv[1:3]
os.makedirs(work, exist_ok=True)
out = os.path.join(work, "orbits.h5")
YEAR = 3.15581e7  # s, sidereal year
OMEGA = 2 * np.pi / YEAR
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


r = subprocess.run([ttlsim, "orbits", "--orbits", "esa-trailing", "--orbits", "keplerian", "--duration", "3.15e7",
                    "--step", "86400", "--out", out], capture_output=True, text=True)
check(r.returncode == 0, f"orbits exits 0 (stderr: {r.stderr[-400:]})")
if r.returncode != 0:
    sys.exit(1)

LEFT = {1: 2, 2: 3, 3: 1}   # remote spacecraft of the left MOSA (12, 23, 31)
RIGHT = {1: 3, 2: 1, 3: 2}  # and of the right one (13, 21, 32)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


with h5py.File(out) as f:
    for kind in ("esa-trailing", "keplerian"):
        g = f["orbits/" + kind]
        n = int(g.attrs["size"])
        check(n == 365 and abs(g.attrs["fs"] * 86400 - 1) < 1e-12 and g.attrs["t0"] == 0.0,
              f"{kind}: grid of 365 daily samples from t0 = 0 (fs, t0, size attributes)")
        for name, units, shape in (("breathing_angle", "rad", (n,)), ("omega_J", "rad/s", (n, 3)),
                                   ("omega_O", "rad/s", (n, 3)), ("position", "m", (n, 3))):
            ok = all(g[f"{name}/{i}"].shape == shape and g[f"{name}/{i}"].attrs["units"] == units for i in "123")
            check(ok and int(g[name].attrs["size"]) == n, f"{kind}: {name}/1..3 shape {shape}, units {units}, group grid")
        x = {i: g[f"position/{i}"][()] for i in (1, 2, 3)}
        phi = np.array([g[f"breathing_angle/{i}"][()] for i in (1, 2, 3)])
        # The breathing angle from the positions (angle between the two arms at spacecraft i).
        mine = np.array([np.arccos(np.clip(np.sum(unit(x[LEFT[i]] - x[i]) * unit(x[RIGHT[i]] - x[i]), axis=1), -1, 1))
                         for i in (1, 2, 3)])
        check(np.max(np.abs(mine - phi)) < 1e-9, f"{kind}: breathing angle = angle between the arms "
              f"(max diff {np.max(np.abs(mine - phi)):.1e} rad)")
        check(np.max(np.abs(phi.sum(axis=0) - np.pi)) < 1e-9, f"{kind}: the three angles sum to 180° "
              f"(max dev {np.max(np.abs(phi.sum(axis=0) - np.pi)):.1e} rad)")
        dev = np.degrees(phi) - 60.0
        print(f"     {kind}: φ_b − 60° in [{dev.min():.3f}, {dev.max():.3f}]°, mean {dev.mean():.3f}°")
        if kind == "esa-trailing":
            check(0.5 < np.max(np.abs(dev)) < 1.5, "esa-trailing: breathing excursion ~±1° over the year")
            check(abs(dev.mean()) < 0.3, "esa-trailing: breathing angle around 60°")
        else:
            check(np.max(np.abs(dev)) < 0.5, "keplerian: breathing smaller than the ESA orbits' (< 0.5°)")
        for i in (1, 2, 3):
            w = g[f"omega_J/{i}"][()]
            wo = g[f"omega_O/{i}"][()]
            norm = np.linalg.norm(w, axis=1)
            check(np.max(np.abs(norm / OMEGA - 1)) < 0.01,
                  f"{kind} sc{i}: |ω_O/J| = 2π/yr within 1 % (range {norm.min() / OMEGA:.4f}–{norm.max() / OMEGA:.4f})")
            check(abs(wo[:, 2].mean() / OMEGA - 0.5) < 0.01 and np.max(np.abs(np.linalg.norm(wo, axis=1) - norm)) < 1e-12 * OMEGA,
                  f"{kind} sc{i}: ω along the constellation normal = Ω cos 60° (mean {wo[:, 2].mean() / OMEGA:.4f} Ω), "
                  "same norm in O and J")
            # Frame O_i from the positions: x along the bisector, y towards the left arm, z = x × y.
            a, b = unit(x[LEFT[i]] - x[i]), unit(x[RIGHT[i]] - x[i])
            e = [unit(a + b), unit(a - b)]
            e.append(np.cross(e[0], e[1]))
            mid = slice(1, n - 1)
            w_fd = 0.5 * sum(np.cross(ek[mid], (ek[2:] - ek[:-2]) / (2 * 86400.0)) for ek in e)
            err = np.max(np.linalg.norm(w_fd - w[mid], axis=1)) / OMEGA
            check(err < 1e-3, f"{kind} sc{i}: ω_O/J = ½ Σ e_k × ė_k of the frame from the positions (max diff {err:.1e} Ω)")

# Bad input exits 2 with one line naming the option and the allowed values.
r = subprocess.run([ttlsim, "orbits", "--orbits", "lunar", "--out", os.path.join(work, "x.h5")], capture_output=True, text=True)
check(r.returncode == 2 and "--orbits lunar" in r.stderr and "esa-trailing, keplerian" in r.stderr,
      f"unknown orbit kind: exit 2 naming it ({r.stderr.strip()})")
r = subprocess.run([ttlsim, "orbits", "--step", "0", "--out", os.path.join(work, "x.h5")], capture_output=True, text=True)
check(r.returncode == 2 and "--step" in r.stderr, f"--step 0: exit 2 naming --step ({r.stderr.strip()})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)

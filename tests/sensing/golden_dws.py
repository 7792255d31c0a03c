#!/usr/bin/python3
"""Independent reference for the non-linear DWS (src/sensing/dws.cpp, paper Eqs. dws-nonlin-eta/phi):
T_i built with scipy's (active, quaternion-based) Rotation instead of our passive matrices.
Passive T_a(x) = R_a(x)^T, so
  T_i = T_z(phib) [T_x(Th) T_y(H) T_z(Ph)]^T [T_y(eta) T_z(phib + phi)]^T
      = R_z(phib)^T . R_z(Ph) R_y(H) R_x(Th) . R_z(phib + phi) R_y(eta),
v = T_i e_x, eta_dws = -asin(v_z), phi_dws = atan2(v_y, v_x).
Prints the C++ table pasted into tests/sensing/test_dws.cpp.
Run: /usr/bin/python3 tests/sensing/golden_dws.py"""
import numpy as np
from scipy.spatial.transform import Rotation as R

rng = np.random.default_rng(20261213)
rows = []
for k in range(12):
    scale = [1e-6, 1e-3, 0.05, 0.3][k % 4]
    th, h, ph, eta, phi = scale * rng.uniform(-1.0, 1.0, 5)
    phib_half = (1 if k % 2 == 0 else -1) * 0.5 * (np.pi / 3 + 0.02 * rng.uniform(-1.0, 1.0))
    t_i = (R.from_euler('z', phib_half).inv() * R.from_euler('ZYX', [ph, h, th]) *
           R.from_euler('z', phib_half + phi) * R.from_euler('y', eta))
    v = t_i.apply([1.0, 0.0, 0.0])
    rows.append((th, h, ph, eta, phi, phib_half, -np.arcsin(v[2]), np.arctan2(v[1], v[0])))

print("// Theta, H, Phi, eta_i, phi_i, phi_b^+-, eta_dws, phi_dws (tests/sensing/golden_dws.py)")
print("const double golden[][8] = {")
for r in rows:
    print("    {" + ", ".join(f"{x:.17g}" for x in r) + "},")
print("};")

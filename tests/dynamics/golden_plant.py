#!/usr/bin/python3
"""Independent reference for the plant EOM (src/dynamics/spacecraft_dynamics.cpp): the same physics
written independently with numpy/scipy and integrated by scipy's DOP853 at rtol 1e-13.
Differences from the C++ code on purpose: rotation matrices from scipy's (active, quaternion)
Rotation; alpha' = solve(E, omega) instead of the closed-form inverse; the spacecraft attitude in
Euler's total-rate form I(w_dot - w x W + T_BO W_dot^O) + (w + W) x I(w + W) = t instead of the
paper's term-by-term Eq. (eom-sc-attitude). The orbital frame O turns about a fixed axis n with
|W| = a + b t, so W^O = (a + b t) n and W_dot^O = b n exactly.
Prints the C++ arrays pasted into tests/dynamics/test_golden_plant.cpp.
Run: /usr/bin/python3 tests/dynamics/golden_plant.py"""
import numpy as np
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation as R

m_sc, m_tm, K = 2000.0, 1.928, -1e-6
tilt = R.from_euler('ZYX', [-0.3, 0.2, 0.1]).as_matrix().T  # passive T(0.1, 0.2, -0.3)
I_sc = tilt.T @ np.diag([1800.0, 1900.0, 2600.0]) @ tilt
I_mo = np.diag([4.0, 6.0, 6.5])
rad, zoff = 0.6, 0.05
r_h = [np.array([rad * np.cos(s * np.pi / 6), rad * np.sin(s * np.pi / 6), zoff]) for s in (1, -1)]
phib = 1.05
half = [0.5 * phib, -0.5 * phib]
n = np.array([0.2, -0.3, 1.0]) / np.linalg.norm([0.2, -0.3, 1.0])
a_rate, b_rate = 1e-3, 2e-6

F = np.array([2e-3, -1e-3, 3e-3])        # thrust force, B
Tq = np.array([1e-3, -2e-3, 1.5e-3])     # thrust torque, B
Tm = [np.array([1e-4, -2e-4, 3e-4]), np.array([-1e-4, 1e-4, 2e-4])]  # MOSA torques, H_i
Fe = [np.array([1e-6, 2e-6, -1e-6]), np.array([-2e-6, 1e-6, 1e-6])]  # TM forces, H_i


def passive(alpha):  # T = T_x(th) T_y(h) T_z(ph) = (R_z R_y R_x)^T
    th, h, ph = alpha
    return R.from_euler('ZYX', [ph, h, th]).as_matrix().T


def e_matrix(alpha):
    th, h = alpha[0], alpha[1]
    return np.array([[1, 0, -np.sin(h)], [0, np.cos(th), np.cos(h) * np.sin(th)],
                     [0, -np.sin(th), np.cos(h) * np.cos(th)]])


def rhs(t, x):
    al, w, r, v = x[0:3], x[3:6], x[6:9], x[9:12]
    W_O = (a_rate + b_rate * t) * n
    Wd_O = b_rate * n
    T_bo = passive(al)
    W = T_bo @ W_O
    T_hb = [passive(x[12 + 6 * i:15 + 6 * i] + np.array([0, 0, half[i]])) for i in range(2)]
    f_tm_b = [T_hb[i].T @ Fe[i] for i in range(2)]
    F_sc = F - f_tm_b[0] - f_tm_b[1]
    wt = w + W
    w_dot = np.linalg.solve(I_sc, Tq - np.cross(wt, I_sc @ wt)) + np.cross(w, W) - T_bo @ Wd_O
    dx = np.zeros(36)
    dx[0:3] = np.linalg.solve(e_matrix(al), w)
    dx[3:6] = w_dot
    dx[6:9] = v
    dx[9:12] = T_bo.T @ F_sc / m_sc - 2 * np.cross(W_O, v) - np.cross(W_O, np.cross(W_O, r)) - np.cross(Wd_O, r)
    for i in range(2):
        am, wm = x[12 + 6 * i:15 + 6 * i], x[15 + 6 * i:18 + 6 * i]
        Iw = I_mo @ wm
        gyro = np.cross(wm, Iw) + np.cross(T_hb[i] @ w, Iw) + np.cross(T_hb[i] @ W, Iw)
        dx[12 + 6 * i:15 + 6 * i] = np.linalg.solve(e_matrix(am), wm)
        dx[15 + 6 * i:18 + 6 * i] = np.linalg.solve(I_mo, Tm[i] - gyro)
    wt_dot = w_dot - np.cross(w, W) + T_bo @ Wd_O
    for i in range(2):
        xi, vi = x[24 + 6 * i:27 + 6 * i], x[27 + 6 * i:30 + 6 * i]
        arm = r_h[i] + xi
        dx[24 + 6 * i:27 + 6 * i] = vi
        dx[27 + 6 * i:30 + 6 * i] = (f_tm_b[i] / m_tm - F_sc / m_sc - np.cross(wt_dot, arm)
                                     - np.cross(wt, np.cross(wt, arm)) - 2 * np.cross(wt, vi) - K * xi)
    return dx


x0 = np.zeros(36)
x0[0:6] = [0.1, -0.05, 0.2, 1e-3, -2e-3, 1.5e-3]
x0[6:12] = [0.01, -0.02, 0.005, 1e-4, 2e-4, -1e-4]
x0[12:18] = [0.02, -0.03, 0.05, 2e-3, -1e-3, 3e-3]
x0[18:24] = [-0.01, 0.04, -0.02, -1e-3, 2e-3, -2e-3]
x0[24:30] = [1e-3, -2e-3, 5e-4, 1e-4, -1e-4, 2e-4]
x0[30:36] = [-5e-4, 1e-3, -1e-3, -2e-4, 1e-4, 1e-4]
t_end = 20.0
sol = solve_ivp(rhs, (0.0, t_end), x0, method='DOP853', rtol=1e-13, atol=1e-20)
print(f"// DOP853, rtol 1e-13, state after {t_end} s (tests/dynamics/golden_plant.py)")
print("const double golden_x0[36] = {" + ", ".join(f"{v:.17g}" for v in x0) + "};")
print("const double golden_x1[36] = {" + ", ".join(f"{v:.17g}" for v in sol.y[:, -1]) + "};")

#!/usr/bin/python3
"""Why the Monte Carlo correlations of ĉ − c exceed (AᵀA)⁻¹, and what the pair phases can do.

  maneuver_correlation.py TASK.h5 [--campaign RESULTS.h5] [--noise NOISE.h5] [--none TASK_NONE.h5]

TASK.h5: one type-1 task saved with `ttlsim run --config campaigns/scenarios/maneuver-type1.toml
--set duration=6000 --save-timeseries --out TASK.h5`. RESULTS.h5: the type-1 campaign
(maneuver-type1.toml), whose correlation of ĉ − c over the seeds is the measured matrix. NOISE.h5:
a long saved task (e.g. 40000 s, maneuver.type = "none") for the residual's cross-spectra (default:
TASK.h5 itself). TASK_NONE.h5: TASK's seed without the maneuver, which isolates the maneuver part of
the DWS rates for the phase scan.

Rebuilds the 24 LS regressor columns from the saved DWS rates and delays (Methods: TTL; Rx_ij:
−(ν0/c)·α̇_ij in link ij, Tx_ji: −(ν0/c)·Ḋ_ij α̇_ji in link ij; second-generation X, Y, Z of
src/tdi/michelson.hpp with cubic-spline interpolated delays), band-passes them like the pipeline
(Butterworth 5, 15–70 mHz, zero phase over the window ± 750 s, App. B) and checks them against the
file: A·C must equal tdi − tdi_subtracted_true and (AᵀA)⁻¹Aᵀy the stored ĉ. The residual
n = tdi_subtracted_true (everything the regressors do not explain, including −A_noise·C) gives the
X, Y, Z cross-spectral matrix S(f) (Welch, 800 s Hann segments). Predictions of corr(ĉ − c), with
ĉ − c = (AᵀA)⁻¹Aᵀn:
  white      (AᵀA)⁻¹                          independent white residuals
  diagonal   (AᵀA)⁻¹ Aᵀ Σ_diag A (AᵀA)⁻¹       the measured PSDs of X, Y, Z, no cross-spectra
  full       (AᵀA)⁻¹ Aᵀ Σ A (AᵀA)⁻¹            the measured 3 × 3 cross-spectral matrix
with AᵀΣA = ∫ Â(f) S(f) Â(f)ᴴ df from the DFT of the zero-padded columns. Each prediction is
followed by the median and 95 % quantile of max |r| over the 276 pairs of a 100-seed sample drawn
from it: what a 100-seed campaign measures when that matrix is the truth.
Phase scan: the second member of every same-frequency pair of a phase (η32, φ31, φ23, φ32, η31, η23)
shifted by ψ (its maneuver part m rotated through the analytic signal, m cos ψ + H[m] sin ψ), all
pairs together and each pair separately (coordinate descent on the full-S max |r|).
"""
import argparse

import h5py
import numpy as np
from scipy import interpolate, signal

LINKS = ["12", "13", "23", "21", "31", "32"]
NAMES = [f"{s}{l}{a}" for s, a in (("Rx", "η"), ("Rx", "φ"), ("Tx", "η"), ("Tx", "φ")) for l in LINKS]
NU0, C = 2.816e14, 299792458.0
FS = 4.0
WINDOW = (2004.5, 3404.5)  # closedloop::maneuver_fit_window at the defaults, output time
MARGIN = 750.0
F1, F2, F3 = 26 / 600, 25 / 600, 44.7e-3
# Type 1 (Exp. 2): (channel, frequency, phase) — the second member of each same-frequency pair last.
TYPE1 = [("η12", F1, 1), ("η32", F1, 1), ("η21", F2, 1), ("φ31", F2, 1), ("φ13", F3, 1), ("φ23", F3, 1),
         ("φ12", F3, 2), ("φ32", F3, 2), ("φ21", F2, 2), ("η31", F2, 2), ("η13", F1, 2), ("η23", F1, 2)]


def distant(link):
    return link[::-1]


class Task:
    def __init__(self, path):
        f = h5py.File(path, "r")
        g = f["timeseries"]
        self.t0, self.n = g.attrs["t0"], int(g.attrs["size"])
        self.t = self.t0 + np.arange(self.n) / FS
        self.tau = {l: g["delay"][l][()] for l in LINKS}
        self.taud = {l: g["delay_rate"][l][()] for l in LINKS}
        self.rate = {("η", l): g["dws_eta_rate"][l][()] for l in LINKS}
        self.rate.update({("φ", l): g["dws_phi_rate"][l][()] for l in LINKS})
        self.tdi = {k: g["tdi"][k][()] for k in "XYZ"}
        self.res = {k: g["tdi_subtracted_true"][k][()] for k in "XYZ"}
        r = f["result"]
        self.c_true = r["c_true"][()]
        self.c_hat = r["estimators/ls/c_hat"][()]

    def delay(self, link, x):
        """Ḋ_ij x(t) = (1 − τ̇_ij) x(t − τ_ij), cubic-spline interpolation."""
        return (1.0 - self.taud[link]) * interpolate.CubicSpline(self.t, x)(self.t - self.tau[link])

    def chain(self, links, x):
        """Ḋ_{l0} Ḋ_{l1} … x (the rightmost applied first)."""
        for l in reversed(links):
            x = self.delay(l, x)
        return x

    def michelson(self, eta):
        """X, Y, Z of six link series (src/tdi/michelson.hpp, factorised form)."""
        out = []
        for p in range(3):
            perm = lambda l: "".join(str((int(c) - 1 + p) % 3 + 1) for c in l)
            e = lambda l: eta.get(perm(l), np.zeros(self.n))
            a1 = e("12") + self.delay(perm("12"), e("21"))
            a2 = e("13") + self.delay(perm("13"), e("31"))
            r1 = a1 + self.chain([perm("12"), perm("21")], a2)
            r2 = self.chain([perm("13"), perm("31")], a1) + a2
            x = self.chain([perm(l) for l in ("13", "31", "12", "21")], r1) - r1
            x -= self.chain([perm(l) for l in ("12", "21", "13", "31")], r2) - r2
            out.append(x)
        return out

    def columns_of(self, key, x):
        """The Rx and Tx columns (index → X, Y, Z) of the channel key = (angle, MOSA) with rate x."""
        ang, mosa = key
        k = 6 * "ηφ".index(ang) + LINKS.index(mosa)
        link = distant(mosa)
        return {k: self.michelson({mosa: -NU0 / C * x}),
                12 + k: self.michelson({link: -NU0 / C * self.delay(link, x)})}

    def columns(self, rate=None):
        rate = rate or self.rate
        cols = []
        for k in range(24):
            side, ang, mosa = k // 12, "ηφ"[(k // 6) % 2], LINKS[k % 6]
            if side == 0:
                link, x = mosa, rate[(ang, mosa)]
            else:
                link = distant(mosa)
                x = self.delay(link, rate[(ang, mosa)])
            cols.append(self.michelson({link: -NU0 / C * x}))
        return cols


def segment(task):
    t0, t1 = WINDOW
    fa, fb = np.searchsorted(task.t, t0 - MARGIN), np.searchsorted(task.t, t1 + MARGIN, "right")
    ka, kb = np.searchsorted(task.t, t0) - fa, np.searchsorted(task.t, t1, "right") - fa
    return fa, fb, ka, kb


SOS = signal.butter(5, [15e-3, 70e-3], "bandpass", fs=FS, output="sos")


def filtered(task, x):
    fa, fb, ka, kb = segment(task)
    return signal.sosfiltfilt(SOS, x[fa:fb])[ka:kb]


def stack(task, xyz):
    return np.concatenate([filtered(task, x) for x in xyz])


def normalise(m):
    s = 1.0 / np.sqrt(np.diag(m))
    return m * s[:, None] * s[None, :]


def cross_spectra(task):
    """Welch 3 × 3 cross-spectral matrix of the filtered residual X, Y, Z over [1500 s, end − 500 s]."""
    start = np.searchsorted(task.t, 1000.0)  # after the closed-loop start-up (filter.transient)
    keep = slice(int(500 * FS), task.n - start - int(500 * FS))  # without the filter's ringing
    r = [signal.sosfiltfilt(SOS, task.res[k][start:])[keep] for k in "XYZ"]
    nper = int(800 * FS)
    f, _ = signal.csd(r[0], r[0], fs=FS, nperseg=nper)
    S = np.zeros((len(f), 3, 3), complex)
    for i in range(3):
        for j in range(3):
            S[:, i, j] = signal.csd(r[i], r[j], fs=FS, nperseg=nper, window="hann")[1]
    return f, S


def weighted(A, nsamp, f, S, diagonal=False, inverse=False):
    """AᵀΣA = Re ∫₀^∞ Â(f) S(f) Â(f)ᴴ df for A stacked as X, Y, Z blocks of nsamp samples, Â the
    (dimensionless) DFT of a block and S one-sided; with inverse, AᵀΣ⁻¹A = (4/fs²) Re ∫ Â S⁻¹ Âᴴ df
    over the pass band (20–65 mHz, where the filtered residual's S is invertible and the columns have
    their power)."""
    nfft = 1 << int(np.ceil(np.log2(4 * nsamp)))
    blocks = [np.fft.rfft(A[i * nsamp:(i + 1) * nsamp], nfft, axis=0) for i in range(3)]
    fk = np.fft.rfftfreq(nfft, 1 / FS)
    Sk = np.empty((len(fk), 3, 3), complex)
    for i in range(3):
        for j in range(3):
            Sk[:, i, j] = np.interp(fk, f, S[:, i, j].real) + 1j * np.interp(fk, f, S[:, i, j].imag)
            if diagonal and i != j:
                Sk[:, i, j] = 0
    band = (fk > 0.02) & (fk < 0.065) if inverse else (fk > 5e-3) & (fk < 0.15)  # columns vanish outside
    fk, Sk, blocks = fk[band], Sk[band], [b[band] for b in blocks]
    if inverse:
        Sk = 4.0 / FS**2 * np.linalg.inv(Sk)
    df = 1.0 / (nfft / FS)
    M = np.zeros((A.shape[1], A.shape[1]), complex)
    for i in range(3):
        for j in range(3):
            # scipy.signal.csd(x_i, x_j) = conj(X̂_i)·X̂_j is the transform of R_ij(m) = E[x_i[k] x_j[k+m]],
            # so Σ_kl a[k] R_ij(l − k) b[l] = ∫ Â S_ij conj(B̂) df.
            M += np.einsum("fa,f,fb->ab", blocks[i], Sk[:, i, j], blocks[j].conj()) * df
    return M.real


def max_off(C):
    off = np.abs(C - np.diag(np.diag(C)))
    return off.max(), np.unravel_index(np.argmax(off), off.shape)


def sampled_max(C, seeds=100, trials=2000):
    """Median and 95 % quantile of max |r| of the sample correlation of `seeds` draws from N(0, C)."""
    rng = np.random.default_rng(20261213)
    L = np.linalg.cholesky(C)
    m = [max_off(np.corrcoef((L @ rng.standard_normal((24, seeds)))))[0] for _ in range(trials)]
    return np.median(m), np.quantile(m, 0.95)


def report(label, C, measured=None, sample=True):
    worst, (i, j) = max_off(C)
    line = f"{label:40s} max |r| {worst:.3f} ({NAMES[i]}–{NAMES[j]})"
    if sample:
        med, q95 = sampled_max(C)
        line += f"; 100 seeds: {med:.2f} [95 % {q95:.2f}]"
    if measured is not None:
        mask = ~np.eye(24, dtype=bool)
        d = C[mask] - measured[mask]
        line += f"; vs measured: rms diff {np.sqrt(np.mean(d ** 2)):.3f}, corr {np.corrcoef(C[mask], measured[mask])[0, 1]:.3f}"
    print(line)
    return C


def predictions(task, A, f, S, measured, tag):
    nsamp = A.shape[0] // 3
    G = A.T @ A
    Gi = np.linalg.inv(G)
    white = report(f"{tag} white (AᵀA)⁻¹", normalise(Gi), measured)
    diag = report(f"{tag} diagonal S", normalise(Gi @ weighted(A, nsamp, f, S, True) @ Gi), measured)
    cov = Gi @ weighted(A, nsamp, f, S) @ Gi
    full = report(f"{tag} full S (cross-spectra)", normalise(cov), measured)
    gls = np.linalg.inv(weighted(A, nsamp, f, S, inverse=True))
    report(f"{tag} noise-weighted LS (AᵀΣ⁻¹A)⁻¹", normalise(gls), measured)
    print(f"{tag} predicted RMS of ĉ − c: LS {np.sqrt(np.mean(np.diag(cov))) * 1e6:.3f} µm/rad,"
          f" noise-weighted LS {np.sqrt(np.mean(np.diag(gls))) * 1e6:.3f} µm/rad")
    return white, diag, full


def pair_table(measured, preds, k=8):
    """The k largest measured pairs beside each prediction."""
    iu = np.tril_indices(24, -1)
    order = np.argsort(-np.abs(measured[iu]))[:k]
    print("pair            measured  " + "  ".join(f"{n:>8s}" for n in preds))
    for o in order:
        i, j = iu[0][o], iu[1][o]
        print(f"{NAMES[i] + '–' + NAMES[j]:14s}  {measured[i, j]:+8.3f}  " + "  ".join(f"{p[i, j]:+8.3f}" for p in preds.values()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("task", help="saved type-1 task (--save-timeseries)")
    ap.add_argument("--campaign", help="type-1 campaign results (measured correlation)")
    ap.add_argument("--noise", help="saved task whose tdi_subtracted_true gives S(f) (default: TASK)")
    ap.add_argument("--none", help="the same seed as TASK without maneuver: scan the pair phase")
    args = ap.parse_args()
    task = Task(args.task)
    cols = task.columns()
    A = np.column_stack([stack(task, c) for c in cols])
    y = stack(task, [task.tdi[k] for k in "XYZ"])
    ttl = stack(task, [task.tdi[k] - task.res[k] for k in "XYZ"])
    print(f"regressors: |A·C − (tdi − tdi_subtracted_true)| / |…| = {np.linalg.norm(A @ task.c_true - ttl) / np.linalg.norm(ttl):.2e}")
    c_hat = np.linalg.solve(A.T @ A, A.T @ y)
    print(f"ĉ: max |ĉ_py − ĉ_file| / |ĉ_file − c| = {np.max(np.abs(c_hat - task.c_hat)) / np.max(np.abs(task.c_hat - task.c_true)):.2e}")
    f, S = cross_spectra(Task(args.noise) if args.noise else task)
    for fr in (F2, F1, F3):
        k = np.argmin(np.abs(f - fr))
        s = S[k]
        coh = lambda i, j: s[i, j] / np.sqrt(s[i, i].real * s[j, j].real)
        print(f"residual at {fr * 1e3:.2f} mHz: ASD X,Y,Z {np.sqrt(s[0, 0].real):.3e} {np.sqrt(s[1, 1].real):.3e} "
              f"{np.sqrt(s[2, 2].real):.3e} Hz/√Hz; coherence XY {coh(0, 1):.3f}, YZ {coh(1, 2):.3f}, ZX {coh(2, 0):.3f}")
    measured = None
    if args.campaign:
        with h5py.File(args.campaign, "r") as r:
            t = r["tasks"]
            ok = t["status"][()] == 1
            err = t["estimators/ls/c_hat"][()][ok] - t["c_true"][()][ok]
        measured = report(f"measured, {len(err)} seeds", np.corrcoef(err.T), sample=False)
    white, diag, full = predictions(task, A, f, S, measured, "type 1:")
    if measured is not None:
        pair_table(measured, {"white": white, "diag S": diag, "full S": full})
    if args.none:
        phase_scan(task, Task(args.none), f, S)


def maneuver_part(task, none):
    return {k: task.rate[k] - none.rate[k] for k in task.rate}


def phase_scan(task, none, f, S):
    parts = maneuver_part(task, none)
    second = [TYPE1[i][0] for i in range(1, 12, 2)]
    print("second member of each same-frequency pair shifted by ψ:", ", ".join(second))
    base = np.column_stack([stack(task, c) for c in task.columns()])
    # Columns are linear in the rates: A(ψ) = A(0) + Σ_p (cos ψ_p − 1)·A_m,p + sin ψ_p·A_h,p, with
    # A_m, A_h the Rx and Tx columns of the maneuver part m of pair p's second member and of H[m].
    parts_m, parts_h = [], []
    for ch in second:
        key = (ch[0], ch[1:])
        m = parts[key]
        for x, out in ((m, parts_m), (np.imag(signal.hilbert(m)), parts_h)):
            out.append({k: stack(task, c) for k, c in task.columns_of(key, x).items()})

    def matrix(psi):
        A = base.copy()
        for p, ang in enumerate(psi):
            for k in parts_m[p]:
                A[:, k] += (np.cos(ang) - 1.0) * parts_m[p][k] + np.sin(ang) * parts_h[p][k]
        return A

    def full_max(psi):
        A = matrix(psi)
        Gi = np.linalg.inv(A.T @ A)
        return max_off(normalise(Gi @ weighted(A, A.shape[0] // 3, f, S) @ Gi))[0]

    grid = np.radians(np.arange(0, 180, 15))
    for deg in range(0, 180, 15):
        predictions(task, matrix([np.radians(deg)] * 6), f, S, None, f"ψ = {deg:3d}° (all pairs):")
    # Each pair's phase separately (coordinate descent on the full-S max |r|, three sweeps).
    psi = [0.0] * 6
    for _ in range(3):
        for p in range(6):
            trial = [full_max(psi[:p] + [g] + psi[p + 1:]) for g in grid]
            psi[p] = grid[int(np.argmin(trial))]
    print("best per-pair phases (full S):", ", ".join(f"{c} {np.degrees(a):.0f}°" for c, a in zip(second, psi)))
    predictions(task, matrix(psi), f, S, None, "per-pair optimum:")


if __name__ == "__main__":
    main()

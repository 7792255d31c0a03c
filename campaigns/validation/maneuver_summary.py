#!/usr/bin/python3
"""Maneuver validation numbers from the maneuver campaigns (campaigns/validation/maneuver-*.toml).

Reads a results file (results-schema/ v1) with h5py and prints each quantity beside its target:

  maneuver_summary.py type1     RESULTS.h5   relative RMS; correlation of ĉ − c over the seeds
  maneuver_summary.py duration  RESULTS.h5   RMS against phase duration T (log-log slope)
  maneuver_summary.py amplitude RESULTS.h5 [MORE.h5 …]   RMS against amplitude, with and without TM
                                             coupling (the files' amplitude rows merged)
  maneuver_summary.py variants  RESULTS.h5 TYPE1.h5   type 2, π/3 against type 1; no maneuver

Errors of means are the standard error over the seeds (std/√n); a slope's error is that of the
weighted least-squares fit of log RMS on log x with the standard errors of log(mean RMS). Uses the
LS estimator. Run with /usr/bin/python3 (Debian numpy + h5py).
"""
import sys

import h5py
import numpy as np

# The paper's 24-vector order: Rx η, Rx φ, Tx η, Tx φ × links 12, 13, 23, 21, 31, 32.
LINKS = ["12", "13", "23", "21", "31", "32"]
NAMES = [f"{side}{l}{ang}" for side, ang in (("Rx", "η"), ("Rx", "φ"), ("Tx", "η"), ("Tx", "φ")) for l in LINKS]
PAIRS = [("Rx12φ", "Rx13φ"), ("Rx12φ", "Tx12φ")]
TARGET_RMS = 0.1e-3  # m/rad


def load(path, estimator="ls"):
    f = h5py.File(path, "r")
    scen = []
    for c in f["scenarios/canonical"][()]:
        kv = {}
        for line in c.decode().splitlines():
            k, _, v = line.partition("=")
            kv[k] = v
        scen.append(kv)
    t = f["tasks"]
    e = t["estimators"][estimator]
    d = {
        "scenario": t["scenario"][()],
        "status": t["status"][()],
        "c_true": t["c_true"][()],
        "c_hat": e["c_hat"][()],
        "rms": e["rms"][()],
        "rms_rel": e["rms_rel"][()],
        "rms_eta": e["rms_eta"][()],
        "rms_phi": e["rms_phi"][()],
    }
    return f, scen, d


def num(v):
    return float(v)


def rows(d, s):
    return (d["scenario"] == s) & (d["status"] == 1)


def mean_sem(x):
    x = np.asarray(x, float)
    n = len(x)
    return x.mean(), (x.std(ddof=1) / np.sqrt(n) if n > 1 else np.nan), n


def error_correlation(d, sel):
    err = d["c_hat"][sel] - d["c_true"][sel]
    return np.corrcoef(err, rowvar=False)


def max_offdiag(r):
    a = np.abs(r.copy())
    np.fill_diagonal(a, 0.0)
    i, j = np.unravel_index(np.nanargmax(a), a.shape)
    return a[i, j], NAMES[i], NAMES[j]


def slope(x, m, se):
    """Weighted LS slope of log m on log x; σ(log m) = se/m."""
    lx, ly, w = np.log(x), np.log(m), (np.asarray(m) / np.asarray(se)) ** 2
    A = np.vstack([lx, np.ones_like(lx)]).T
    W = np.diag(w)
    cov = np.linalg.inv(A.T @ W @ A)
    p = cov @ A.T @ W @ ly
    return p[0], np.sqrt(cov[0, 0])


def check(ok):
    return "MET" if ok else "NOT MET"


def null_max_r(n, draws=2000):
    """Median and 95th percentile of the largest off-diagonal |r| among 24 independent Gaussian
    components estimated from n samples: what sampling alone gives (fixed generator seed)."""
    rng = np.random.default_rng(20261207)
    out = np.empty(draws)
    iu = np.triu_indices(24, 1)
    for k in range(draws):
        out[k] = np.abs(np.corrcoef(rng.standard_normal((n, 24)), rowvar=False)[iu]).max()
    return np.median(out), np.quantile(out, 0.95)


def report_correlation(d, sel, label, bound_all=0.45, bound_pairs=0.3, targets=True):
    r = error_correlation(d, sel)
    n = int(sel.sum())
    m, a, b = max_offdiag(r)
    # Pure sampling scatter: each r of uncorrelated errors has σ ≈ 1/√n; the max over 276 pairs
    # of such noise is ≈ 3/√n.
    null = null_max_r(n)
    print(f"  {label}: correlation of ĉ − c over {n} seeds: max |r| = {m:.3f} ({a}–{b})"
          + (f" [target ≤ {bound_all}: {check(m <= bound_all)}]" if targets else "")
          + f"; sampling σ(r) ≈ {1 / np.sqrt(n):.3f};"
          f" max |r| of {n} draws of 24 independent errors: median {null[0]:.3f}, 95 % {null[1]:.3f}")
    a_ = np.abs(r.copy())
    np.fill_diagonal(a_, 0.0)
    top = np.dstack(np.unravel_index(np.argsort(-a_, axis=None), a_.shape))[0][:10:2]
    print("    largest: " + ", ".join(f"{NAMES[i]}–{NAMES[j]} {r[i, j]:+.3f}" for i, j in top))
    for p, q in PAIRS:
        v = r[NAMES.index(p), NAMES.index(q)]
        print(f"    r({p}, {q}) = {v:+.3f}"
              + (f" [target |r| ≤ {bound_pairs}: {check(abs(v) <= bound_pairs)}]" if targets else ""))
    return r


def type1(path):
    f, scen, d = load(path)
    sel = rows(d, 0)
    m, se, n = mean_sem(d["rms_rel"][sel])
    ma, sea, _ = mean_sem(d["rms"][sel])
    print(f"{path}: type 1, equal {num(scen[0]['ttl.level']) * 1e3:g} mm/rad, "
          f"{num(scen[0]['duration']):g} s, {n} seeds")
    print(f"  relative RMS = {100 * m:.4f} ± {100 * se:.4f} % (seed std {100 * se * np.sqrt(n):.4f} %)"
          f" [target ≤ 0.3 %: {check(m <= 3e-3)}; paper ≈ 0.1 %]")
    print(f"  RMS = {ma * 1e6:.3f} ± {sea * 1e6:.3f} µm/rad; RMS_η = {np.mean(d['rms_eta'][sel]) * 1e6:.3f},"
          f" RMS_φ = {np.mean(d['rms_phi'][sel]) * 1e6:.3f} µm/rad")
    report_correlation(d, sel, "type 1")


def by_key(scen, d, key, extra=None):
    out = {}
    for s, kv in enumerate(scen):
        if extra and any(kv.get(k) != v for k, v in extra.items()):
            continue
        sel = rows(d, s)
        if sel.sum() == 0:
            continue
        out[num(kv[key])] = mean_sem(d["rms"][sel])
    return dict(sorted(out.items()))


def duration(path):
    f, scen, d = load(path)
    t = by_key(scen, d, "maneuver.phase_duration")
    print(f"{path}: type 1 against phase duration T ({num(scen[0]['duration']):g} s runs)")
    for T, (m, se, n) in t.items():
        print(f"  T = {T:6.0f} s: RMS = {m * 1e6:7.3f} ± {se * 1e6:.3f} µm/rad ({n} seeds)"
              f" [< 0.1 mm/rad: {check(m < TARGET_RMS)}]")
    xs = [T for T in t if 600 <= T <= 2400]
    s, ss = slope(xs, [t[T][0] for T in xs], [t[T][1] for T in xs])
    print(f"  log-log slope over T = {xs[0]:g}–{xs[-1]:g} s: {s:+.3f} ± {ss:.3f}"
          f" [target −0.5 ± 0.15: {check(abs(s + 0.5) <= 0.15)}]")


def amplitude(*paths):
    loaded = [load(p) for p in paths]
    groups = sorted({(kv["dynamics.tm_coupling"], kv["maneuver.ramp"]) for _, scen, _ in loaded for kv in scen},
                    key=lambda g: (g[0] != "true", num(g[1]) != 30.0, num(g[1])))
    for coupling, ramp in groups:
        a = {}
        for f, scen, d in loaded:
            a.update(by_key(scen, d, "maneuver.amplitude", {"dynamics.tm_coupling": coupling, "maneuver.ramp": ramp}))
        if not a:
            continue
        a = dict(sorted(a.items()))
        print(f"{' + '.join(paths)}: type 1 against amplitude, dynamics.tm_coupling = {coupling},"
              f" ramp {num(ramp):g} s")
        # one-seed (noise-free) rows have no scatter: weight them by 1 % of the value
        err = {A: a[A][1] if np.isfinite(a[A][1]) else 0.01 * a[A][0] for A in a}
        ref = a.get(1.0, (np.nan,))[0]
        for A, (m, se, n) in a.items():
            print(f"  A = {A:5.2f}×: RMS = {m * 1e6:9.3f} ± {se * 1e6:7.3f} µm/rad ({n} seeds);"
                  f" RMS·A / RMS(1×) = {m * A / ref:6.3f}")
        xs = [A for A in a if 0.05 <= A <= 0.5]
        if len(xs) >= 3:
            s, ss = slope(xs, [a[A][0] for A in xs], [a[A][1] for A in xs])
            print(f"  log-log slope over {xs[0]:g}–{xs[-1]:g}×: {s:+.3f} ± {ss:.3f}"
                  f" [target −1 ± 0.2: {check(abs(s + 1) <= 0.2)}]")
        hi = [A for A in a if A >= 1]
        if len(hi) >= 3:
            s, ss = slope(hi, [a[A][0] for A in hi], [err[A] for A in hi])
            print(f"  log-log slope over {hi[0]:g}–{hi[-1]:g}×: {s:+.3f} ± {ss:.3f} (a rise would be > 0)")
        amps = np.array(list(a))
        rms = np.array([a[A][0] for A in amps])
        below = np.where(rms < TARGET_RMS)[0]
        if len(below) and below[0] > 0:
            k = below[0]
            la = np.interp(np.log(TARGET_RMS), np.log(rms[[k, k - 1]]), np.log(amps[[k, k - 1]]))
            print(f"  0.1 mm/rad crossed at A = {np.exp(la):.4f}×, a {1 / np.exp(la):.1f}× reduction"
                  f" [target 10–40×: {check(10 <= 1 / np.exp(la) <= 40)}; paper ~20×]")
        hi = [A for A in a if A > 1]
        if hi:
            best = min(a, key=lambda A: a[A][0])
            print(f"  minimum RMS at A = {best:g}× ({a[best][0] * 1e6:.3f} µm/rad); above 1×: "
                  + ", ".join(f"{A:g}× → {a[A][0] / ref:.3f}·RMS(1×)" for A in hi))
            up = [A for A in a if A >= best]
            if len(up) >= 2:
                s, ss = slope(up, [a[A][0] for A in up], [err[A] for A in up])
                print(f"  log-log slope above the minimum ({up[0]:g}–{up[-1]:g}×): {s:+.3f} ± {ss:.3f}")


def variants(path, type1_path):
    f, scen, d = load(path)
    print(f"{path}: maneuver variants ({num(scen[0]['duration']):g} s runs), type 1 from {type1_path}")
    _, _, d1 = load(type1_path)
    sel1 = rows(d1, 0)
    m1, se1, n1 = mean_sem(d1["rms"][sel1])
    res = [("type1", m1, se1, n1)]
    print(f"  {'type1':14s}: RMS = {m1 * 1e6:9.3f} ± {se1 * 1e6:.3f} µm/rad ({n1} seeds); RMS_η "
          f"{np.mean(d1['rms_eta'][sel1]) * 1e6:.3f}, RMS_φ {np.mean(d1['rms_phi'][sel1]) * 1e6:.3f} µm/rad")
    for s, kv in enumerate(scen):
        sel = rows(d, s)
        label = kv["maneuver.type"] + (" π/3" if kv["ttl.breathing_pi3"] == "true" else "") + (
            " random" if kv["ttl.mode"] == '"random"' else "")
        label = label.replace('"', "")
        m, se, n = mean_sem(d["rms"][sel])
        mr, ser, _ = mean_sem(d["rms_rel"][sel])
        res.append((label, m, se, n))
        print(f"  {label:14s}: RMS = {m * 1e6:9.3f} ± {se * 1e6:.3f} µm/rad, relative {100 * mr:.4f} ± "
              f"{100 * ser:.4f} % ({n} seeds); RMS_η {np.mean(d['rms_eta'][sel]) * 1e6:.3f}, "
              f"RMS_φ {np.mean(d['rms_phi'][sel]) * 1e6:.3f} µm/rad")
        if label.startswith("none"):
            report_correlation(d, sel, "no maneuver", targets=False)
    base = next(r for r in res if r[0] == "type1")
    for label, m, se, n in res:
        if label == "type1":
            continue
        q = m / base[1]
        dq = q * np.hypot(se / m, base[2] / base[1])
        print(f"  {label} / type1 = {q:.3f} ± {dq:.3f}")


if __name__ == "__main__":
    modes = {"type1": (type1, 1), "duration": (duration, 1), "amplitude": (amplitude, -1), "variants": (variants, 2)}
    n_files = modes.get(sys.argv[1], (None, 0))[1] if len(sys.argv) > 1 else 0
    if len(sys.argv) < 3 or sys.argv[1] not in modes or (n_files > 0 and len(sys.argv) != 2 + n_files):
        sys.exit(__doc__)
    modes[sys.argv[1]][0](*sys.argv[2:])

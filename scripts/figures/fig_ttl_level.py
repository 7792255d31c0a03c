"""TTL-level and DWS-noise dependence: ttl-level-dependence (with the App. C bias prediction),
ttl-dws-dependence."""
import numpy as np

from common import DWS_NOMINAL, Figure, Missing, dws_label, find, plt
from results import use

CAMPAIGN_LEVEL = "campaigns/paper/ttl-level.toml"
CAMPAIGN_DWS = "campaigns/paper/dws-dependence.toml"
K_PAPER = {"eta3": 0.0378, "phi3": 0.0122}  # Eq. bias-coeff3-explicit (nominal DWS noise)


def bias_rms_rel(kh3, kp3):
    """RMS of the LS bias relative to C_eq for equal coefficients: √(8(K_η3² + K_φ3²)) (App. C)."""
    return np.sqrt(8 * (kh3**2 + kp3**2))


def sweep(results, key, est, **keys):
    """Points (x, Results, scenario) of one estimator along `key`, sorted by x, all from the one file
    with the most distinct x values (mixing campaigns would mix seeds, durations and estimators)."""
    per_file = {}
    for r, i in find(results, **keys):
        if r.has_estimator(i, est):
            per_file.setdefault(r.path, {}).setdefault(float(r.scenarios[i][key]), (r, i))
    if not per_file:
        return []
    best = max(per_file.values(), key=len)
    return [(x,) + use(*best[x]) for x in sorted(best)]


def _stat(r, i, est, q):
    v = r.task(f"estimators/{est}/{q}")[r.rows(i)]
    v = v[np.isfinite(v)]
    return v.mean(), (v.std(ddof=1) if len(v) > 1 else 0.0)


def level_dependence(results):
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    for a, n in zip(ax[0], (DWS_NOMINAL, DWS_NOMINAL / 2)):
        pts = sweep(results, "ttl.level", "ls", dws_noise=n, ttl__mode="equal", maneuver__type="none")
        pts = [p for p in pts if p[0] > 0]
        if len(pts) < 2:
            raise Missing(f"a ttl.level sweep (≥ 2 levels > 0, equal mode, LS) at dws_noise = {n:g}")
        x = np.array([p[0] for p in pts])
        for q, lab in (("rms", "total"), ("rms_eta", "η"), ("rms_phi", "φ")):
            m, s = np.array([_stat(r, i, "ls", q) for _, r, i in pts]).T
            a.errorbar(x * 1e3, m / x, yerr=s / x, fmt="o-", capsize=3, label=f"LS {lab}")
        k = np.array([np.nanmean(r.task("bias_k")[r.rows(i)], axis=0) for _, r, i in pts]).mean(axis=0)
        a.axhline(bias_rms_rel(k[2], k[6]), color="C0", alpha=0.5, ls="--",
                  label=f"bias prediction √(8(K_η3²+K_φ3²)) = {bias_rms_rel(k[2], k[6]):.3f} (ours)")
        a.axhline(np.sqrt(8) * abs(k[2]), color="C1", alpha=0.5, ls="--", label="bias η part")
        a.axhline(np.sqrt(8) * abs(k[6]), color="C2", alpha=0.5, ls="--", label="bias φ part")
        if n == DWS_NOMINAL:
            a.axhline(bias_rms_rel(K_PAPER["eta3"], K_PAPER["phi3"]), color="k", ls=":", label="paper bias prediction (0.112)")
        a.set_title(dws_label(n), fontsize=9)
    a = ax[1, 0]
    for est in ("ls", "tikhonov-optimal", "tikhonov-heuristic"):
        good = [p for p in sweep(results, "ttl.level", est, dws_noise=DWS_NOMINAL, ttl__mode="equal",
                                 maneuver__type="none") if p[0] > 0]
        if len(good) < 2:
            raise Missing(f"estimator '{est}' along the ttl.level sweep at nominal DWS noise")
        xe = np.array([g[0] for g in good])
        m, s = np.array([_stat(r, i, est, "rms") for _, r, i in good]).T
        a.errorbar(xe * 1e3, m / xe, yerr=s / xe, fmt="o-", capsize=3, label=est)
    a.set_title(f"estimators, {dws_label(DWS_NOMINAL)}", fontsize=9)
    for a in (ax[0, 0], ax[0, 1], ax[1, 0]):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlabel("equal TTL coefficient level C_eq [mm/rad]")
        a.set_ylabel("mean RMS(Ĉ − C) / C_eq")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=7)
    ax[1, 1].axis("off")
    seeds = len(pts[0][1].rows(pts[0][2]))
    fig.suptitle(f"TTL level dependence ({seeds} seeds per point, error bars: std)")
    fig.tight_layout()
    return fig


def dws_dependence(results):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for a, est in zip(ax, ("ls", "tikhonov-heuristic")):
        pts = sweep(results, "dws_noise", est, ttl__mode="equal", ttl__level=23e-3, maneuver__type="none")
        if len(pts) < 2:
            raise Missing(f"a dws_noise sweep (≥ 2 values, equal 23 mm/rad, estimator '{est}')")
        x = np.array([p[0] for p in pts])
        for q, lab in (("rms", "total"), ("rms_eta", "η"), ("rms_phi", "φ")):
            m, s = np.array([_stat(r, i, est, q) for _, r, i in pts]).T
            a.errorbar(x * 1e9, m * 1e3, yerr=s * 1e3, fmt="o-", capsize=3, label=lab)
        a.set_yscale("log")
        a.set_xlabel("DWS readout noise [nrad/√Hz]")
        a.set_title(est, fontsize=9)
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_ylabel("mean RMS(Ĉ − C) [mm/rad]")
    fig.suptitle("DWS noise dependence, equal TTL coefficients 23 mm/rad")
    return fig


FIGURES = [
    Figure("ttl-level-dependence", CAMPAIGN_LEVEL, level_dependence, "fig:ttl-level-dependence"),
    Figure("ttl-dws-dependence", CAMPAIGN_DWS, dws_dependence, "fig:ttl-dws-dependence"),
]

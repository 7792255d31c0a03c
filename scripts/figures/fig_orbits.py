"""App. G, Fig. long-term-changes: breathing half-angle φ_b⁺ = φ_b/2 of the ESA trailing and the
Keplerian orbits over a year, and the components of the orbital-frame angular velocity ω_O/J, from
an orbit export of `ttlsim orbits` (results-schema/README.md, "Orbit export")."""
import numpy as np

from common import Figure, Missing, plt
from results import orbits, use

COMMAND = "ttlsim orbits --orbits esa-trailing --orbits keplerian --duration 3.15e7 --step 86400 --out orbits.h5"
YEAR = 3.15581e7  # s, sidereal year
DAY = 86400.0
STYLE = {"esa-trailing": "-", "keplerian": ":"}
LABEL = {"esa-trailing": "ESA trailing", "keplerian": "Kepler"}


def long_term(results):
    exports = orbits(results)
    kinds = {k: o for o in exports for k in o.kinds}
    if "esa-trailing" not in kinds:
        raise Missing("an orbit export with the ESA trailing orbits (breathing angle, ω_O/J over a year)")
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for kind in ("esa-trailing", "keplerian"):
        if kind not in kinds:
            continue
        use(kinds[kind], kind)
        for i, c in zip((1, 2, 3), ("C0", "C1", "C2")):
            t, phi, _ = kinds[kind].series(kind, "breathing_angle", i)
            ax[0].plot(t / DAY, np.degrees(phi / 2), STYLE[kind], color=c, lw=1.2, label=f"{LABEL[kind]}, SC {i}")
    ax[0].axhline(30.0, color="k", lw=0.8, ls="--", label="π/6 (equilateral)")
    ax[0].set_xlabel("time since 2036-12-09 [days]")
    ax[0].set_ylabel("breathing half-angle φ_b⁺ [deg]")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].grid(True, alpha=0.3)
    omega = 2 * np.pi / YEAR
    o = kinds["esa-trailing"]
    t, w, _ = o.series("esa-trailing", "omega_O", 1)
    for k, name in enumerate(("x (arm bisector)", "y", "z (constellation normal)")):
        ax[1].plot(t / DAY, w[:, k] * 1e9, lw=1.2, label=f"ω_O/J,{name[0]} — {name}")
    ax[1].plot(t / DAY, np.linalg.norm(w, axis=1) * 1e9, "k", lw=1.2, label="|ω_O/J|")
    for level, lab in ((omega, "2π/yr"), (omega / 2, "Ω cos 60°"), (omega * np.sqrt(3) / 2, "Ω sin 60°"),
                       (-omega * np.sqrt(3) / 2, "−Ω sin 60°")):
        ax[1].axhline(level * 1e9, color="grey", lw=0.8, ls="--")
        ax[1].annotate(lab, (t[-1] / DAY, level * 1e9), fontsize=7, ha="right", va="bottom", color="grey")
    if "keplerian" in kinds:
        tk, wk, _ = kinds["keplerian"].series("keplerian", "omega_O", 1)
        ax[1].plot(tk / DAY, np.linalg.norm(wk, axis=1) * 1e9, "k:", lw=1.0, label="|ω_O/J|, Kepler")
    ax[1].set_xlabel("time since 2036-12-09 [days]")
    ax[1].set_ylabel("ω_O/J of SC 1, O-frame components [nrad/s]")
    ax[1].legend(fontsize=7)
    ax[1].grid(True, alpha=0.3)
    fig.suptitle("Long-term variation over one year (App. G): breathing angle and orbital angular velocity")
    return fig


FIGURES = [Figure("long-term-changes", COMMAND, long_term, "fig:long-term-changes")]

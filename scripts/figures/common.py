"""Shared pieces of the figure modules: the figure registry entry, the missing-data error,
reference curves of the paper, saving."""
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from results import NU0, find, first  # noqa: E402,F401

C_LIGHT = 299792458.0
L_ARM = 2.5e9  # m
DWS_NOMINAL = 0.2e-9  # rad/√Hz (App. A)
TTL_BAND = (8e-3, 200e-3)  # Hz: where TTL shows in TDI-X (Results)
# Hz: passband edge of the ADC anti-aliasing filter (Kaiser 240 dB, pass 1.1 Hz, stop 2.9 Hz at 16 Hz,
# instrument/beatnote_simulator.cpp). Laser noise between 2 and 2.9 Hz aliases into 1.1-2 Hz at 4 Hz,
# where TDI cannot cancel it (the delays act on the aliased frequency): TDI-X is not valid there.
ADC_PASSBAND = 1.1


class Missing(Exception):
    """The results given do not contain the data a figure needs (message: what is missing)."""


class Figure:
    """One paper figure: `build(results)` returns a matplotlib figure or raises Missing.
    `campaign` is the campaign file (relative to the repository) that produces its data."""

    def __init__(self, name, campaign, build, label):
        self.name, self.campaign, self.build, self.label = name, campaign, build, label


def need(hit, what):
    if hit is None:
        raise Missing(what)
    return hit


def requirement_x2(f):
    """Fractional-frequency ASD of second-generation TDI-X from the requirement levels of
    Eqs. req-tm-displacement and req-tm-acc (13.5 pm/√Hz, 2.7 fm/s²/√Hz), with the analytic TDI
    response of Babak et al. 2021: S_X2 = 64 sin²x sin²2x [S_oms + (3 + cos 2x) S_acc]."""
    s_oms = (2 * np.pi * f * 13.5e-12 / C_LIGHT) ** 2 * (1 + (2e-3 / f) ** 4)
    s_acc = (2.7e-15 / (2 * np.pi * f * C_LIGHT)) ** 2 * (1 + (0.4e-3 / f) ** 2) * (1 + (f / 8e-3) ** 4)
    x = 2 * np.pi * f * L_ARM / C_LIGHT
    return np.sqrt(64 * np.sin(x) ** 2 * np.sin(2 * x) ** 2 * (s_oms + (3 + np.cos(2 * x)) * s_acc))


def colored_sc_jitter_reference(f):
    """Colored SC jitter reference of Eq. ref_col_sc_jitter [rad/√Hz]."""
    def res(f0):
        return f0**2 / np.sqrt(0.7**2 * (f**2 - f0**2) ** 2 + f0**2 * f**2)

    return 0.7**2 * 40e-15 * (1 + f**2 / 20e-6**2) / (1 + f**2 / 8.0**2) * res(10e-3) * res(50e-3)


def positive(f, asd):
    m = f > 0
    return f[m], asd[m]


def save(fig, out_dir, name):
    paths = []
    for ext in ("png", "pdf"):
        p = out_dir / f"{name}.{ext}"
        fig.savefig(p, dpi=130, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def dws_label(v):
    return f"DWS noise {v * 1e9:g} nrad/√Hz"

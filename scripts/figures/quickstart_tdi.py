#!/usr/bin/python3
"""Quickstart figure: ASD of TDI-X from `ttlsim psd` against the analytic second-generation
Michelson noise (Babak et al. 2021, PHYSICS_NOTES) for the App. A OMS and test-mass levels.

Usage: quickstart_tdi.py ASD.csv --out FIG.png [--params params/lisa.toml]
Prints a summary table (simulated/analytic at a few frequencies) on stdout.
"""
import argparse
import sys
import tomllib  # Python 3.11

import numpy as np

C = 299792458.0
NU0 = 2.816e14


def oms_frequency_psd(f, x_asd, knee=2e-3):
    """Displacement noise x·√(1+(knee/f)⁴) [m/√Hz] as a frequency PSD [Hz²/Hz]."""
    return (2 * np.pi * f * NU0 * x_asd / C) ** 2 * (1 + (knee / f) ** 4)


def test_mass_frequency_psd(f, acc_asd, knee=0.4e-3, brk=8e-3):
    """Test-mass acceleration (App. A) as single-pass Doppler ν0·v/c [Hz²/Hz]."""
    s_acc = acc_asd**2 * (1 + (knee / f) ** 2) * (1 + (f / brk) ** 4)
    return s_acc / (2 * np.pi * f) ** 2 * (NU0 / C) ** 2


def x2_psd(f, s_oms, s_acc, L=2.5e9):
    wl = 2 * np.pi * f * L / C
    return 64 * np.sin(wl) ** 2 * np.sin(2 * wl) ** 2 * (s_oms + (3 + np.cos(2 * wl)) * s_acc)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("asd_csv")
    ap.add_argument("--out", required=True)
    ap.add_argument("--params", default="params/lisa.toml")
    a = ap.parse_args()
    data = np.loadtxt(a.asd_csv, delimiter=",", skiprows=1)
    # Skip DC and the first bins: they sit inside the Nuttall4 main lobe (±4 bins) of the mean/trend.
    f, asd = data[4:, 0], data[4:, 1]
    with open(a.params, "rb") as fh:
        noise = tomllib.load(fh)["noise"]["instrument"]
    # ISI OMS dominates the single-link OMS of X; RFI/TMI OMS enter ξ with ½ weights twice.
    s_oms = oms_frequency_psd(f, noise["oms_isi"]) + 0.5 * (
        oms_frequency_psd(f, noise["oms_rfi"]) + oms_frequency_psd(f, noise["oms_tmi"]))
    s_acc = test_mass_frequency_psd(f, noise["testmass"])
    model = np.sqrt(x2_psd(f, s_oms, s_acc))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.loglog(f, asd / NU0, lw=0.8, label="ttlsim: instrument noises → ADC → TDI-X (2nd generation)")
    ax.loglog(f, model / NU0, "k--", lw=1, label="analytic TDI-2 X noise (ISI OMS + ½(RFI+TMI) OMS + test mass)")
    ax.axvspan(15e-3, 70e-3, color="0.9", zorder=0, label="TTL fit band 15–70 mHz")
    ax.set_xlim(1e-4, 1.0)  # the ADC passes up to 1.1 Hz
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("ASD of TDI-X [1/√Hz] (fractional frequency)")
    ax.set_title("ttlsim quickstart: TDI-X noise, Keplerian orbits")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)

    print(f"{'f [mHz]':>8} {'ASD_X/nu0 [1/rtHz]':>20} {'analytic':>12} {'ratio':>7}")
    for fq in (2e-3, 5e-3, 1e-2, 2e-2, 4e-2, 7e-2, 0.1, 0.2):
        k = np.argmin(np.abs(f - fq))
        sl = slice(max(k - 3, 0), k + 4)
        sim = np.sqrt(np.mean(asd[sl] ** 2))
        ana = np.sqrt(np.mean(model[sl] ** 2))
        print(f"{fq * 1e3:8.1f} {sim / NU0:20.3e} {ana / NU0:12.3e} {sim / ana:7.2f}")
    print(f"figure: {a.out}")


if __name__ == "__main__":
    sys.exit(main())

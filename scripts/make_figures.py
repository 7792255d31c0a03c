#!/usr/bin/python3
"""Rebuild the paper's figures from ttlsim campaign results files.

Usage: make_figures.py RESULTS.h5 [RESULTS.h5 ...] --out DIR [--only NAME] [--list]

Every figure whose data are in the given files is written as DIR/NAME.png and DIR/NAME.pdf; the
others are listed on stderr with a warning naming the missing data and the campaign file
(campaigns/paper/) that produces them. `--only NAME` builds that one figure and exits with status 1
(naming the missing data and the campaign) when it cannot. Exit 2: bad arguments or unreadable file.
"""
import argparse
import pathlib
import sys
import traceback

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent / "figures"))

import common  # noqa: E402
import fig_correlations  # noqa: E402
import fig_inference  # noqa: E402
import fig_maneuvers  # noqa: E402
import fig_orbits  # noqa: E402
import fig_spectra  # noqa: E402
import fig_ttl_level  # noqa: E402
import results  # noqa: E402

FIGURES = (fig_spectra.FIGURES + fig_inference.FIGURES + fig_ttl_level.FIGURES + fig_maneuvers.FIGURES
           + fig_correlations.FIGURES + fig_orbits.FIGURES)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="*", help="campaign results files (results-schema/ v1) and orbit exports of ttlsim orbits")
    ap.add_argument("--out", help="output folder")
    ap.add_argument("--only", metavar="NAME", help="build only this figure; fail if its data are missing")
    ap.add_argument("--list", action="store_true", help="list the figures and their campaigns")
    a = ap.parse_args()
    by_name = {f.name: f for f in FIGURES}
    if a.list:
        for f in FIGURES:
            print(f"{f.name:34s} {f.label:38s} {f.campaign}")
        return 0
    if not a.results or not a.out:
        ap.error("RESULTS and --out are required")
    if a.only and a.only not in by_name:
        ap.error(f"--only {a.only}: unknown figure (known: {', '.join(by_name)})")
    try:
        res = results.open_all(a.results)
    except (OSError, ValueError, KeyError) as e:
        print(f"make_figures: cannot read results: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    todo = [by_name[a.only]] if a.only else FIGURES
    built, skipped = [], []
    for f in todo:
        try:
            fig = f.build(res)
        except common.Missing as e:
            if a.only:
                print(f"make_figures: error: figure '{f.name}' ({f.label}) cannot be built: missing {e}. "
                      f"Produce it with {f.campaign} and pass the output file.", file=sys.stderr)
                return 1
            skipped.append((f, str(e)))
            continue
        except Exception:  # a plotting bug must not hide the other figures, but must be loud
            traceback.print_exc()
            if a.only:
                return 1
            skipped.append((f, "ERROR while plotting (traceback above)"))
            continue
        paths = common.save(fig, out, f.name)
        built.append(f)
        print(f"built {f.name}: {', '.join(str(p) for p in paths)}")
    for f, why in skipped:
        print(f"make_figures: warning: skipped '{f.name}' ({f.label}): missing {why}; produced by {f.campaign}",
              file=sys.stderr)
    print(f"{len(built)} figure(s) built, {len(skipped)} skipped", file=sys.stderr)
    return 1 if any(w.startswith("ERROR") for _, w in skipped) else 0


if __name__ == "__main__":
    sys.exit(main())

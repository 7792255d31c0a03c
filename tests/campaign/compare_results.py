#!/usr/bin/python3
"""Compare the result datasets of two campaign results files byte for byte.

Usage: compare_results.py A.h5 B.h5 SCHEMA.json
Result datasets are those the schema marks "result": true (timings, hosts, worker ids, attempt
and run counters are provenance and are skipped). Exit 0 when all are equal, 1 otherwise.
"""
import json
import sys

import h5py
import numpy as np


def expand(path, estimators):
    if "{estimator}" not in path:
        return [path]
    return [path.replace("{estimator}", e) for e in estimators]


def main():
    a_path, b_path, schema_path = sys.argv[1:4]
    schema = json.load(open(schema_path))
    problems = []
    compared = 0
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        ea = a.attrs["estimators"].split(",")
        eb = b.attrs["estimators"].split(",")
        if ea != eb:
            problems.append(f"estimators differ: {ea} vs {eb}")
        for d in schema["datasets"]:
            if not d["result"]:
                continue
            for path in expand(d["path"], ea):
                x, y = a[path][()], b[path][()]
                compared += 1
                if x.dtype != y.dtype or x.shape != y.shape or np.asarray(x).tobytes() != np.asarray(y).tobytes():
                    problems.append(f"{path}: differs ({x.dtype}{x.shape} vs {y.dtype}{y.shape})")
    for p in problems:
        print(p)
    print(f"compared {compared} result datasets: {'equal' if not problems else str(len(problems)) + ' differ'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env bash
# Runs the benchmarks and writes one JSON summary: the whole-task benchmark
# (ttlsim-bench task) and the Google Benchmark kernels of bench/<module>/.
#   scripts/bench.sh [--short] [--build DIR] [OUT.json]      (default: build, bench/results.json)
# --short: a 300 s Keplerian task and only the list of each kernel's benchmarks (so CI checks that
# everything still builds, starts and reports, in well under a minute). Timings are for people to
# read (docs/performance.md); nothing here compares them with a target.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
short=0
build="$root/build"
out="$root/bench/results.json"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --short) short=1 ;;
    --build) build="$2"; shift ;;
    -h|--help) sed -n 2,7p "${BASH_SOURCE[0]}"; exit 0 ;;
    *) out="$1" ;;
  esac
  shift
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

bench="$build/bench/pipeline/ttlsim-bench"
[[ -x "$bench" ]] || { echo "bench.sh: $bench not built (cmake --build $build --target ttlsim-bench)" >&2; exit 1; }
if [[ $short == 1 ]]; then
  "$bench" task --duration 300 --orbits keplerian --json "$tmp/task.json"
else
  "$bench" task --duration 86400 --json "$tmp/task.json"
fi

for exe in "$build"/bench/*/bench_*; do
  [[ -x "$exe" && -f "$exe" ]] || continue
  name="$(basename "$exe")"
  if [[ $short == 1 ]]; then
    "$exe" --benchmark_list_tests > "$tmp/$name.list"
  else
    "$exe" --benchmark_format=json --benchmark_out="$tmp/$name.json" --benchmark_out_format=json > /dev/null
  fi
done

/usr/bin/python3 - "$tmp" "$out" "$short" <<'PY'
import json, os, sys, platform, datetime
tmp, out, short = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
summary = {
    "date_utc": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ"),
    "host": platform.node(), "cpus": os.cpu_count(), "loadavg": os.getloadavg(),
    "mode": "short" if short else "full",
    "task": json.load(open(os.path.join(tmp, "task.json"))),
    "kernels": {},
}
for f in sorted(os.listdir(tmp)):
    name, ext = os.path.splitext(f)
    if ext == ".list":
        summary["kernels"][name] = {"benchmarks": open(os.path.join(tmp, f)).read().split()}
    elif ext == ".json" and name != "task":
        d = json.load(open(os.path.join(tmp, f)))
        summary["kernels"][name] = [{k: b.get(k) for k in ("name", "real_time", "cpu_time", "time_unit")}
                                    for b in d.get("benchmarks", [])]
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
json.dump(summary, open(out, "w"), indent=2)
t = summary["task"]
print(f"bench.sh: {t['duration_s']:.0f} s task: wall {t['total_wall_s']:.2f} s, CPU {t['total_cpu_s']:.2f} s, "
      f"peak RSS {t['peak_rss_mib']:.0f} MiB (load {summary['loadavg'][0]:.1f}); "
      f"{len(summary['kernels'])} kernel executables; summary in {out}")
PY

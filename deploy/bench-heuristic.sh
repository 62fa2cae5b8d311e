#!/usr/bin/env bash
# The acceptance benchmark of a trained G-heuristic (docs/training.md, "Shipping a heuristic"): GIT* with it,
# GIT* with `paper` and EIT* on the six paper problems plus DW-R16, at the paper's budgets, then the verdict of
# issue 6's rule — median t_init at least 20 % below EIT*'s on every problem, success no lower, median c_final at
# most 1 % worse — against EIT* and against `paper`.
#
#   deploy/bench-heuristic.sh HEURISTIC [OUT_DIR]
#
# HEURISTIC is anything gitstar:<...> accepts (a file, a built-in name, heuristic text). Environment:
#   BENCH=build/bin/gitstar-bench  RUNS=100  RR_RUNS=10 (per instance 1-10)  R16_RUNS=30  CLOCK=wall|cpu
#   JOBS=1 (problems measured at the same time; 2 on an idle 2-core machine doubles the speed)
set -euo pipefail

heuristic=${1:?usage: deploy/bench-heuristic.sh HEURISTIC [OUT_DIR]}
out=${2:-$(mktemp -d /tmp/bench-heuristic.XXXXXX)}
bench=${BENCH:-build/bin/gitstar-bench}
runs=${RUNS:-100}
rrRuns=${RR_RUNS:-10}
r16Runs=${R16_RUNS:-30}
clock=${CLOCK:-wall}
jobs=${JOBS:-1}
planners="gitstar:${heuristic},gitstar:paper,eitstar"
mkdir -p "$out"

# name | arguments
cases=(
  "DW-R4|--problem dividing_walls --dim 4 --time 0.3 --runs $runs"
  "DW-R8|--problem dividing_walls --dim 8 --time 0.6 --runs $runs"
  "GE-R4|--problem goal_enclosure --dim 4 --time 0.1 --runs $runs"
  "GE-R8|--problem goal_enclosure --dim 8 --time 0.5 --runs $runs"
  "DW-R16|--problem dividing_walls --dim 16 --time 2 --runs $r16Runs"
)
for instance in $(seq 1 10); do
  cases+=("RR-R4#$instance|--problem random_rectangles --dim 4 --time 0.2 --runs $rrRuns --instance $instance")
  cases+=("RR-R8#$instance|--problem random_rectangles --dim 8 --time 1.5 --runs $rrRuns --instance $instance")
done

runCase() {
  local name=${1%%|*} arguments=${1#*|}
  # shellcheck disable=SC2086
  "$bench" $arguments --clock "$clock" --planners "$planners" --format csv > "$out/$name.csv"
  echo "  $name done ($(date +%H:%M:%S), load $(cut -d' ' -f1 /proc/loadavg))" >&2
}
export -f runCase
export bench clock planners out

echo "bench-heuristic: ${#cases[@]} invocations of $bench, clock $clock, results in $out" >&2
printf '%s\n' "${cases[@]}" | xargs -d '\n' -P "$jobs" -I{} bash -c 'runCase "$1"' _ {}

python3 - "$out" "$heuristic" <<'PY'
import csv, glob, math, os, statistics, sys

out, heuristic = sys.argv[1], sys.argv[2]
rows = {}
for path in sorted(glob.glob(os.path.join(out, "*.csv"))):
    name = os.path.basename(path)[:-4]
    with open(path) as f:
        for row in csv.DictReader(f):
            rows.setdefault(name, {})[row["planner"]] = row

candidate, paper, eit = "gitstar:" + heuristic, "gitstar:paper", "eitstar"
def pooled(group):
    """RR: success pooled over instances, t_init and c_final the median of the instances' medians."""
    names = [n for n in rows if n.split("#")[0] == group]
    result = {}
    for planner in (candidate, paper, eit):
        per = [rows[n][planner] for n in names]
        result[planner] = {
            "success": statistics.mean(float(r["success"]) for r in per),
            "t_init": statistics.median(float(r["t_init_median"]) for r in per),
            "c_final": statistics.median(float(r["c_final_median"]) for r in per),
        }
    return result

problems = {}
for name in ("DW-R4", "DW-R8", "RR-R4", "RR-R8", "GE-R4", "GE-R8", "DW-R16"):
    if name.startswith("RR"):
        problems[name] = pooled(name)
    else:
        problems[name] = {p: {"success": float(r["success"]), "t_init": float(r["t_init_median"]),
                              "c_final": float(r["c_final_median"])} for p, r in rows[name].items()}

def ratio(a, b):
    if math.isinf(a) and math.isinf(b):
        return float("nan")
    return a / b if b > 0 else float("inf")

print("| problem | planner | success | median t_init [ms] | median c_final | t_init / EIT* | c_final / EIT* |")
print("|---|---|---|---|---|---|---|")
verdict = {eit: True, paper: True}
for name, result in problems.items():
    for planner in (candidate, paper, eit):
        m = result[planner]
        print(f"| {name} | {planner} | {100 * m['success']:.0f}% | {1000 * m['t_init']:.2f} | {m['c_final']:.4g} | "
              f"{ratio(m['t_init'], result[eit]['t_init']):.2f} | {ratio(m['c_final'], result[eit]['c_final']):.3f} |")
    c = result[candidate]
    for reference in (eit, paper):
        r = result[reference]
        ok = (c["t_init"] <= 0.8 * r["t_init"] and c["success"] >= r["success"] - 1e-9
              and c["c_final"] <= 1.01 * r["c_final"])
        verdict[reference] = verdict[reference] and ok
print()
for reference, ok in verdict.items():
    print(f"{candidate} against {reference}: {'PASSES' if ok else 'does not pass'} (t_init <= 0.8x on every "
          "problem, success no lower, c_final <= +1 %)")
PY

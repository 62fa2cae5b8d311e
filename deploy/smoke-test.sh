#!/usr/bin/env bash
# Container smoke test: builds the image from binaries already built on this host, runs it the way this sandbox
# allows (runc, computed ulimits, host network, no pulls, an init process), and checks that
#   1. `gitstar health` against the container reports SERVING (and the image's own HEALTHCHECK passes);
#   2. a plan through the container streams improvements, then a FINAL update;
#   3. /metrics answers with the server's metrics;
#   4. SIGTERM during a running plan lets it finish, then stops the container with exit code 0 within the grace
#      period;
#   5. `podman save --format oci-archive` writes the image archive into the artifact directory.
#
#   deploy/smoke-test.sh [--bin-dir DIR] [--artifact-dir DIR] [--tag NAME] [--no-build]
#
# Defaults: --bin-dir build/bin, --artifact-dir build. Prints each step's time; under 5 minutes on 2 cores once
# the base image is cached (the first run adds the debootstrap).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"
bin_dir="$repo/build/bin"
artifact_dir="$repo/build"
tag=localhost/gitstar-server:smoke
build=1
grace_period=10

while [ $# -gt 0 ]; do
  case "$1" in
    --bin-dir) bin_dir="$(cd "$2" && pwd)"; shift 2 ;;
    --artifact-dir) artifact_dir="$2"; shift 2 ;;
    --tag) tag="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    -h | --help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "smoke-test.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

started=$(date +%s)
step() { printf '[smoke %3ds] %s\n' "$(($(date +%s) - started))" "$*"; }
fail() { printf '[smoke %3ds] FAIL: %s\n' "$(($(date +%s) - started))" "$*" >&2; exit 1; }

cli="$bin_dir/gitstar"
[ -x "$cli" ] && [ -x "$bin_dir/gitstar-server" ] || fail "build gitstar-server and gitstar into $bin_dir first"
mkdir -p "$artifact_dir"
artifact_dir="$(cd "$artifact_dir" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/gitstar-smoke.XXXXXX")"
container="gitstar-smoke-$$"

cleanup() {
  local rc=$?
  if [ "$rc" -ne 0 ] && podman container exists "$container" 2>/dev/null; then
    echo "--- container log ---" >&2
    podman logs "$container" 2>&1 | tail -40 >&2 || true
    [ -s "$work/podman.log" ] && { echo "--- podman ---" >&2; tail -20 "$work/podman.log" >&2; }
  fi
  podman rm -f -t 0 "$container" >/dev/null 2>&1 || true
  [ -n "${plan_pid:-}" ] && kill "$plan_pid" 2>/dev/null
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT

if [ "$build" -eq 1 ]; then
  step "building $tag from $bin_dir"
  bash "$here/build-image.sh" --binaries host --bin-dir "$bin_dir" --tag "$tag" >"$work/build.log" 2>&1 ||
    { tail -40 "$work/build.log" >&2; fail "image build failed"; }
  step "image built"
else
  bash "$repo/deploy/install-deps.sh" --containers-only >/dev/null
fi

# Free loopback ports, so a server already running on the defaults does not matter.
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
grpc_port="$(free_port)"
metrics_port="$(free_port)"
while [ "$metrics_port" = "$grpc_port" ]; do metrics_port="$(free_port)"; done
address="127.0.0.1:$grpc_port"

# podman cannot raise limits above its own and its defaults are higher than this sandbox allows.
nofile="$(ulimit -Hn)"
nproc="$(ulimit -Hu)"
pid_max="$(cat /proc/sys/kernel/pid_max)"
if [ "$nproc" = unlimited ] || [ "$nproc" -gt "$pid_max" ]; then nproc="$pid_max"; fi

step "starting $container (grpc $address, metrics 127.0.0.1:$metrics_port)"
# The same hardening as the Kubernetes pod: read-only root, no capabilities, no privilege escalation.
podman run -d --name "$container" --runtime runc --network=host --pull=never --init \
  --ulimit "nofile=$nofile:$nofile" --ulimit "nproc=$nproc:$nproc" \
  --read-only --tmpfs /tmp --cap-drop ALL --security-opt no-new-privileges \
  -e GITSTAR_SERVER="$address" \
  "$tag" --listen "$address" --metrics-listen "127.0.0.1:$metrics_port" --workers 2 \
  --grace-period "$grace_period" --log-level info >/dev/null 2>>"$work/podman.log"

# 1. health
deadline=$(($(date +%s) + 60))
until health="$("$cli" --server "$address" health --timeout 2 2>/dev/null)"; do
  [ "$(podman inspect --format '{{.State.Running}}' "$container")" = true ] || fail "container exited early"
  [ "$(date +%s)" -lt "$deadline" ] || fail "no SERVING answer within 60 s (last: ${health:-none})"
  sleep 0.5
done
[ "$health" = SERVING ] || fail "health answered '$health'"
step "gitstar health: $health"
# Without systemd, podman cannot schedule health checks (it logs that), but runs one on request.
podman healthcheck run "$container" >/dev/null 2>>"$work/podman.log" ||
  fail "the image's HEALTHCHECK (gitstar health inside) failed"
step "image HEALTHCHECK passed"

# 2. a plan streams improvements, then FINAL. An anytime planner, because a one-shot planner such as RRT-Connect
#    may finish before its first solution is streamed as an improvement: the best one the server offers.
planners="$("$cli" --server "$address" info | sed -n 's/^planners: *//p' | tr -d ' ' | tr ',' ' ')"
anytime=""
for candidate in gitstar eitstar bitstar aitstar rrtstar; do
  case " $planners " in *" $candidate "*) anytime="$candidate"; break ;; esac
done
[ -n "$anytime" ] || fail "the server offers no anytime planner (planners: $planners)"
"$cli" --server "$address" plan --problem dividing_walls --dim 4 --time 1 --planner "$anytime" --format json \
  >"$work/plan.jsonl" || fail "gitstar plan failed: $(cat "$work/plan.jsonl")"
python3 - "$work/plan.jsonl" <<'EOF' || fail "the plan stream is not improvements followed by FINAL"
import json, sys
updates = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
kinds = [u["kind"] for u in updates]
improved = [u for u in updates if u["kind"] == "IMPROVED"]
assert kinds and kinds[-1] == "FINAL" and kinds.count("FINAL") == 1, kinds
assert improved, "no IMPROVED update before FINAL"
costs = [u["cost"] for u in improved]
assert all(b <= a + 1e-9 for a, b in zip(costs, costs[1:])), f"costs rise: {costs}"
final = updates[-1]
print(f"  {final['planner']}: {len(improved)} improvements, costs {costs[0]:.4f} -> {costs[-1]:.4f}, "
      f"final {final['code']}")
EOF
step "plan streamed through the container"

# 3. metrics
curl -fsS --max-time 5 "http://127.0.0.1:$metrics_port/metrics" >"$work/metrics.txt" || fail "/metrics did not answer"
grep -q '^gitstar_workers 2' "$work/metrics.txt" || fail "/metrics lacks gitstar_workers 2"
grep -q '^gitstar_plan_requests_total' "$work/metrics.txt" || fail "/metrics lacks gitstar_plan_requests_total"
step "/metrics answered ($(grep -c '^gitstar_' "$work/metrics.txt") gitstar_ samples)"

# 4. SIGTERM while a plan runs: the server stops taking plans but lets the running one use its budget (shorter
#    than the grace period), so the plan ends with SUCCESS after the signal, and the server then exits with 0.
#    RRT* is anytime and always uses its whole budget, so the plan is still running when SIGTERM arrives.
plan_budget=4
"$cli" --server "$address" plan --problem dividing_walls --dim 4 --time "$plan_budget" --planner rrtstar \
  --format json >"$work/drain.jsonl" 2>&1 &
plan_pid=$!
sleep 1.5
stop_started=$(date +%s.%N)
podman stop -t "$((grace_period + 10))" "$container" >/dev/null 2>>"$work/podman.log"
stop_seconds="$(python3 -c "import time; print(f'{time.time() - $stop_started:.1f}')")"
wait "$plan_pid" || fail "the running plan did not end cleanly on SIGTERM: $(tail -2 "$work/drain.jsonl")"
plan_pid=""
python3 - "$work/drain.jsonl" "$plan_budget" <<'CHECK' || fail "the plan running at SIGTERM was not allowed to finish"
import json, sys
final = json.loads(open(sys.argv[1]).read().splitlines()[-1])
assert final["kind"] == "FINAL" and final["code"] == "SUCCESS", final.get("code")
assert final["elapsed"] >= 0.9 * float(sys.argv[2]), f"ended after {final['elapsed']} s"
print(f"  the running plan finished during the drain: {final['code']} after {final['elapsed']:.2f} s")
CHECK
exit_code="$(podman inspect --format '{{.State.ExitCode}}' "$container")"
[ "$exit_code" = 0 ] || fail "container exit code $exit_code after SIGTERM"
# Exit code 0 already rules out podman's SIGKILL after its timeout; the server's own log times the drain.
podman logs "$container" >"$work/server.log" 2>&1
drain_seconds="$(python3 - "$work/server.log" <<'CHECK'
import datetime, sys
def stamp(line):
    return datetime.datetime.strptime(line.split()[0], "%Y-%m-%dT%H:%M:%S.%f")
lines = open(sys.argv[1]).read().splitlines()
drain = [stamp(l) for l in lines if " info drain " in l]
stopped = [stamp(l) for l in lines if l.endswith(" info stopped")]
print(f"{(stopped[-1] - drain[0]).total_seconds():.1f}" if drain and stopped else "none")
CHECK
)"
[ "$drain_seconds" != none ] || fail "the server did not log its drain and stop"
python3 -c "import sys; sys.exit(0 if $drain_seconds < $grace_period else 1)" ||
  fail "the drain took $drain_seconds s, beyond the grace period $grace_period s"
step "SIGTERM: drained in $drain_seconds s (grace period $grace_period s), exit code 0, podman stop took $stop_seconds s"

# 5. the OCI archive artifact
archive="$artifact_dir/gitstar-server-image.oci.tar"
rm -f "$archive"
podman save -q --format oci-archive -o "$archive" "$tag"
tar -tf "$archive" | grep -q '^index.json$' || fail "$archive is not an OCI archive"
step "saved $archive ($(du -h "$archive" | cut -f1))"
step "PASS"

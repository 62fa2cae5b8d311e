#!/usr/bin/env bash
# Runs the service measurements of docs/benchmarks-service.md on loopback: starts gitstar-server with the
# needed worker count for each, runs gitstar-load against it, and stops it.
# Usage: server/load/run_benchmarks.sh [BUILD_DIR] [SOAK_PLANS]   (SOAK_PLANS defaults to the 10,000 of the goal)
# Environment: TTFB_REQUESTS (1000), DURATION (10 s), RELEASES (100), WARMUP (1000).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
soak="${2:-10000}"
bin="$build/bin"

start_server() {  # start_server WORKERS -> sets server_pid, grpc, metrics
  local out; out="$(mktemp)"
  "$bin/gitstar-server" --listen 127.0.0.1:0 --metrics-listen 127.0.0.1:0 --workers "$1" --queue-depth 64 \
    --log-level warn >"$out" 2>/dev/null &
  server_pid=$!
  for _ in $(seq 1 300); do
    grpc="$(sed -n 's/.* grpc=\([^ ]*\) .*/\1/p' "$out")"; metrics="$(sed -n 's/.* metrics=\([^ ]*\) .*/\1/p' "$out")"
    [ -n "$grpc" ] && break; sleep 0.1
  done
  rm -f "$out"
}
stop_server() { kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; }
trap stop_server EXIT

echo "== machine: $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg)"
start_server 1
echo "== ttfb (1 worker, cached scene, rrtconnect)"
"$bin/gitstar-load" --server "$grpc" ttfb --requests "${TTFB_REQUESTS:-1000}"
echo "== improvement latency (1 worker, DW-R4, rrtstar, 1 s plans)"
"$bin/gitstar-load" --server "$grpc" latency --requests 10 --time 1
echo "== throughput, 1 worker"
"$bin/gitstar-load" --server "$grpc" throughput --clients 2 --duration "${DURATION:-10}" --time 0.05
echo "== worker release after client cancel / client deadline (1 worker, ${RELEASES:-100} of each)"
"$bin/gitstar-load" --server "$grpc" release --requests "${RELEASES:-100}" --planner gitstar
stop_server
start_server 2
echo "== throughput, 2 workers"
"$bin/gitstar-load" --server "$grpc" throughput --clients 4 --duration "${DURATION:-10}" --time 0.05
stop_server
start_server 2
echo "== soak ($soak plans, 2 workers)"
"$bin/gitstar-load" --server "$grpc" --metrics "$metrics" soak --requests "$soak" --warmup "${WARMUP:-1000}" --clients 2
stop_server

#!/usr/bin/env bash
# Starts gitstar-server on loopback (ephemeral ports), waits until it is healthy, plans on a built-in problem
# with the gitstar CLI (printing each improvement live, then the final path), and stops the server.
# Usage: client/demo.sh [BUILD_DIR] [extra 'gitstar plan' arguments...]
#   BUILD_DIR defaults to ./build; without extra arguments it plans DW-R4 for 1 s with the default planner.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
[ $# -gt 0 ] && shift
bin="$build/bin"
for tool in gitstar-server gitstar; do
  [ -x "$bin/$tool" ] || { echo "demo: $bin/$tool not built (cmake --build $build --target $tool)" >&2; exit 2; }
done

log="$(mktemp -t gitstar-demo-server.XXXXXX.log)"
out="$(mktemp -t gitstar-demo-server.XXXXXX.out)"
"$bin/gitstar-server" --listen 127.0.0.1:0 --metrics-listen 127.0.0.1:0 >"$out" 2>"$log" &
server_pid=$!
cleanup() {
  if kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" 2>/dev/null || true
    for _ in $(seq 1 100); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$server_pid" 2>/dev/null || true
  fi
  wait "$server_pid" 2>/dev/null || true
  rm -f "$out"
}
trap cleanup EXIT

address=""
for _ in $(seq 1 300); do
  address="$(sed -n 's/^gitstar-server listening grpc=\([^ ]*\) .*/\1/p' "$out")"
  [ -n "$address" ] && break
  kill -0 "$server_pid" 2>/dev/null || { echo "demo: server exited; log: $log" >&2; cat "$log" >&2; exit 1; }
  sleep 0.1
done
[ -n "$address" ] || { echo "demo: server did not start; log: $log" >&2; exit 1; }

for _ in $(seq 1 100); do
  "$bin/gitstar" --server "$address" health --timeout 1 >/dev/null 2>&1 && break
  sleep 0.1
done
echo "== gitstar-server on $address (log: $log)"
"$bin/gitstar" --server "$address" info
echo
if [ $# -eq 0 ]; then
  set -- --problem dividing_walls --dim 4 --time 1
fi
echo "== gitstar plan $*"
"$bin/gitstar" --server "$address" plan "$@"

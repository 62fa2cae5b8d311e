#!/usr/bin/env bash
# Builds tests/fuzz/fuzz_plan_request.cpp with clang++ -fsanitize=fuzzer,address,undefined and runs it.
# Usage: tests/fuzz/run_plan_request_fuzz.sh [SECONDS] [BUILD_DIR]
#   SECONDS    how long to fuzz (default 120)
#   BUILD_DIR  a configured build directory holding the generated protobuf sources (default build)
# Only the validation sources and the generated messages are compiled here (with clang and the sanitizers);
# protobuf and gRPC come from the system. Exits non-zero if the fuzzer finds a crash.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
seconds="${1:-120}"
build="${2:-$root/build}"
gen="$build/proto/gen"
out="$build/fuzz"
command -v clang++ >/dev/null || { echo "clang++ not found (deploy/install-deps.sh installs clang)" >&2; exit 2; }
[ -f "$gen/gitstar/v1/planning.pb.cc" ] || cmake --build "$build" --target gitstar_proto
mkdir -p "$out/corpus"

flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$root/server/include" -I"$gen" $(pkg-config --cflags protobuf grpc++))
clang++ "${flags[@]}" -o "$out/fuzz_plan_request" \
  "$here/fuzz_plan_request.cpp" "$root/server/src/Validation.cpp" \
  "$gen/gitstar/v1/planning.pb.cc" "$gen/gitstar/v1/scene.pb.cc" \
  $(pkg-config --libs protobuf grpc++)

# Seeds: a few well-formed requests, so the fuzzer starts inside the message format.
python3 - "$out/corpus" <<'PY' || true
import sys, struct
d = sys.argv[1]
def varint(n):
    out = b""
    while True:
        b = n & 0x7F; n >>= 7
        out += bytes([b | (0x80 if n else 0)])
        if not n: return out
def field(num, wire, payload):
    return varint((num << 3) | wire) + payload
def ld(num, data): return field(num, 2, varint(len(data)) + data)
def dbl(num, x): return field(num, 1, struct.pack("<d", x))
problem = ld(4, ld(1, b"dividing_walls") + field(2, 0, varint(4)))
js = ld(2, b"".join(struct.pack("<d", v) for v in (0.1, 0.2, 0.3)))
goal = ld(7, ld(1, js))
point = ld(5, ld(3, field(1, 0, varint(3))))
open(f"{d}/seed_problem", "wb").write(problem + dbl(10, 1.0))
open(f"{d}/seed_scene", "wb").write(ld(2, b"a" * 64) + point + ld(6, js) + goal + dbl(10, 0.5))
open(f"{d}/seed_inline", "wb").write(ld(3, ld(4, ld(11, dbl(1, 0.2)))) + point + ld(6, js) + goal + dbl(10, 0.5))
PY

echo "fuzzing for ${seconds}s; crashes go to $out"
cd "$out"
./fuzz_plan_request -max_total_time="$seconds" -max_len=4096 -timeout=5 -print_final_stats=1 corpus

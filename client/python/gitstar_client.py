#!/usr/bin/python3
"""Example Python client of the gitstar planning service.

Plans on a built-in problem and prints every streamed improvement, then the final result. The gRPC stubs
(gitstar/v1/*_pb2*.py) are generated at build time next to this file in <build>/python; run it from there:

    PYTHONPATH=build/python /usr/bin/python3 build/python/gitstar_client.py --server 127.0.0.1:50051 \
        --problem dividing_walls --dim 4 --time 1

Exit status: 0 if the FINAL update says SUCCESS, 3 for another result code, 1 for a gRPC error.
"""
import argparse
import json
import sys

import grpc

from gitstar.v1 import planning_pb2, service_pb2, service_pb2_grpc


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", default="127.0.0.1:50051")
    parser.add_argument("--problem", default="dividing_walls")
    parser.add_argument("--dim", type=int, default=4)
    parser.add_argument("--instance", type=int, default=0)
    parser.add_argument("--planner", default="")
    parser.add_argument("--time", type=float, default=1.0)
    parser.add_argument("--request-id", default="python-example")
    parser.add_argument("--info", action="store_true", help="print GetServerInfo and exit")
    parser.add_argument("--json", action="store_true", help="one JSON object per update")
    args = parser.parse_args()

    with grpc.insecure_channel(args.server) as channel:
        stub = service_pb2_grpc.PlanningServiceStub(channel)
        try:
            if args.info:
                info = stub.GetServerInfo(service_pb2.GetServerInfoRequest(), timeout=10)
                print(f"version {info.version}, default planner {info.default_planner}, "
                      f"planners {', '.join(info.planners)}, workers {info.workers}")
                return 0
            request = planning_pb2.PlanRequest(
                request_id=args.request_id,
                problem=planning_pb2.BuiltinProblem(name=args.problem, dimension=args.dim,
                                                    instance=args.instance),
                planner_id=args.planner,
                allowed_planning_time=args.time,
            )
            final = None
            for update in stub.Plan(request, timeout=args.time + 30):
                kind = planning_pb2.UpdateKind.Name(update.kind)
                code = planning_pb2.ResultCode.Name(update.code)
                if args.json:
                    print(json.dumps({"seq": update.sequence, "kind": kind, "code": code,
                                      "cost": update.cost, "elapsed": update.elapsed,
                                      "waypoints": len(update.path.waypoints)}), flush=True)
                else:
                    print(f"{kind:8s} seq={update.sequence} t={update.elapsed:.4f}s cost={update.cost:.6f} "
                          f"waypoints={len(update.path.waypoints)}", flush=True)
                if update.kind == planning_pb2.FINAL:
                    final = update
        except grpc.RpcError as error:
            print(f"error: {error.code().name}: {error.details()}", file=sys.stderr)
            return 1
    if final is None:
        print("error: stream ended without a FINAL update", file=sys.stderr)
        return 1
    if not args.json:
        print(f"final {planning_pb2.ResultCode.Name(final.code)} cost={final.cost:.6f}")
    return 0 if final.code == planning_pb2.SUCCESS else 3


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Example Python client of the gitstar planning service.

Plans on a built-in problem and prints every streamed improvement, then the final result. The gRPC stubs
(gitstar/v1/*_pb2*.py) are generated at build time next to this file in <build>/python; run it from there:

    PYTHONPATH=build/python /usr/bin/python3 build/python/gitstar_client.py --server 127.0.0.1:50051 \
        --problem dividing_walls --dim 4 --time 1

With TLS (--tls-ca), mutual TLS (--tls-cert, --tls-key) and a bearer token (--token-file), as the C++ CLI
takes them; see docs/deploy.md §6.

--velocity-scaling, --acceleration-scaling and --publish-improvements set PlanRequest.trajectory, which a server
with --dds uses to time the trajectories it publishes (docs/dds.md).

--start-retreat LINK:DX,DY,DZ:DIST[:link] sets PlanRequest.start_retreat: the link leaves the problem's start along
that straight line (world frame, or the link's with :link; metres), e.g. panda_tcp:-1,0,0:0.2 on kitchen.

Exit status: 0 if the FINAL update says SUCCESS, 3 for another result code, 1 for a gRPC error, 2 for an
unreadable file or a bad option.
"""
import argparse
import json
import sys

import grpc

from gitstar.v1 import planning_pb2, service_pb2, service_pb2_grpc


def read_bytes(path):
    with open(path, "rb") as source:
        return source.read()


def linear_motion(text):
    """PlanRequest.LinearMotion from LINK:DX,DY,DZ:DIST[:link]; the server checks the ranges."""
    parts = text.split(":")
    if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "link") or not parts[0]:
        raise argparse.ArgumentTypeError(f"expected LINK:DX,DY,DZ:DIST[:link], got '{text}'")
    try:
        direction = [float(value) for value in parts[1].split(",")]
        distance = float(parts[2])
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"'{text}': {error}") from None
    if len(direction) != 3:
        raise argparse.ArgumentTypeError(f"'{text}': the direction needs 3 values DX,DY,DZ")
    return planning_pb2.LinearMotion(link=parts[0], direction=direction, distance=distance,
                                     link_frame=len(parts) == 4)


def open_channel(args):
    """The channel, plus per-call metadata for the token where the channel cannot carry it."""
    token = read_bytes(args.token_file).decode().rstrip() if args.token_file else ""
    if not (args.tls_ca or args.tls_cert):
        # gRPC refuses call credentials on a plaintext channel, so the token travels with each call.
        return grpc.insecure_channel(args.server), ([("authorization", f"Bearer {token}")] if token else None)
    credentials = grpc.ssl_channel_credentials(
        root_certificates=read_bytes(args.tls_ca) if args.tls_ca else None,
        private_key=read_bytes(args.tls_key) if args.tls_key else None,
        certificate_chain=read_bytes(args.tls_cert) if args.tls_cert else None)
    if token:
        credentials = grpc.composite_channel_credentials(credentials, grpc.access_token_call_credentials(token))
    options = [("grpc.ssl_target_name_override", args.tls_server_name)] if args.tls_server_name else []
    return grpc.secure_channel(args.server, credentials, options=options), None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", default="127.0.0.1:50051")
    parser.add_argument("--problem", default="dividing_walls")
    parser.add_argument("--dim", type=int, default=4)
    parser.add_argument("--instance", type=int, default=0)
    parser.add_argument("--planner", default="")
    parser.add_argument("--time", type=float, default=1.0)
    parser.add_argument("--request-id", default="python-example")
    parser.add_argument("--start-retreat", type=linear_motion, metavar="LINK:DX,DY,DZ:DIST[:link]",
                        help="how a link leaves the start along a straight line, e.g. panda_tcp:-1,0,0:0.2")
    parser.add_argument("--info", action="store_true", help="print GetServerInfo and exit")
    parser.add_argument("--json", action="store_true", help="one JSON object per update")
    parser.add_argument("--tls-ca", help="PEM CA bundle to verify the server with; turns TLS on")
    parser.add_argument("--tls-cert", help="PEM client certificate, for mutual TLS")
    parser.add_argument("--tls-key", help="PEM private key of --tls-cert")
    parser.add_argument("--tls-server-name", help="name the server certificate must carry, if not the host")
    parser.add_argument("--token-file", help="file holding the bearer token the server requires")
    trajectory = parser.add_argument_group("trajectory (servers with --dds)")
    trajectory.add_argument("--velocity-scaling", type=float,
                            help="fraction of every joint's velocity limit, in (0, 1] (default 1)")
    trajectory.add_argument("--acceleration-scaling", type=float,
                            help="fraction of every joint's acceleration limit, in (0, 1] (default 1)")
    trajectory.add_argument("--publish-improvements", action="store_true",
                            help="publish a timed trajectory for every improvement, not only the final path")
    args = parser.parse_args()
    # The server validates these too and stays the authority; checking here names the flag, not the field.
    for flag, factor in (("--velocity-scaling", args.velocity_scaling),
                         ("--acceleration-scaling", args.acceleration_scaling)):
        if factor is not None and not 0.0 < factor <= 1.0:
            parser.error(f"{flag}: {factor} is not in (0, 1]; give the fraction of the robot's limits "
                         "to move at, e.g. 0.5")

    try:
        channel, metadata = open_channel(args)
    except OSError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    with channel:
        stub = service_pb2_grpc.PlanningServiceStub(channel)
        try:
            if args.info:
                info = stub.GetServerInfo(service_pb2.GetServerInfoRequest(), timeout=10, metadata=metadata)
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
            if args.start_retreat is not None:
                request.start_retreat.CopyFrom(args.start_retreat)
            if args.velocity_scaling is not None or args.acceleration_scaling is not None \
                    or args.publish_improvements:
                request.trajectory.velocity_scaling = args.velocity_scaling or 0.0
                request.trajectory.acceleration_scaling = args.acceleration_scaling or 0.0
                request.trajectory.publish_improvements = args.publish_improvements
            final = None
            for update in stub.Plan(request, timeout=args.time + 30, metadata=metadata):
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

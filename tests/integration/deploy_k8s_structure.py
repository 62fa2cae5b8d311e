#!/usr/bin/env python3
"""Structural test of the deployment files: renders every kustomize overlay and checks what a schema cannot.

There is no cluster or schema validator offline, so this checks the rules our own server imposes:
  - every flag given to gitstar-server (Deployment args, compose command, ConfigMap keys) is one it accepts;
  - gRPC probe ports, container ports, Service target ports and the metrics annotation agree with the
    --listen, --health-listen and --metrics-listen flags; with TLS on --listen, probes use the plaintext
    --health-listen port (kubelet grpc probes cannot do TLS);
  - Guaranteed QoS: limits present and equal to requests, whole CPUs;
  - --workers comes from limits.cpu through the Downward API;
  - the pod and container securityContext (non-root, read-only root, no privilege escalation, no capabilities);
  - terminationGracePeriodSeconds exceeds max-budget + grace-period + the preStop delay;
  - an autoscaling/v2 HPA on a Pods metric that the server exports, plus headless and ClusterIP Services, a PDB,
    an Indexed training Job, and prometheus-adapter rules for exported series;
  - compose.yaml and the Prometheus config point at the same ports.

  deploy_k8s_structure.py [--server-binary PATH] [--train-binary PATH] [--self-test]

--server-binary reads the accepted flags from `gitstar-server --help` instead of from the server's source;
--train-binary does the same for the training Job's `gitstar-train` flags.
--self-test breaks rendered manifests on purpose and requires each break to be reported.
Exit code 0: all good; 1: a check failed; 77: kubectl is missing (ctest reports the test as skipped).
"""
import argparse
import copy
import glob
import os
import re
import shutil
import subprocess
import sys

import yaml

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEPLOY = os.path.join(REPO, "deploy")
OVERLAYS = ["dev", "production", "training"]
FLEET_OVERLAYS = ["dev", "production"]
SCALING_METRICS = {"gitstar_queue_depth", "gitstar_inflight_plans"}


class Failures:
    """Collects failed checks so one run reports all of them."""

    def __init__(self):
        self.messages = []

    def check(self, condition, where, message):
        if not condition:
            self.messages.append(f"{where}: {message}")
        return condition


# --- what the server accepts and exports ------------------------------------------------------------------------


def server_source_files():
    patterns = ["server/src/*.cpp", "server/dds/**/*.cpp", "server/dds/**/*.h"]
    files = []
    for pattern in patterns:
        files += glob.glob(os.path.join(REPO, pattern), recursive=True)
    return files


def accepted_flags(server_binary):
    """Long options of gitstar-server, from its --help or else from the CLI11 calls in its source."""
    if server_binary:
        text = subprocess.run([server_binary, "--help"], capture_output=True, text=True, check=True).stdout
        return set(re.findall(r"(--[a-z][a-z0-9-]*)", text))
    flags = set()
    for path in server_source_files():
        with open(path, encoding="utf-8") as source:
            text = source.read()
        flags |= set(re.findall(r'(?:add_(?:option|flag)\w*|set_config)\(\s*"(?:-\w,\s*)?(--[a-z][a-z0-9-]*)', text))
    return flags


def trainer_flags(train_binary):
    """Long options of gitstar-train, from its --help or else from the CLI11 calls in its sources."""
    if train_binary:
        text = subprocess.run([train_binary, "--help"], capture_output=True, text=True, check=True).stdout
        return set(re.findall(r"(--[a-z][a-z0-9-]*)", text))
    flags = set()
    for path in ("planner/apps/gitstar_train.cpp", "client/apps/ConnectionFlags.cpp"):
        with open(os.path.join(REPO, path), encoding="utf-8") as source:
            flags |= set(re.findall(r'add_(?:option|flag)\w*\(\s*"(--[a-z][a-z0-9-]*)', source.read()))
    return flags


def exported_metrics():
    names = set()
    for path in glob.glob(os.path.join(REPO, "server", "src", "*.cpp")):
        with open(path, encoding="utf-8") as source:
            names |= set(re.findall(r'"(gitstar_[a-z0-9_]+)"', source.read()))
    return names


def server_defaults():
    """Default --listen and --metrics-listen from the server's source (the brief's defaults otherwise)."""
    defaults = {"listen": "127.0.0.1:50051", "metrics-listen": "127.0.0.1:9464", "max-budget": 60.0,
                "grace-period": 5.0}
    main = os.path.join(REPO, "server", "src", "main.cpp")
    if os.path.exists(main):
        with open(main, encoding="utf-8") as source:
            text = source.read()
        for key, member in (("listen", "listen"), ("metrics-listen", "metricsListen")):
            match = re.search(member + r'\{"([^"]+)"\}', text)
            if match:
                defaults[key] = match.group(1)
        for key, member in (("max-budget", "maxBudget"), ("grace-period", "gracePeriod")):
            match = re.search(member + r"\{([0-9.]+)\}", text)
            if match:
                defaults[key] = float(match.group(1))
    return defaults


# --- rendering -------------------------------------------------------------------------------------------------


def render(path):
    result = subprocess.run(["kubectl", "kustomize", path], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"kubectl kustomize {path} failed:\n{result.stderr}")
    return [doc for doc in yaml.safe_load_all(result.stdout) if doc]


def typed_decode_errors(docs):
    """Decodes each workload into kubectl's Go types (`kubectl set image --local`), which catches wrong field types
    such as a string where an integer belongs. Unknown fields pass: kubectl 1.20 does not know grpc probes."""
    errors = []
    for doc in docs:
        if doc.get("kind") not in ("Deployment", "Job"):
            continue
        result = subprocess.run(["kubectl", "set", "image", "--local", "-f", "-", "*=decode-check:1", "-o", "name"],
                                input=yaml.safe_dump(doc), capture_output=True, text=True, errors="replace")
        if result.returncode != 0:
            errors.append(f"{doc['kind']}/{doc['metadata']['name']}: {result.stderr.strip()}")
    return errors


def by_kind(docs, kind):
    return [doc for doc in docs if doc.get("kind") == kind]


def parse_flag_list(args):
    """['--a=1', '--b', '2', '--c'] -> {'a': '1', 'b': '2', 'c': ''}"""
    flags = {}
    index = 0
    while index < len(args):
        arg = str(args[index])
        if arg.startswith("--"):
            name, _, value = arg[2:].partition("=")
            if not _ and index + 1 < len(args) and not str(args[index + 1]).startswith("--"):
                value = str(args[index + 1])
                index += 1
            flags[name] = value
        index += 1
    return flags


def parse_toml_like(text):
    """The flat key = value subset of TOML that CLI11 reads."""
    values = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or line.startswith("["):
            continue
        key, _, value = line.partition("=")
        values[key.strip()] = value.strip().strip('"')
    return values


def port_of(address):
    return int(str(address).rsplit(":", 1)[1])


def cpu_is_integer(quantity):
    return re.fullmatch(r"[1-9][0-9]*", str(quantity)) is not None


# --- checks ----------------------------------------------------------------------------------------------------


def check_restricted_security(failures, where, pod_spec, container):
    pod_security = pod_spec.get("securityContext") or {}
    security = container.get("securityContext") or {}
    failures.check(pod_security.get("runAsNonRoot") is True or security.get("runAsNonRoot") is True, where,
                   "runAsNonRoot must be true")
    user = security.get("runAsUser", pod_security.get("runAsUser"))
    failures.check(user == 10001, where, f"runAsUser must be the image's UID 10001, got {user}")
    failures.check(security.get("readOnlyRootFilesystem") is True, where, "readOnlyRootFilesystem must be true")
    failures.check(security.get("allowPrivilegeEscalation") is False, where,
                   "allowPrivilegeEscalation must be false")
    failures.check(security.get("privileged") in (None, False), where, "must not be privileged")
    drop = (security.get("capabilities") or {}).get("drop") or []
    failures.check(drop == ["ALL"], where, f"capabilities.drop must be [ALL], got {drop}")
    failures.check(not (security.get("capabilities") or {}).get("add"), where, "no capabilities may be added")


def check_guaranteed_resources(failures, where, container):
    resources = container.get("resources") or {}
    limits, requests = resources.get("limits") or {}, resources.get("requests") or {}
    for resource in ("cpu", "memory"):
        failures.check(resource in limits, where, f"limits.{resource} missing")
        failures.check(str(requests.get(resource)) == str(limits.get(resource)), where,
                       f"requests.{resource} ({requests.get(resource)}) must equal limits ({limits.get(resource)})")
    failures.check(cpu_is_integer(limits.get("cpu")), where, f"limits.cpu must be whole CPUs, got {limits.get('cpu')}")


def downward_cpu_env(container):
    """Names of env vars that carry this container's CPU limit in whole CPUs."""
    names = set()
    for env in container.get("env") or []:
        ref = (env.get("valueFrom") or {}).get("resourceFieldRef") or {}
        if ref.get("resource") == "limits.cpu" and str(ref.get("divisor", "1")) == "1" and \
                ref.get("containerName", container["name"]) == container["name"]:
            names.add(env["name"])
    return names


def check_fleet(failures, overlay, docs, flags, metrics, defaults):
    where = f"overlay {overlay}"
    deployments = by_kind(docs, "Deployment")
    if not failures.check(len(deployments) == 1, where, f"expected one Deployment, got {len(deployments)}"):
        return
    deployment = deployments[0]
    pod_spec = deployment["spec"]["template"]["spec"]
    pod_labels = deployment["spec"]["template"]["metadata"].get("labels") or {}
    containers = {c["name"]: c for c in pod_spec["containers"]}
    server = containers.get("server")
    if not failures.check(server is not None, where, "no container named server"):
        return
    where = f"overlay {overlay}, Deployment {deployment['metadata']['name']}"

    args = [str(a) for a in server.get("args") or []]
    command = server.get("command")
    failures.check(command in (None, ["/usr/local/bin/gitstar-server"]), where,
                   f"command must stay the image's gitstar-server entrypoint, got {command}")
    given = parse_flag_list(args)
    for name in given:
        failures.check(f"--{name}" in flags, where, f"gitstar-server has no flag --{name}")

    # The server's effective settings: defaults, then the ConfigMap file given by --config, then flags.
    settings = dict(defaults)
    config_maps = {cm["metadata"]["name"]: cm for cm in by_kind(docs, "ConfigMap")}
    volumes = {v["name"]: v for v in pod_spec.get("volumes") or []}
    mounts = {m["mountPath"]: m for m in server.get("volumeMounts") or []}
    for volume in volumes.values():
        if "configMap" in volume:
            failures.check(volume["configMap"]["name"] in config_maps, where,
                           f"volume {volume['name']} names a ConfigMap that is not rendered: "
                           f"{volume['configMap']['name']}")
    # A mount point inside a read-only ConfigMap volume cannot be created, so such mounts never nest.
    for outer in mounts.values():
        if "configMap" in volumes.get(outer["name"], {}):
            for inner in mounts.values():
                nested = inner["mountPath"].startswith(outer["mountPath"].rstrip("/") + "/")
                failures.check(inner is outer or not nested,
                               where, f"{inner['mountPath']} is mounted inside the ConfigMap volume at "
                               f"{outer['mountPath']}")
    if failures.check("config" in given, where, "--config must name the server config from the ConfigMap"):
        directory, file_name = os.path.split(given["config"])
        mount = mounts.get(directory)
        if failures.check(mount is not None, where, f"nothing is mounted at {directory}"):
            volume = volumes.get(mount["name"], {})
            config_map = config_maps.get((volume.get("configMap") or {}).get("name"), {})
            text = (config_map.get("data") or {}).get(file_name)
            if failures.check(text is not None, where, f"ConfigMap has no key {file_name}"):
                config = parse_toml_like(text)
                for key in config:
                    failures.check(f"--{key}" in flags, where, f"config key {key} is not a gitstar-server flag")
                settings.update(config)
    settings.update(given)

    # Ports: probes, container ports and the metrics annotation agree with the listen flags.
    grpc_port = port_of(settings["listen"])
    metrics_port = port_of(settings["metrics-listen"])
    failures.check(settings["listen"].startswith("0.0.0.0:") or settings["listen"].startswith("[::]:"), where,
                   f"--listen must bind every interface in a pod, got {settings['listen']}")
    # Issue 7: plaintext on a non-loopback address needs an explicit --insecure, once the server has that flag.
    if "--insecure" in flags and "tls-cert" not in settings:
        failures.check("insecure" in settings, where,
                       "plaintext on a pod address needs --insecure (or --tls-cert/--tls-key)")
    named_ports = {p.get("name"): p["containerPort"] for p in server.get("ports") or []}
    failures.check(named_ports.get("grpc") == grpc_port, where,
                   f"container port grpc ({named_ports.get('grpc')}) != --listen port {grpc_port}")
    failures.check(named_ports.get("metrics") == metrics_port, where,
                   f"container port metrics ({named_ports.get('metrics')}) != --metrics-listen port {metrics_port}")
    # Kubelet grpc probes speak plaintext without a token, so under TLS they need the separate health port.
    tls = "tls-cert" in settings
    probe_port = grpc_port
    if "health-listen" in settings:
        probe_port = port_of(settings["health-listen"])
        failures.check(named_ports.get("health") == probe_port, where,
                       f"container port health ({named_ports.get('health')}) != --health-listen port {probe_port}")
    else:
        failures.check(not tls, where, "with --tls-cert the grpc probes need a plaintext --health-listen port")
    # Key material comes from Secrets mounted read-only, never from the image or a ConfigMap.
    for flag in ("tls-cert", "tls-key", "tls-client-ca", "token-file"):
        if flag not in settings:
            continue
        directory = os.path.dirname(settings[flag])
        mount = mounts.get(directory)
        if failures.check(mount is not None, where, f"--{flag}: nothing is mounted at {directory}"):
            failures.check("secret" in volumes.get(mount["name"], {}), where,
                           f"--{flag}: {directory} must be a Secret volume")
            failures.check(mount.get("readOnly") is True, where, f"--{flag}: mount {directory} readOnly")
    for probe_name in ("startupProbe", "readinessProbe", "livenessProbe"):
        probe = server.get(probe_name)
        if not failures.check(probe is not None, where, f"{probe_name} missing"):
            continue
        grpc = probe.get("grpc")
        if failures.check(grpc is not None, where, f"{probe_name} must be a grpc probe on the health service"):
            failures.check(grpc.get("port") == probe_port, where,
                           f"{probe_name} port {grpc.get('port')} != the health port {probe_port} "
                           f"(--health-listen, else --listen)")
            failures.check(grpc.get("service", "") == "", where, f"{probe_name} must ask for the server as a whole")
    startup = server.get("startupProbe") or {}
    failures.check(startup.get("periodSeconds", 10) * startup.get("failureThreshold", 3) >= 30, where,
                   "the startup probe must allow at least 30 s of warm-up")
    annotations = deployment["spec"]["template"]["metadata"].get("annotations") or {}
    failures.check(annotations.get("prometheus.io/port") == str(metrics_port), where,
                   f"prometheus.io/port annotation must be {metrics_port}")

    check_guaranteed_resources(failures, where, server)
    check_restricted_security(failures, where, pod_spec, server)
    failures.check(pod_spec.get("automountServiceAccountToken") is False, where,
                   "the server needs no API token: automountServiceAccountToken must be false")

    # --workers from the CPU limit.
    cpu_env = downward_cpu_env(server)
    workers = settings.get("workers", "")
    failures.check(any(workers == f"$({name})" for name in cpu_env), where,
                   f"--workers must be $(VAR) with VAR from resourceFieldRef limits.cpu, got '{workers}'")

    # Shutdown: the grace period covers a whole plan budget, the drain and the preStop delay.
    pre_stop = ((server.get("lifecycle") or {}).get("preStop") or {}).get("exec", {}).get("command") or []
    pre_stop_seconds = float(pre_stop[-1]) if pre_stop[:1] == ["/bin/sleep"] else 0.0
    needed = float(settings["max-budget"]) + float(settings["grace-period"]) + pre_stop_seconds
    termination = pod_spec.get("terminationGracePeriodSeconds", 30)
    failures.check(termination > needed, where,
                   f"terminationGracePeriodSeconds {termination} must exceed max-budget + grace-period + preStop "
                   f"= {needed:g}")

    # Services.
    services = by_kind(docs, "Service")
    selects = [s for s in services
               if s["spec"].get("selector") and all(pod_labels.get(k) == v for k, v in s["spec"]["selector"].items())]
    failures.check(len(selects) == len(services) and services, where, "every Service must select the server pods")
    headless = [s for s in selects if s["spec"].get("clusterIP") == "None"]
    cluster_ip = [s for s in selects if s["spec"].get("clusterIP") != "None" and
                  s["spec"].get("type", "ClusterIP") == "ClusterIP"]
    failures.check(len(headless) == 1, where, "need exactly one headless Service (clusterIP: None)")
    failures.check(len(cluster_ip) == 1, where, "need exactly one ClusterIP Service")
    for service in selects:
        for port in service["spec"].get("ports") or []:
            target = port.get("targetPort", port["port"])
            failures.check(target in named_ports or target in named_ports.values(), where,
                           f"Service {service['metadata']['name']} targets unknown port {target}")
        grpc_ports = [p for p in service["spec"].get("ports") or [] if p.get("name") == "grpc"]
        failures.check(len(grpc_ports) == 1, where, f"Service {service['metadata']['name']} needs a grpc port")

    # PDB.
    pdbs = by_kind(docs, "PodDisruptionBudget")
    if failures.check(len(pdbs) == 1, where, "need one PodDisruptionBudget"):
        pdb = pdbs[0]
        failures.check(pdb["apiVersion"] == "policy/v1", where, "PDB must be policy/v1")
        selector = (pdb["spec"].get("selector") or {}).get("matchLabels") or {}
        failures.check(selector and all(pod_labels.get(k) == v for k, v in selector.items()), where,
                       "PDB selector must match the server pods")
        replicas = deployment["spec"].get("replicas", 1)
        if "maxUnavailable" in pdb["spec"]:
            failures.check(int(pdb["spec"]["maxUnavailable"]) < max(replicas, 2), where,
                           "PDB maxUnavailable must leave a pod running")

    # HPA.
    hpas = by_kind(docs, "HorizontalPodAutoscaler")
    if failures.check(len(hpas) == 1, where, "need one HorizontalPodAutoscaler"):
        hpa = hpas[0]
        failures.check(hpa["apiVersion"] == "autoscaling/v2", where, "HPA must be autoscaling/v2")
        target = hpa["spec"]["scaleTargetRef"]
        failures.check(target.get("kind") == "Deployment" and target.get("name") == deployment["metadata"]["name"],
                       where, "HPA must scale the server Deployment")
        hpa_metrics = hpa["spec"].get("metrics") or []
        failures.check(hpa_metrics and all(m.get("type") == "Pods" for m in hpa_metrics), where,
                       "HPA must scale on Pods metrics only (never CPU: anytime planners always saturate it)")
        for metric in hpa_metrics:
            name = ((metric.get("pods") or {}).get("metric") or {}).get("name")
            failures.check(name in SCALING_METRICS, where, f"HPA metric {name} is not a queue/in-flight gauge")
            failures.check(name in metrics, where, f"HPA metric {name} is not exported by the server")
            failures.check(((metric.get("pods") or {}).get("target") or {}).get("type") == "AverageValue", where,
                           "a Pods metric target must be an AverageValue")
        failures.check(hpa["spec"].get("minReplicas", 1) <= hpa["spec"]["maxReplicas"], where,
                       "HPA minReplicas > maxReplicas")


def check_training(failures, docs, train_flags):
    where = "overlay training"
    jobs = by_kind(docs, "Job")
    if not failures.check(len(jobs) == 1, where, "expected one Job"):
        return
    job = jobs[0]
    failures.check(job["spec"].get("completionMode") == "Indexed", where, "the training Job must be Indexed")
    failures.check(job["spec"].get("completions", 1) >= 1, where, "completions must be positive")
    pod_spec = job["spec"]["template"]["spec"]
    failures.check(pod_spec.get("restartPolicy") in ("Never", "OnFailure"), where, "Job pods must not restart Always")
    for container in pod_spec["containers"]:
        check_guaranteed_resources(failures, f"{where}, {container['name']}", container)
        check_restricted_security(failures, f"{where}, {container['name']}", pod_spec, container)
        script = " ".join(container.get("command") or []) + " " + " ".join(container.get("args") or [])
        failures.check("gitstar-train" in script, where, "the Job must run gitstar-train")
        failures.check("JOB_COMPLETION_INDEX" in script, where, "each index must use its own seed and output")
        failures.check(downward_cpu_env(container), where, "trainer workers must come from the CPU limit")
        for flag in sorted(set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", script))):
            failures.check(flag in train_flags, where, f"gitstar-train has no flag {flag}")
    claims = {c["metadata"]["name"] for c in by_kind(docs, "PersistentVolumeClaim")}
    for volume in pod_spec.get("volumes") or []:
        claim = (volume.get("persistentVolumeClaim") or {}).get("claimName")
        if claim:
            failures.check(claim in claims, where, f"PVC {claim} is not rendered")


def check_adapter(failures, docs, metrics):
    where = "prometheus-adapter"
    maps = by_kind(docs, "ConfigMap")
    if not failures.check(len(maps) == 1, where, "expected one ConfigMap"):
        return
    config = yaml.safe_load(maps[0]["data"]["config.yaml"])
    exposed = set()
    for rule in config.get("rules") or []:
        series = re.match(r"([a-z_:][a-z0-9_:]*)", rule["seriesQuery"]).group(1)
        failures.check(series in metrics, where, f"rule reads {series}, which the server does not export")
        overrides = (rule.get("resources") or {}).get("overrides") or {}
        failures.check(overrides.get("pod", {}).get("resource") == "pod", where, f"{series}: map the pod label")
        failures.check("<<.GroupBy>>" in rule.get("metricsQuery", ""), where, f"{series}: group by <<.GroupBy>>")
        exposed.add((rule.get("name") or {}).get("as", series))
    failures.check(SCALING_METRICS <= exposed, where, f"adapter must expose {sorted(SCALING_METRICS)}")


def check_compose(failures, compose, prometheus, flags):
    where = "deploy/compose.yaml"
    server = compose["services"].get("gitstar-server")
    if not failures.check(server is not None, where, "no gitstar-server service"):
        return
    failures.check(server.get("network_mode") == "host", where, "DDS needs the host network")
    failures.check(server.get("init") is True, where, "init: true, so SIGTERM reaches the server")
    failures.check(server.get("read_only") is True, where, "read_only root filesystem")
    failures.check(server.get("cap_drop") == ["ALL"], where, "cap_drop: [ALL]")
    command = [re.sub(r"\$\{[A-Z_]+:-([^}]*)\}", r"\1", str(a)) for a in server.get("command") or []]
    given = parse_flag_list(command)
    for name in given:
        failures.check(f"--{name}" in flags, where, f"gitstar-server has no flag --{name}")
    failures.check("dds" in given, where, "the compose server must mirror plans to DDS (--dds)")
    metrics_address = given.get("metrics-listen", "127.0.0.1:9464")
    targets = [t for job in prometheus.get("scrape_configs") or [] for sc in job.get("static_configs") or []
               for t in sc.get("targets") or []]
    failures.check(metrics_address in targets, where,
                   f"Prometheus scrapes {targets}, the server serves metrics on {metrics_address}")
    scraper = compose["services"].get("prometheus") or {}
    failures.check(scraper.get("network_mode") == "host", where, "Prometheus must share the host network")
    grace = float(given.get("grace-period", 5))
    stop = str(server.get("stop_grace_period", "10s"))
    failures.check(stop.endswith("s") and float(stop[:-1]) > grace, where,
                   f"stop_grace_period {stop} must exceed --grace-period {grace:g}")


def run_checks(rendered, compose, prometheus, flags, metrics, defaults, train_flags):
    failures = Failures()
    for overlay in FLEET_OVERLAYS:
        check_fleet(failures, overlay, rendered[overlay], flags, metrics, defaults)
    check_training(failures, rendered["training"], train_flags)
    check_adapter(failures, rendered["prometheus-adapter"], metrics)
    check_compose(failures, compose, prometheus, flags)
    return failures.messages


def self_test(rendered, compose, prometheus, flags, metrics, defaults, train_flags):
    """Each mutation must make run_checks fail: the checks can fail, and fail for the right reason."""

    def server_of(docs):
        return by_kind(docs, "Deployment")[0]["spec"]["template"]["spec"]["containers"][0]

    def pod_of(docs):
        return by_kind(docs, "Deployment")[0]["spec"]["template"]["spec"]

    mutations = {
        "probe port": lambda r, c: server_of(r["dev"])["readinessProbe"]["grpc"].update(port=50099),
        "probe on the tls port": lambda r, c: [server_of(r["dev"])[p]["grpc"].update(port=50051) for p in
                                               ("startupProbe", "readinessProbe", "livenessProbe")],
        "tls key from a configmap": lambda r, c: server_of(r["dev"])["args"].append(
            "--tls-key=/etc/gitstar/tls.key"),
        "writable secret mount": lambda r, c: [m.update(readOnly=False) for m in server_of(r["dev"])["volumeMounts"]
                                               if m["mountPath"] == "/etc/gitstar-token"],
        "no health port under tls": lambda r, c: server_of(r["dev"]).update(
            args=[a for a in server_of(r["dev"])["args"] if not str(a).startswith("--health-listen")]),
        "missing limits": lambda r, c: server_of(r["production"])["resources"].pop("limits"),
        "fractional cpu": lambda r, c: [server_of(r["dev"])["resources"][k].update(cpu="1500m")
                                        for k in ("limits", "requests")],
        "root filesystem writable": lambda r, c: server_of(r["dev"])["securityContext"].update(
            readOnlyRootFilesystem=False),
        "capabilities kept": lambda r, c: server_of(r["dev"])["securityContext"].pop("capabilities"),
        "short grace": lambda r, c: pod_of(r["production"]).update(terminationGracePeriodSeconds=30),
        "fixed workers": lambda r, c: server_of(r["dev"])["args"].append("--workers=8"),
        "unknown flag": lambda r, c: server_of(r["dev"])["args"].append("--no-such-flag=1"),
        "cpu hpa": lambda r, c: by_kind(r["dev"], "HorizontalPodAutoscaler")[0]["spec"].update(
            metrics=[{"type": "Resource", "resource": {"name": "cpu"}}]),
        "no headless": lambda r, c: [s["spec"].pop("clusterIP", None) for s in by_kind(r["dev"], "Service")],
        "no pdb": lambda r, c: r["production"].remove(by_kind(r["production"], "PodDisruptionBudget")[0]),
        "job not indexed": lambda r, c: by_kind(r["training"], "Job")[0]["spec"].pop("completionMode"),
        "unknown trainer flag": lambda r, c: by_kind(r["training"], "Job")[0]["spec"]["template"]["spec"][
            "containers"][0]["args"].append("--server-slot 8"),
        "compose bridge network": lambda r, c: c["services"]["gitstar-server"].pop("network_mode"),
        "nested config mount": lambda r, c: server_of(r["dev"])["volumeMounts"][1].update(
            mountPath="/etc/gitstar/scenes"),
    }
    problems = []
    for name, mutate in mutations.items():
        broken, broken_compose = copy.deepcopy(rendered), copy.deepcopy(compose)
        mutate(broken, broken_compose)
        if not run_checks(broken, broken_compose, prometheus, flags, metrics, defaults, train_flags):
            problems.append(f"self-test: the '{name}' mutation was not detected")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server-binary", help="gitstar-server to read the accepted flags from")
    parser.add_argument("--train-binary", help="gitstar-train to read the training Job's accepted flags from")
    parser.add_argument("--self-test", action="store_true", help="also check that broken manifests are caught")
    options = parser.parse_args()

    if shutil.which("kubectl") is None:
        print("SKIP: kubectl is not installed (deploy/install-deps.sh installs kubernetes-client)")
        return 77
    binary = options.server_binary if options.server_binary and os.path.exists(options.server_binary) else None
    flags = accepted_flags(binary)
    trainer = options.train_binary if options.train_binary and os.path.exists(options.train_binary) else None
    train_flags = trainer_flags(trainer)
    metrics = exported_metrics()
    defaults = server_defaults()
    print(f"flags from {'`' + binary + ' --help`' if binary else 'server source'}: {len(flags)}; "
          f"exported gitstar_* metrics: {len(metrics)}")
    if not flags or not metrics:
        print("FAIL: could not read the server's flags or metrics")
        return 1

    rendered = {}
    for overlay in OVERLAYS:
        rendered[overlay] = render(os.path.join(DEPLOY, "k8s", "overlays", overlay))
        print(f"rendered overlays/{overlay}: " + ", ".join(sorted(f"{d['kind']}/{d['metadata']['name']}"
                                                                  for d in rendered[overlay])))
    rendered["prometheus-adapter"] = render(os.path.join(DEPLOY, "k8s", "prometheus-adapter"))
    with open(os.path.join(DEPLOY, "compose.yaml"), encoding="utf-8") as f:
        compose = yaml.safe_load(f)
    with open(os.path.join(DEPLOY, "prometheus", "prometheus.yml"), encoding="utf-8") as f:
        prometheus = yaml.safe_load(f)

    problems = run_checks(rendered, compose, prometheus, flags, metrics, defaults, train_flags)
    for overlay in OVERLAYS:
        problems += [f"overlay {overlay}: {error}" for error in typed_decode_errors(rendered[overlay])]
    broken = copy.deepcopy(rendered["dev"])
    by_kind(broken, "Deployment")[0]["spec"]["template"]["spec"]["terminationGracePeriodSeconds"] = "long"
    if options.self_test and not typed_decode_errors(broken):
        problems.append("self-test: a string terminationGracePeriodSeconds decoded without error")
    if options.self_test and not problems:
        problems = self_test(rendered, compose, prometheus, flags, metrics, defaults, train_flags)
    for problem in problems:
        print("FAIL: " + problem)
    if problems:
        return 1
    print("PASS: all deployment structure checks" + (" and self-test mutations" if options.self_test else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())

# gitstar-server plus a Prometheus that scrapes it, for one robot computer.
#
#   deploy/build-image.sh --binaries host        # or without --binaries: compile inside the image
#   docker compose -f deploy/compose.yaml up -d  # podman-compose: see docs/deploy.md (Debian's 1.0.3)
#   gitstar --server 127.0.0.1:50051 health
#   docker compose -f deploy/compose.yaml --profile dashboards up -d   # adds Grafana on 127.0.0.1:3000
#
# Every service uses the host network: DDS discovery (multicast on the host's interfaces) then reaches ROS 2
# nodes on the same machine and LAN, and the gRPC and metrics ports stay on loopback unless you change
# GITSTAR_LISTEN. See docs/deploy.md.
name: gitstar

services:
  gitstar-server:
    image: ${GITSTAR_IMAGE:-localhost/gitstar-server:latest}
    network_mode: host
    init: true
    restart: unless-stopped
    command:
      - --listen=${GITSTAR_LISTEN:-127.0.0.1:50051}
      - --metrics-listen=${GITSTAR_METRICS_LISTEN:-127.0.0.1:9464}
      - --workers=${GITSTAR_WORKERS:-0}
      - --max-budget=${GITSTAR_MAX_BUDGET:-30}
      - --grace-period=${GITSTAR_GRACE_PERIOD:-30}
      - --dds
      - --dds-domain=${ROS_DOMAIN_ID:-0}
    environment:
      GITSTAR_SERVER: ${GITSTAR_LISTEN:-127.0.0.1:50051}
      # To pin DDS to an interface or list unicast peers, add a Cyclone DDS configuration here, e.g.
      # CYCLONEDDS_URI: '<CycloneDDS><Domain><General><Interfaces><NetworkInterface name="eth0"/></Interfaces></General></Domain></CycloneDDS>'
    user: "10001:10001"
    read_only: true
    tmpfs:
      - /tmp:size=64m
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    ulimits:
      nofile: {soft: 20000, hard: 20000}
    # > grace-period + a few seconds to cancel and send final updates.
    stop_grace_period: 45s
    healthcheck:
      test: ["CMD", "/usr/local/bin/gitstar", "health", "--timeout", "3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 10s

  prometheus:
    image: ${PROMETHEUS_IMAGE:-docker.io/prom/prometheus:v2.42.0}
    network_mode: host
    restart: unless-stopped
    command:
      - --config.file=/etc/prometheus/prometheus.yml
      - --storage.tsdb.path=/prometheus
      - --storage.tsdb.retention.time=15d
      - --web.listen-address=127.0.0.1:${PROMETHEUS_PORT:-19090}
    volumes:
      - ./prometheus:/etc/prometheus:ro
      - prometheus-data:/prometheus
    depends_on:
      - gitstar-server

  grafana:
    image: ${GRAFANA_IMAGE:-docker.io/grafana/grafana:9.5.3}
    profiles: [dashboards]
    network_mode: host
    restart: unless-stopped
    environment:
      GF_SERVER_HTTP_ADDR: 127.0.0.1
      GF_SERVER_HTTP_PORT: ${GRAFANA_PORT:-3000}
      GF_AUTH_ANONYMOUS_ENABLED: "true"
      GF_AUTH_ANONYMOUS_ORG_ROLE: Viewer
      PROMETHEUS_URL: http://127.0.0.1:${PROMETHEUS_PORT:-19090}
    volumes:
      - ./grafana/provisioning:/etc/grafana/provisioning:ro
      - ./grafana/dashboards:/var/lib/grafana/dashboards:ro
    depends_on:
      - prometheus

volumes:
  prometheus-data: {}

# Prometheus for deploy/compose.yaml: both containers share the host network, so the server's metrics are on
# loopback. Checked by `promtool check config` in the deploy tests.
global:
  scrape_interval: 5s
  evaluation_interval: 5s
rule_files:
  # Relative to this file: /etc/prometheus/ in the container.
  - gitstar-rules.yml
scrape_configs:
  - job_name: gitstar-server
    metrics_path: /metrics
    static_configs:
      - targets: ["127.0.0.1:9464"]
        labels:
          instance: gitstar-server

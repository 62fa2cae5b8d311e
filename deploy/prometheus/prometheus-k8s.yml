# Prometheus scrape config for a cluster: finds the gitstar pods by their prometheus.io annotations and keeps
# the namespace and pod labels that prometheus-adapter maps to Kubernetes objects. Needs upstream Prometheus:
# Debian's build leaves out Kubernetes discovery, so `promtool check config` there rejects this file.
global:
  scrape_interval: 15s
  evaluation_interval: 15s
rule_files:
  # Relative to this file: /etc/prometheus/ in the container.
  - gitstar-rules.yml
scrape_configs:
  - job_name: gitstar-pods
    kubernetes_sd_configs:
      - role: pod
    relabel_configs:
      - source_labels: [__meta_kubernetes_pod_label_app_kubernetes_io_name]
        regex: gitstar-server
        action: keep
      - source_labels: [__meta_kubernetes_pod_annotation_prometheus_io_scrape]
        regex: "true"
        action: keep
      - source_labels: [__meta_kubernetes_pod_annotation_prometheus_io_path]
        regex: (.+)
        target_label: __metrics_path__
      - source_labels: [__address__, __meta_kubernetes_pod_annotation_prometheus_io_port]
        regex: ([^:]+)(?::\d+)?;(\d+)
        replacement: $1:$2
        target_label: __address__
      - source_labels: [__meta_kubernetes_namespace]
        target_label: namespace
      - source_labels: [__meta_kubernetes_pod_name]
        target_label: pod

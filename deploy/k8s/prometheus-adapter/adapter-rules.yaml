# Exposes the server's queue and in-flight gauges per pod as custom metrics, under their own names:
#   kubectl get --raw "/apis/custom.metrics.k8s.io/v1beta1/namespaces/gitstar/pods/*/gitstar_queue_depth"
# Prometheus must scrape the pods with namespace and pod labels (deploy/prometheus/prometheus-k8s.yml does).
apiVersion: v1
kind: ConfigMap
metadata:
  name: adapter-config
  labels:
    app.kubernetes.io/name: prometheus-adapter
    app.kubernetes.io/part-of: gitstar
data:
  config.yaml: |
    rules:
      - seriesQuery: 'gitstar_queue_depth{namespace!="",pod!=""}'
        resources:
          overrides:
            namespace: {resource: "namespace"}
            pod: {resource: "pod"}
        name:
          matches: "^gitstar_queue_depth$"
          as: "gitstar_queue_depth"
        # A gauge: average over the scrape jitter instead of taking one sample.
        metricsQuery: 'sum(avg_over_time(<<.Series>>{<<.LabelMatchers>>}[1m])) by (<<.GroupBy>>)'
      - seriesQuery: 'gitstar_inflight_plans{namespace!="",pod!=""}'
        resources:
          overrides:
            namespace: {resource: "namespace"}
            pod: {resource: "pod"}
        name:
          matches: "^gitstar_inflight_plans$"
          as: "gitstar_inflight_plans"
        metricsQuery: 'sum(avg_over_time(<<.Series>>{<<.LabelMatchers>>}[1m])) by (<<.GroupBy>>)'

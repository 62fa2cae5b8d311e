# Grafana datasource for deploy/compose.yaml (PROMETHEUS_URL is set there).
apiVersion: 1
datasources:
  - name: Prometheus
    uid: gitstar-prometheus
    type: prometheus
    access: proxy
    url: ${PROMETHEUS_URL}
    isDefault: true

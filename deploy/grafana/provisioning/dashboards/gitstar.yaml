apiVersion: 1
providers:
  - name: gitstar
    folder: gitstar
    type: file
    disableDeletion: true
    options:
      path: /var/lib/grafana/dashboards

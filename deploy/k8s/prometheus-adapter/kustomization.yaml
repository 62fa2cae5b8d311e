# Rules for prometheus-adapter (kubernetes-sigs/prometheus-adapter), which serves the custom metrics API the
# HPA reads. Install the adapter itself from its chart or manifests, then point it at this ConfigMap
# (--config=/etc/adapter/config.yaml), in the adapter's namespace.
namespace: monitoring
resources:
  - adapter-rules.yaml

# One small pod for trying the service on a laptop cluster (kind, k3d, minikube): 1 CPU, no autoscaling headroom.
namespace: gitstar-dev
bases:
  - ../../base
resources:
  - namespace.yaml
patchesStrategicMerge:
  - deployment-small.yaml
  - hpa-small.yaml

apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: gitstar-server
spec:
  maxUnavailable: 2

# Voluntary disruptions (node drains, upgrades) take at most one planning pod at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: gitstar-server
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: gitstar-server

apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: gitstar-server
spec:
  minReplicas: 1
  maxReplicas: 2

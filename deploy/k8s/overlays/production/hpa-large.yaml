apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: gitstar-server
spec:
  minReplicas: 3
  maxReplicas: 30

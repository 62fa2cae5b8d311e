# Scale on queued plans per pod, never on CPU: an anytime planner uses every core until its budget ends, so CPU
# is always near 100 % and says nothing about load. gitstar_queue_depth reaches the custom metrics API through
# prometheus-adapter (deploy/k8s/prometheus-adapter). Scaling helps only new connections; the headless Service and
# the server's maximum connection age spread existing clients onto new pods.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: gitstar-server
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: gitstar-server
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Pods
      pods:
        metric:
          name: gitstar_queue_depth
        target:
          type: AverageValue
          # Queued plans per pod; with 2 workers a queue of 2 means a request waits about one budget.
          averageValue: "2"
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 30
      policies:
        - type: Pods
          value: 2
          periodSeconds: 60
    scaleDown:
      # Slow: removing a pod waits for its plans to drain.
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 120

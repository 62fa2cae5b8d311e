# Two Services over the same pods.
# - gitstar-server-headless (clusterIP: None): DNS returns every ready pod, so a gRPC client with
#   dns:///gitstar-server-headless.<ns>.svc.cluster.local:50051 and the round_robin policy spreads its plans over
#   the fleet (one HTTP/2 connection per pod). The server's maximum connection age makes clients re-resolve.
# - gitstar-server (ClusterIP): one virtual IP for simple clients and tools; balances per connection only.
apiVersion: v1
kind: Service
metadata:
  name: gitstar-server-headless
  labels:
    app.kubernetes.io/name: gitstar-server
spec:
  clusterIP: None
  # Pods that are draining are not returned; clients only see servers that accept plans.
  publishNotReadyAddresses: false
  selector:
    app.kubernetes.io/name: gitstar-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
---
apiVersion: v1
kind: Service
metadata:
  name: gitstar-server
  labels:
    app.kubernetes.io/name: gitstar-server
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: gitstar-server
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
    - name: metrics
      port: 9464
      targetPort: metrics
      protocol: TCP

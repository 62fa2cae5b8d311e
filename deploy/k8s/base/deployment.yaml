# The planning fleet. Every number that must agree with the server is checked by
# tests/integration/deploy_k8s_structure.py against the rendered overlays.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: gitstar-server
  labels:
    app.kubernetes.io/name: gitstar-server
    app.kubernetes.io/component: planner
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: gitstar-server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: gitstar-server
        app.kubernetes.io/component: planner
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      # > preStop (5 s) + grace-period (30 s: running plans finish) + cancel and final updates (5 s) + shutdown
      # (1 s), and max-budget (30 s) fits inside the grace period, so no plan is cut that started before SIGTERM.
      terminationGracePeriodSeconds: 75
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: gitstar-server
      containers:
        - name: server
          image: gitstar-server
          imagePullPolicy: IfNotPresent
          args:
            - --config=/etc/gitstar/server.toml
            - --listen=0.0.0.0:50051
            - --metrics-listen=0.0.0.0:9464
            # One planning thread per whole CPU of the limit; the Downward API rounds the limit up to cores.
            - --workers=$(GITSTAR_CPU_LIMIT)
          env:
            - name: GITSTAR_CPU_LIMIT
              valueFrom:
                resourceFieldRef:
                  containerName: server
                  resource: limits.cpu
                  divisor: "1"
            # The CLI in the hooks and in `kubectl exec` talks to the local server.
            - name: GITSTAR_SERVER
              value: 127.0.0.1:50051
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: metrics
              containerPort: 9464
              protocol: TCP
          # Guaranteed QoS: requests equal limits, whole CPUs (exclusive cores under the static CPU manager).
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 2Gi
          # grpc.health.v1 on the plaintext gRPC port (Kubernetes >= 1.24). The startup probe gives the scene
          # preload up to 2 minutes before liveness takes over.
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            timeoutSeconds: 2
            failureThreshold: 60
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          lifecycle:
            postStart:
              exec:
                command: ["/bin/sh", "/etc/gitstar/preload-scenes.sh"]
            # Let the endpoint controllers drop the pod before the server starts refusing new plans.
            preStop:
              exec:
                command: ["/bin/sleep", "5"]
          securityContext:
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: config
              mountPath: /etc/gitstar
              readOnly: true
            - name: scenes
              mountPath: /etc/gitstar-scenes
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: config
          configMap:
            name: gitstar-server-config
        - name: scenes
          configMap:
            name: gitstar-scenes
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 64Mi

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
            # TLS and the bearer token from Secrets (docs/deploy.md §6 shows how to create them). Probes use the
            # plaintext health port, which serves only grpc.health.v1.Health.
            - --tls-cert=/etc/gitstar-tls/tls.crt
            - --tls-key=/etc/gitstar-tls/tls.key
            - --token-file=/etc/gitstar-token/token
            - --health-listen=0.0.0.0:50052
            # Clients reconnect (and re-resolve the headless Service) every 5 minutes, so a scale-up gets traffic.
            # Streams in flight get max-budget + 30 s to finish first.
            - --max-connection-age=300
            # One planning thread per whole CPU of the limit; the Downward API rounds the limit up to cores.
            - --workers=$(GITSTAR_CPU_LIMIT)
          env:
            - name: GITSTAR_CPU_LIMIT
              valueFrom:
                resourceFieldRef:
                  containerName: server
                  resource: limits.cpu
                  divisor: "1"
            # The CLI in the hooks and in `kubectl exec` talks to the local server over TLS, checking the
            # certificate against the Service name it carries, with the same token file.
            - name: GITSTAR_SERVER
              value: 127.0.0.1:50051
            - name: GITSTAR_TLS_CA
              value: /etc/gitstar-tls/ca.crt
            - name: GITSTAR_TLS_SERVER_NAME
              value: gitstar-server
            - name: GITSTAR_TOKEN_FILE
              value: /etc/gitstar-token/token
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: metrics
              containerPort: 9464
              protocol: TCP
            - name: health
              containerPort: 50052
              protocol: TCP
          # Guaranteed QoS: requests equal limits, whole CPUs (exclusive cores under the static CPU manager).
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 2Gi
          # grpc.health.v1 on the plaintext health port (Kubernetes >= 1.24; kubelet grpc probes cannot do TLS or
          # send a token). It mirrors the main server: NOT_SERVING during the drain. The startup probe gives
          # the scene preload up to 2 minutes before liveness takes over.
          startupProbe:
            grpc:
              port: 50052
            periodSeconds: 2
            timeoutSeconds: 2
            failureThreshold: 60
          readinessProbe:
            grpc:
              port: 50052
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50052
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
            - name: tls
              mountPath: /etc/gitstar-tls
              readOnly: true
            - name: token
              mountPath: /etc/gitstar-token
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
        # Created by the operator, never kept in git: tls.crt, tls.key and ca.crt (the CA clients trust).
        # Rotation: replace the Secret, then `kubectl rollout restart` (the server reads the files at start).
        - name: tls
          secret:
            secretName: gitstar-server-tls
            defaultMode: 0440
        - name: token
          secret:
            secretName: gitstar-server-token
            defaultMode: 0440
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 64Mi

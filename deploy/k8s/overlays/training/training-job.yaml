# gitstar-train in the server image. Index i writes /out/seed-i and uses seed i+1; a restarted pod resumes from
# its newest checkpoint. By default each trainer evaluates on the planning fleet (the base Deployment) through the
# Evaluate RPC: --servers points at the headless Service, whose DNS name resolves to every ready pod, and the
# trainer keeps GITSTAR_TRAIN_SERVER_SLOTS calls in flight over them (about pods x workers; more only queue, and
# the queue-depth HPA then adds pods). A lost pod's jobs are retried on the others. Set GITSTAR_TRAIN_SERVERS to ""
# to evaluate on the trainer pod's own CPUs instead (then raise its CPU limit: --workers follows it).
apiVersion: batch/v1
kind: Job
metadata:
  name: gitstar-train
  labels:
    app.kubernetes.io/name: gitstar-train
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: gitstar-train
    spec:
      restartPolicy: OnFailure
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: trainer
          image: gitstar-server
          imagePullPolicy: IfNotPresent
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              out="/out/seed-${JOB_COMPLETION_INDEX}"
              set -- --out "$out" --seed "$((JOB_COMPLETION_INDEX + 1))" --budget-hours "$GITSTAR_TRAIN_BUDGET_HOURS"
              if [ -n "$GITSTAR_TRAIN_SERVERS" ]; then
                set -- "$@" --servers "$GITSTAR_TRAIN_SERVERS" --server-slots "$GITSTAR_TRAIN_SERVER_SLOTS"
              else
                set -- "$@" --workers "$GITSTAR_CPU_LIMIT"
              fi
              if ls "$out"/checkpoints/* >/dev/null 2>&1; then set -- "$@" --resume "$out"; fi
              exec /usr/local/bin/gitstar-train "$@"
          env:
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
            - name: GITSTAR_CPU_LIMIT
              valueFrom:
                resourceFieldRef:
                  containerName: trainer
                  resource: limits.cpu
                  divisor: "1"
            - name: GITSTAR_TRAIN_BUDGET_HOURS
              value: "6"
            - name: GITSTAR_TRAIN_SERVERS
              value: dns:///gitstar-server-headless.gitstar.svc.cluster.local:50051
            - name: GITSTAR_TRAIN_SERVER_SLOTS
              value: "8"
            # The fleet requires TLS and its bearer token (base Deployment); the certificate names the headless
            # Service, so the target's host name verifies it.
            - name: GITSTAR_TLS_CA
              value: /etc/gitstar-tls/ca.crt
            - name: GITSTAR_TOKEN_FILE
              value: /etc/gitstar-token/token
          # Enough for the GP and the RPCs; the fleet does the planning.
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "1"
              memory: 1Gi
          securityContext:
            runAsNonRoot: true
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: output
              mountPath: /out
            - name: tls
              mountPath: /etc/gitstar-tls
              readOnly: true
            - name: token
              mountPath: /etc/gitstar-token
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: output
          persistentVolumeClaim:
            claimName: gitstar-train-output
        # The servers' Secrets (docs/deploy.md §6); the trainer needs only the CA, never the server's key.
        - name: tls
          secret:
            secretName: gitstar-server-tls
            defaultMode: 0440
            items:
              - key: ca.crt
                path: ca.crt
        - name: token
          secret:
            secretName: gitstar-server-token
            defaultMode: 0440
        - name: tmp
          emptyDir: {}

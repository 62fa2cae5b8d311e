# gitstar-train in the server image. Index i writes /out/seed-i and uses seed i+1; a restarted pod resumes from
# its newest checkpoint. Once gitstar-train supports remote evaluation, replace --workers by
#   --servers=dns:///gitstar-server-headless.gitstar.svc.cluster.local:50051
# and give the trainer pods 1 CPU: the planning fleet then does the evaluations.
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
              set -- --out "$out" --seed "$((JOB_COMPLETION_INDEX + 1))" --workers "$GITSTAR_CPU_LIMIT" \
                --budget-hours "$GITSTAR_TRAIN_BUDGET_HOURS"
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
          resources:
            requests:
              cpu: "4"
              memory: 4Gi
            limits:
              cpu: "4"
              memory: 4Gi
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
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: output
          persistentVolumeClaim:
            claimName: gitstar-train-output
        - name: tmp
          emptyDir: {}

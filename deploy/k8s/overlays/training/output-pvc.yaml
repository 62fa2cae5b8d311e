# Checkpoints and results of every index. ReadWriteMany because the indexes may run on different nodes; on a
# single-node cluster ReadWriteOnce works too.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: gitstar-train-output
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 5Gi

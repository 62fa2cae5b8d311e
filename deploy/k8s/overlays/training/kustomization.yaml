# RGP heuristic training as an Indexed Job: each index runs an independent genetic-programming search with its
# own seed and checkpoint directory on a shared volume. Apply next to (or without) the planning fleet.
namespace: gitstar
commonLabels:
  app.kubernetes.io/part-of: gitstar
resources:
  - namespace.yaml
  - output-pvc.yaml
  - training-job.yaml
images:
  - name: gitstar-server
    newName: localhost/gitstar-server
    newTag: latest

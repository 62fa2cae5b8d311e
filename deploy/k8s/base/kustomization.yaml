# gitstar-server on Kubernetes: the base every overlay builds on.
# Render with `kubectl kustomize deploy/k8s/overlays/<name>`.
# Written for kustomize v2.0.3 (kubectl 1.20, Debian 12) as well as current kustomize.
commonLabels:
  app.kubernetes.io/part-of: gitstar
resources:
  - deployment.yaml
  - services.yaml
  - pdb.yaml
  - hpa.yaml
configMapGenerator:
  # A changed config gets a new name (hash suffix), so the Deployment rolls out.
  - name: gitstar-server-config
    files:
      - config/server.toml
      - config/preload-scenes.sh
  # Scenes stored by the postStart hook at every pod start; add yours here (protobuf JSON or text format).
  - name: gitstar-scenes
    files:
      - config/scenes/workcell.json
images:
  - name: gitstar-server
    newName: localhost/gitstar-server
    newTag: latest

# The production fleet: 4-CPU pods (4 workers each), at least 3 of them, up to 30 under load.
# Pin the image by digest or version tag here (`images:`) when you push it to your registry.
namespace: gitstar
bases:
  - ../../base
resources:
  - namespace.yaml
patchesStrategicMerge:
  - deployment-large.yaml
  - hpa-large.yaml
  - pdb-large.yaml
images:
  # The base already maps the placeholder to localhost/gitstar-server; re-map that name.
  - name: localhost/gitstar-server
    newName: registry.example.com/robotics/gitstar-server
    newTag: "0.1.0"

apiVersion: apps/v1
kind: Deployment
metadata:
  name: gitstar-server
spec:
  replicas: 3
  template:
    spec:
      containers:
        - name: server
          imagePullPolicy: Always
          resources:
            requests:
              cpu: "4"
              memory: 4Gi
            limits:
              cpu: "4"
              memory: 4Gi

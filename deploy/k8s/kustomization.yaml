# kubectl apply -k deploy/k8s   (after the Secrets: see docs/deployment.md)
# The Secrets are not listed: generate them with make-secret.sh (secret.example.yaml is a template).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: evosig
resources:
  - configmap.yaml
  - pvc.yaml
  - service.yaml
  - master-job.yaml
  - workers-deployment.yaml

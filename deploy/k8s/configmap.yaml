# The experiment, as an ExperimentConfig in protobuf text format. Fields given here override the
# named preset (smoke, demo, paper); repeated fields replace the preset's list. The master reads it
# only when it starts a new run: a resumed run keeps RUN_DIR/config.textproto.
apiVersion: v1
kind: ConfigMap
metadata:
  name: evosig-config
  labels:
    app.kubernetes.io/name: evosig
data:
  experiment.textproto: |
    preset: "paper"
    name: "paper-k8s"
    seed: 1

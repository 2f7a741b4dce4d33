# Stateless workers: scale freely (kubectl scale deployment/evosig-worker --replicas=N).
#
# While the master pod is replaced, workers reconnect to tcp://evosig-master:5555 with back-off (a
# pause). A worker exits 0 when the run is finished, or after --max-silence without a master. A
# Deployment allows only restartPolicy Always, which fits: an exited worker is restarted and
# reconnects, so a master that was away longer than max-silence still gets its workers back. (A Job of
# workers would not: once one pod exits 0, a work-queue Job creates no new pods.) When the run is
# finished, scale to 0 or delete the Deployment; otherwise the workers keep restarting with back-off
# ("Completed"/"CrashLoopBackOff"). A worker refused by the master (exit 3: other build or key) also
# restarts with back-off: look at its log.
# On SIGTERM (scale down, rollout) a worker just stops; the master re-dispatches its tasks.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: evosig-worker
  labels:
    app.kubernetes.io/name: evosig
    app.kubernetes.io/component: worker
spec:
  replicas: 4
  selector:
    matchLabels:
      app.kubernetes.io/name: evosig
      app.kubernetes.io/component: worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: evosig
        app.kubernetes.io/component: worker
    spec:
      restartPolicy: Always
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: worker
          image: evosig:dev       # the same image (same build id) as the master, or the master refuses it
          imagePullPolicy: IfNotPresent
          command: ["evosig-worker"]
          args:
            - --connect
            - tcp://evosig-master:5555
            - --capacity
            - "2"
            - --max-silence
            - "600"
            - --master-key
            - /etc/evosig/keys/master.pub
            - --key
            - /etc/evosig/keys/worker.key
          resources:              # one simulation at a time per worker process: one core each
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 512Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
          volumeMounts:
            - name: keys
              mountPath: /etc/evosig/keys
              readOnly: true
      volumes:
        - name: keys
          secret:
            secretName: evosig-worker-curve
            defaultMode: 0440
            optional: false       # the default, said aloud: podman 4.3 kube play crashes without it
            items:
              - key: master.pub
                path: master.pub
              - key: worker.key
                path: worker.key

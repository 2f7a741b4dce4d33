# The master: one pod of a Job, on the run directory's PVC, reachable as Service evosig-master:5555.
#
# Run or resume: on every start the command looks at /data/run. With config.textproto there it runs
# `evosig-master resume`, otherwise `evosig-master run --config` from the ConfigMap. On SIGTERM
# (pod deletion, eviction, node drain) the master writes a checkpoint and exits 0 well inside
# terminationGracePeriodSeconds. Because a Job counts a pod that exits 0 as the Job's success, the
# wrapper turns "exited 0 but the run has no results yet" into exit code 75 (EX_TEMPFAIL); the
# podFailurePolicy ignores 75 and disruptions (no backoffLimit used up), so the Job starts a new pod,
# which resumes from the checkpoint. Exit 2 (bad config/usage) fails the Job at once; exit 1
# (failure) is retried up to backoffLimit times.
apiVersion: batch/v1
kind: Job
metadata:
  name: evosig-master
  labels:
    app.kubernetes.io/name: evosig
    app.kubernetes.io/component: master
spec:
  completions: 1
  parallelism: 1
  backoffLimit: 4
  podFailurePolicy:
    rules:
      - action: Ignore            # evicted / preempted / node drained: not the master's fault
        onPodConditions:
          - type: DisruptionTarget
      - action: Ignore            # checkpointed on SIGTERM, run unfinished: start a new pod that resumes
        onExitCodes:
          containerName: master
          operator: In
          values: [75]
      - action: FailJob           # bad configuration or usage: retrying cannot help
        onExitCodes:
          containerName: master
          operator: In
          values: [2]
  template:
    metadata:
      labels:
        app.kubernetes.io/name: evosig
        app.kubernetes.io/component: master
    spec:
      restartPolicy: Never        # required by podFailurePolicy; a new pod is created instead
      terminationGracePeriodSeconds: 60
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: master
          image: evosig:dev       # built from deploy/docker/Dockerfile; push it to your registry
          imagePullPolicy: IfNotPresent
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -u
              run=/data/run
              # CURVE keys come from the Secret: the master's pair and the authorized worker keys.
              mkdir -p "$run/keys/authorized"
              # install, not cp: a resumed pod finds the copies of the last pod, and cp cannot
              # overwrite a copy of a 0440 Secret file (read-only to its owner).
              install -m 600 /etc/evosig/keys/master.key "$run/keys/master.key"
              install -m 644 /etc/evosig/keys/master.pub "$run/keys/master.pub"
              for f in /etc/evosig/keys/authorized-*.pub; do
                [ -e "$f" ] && install -m 644 "$f" "$run/keys/authorized/${f##*/authorized-}"
              done
              if [ -f "$run/config.textproto" ]; then
                set -- resume "$run"
              else
                set -- run --config /etc/evosig/config/experiment.textproto --out "$run"
              fi
              echo "evosig-master $*"
              evosig-master "$@" --bind 'tcp://*:5555' --curve --local-workers 0 &
              pid=$!
              # bash is PID 1 here: forward the signals the master checkpoints on.
              trap 'kill -TERM $pid 2>/dev/null' TERM
              trap 'kill -INT $pid 2>/dev/null' INT
              trap 'kill -USR1 $pid 2>/dev/null' USR1
              wait $pid; rc=$?
              while kill -0 $pid 2>/dev/null; do wait $pid; rc=$?; done
              if [ "$rc" -eq 0 ] && ! compgen -G "$run/results/*.csv" > /dev/null; then
                echo "checkpointed before the end; exit 75 so that the Job starts a pod that resumes"
                exit 75
              fi
              exit "$rc"
          ports:
            - name: zmq
              containerPort: 5555
              protocol: TCP
          env:
            - name: MPLCONFIGDIR  # matplotlib (the report) needs a writable config dir
              value: /tmp
          readinessProbe:         # the master publishes its endpoint once it is bound
            exec:
              command: ["test", "-s", "/data/run/master.endpoint"]
            periodSeconds: 5
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
          volumeMounts:
            - name: run
              mountPath: /data
            - name: config
              mountPath: /etc/evosig/config
              readOnly: true
            - name: keys
              mountPath: /etc/evosig/keys
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: run
          persistentVolumeClaim:
            claimName: evosig-run
        - name: config
          configMap:
            name: evosig-config
            items:
              - key: experiment.textproto
                path: experiment.textproto
        - name: keys
          secret:
            secretName: evosig-master-curve
            defaultMode: 0440     # group-readable: fsGroup 10001 owns the files
            optional: false       # the default, said aloud: podman 4.3 kube play crashes without it
        - name: tmp
          emptyDir: {}

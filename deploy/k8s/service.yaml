# Stable DNS name for the workers: tcp://evosig-master:5555 (ZeroMQ resolves it at connect time).
apiVersion: v1
kind: Service
metadata:
  name: evosig-master
  labels:
    app.kubernetes.io/name: evosig
    app.kubernetes.io/component: master
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: evosig
    app.kubernetes.io/component: master
  ports:
    - name: zmq
      port: 5555
      targetPort: zmq
      protocol: TCP

# Joins the parts of render-job.yaml once it is complete:
#   kubectl wait --for=condition=complete job/inbetween-render --timeout=24h && kubectl apply -f deploy/render-concat-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: inbetween-concat
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: concat
          image: registry.example.com/inbetween-render:latest
          command: ["sh", "-c", "npx --no-install inbetween concat /out/part-*.mp4 -o /out/full.mp4"]
          volumeMounts:
            - { name: out, mountPath: /out }
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: inbetween-render-out }

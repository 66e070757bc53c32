# A Kubernetes Indexed Job that renders one scene in PARTS parts, one pod per part (docs/render-farm.md).
# Kubernetes gives each pod JOB_COMPLETION_INDEX = 0 … completions − 1; deploy/render-part.sh turns
# it into `inbetween render --part INDEX/PARTS`. Keep PARTS equal to `completions`.
# The scene comes from a ConfigMap (kubectl create configmap inbetween-scene --from-file=scene.inbetween.json),
# the parts go to a ReadWriteMany volume, and the Job after it (render-concat-job.yaml) joins them.
apiVersion: batch/v1
kind: Job
metadata:
  name: inbetween-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2   # a failed part is retried on its own; the others keep their output
  maxFailedIndexes: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.com/inbetween-render:latest   # built from deploy/Dockerfile
          env:
            - name: PARTS
              value: "8"
            - name: SCENE
              value: /scene/scene.inbetween.json
            - name: OUT_DIR
              value: /out
            - name: RENDER_ARGS
              value: "--size 1920x1080"
          resources:
            requests: { cpu: "2", memory: 2Gi }
          volumeMounts:
            - { name: scene, mountPath: /scene, readOnly: true }
            - { name: out, mountPath: /out }
      volumes:
        - name: scene
          configMap: { name: inbetween-scene }
        - name: out
          persistentVolumeClaim: { claimName: inbetween-render-out }

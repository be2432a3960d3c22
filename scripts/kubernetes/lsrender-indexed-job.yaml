# A LightShop sequence as a Kubernetes Indexed Job (docs/farm.md): pod K of N renders frames
# A+K, A+K+N, … (`lsrender --shard K/N`, K from JOB_COMPLETION_INDEX). Frames on disk are skipped
# and written atomically, so a failed pod is simply retried (backoffLimitPerIndex).
#
#   kubectl apply -f scripts/kubernetes/lsrender-indexed-job.yaml
#   kubectl wait --for=condition=complete job/lsrender-sequence --timeout=24h
#
# Change the image (one with lsrender and the scene, shader and light fields under /work), the
# frame range, `completions` and SHARDS (they must agree) and the volume holding /work.
apiVersion: batch/v1
kind: Job
metadata:
  name: lsrender-sequence
spec:
  completionMode: Indexed
  completions: 8          # N: the number of shards
  parallelism: 8          # how many pods run at once
  backoffLimitPerIndex: 3 # retries per shard (Kubernetes 1.29+; use backoffLimit before)
  maxFailedIndexes: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: lsrender
          image: registry.example.org/lightshop:latest
          workingDir: /work
          env:
            - name: SHARDS
              value: "8"  # = completions
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec lsrender scene.toml shader.lsl --frames 1-240 --fps 24 --size 1920x1080
              --shard "$JOB_COMPLETION_INDEX/$SHARDS" -o 'frames/%04d.png'
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: work
              mountPath: /work
      volumes:
        - name: work
          persistentVolumeClaim:
            claimName: lightshop-work  # shared (ReadWriteMany) by every pod

# `bevelforge batch` as a Kubernetes Indexed Job: 4 pods, one shard each
# (--shard auto: JOB_COMPLETION_INDEX, set by Kubernetes, with
# BEVELFORGE_SHARD_COUNT, which must equal `completions`). The table and the
# outputs live on a volume every pod mounts (ReadWriteMany). The image is
# yours to build: any image with the bevelforge binary on its PATH.
apiVersion: batch/v1
kind: Job
metadata:
  name: bevelforge-batch
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: bevelforge:latest
          # Exit 2 (some rows failed, the others and the summary written)
          # completes the index; the merge reports the failed rows.
          command: ["sh", "-c", "bevelforge batch /data/table.csv --out /data/out --shard auto || [ $? -eq 2 ]"]
          env:
            - name: BEVELFORGE_SHARD_COUNT
              value: "4"
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: bevelforge-data

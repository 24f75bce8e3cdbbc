# The merge of the shard summaries that batch-indexed-job.yaml wrote;
# apply it once that Job is complete:
#   kubectl wait --for=condition=complete --timeout=24h job/bevelforge-batch
#   kubectl apply -f tools/cluster/batch-merge-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: bevelforge-batch-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: bevelforge:latest
          command: ["sh", "-c", "bevelforge batch merge /data/out/batch-summary.shard-*-of-4.json --out /data/out/batch-summary.json"]
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: bevelforge-data

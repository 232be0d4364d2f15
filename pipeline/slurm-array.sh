#!/bin/bash
# slurm-array.sh QUEUE CHUNK [SBATCH_OPTION...]: run the commands of QUEUE (one per line, from
# enqueue.sh) as one Slurm job array, CHUNK commands per array task, and wait for it. Each task
# runs its commands one after another on one core; each fn-solve writes its files atomically
# where make expects them. Exit 0 only if every command succeeded; the logs are QUEUE.d/*.log.
set -eu
queue=$(realpath "$1") chunk=$2
shift 2
command -v sbatch >/dev/null || { echo "slurm-array: no sbatch here: make array needs a Slurm cluster (doc/cluster.md)" >&2; exit 2; }
n=$(wc -l <"$queue")
[ "$n" -gt 0 ] || { echo "slurm-array: nothing to run" >&2; exit 0; }
d=$queue.d
rm -rf "$d" && mkdir -p "$d"
split -l "$chunk" -d -a 6 "$queue" "$d/chunk."
tasks=$(ls "$d" | grep -c '^chunk\.')
cat >"$d/task.sh" <<'TASK'
#!/bin/bash
# one array task: the commands of its chunk, in order; a failed command fails the task
status=0
while IFS= read -r line; do eval "$line" || status=1; done <"$(printf '%s/chunk.%06d' "$1" "$SLURM_ARRAY_TASK_ID")"
exit $status
TASK
chmod +x "$d/task.sh"
echo "slurm-array: $n commands in $tasks array tasks of up to $chunk" >&2
sbatch --wait --parsable --job-name=fibnet-array --array="0-$((tasks - 1))" --ntasks=1 --cpus-per-task=1 \
  --output="$d/%a.log" --chdir="$PWD" "$@" "$d/task.sh" "$d" >"$d/job" || {
  if compgen -G "$d/*.log" >/dev/null; then echo "slurm-array: job $(cat "$d/job" 2>/dev/null) failed: see $d/*.log" >&2
  else echo "slurm-array: sbatch failed before any task ran (its message above)" >&2; fi
  exit 1; }

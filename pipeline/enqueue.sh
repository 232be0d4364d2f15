#!/bin/bash
# enqueue.sh QUEUE COMMAND...: as $(RUN), append the command to QUEUE (one shell-quoted line,
# written at once, so make -j may enqueue in parallel) instead of running it. make array
# collects the study's solves this way, then runs them as Slurm job arrays (slurm-array.sh).
set -eu
queue=$1
shift
printf '%q ' "$@" | sed 's/ $/\n/' >>"$queue"

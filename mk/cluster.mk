# ---- on a Slurm cluster (doc/cluster.md) -------------------------------------------------------
# make -j64 RUN='srun -N1 -n1 -c1' all: every solve an srun step (large solves, few of them).
# make array: the study's solves collected (enqueue.sh as RUN) and run as one Slurm job array of
# ARRAY_CHUNK solves per task (slurm-array.sh, sbatch --wait), then the tables and figures
# locally: for many small solves, where an srun step costs more than the solve. The array's
# tasks run in no order, so its sweep is solved cold (SWEEP_CHAIN=0).
.PHONY: array test-slurm
ARRAY_CHUNK ?= 50
SBATCH_OPTIONS ?=
array: $(TOOLS)
	@mkdir -p $(OUT)
	rm -f $(OUT)/queue.txt
	$(MAKE) RUN='$(CURDIR)/pipeline/enqueue.sh $(abspath $(OUT))/queue.txt' SWEEP_CHAIN=0 solves
	pipeline/slurm-array.sh $(OUT)/queue.txt $(ARRAY_CHUNK) $(SBATCH_OPTIONS)
	$(MAKE) SWEEP_CHAIN=0 groups sweep figures tables

# make test-slurm: a one-host Slurm cluster started for the test (pipeline/slurm-cluster.sh),
# the reduced reproduction through it in both modes, compared with a local run; stops what it
# started.
test-slurm: $(TOOLS)
	pipeline/install-deps.sh slurm
	@mkdir -p $(TAB)
	set -o pipefail; tests/slurm/test-slurm.sh $(CURDIR) | tee $(TAB)/slurm.txt.tmp.$$$$ && \
	  { echo '```'; cat $(TAB)/slurm.txt.tmp.$$$$; echo '```'; } >$(TAB)/slurm.md && rm $(TAB)/slurm.txt.tmp.$$$$

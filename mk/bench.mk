# ---- bench (make bench): the speed tables and figures of doc/performance.md ------------------------
# BENCH_BASE=REV: that git revision's fn-solve is built and timed beside this one (before/after).
.PHONY: bench bench-process bench-load bench-backends bench-reuse bench-noag bench-steps bench-amg bench-ranks bench-threads bench-million bench-answers bench-packages print-seeds print-group-labels
BENCH_DENSITIES ?= 170 1700 17000
BENCH_LOAD_DENSITY ?= 1000
BENCH_BACKEND_DENSITIES ?= 20 120 400 800 1000 1700
BENCH_REUSE_DENSITIES ?= 1700 17000
BENCH_NOAG_DENSITIES ?= 170 1700 17000
BENCH_STEP_DENSITIES ?= 170 1700 17000
BENCH_THREAD_DENSITIES ?= 1700 17000
BENCH_MILLION_DENSITY ?= 170000
STUDY_FIGURES += bench-scaling work-precision
help.bench-process = section 1b: the whole-process time of the group solves (a minute)
help.bench-load = section 6: the threads beside a busy core (a minute or two)
help.bench-backends = section 4b: LDL^T against CHOLMOD around the switch (a few minutes)
help.bench-reuse = section 3b: every step factorised against the kept factor (~15 min at 1e5 fibres)
help.bench-noag = section 3c: NoAg by continuation and load steps against one step (~20 min)
help.bench-steps = section 3d: every step strategy, clipped and periodic (an hour or more)
help.bench-amg = section 3d for algebraic multigrid (systems and scalar): its paths at ~1e3 and 1e4 fibres, and HiAg at 1e5 (~20 minutes)
help.bench-ranks = sections 3d and 7 for multigrid on 2 MPI ranks against one (mpirun -np 2 fn-solve): LoAg and HiAg at ~1e3 to 1e5 fibres, HiAg at ~1e6 (~30 minutes)
help.bench-threads = section 6b: the thread rule at 1e4 and 1e5 fibres
help.bench-answers = section 1c: the answers of the group runs and of network 1 at 1e4 and 1e5 fibres against BENCH_BASE's fn-solve (a few minutes)
help.bench-million = section 7: the HiAg solve of a ~1e6-fibre RVE by the direct step and by multigrid, each its time and peak memory (~45 minutes)
help.bench-packages = the packages of a first make all, into a scratch Debian 12 root (~2 min; root)
help.bench-scaling = time and memory per solve against the fibre count (make bench)
help.work-precision = error against solve time, cold and warm (make bench)
# pipeline/bench.sh as the targets run it, with the study's values in its environment (it reads
# them there, not by calling make back: a make that rebuilt the tools meanwhile would print into them).
BENCH = BENCH_SOLVE_FLAGS="$(SOLVE_FLAGS)" BENCH_GROUPS="$(foreach g,$(GROUPS),$(g):$(group_G.$(g)))" BENCH_NU_M=$(NU_M) \
  BENCH_NET=$(NET) BENCH_SEEDS="$(SEEDS)" BENCH_PRESTRETCH=$(PRESTRETCH) pipeline/bench.sh
BENCH_STEP_NETS = $(foreach d,$(BENCH_STEP_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net $(OUT)/rve/s1_d$(d)_p$(PRESTRETCH)_bcper.net)
bench: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net) $(BENCH_STEP_NETS) $(foreach d,$(sort $(BENCH_DENSITIES) $(BENCH_LOAD_DENSITY) $(BENCH_BACKEND_DENSITIES) $(BENCH_REUSE_DENSITIES) $(BENCH_THREAD_DENSITIES)),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	BENCH_DENSITIES="$(BENCH_DENSITIES)" BENCH_BACKEND_DENSITIES="$(BENCH_BACKEND_DENSITIES)" BENCH_REUSE_DENSITIES="$(BENCH_REUSE_DENSITIES)" BENCH_LOAD_DENSITY=$(BENCH_LOAD_DENSITY) BENCH_STEP_DENSITIES="$(BENCH_STEP_DENSITIES)" BENCH_THREAD_DENSITIES="$(BENCH_THREAD_DENSITIES)" BENCH_BASE="$(BENCH_BASE)" $(BENCH) $(OUT)
	mv $(OUT)/bench/bench.txt.tmp $(OUT)/bench/bench.txt
	$(call plot,bench-scaling,bench-scaling,scaling='$(OUT)/bench/scaling.txt')
	$(call plot,work-precision,work-precision,wp='$(OUT)/bench/work-precision.txt')
# make bench-process: section 1b alone (the whole-process time of the group solves, with and
# without CHOLMOD's chain, and with BENCH_BASE=REV that revision's), a minute.
bench-process: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_BASE="$(BENCH_BASE)" $(BENCH) $(OUT) process
# make bench-load: section 6 alone (threads under load; with BENCH_BASE=REV that revision's
# fn-solve beside), a minute or two.
bench-load: $(TOOLS) $(PLUGIN) $(OUT)/rve/s1_d$(BENCH_LOAD_DENSITY)_p$(PRESTRETCH).net
	BENCH_LOAD_DENSITY=$(BENCH_LOAD_DENSITY) BENCH_BASE="$(BENCH_BASE)" $(BENCH) $(OUT) load
# make bench-backends: section 4b alone (LDL^T against CHOLMOD on the same solves around the size
# at which fn-solve switches; BENCH_BACKEND_DENSITIES), a few minutes.
bench-backends: $(TOOLS) $(PLUGIN) $(foreach d,$(sort $(BENCH_BACKEND_DENSITIES)),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	BENCH_BACKEND_DENSITIES="$(BENCH_BACKEND_DENSITIES)" $(BENCH) $(OUT) backends
# make bench-steps: section 3d alone (every step strategy at BENCH_STEP_DENSITIES, clipped and
# periodic; an hour or more at 1e5 fibres); make bench-threads: section 6b alone (the thread rule).
bench-steps: $(TOOLS) $(PLUGIN) $(BENCH_STEP_NETS)
	@mkdir -p $(OUT)/bench/solves
	BENCH_STEP_DENSITIES="$(BENCH_STEP_DENSITIES)" BENCH_STEP_PATHS="$(BENCH_STEP_PATHS)" $(BENCH) $(OUT) steps >$(OUT)/bench/steps.txt.tmp
	mv $(OUT)/bench/steps.txt.tmp $(OUT)/bench/steps.txt && cat $(OUT)/bench/steps.txt
# make bench-amg: section 3d for the multigrid preconditioner: the systems AMG (--preconditioner
# amg) in both CG steps and the scalar one (amg-scalar) in the regularised step, beside the direct
# step and the factor-preconditioned ones, at ~1e3 and 1e4 fibres, clipped and periodic, no path
# skipped for its time at the size below (one that did not converge there still is); then HiAg
# clipped at 1e5 (limit 600 s), the regularised step's two (the truncated step with multigrid
# takes 10x or more the direct step's time at 1e4: not run there).
BENCH_AMG_PATHS = regularised-cg regularised-cg-amg regularised-cg-amg-scalar truncated-cg truncated-cg-amg
bench-amg: $(TOOLS) $(PLUGIN) $(foreach d,170 1700,$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net $(OUT)/rve/s1_d$(d)_p$(PRESTRETCH)_bcper.net) $(OUT)/rve/s1_d17000_p$(PRESTRETCH).net
	@mkdir -p $(OUT)/bench/solves
	set -o pipefail; { BENCH_STEP_DENSITIES="170 1700" BENCH_STEP_SKIP=1e9 BENCH_STEP_PATHS="$(BENCH_AMG_PATHS)" $(BENCH) $(OUT) steps && \
	  BENCH_STEP_DENSITIES=17000 BENCH_STEP_BCS=clipped BENCH_STEP_GROUPS=HiAg BENCH_STEP_LIMIT=600 BENCH_STEP_PATHS="regularised-cg-amg regularised-cg-amg-scalar" \
	    $(BENCH) $(OUT) steps | sed -n '/^## /,$$p'; } >$(OUT)/bench/amg.txt.tmp
	mv $(OUT)/bench/amg.txt.tmp $(OUT)/bench/amg.txt && cat $(OUT)/bench/amg.txt
$(TAB)/bench-amg.md: $(OUT)/bench/amg.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-amg:$(OUT)/bench/amg.txt
# make bench-ranks: section 3d for the regularised step with multigrid by axis on one rank and on
# 2 MPI ranks (mpirun -np 2 fn-solve: the hierarchy's rows shared, src/solver/hypre_backend.cpp),
# beside the direct step, clipped, with a matrix (NoAg's direct solve at 1e5 alone takes minutes),
# at ~1e3, 1e4 and 1e5 fibres, no path skipped, limit 600 s; then section 7's HiAg solve at
# BENCH_MILLION_DENSITY by the same two (not the direct step's half hour: make bench-million's
# block has it). About 30 minutes.
bench-ranks: $(TOOLS) $(PLUGIN) $(foreach d,170 1700 17000 $(BENCH_MILLION_DENSITY),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	set -o pipefail; { BENCH_STEP_DENSITIES="170 1700 17000" BENCH_STEP_BCS=clipped BENCH_STEP_GROUPS="LoAg HiAg" BENCH_STEP_SKIP=1e9 BENCH_STEP_LIMIT=600 \
	  BENCH_STEP_PATHS="regularised-cg-amg regularised-cg-amg-2ranks" $(BENCH) $(OUT) steps && \
	  BENCH_MILLION_DENSITY=$(BENCH_MILLION_DENSITY) BENCH_MILLION_PATHS="regularised-cg-amg regularised-cg-amg-2ranks" BENCH_LIMIT=$(BENCH_MILLION_LIMIT) \
	    $(BENCH) $(OUT) million | sed -n '/^## /,$$p'; } >$(OUT)/bench/ranks.txt.tmp
	mv $(OUT)/bench/ranks.txt.tmp $(OUT)/bench/ranks.txt && cat $(OUT)/bench/ranks.txt
$(TAB)/bench-ranks.md: $(OUT)/bench/ranks.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-ranks:$(OUT)/bench/ranks.txt
bench-threads: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_THREAD_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_THREAD_DENSITIES="$(BENCH_THREAD_DENSITIES)" $(BENCH) $(OUT) threads | tee $(OUT)/bench/threads.txt
# make bench-answers BENCH_BASE=REV: section 1c alone (every group run, and network 1 at
# BENCH_ANSWER_DENSITIES with a matrix, by fn-solve now and at REV: the same answers?); not in
# make bench, whose section 1 counts the group runs' only.
BENCH_ANSWER_DENSITIES ?= 1700 17000
bench-answers: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net) $(foreach d,$(BENCH_ANSWER_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_ANSWER_DENSITIES="$(BENCH_ANSWER_DENSITIES)" BENCH_BASE="$(BENCH_BASE)" $(BENCH) $(OUT) answers >$(OUT)/bench/answers.txt.tmp && mv $(OUT)/bench/answers.txt.tmp $(OUT)/bench/answers.txt
	cat $(OUT)/bench/answers.txt
$(TAB)/bench-answers.md: $(OUT)/bench/answers.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-answers:$(OUT)/bench/answers.txt
# make bench-million: section 7 alone (the HiAg solve at BENCH_MILLION_DENSITY, ~1e6 fibres, by
# each of BENCH_MILLION_PATHS, the direct step and the regularised step with multigrid: its
# network's generation and prestretch, and each solve's time and peak memory; not in make bench.
# (Multigrid on 2 MPI ranks at this size is make bench-ranks' question, and its block's row.)
BENCH_MILLION_PATHS ?= direct regularised-cg-amg
BENCH_MILLION_LIMIT ?= 3000
bench-million: $(TOOLS) $(PLUGIN) $(OUT)/rve/s1_d$(BENCH_MILLION_DENSITY)_p$(PRESTRETCH).net
	@mkdir -p $(OUT)/bench/solves
	BENCH_MILLION_DENSITY=$(BENCH_MILLION_DENSITY) BENCH_MILLION_PATHS="$(BENCH_MILLION_PATHS)" BENCH_LIMIT=$(BENCH_MILLION_LIMIT) $(BENCH) $(OUT) million >$(OUT)/bench/million.txt.tmp && mv $(OUT)/bench/million.txt.tmp $(OUT)/bench/million.txt
	cat $(OUT)/bench/million.txt
$(TAB)/bench-million.md: $(OUT)/bench/million.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-million:$(OUT)/bench/million.txt
# make bench-reuse: section 3b alone (every step factorised against the kept factor, at
# BENCH_REUSE_DENSITIES; at 1e5 fibres NoAg's pair takes ~15 minutes).
bench-reuse: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_REUSE_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_REUSE_DENSITIES="$(BENCH_REUSE_DENSITIES)" $(BENCH) $(OUT) reuse | tee $(OUT)/bench/reuse.txt
# make bench-noag: section 3c alone (NoAg by a continuation in G and by load steps against one
# load step, at BENCH_NOAG_DENSITIES, by the methods BENCH_NOAG_METHODS: pipeline/bench.sh), ~20
# minutes; its own block in doc/performance.md.
bench-noag: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_NOAG_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_NOAG_DENSITIES="$(BENCH_NOAG_DENSITIES)" BENCH_NOAG_METHODS="$(BENCH_NOAG_METHODS)" $(BENCH) $(OUT) noag >$(OUT)/bench/noag.txt.tmp
	mv $(OUT)/bench/noag.txt.tmp $(OUT)/bench/noag.txt && cat $(OUT)/bench/noag.txt
$(TAB)/bench.md: $(OUT)/bench/bench.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench:$(OUT)/bench/bench.txt runtime:$(OUT)/bench/bench.txt
# make bench-packages: the packages of a first make all, installed into a scratch Debian 12 root
# and timed (root and the Debian mirror needed; ~2 minutes; pipeline/bench-packages.sh).
bench-packages:
	pipeline/bench-packages.sh $(OUT)
$(TAB)/packages.md: $(OUT)/bench/packages.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += packages:$(OUT)/bench/packages.txt
# (make bench-noag's run, where it ran)
$(TAB)/bench-noag.md: $(OUT)/bench/noag.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-noag:$(OUT)/bench/noag.txt
# The README's run time: section 2 of the bench (the whole paper from clean, and the build).
$(TAB)/runtime.md: $(OUT)/bench/bench.txt
	@mkdir -p $(@D)
	sed -n 's/^## 2\. //p' $< >$@.tmp && [ -s $@.tmp ] && mv $@.tmp $@
# (what the tests ask of the study)
print-seeds:
	@echo $(SEEDS)
print-group-labels:
	@echo $(GROUPS)

# ---- bench (make bench): the speed tables and figures of doc/performance.md ------------------------
# BENCH_BASE=REV: that git revision's fn-solve is built and timed beside this one (before/after).
.PHONY: bench bench-process bench-load bench-backends bench-reuse bench-noag bench-steps bench-threads bench-million bench-packages print-solve-flags print-net print-seeds print-prestretch print-groups print-group-labels print-nu-m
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
help.bench-threads = section 6b: the thread rule at 1e4 and 1e5 fibres
help.bench-million = section 7: one HiAg solve of a ~1e6-fibre RVE, its time and peak memory (~half an hour)
help.bench-packages = the packages of a first make all, into a scratch Debian 12 root (~2 min; root)
help.bench-scaling = time and memory per solve against the fibre count (make bench)
help.work-precision = error against solve time, cold and warm (make bench)
BENCH_STEP_NETS = $(foreach d,$(BENCH_STEP_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net $(OUT)/rve/s1_d$(d)_p$(PRESTRETCH)_bcper.net)
bench: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net) $(BENCH_STEP_NETS) $(foreach d,$(sort $(BENCH_DENSITIES) $(BENCH_LOAD_DENSITY) $(BENCH_BACKEND_DENSITIES) $(BENCH_REUSE_DENSITIES) $(BENCH_THREAD_DENSITIES)),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	BENCH_DENSITIES="$(BENCH_DENSITIES)" BENCH_BACKEND_DENSITIES="$(BENCH_BACKEND_DENSITIES)" BENCH_REUSE_DENSITIES="$(BENCH_REUSE_DENSITIES)" BENCH_LOAD_DENSITY=$(BENCH_LOAD_DENSITY) BENCH_STEP_DENSITIES="$(BENCH_STEP_DENSITIES)" BENCH_THREAD_DENSITIES="$(BENCH_THREAD_DENSITIES)" BENCH_BASE="$(BENCH_BASE)" pipeline/bench.sh $(OUT)
	mv $(OUT)/bench/bench.txt.tmp $(OUT)/bench/bench.txt
	$(call plot,bench-scaling,bench-scaling,scaling='$(OUT)/bench/scaling.txt')
	$(call plot,work-precision,work-precision,wp='$(OUT)/bench/work-precision.txt')
# make bench-process: section 1b alone (the whole-process time of the group solves, with and
# without CHOLMOD's chain, and with BENCH_BASE=REV that revision's), a minute.
bench-process: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_BASE="$(BENCH_BASE)" pipeline/bench.sh $(OUT) process
# make bench-load: section 6 alone (threads under load; with BENCH_BASE=REV that revision's
# fn-solve beside), a minute or two.
bench-load: $(TOOLS) $(PLUGIN) $(OUT)/rve/s1_d$(BENCH_LOAD_DENSITY)_p$(PRESTRETCH).net
	BENCH_LOAD_DENSITY=$(BENCH_LOAD_DENSITY) BENCH_BASE="$(BENCH_BASE)" pipeline/bench.sh $(OUT) load
# make bench-backends: section 4b alone (LDL^T against CHOLMOD on the same solves around the size
# at which fn-solve switches; BENCH_BACKEND_DENSITIES), a few minutes.
bench-backends: $(TOOLS) $(PLUGIN) $(foreach d,$(sort $(BENCH_BACKEND_DENSITIES)),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	BENCH_BACKEND_DENSITIES="$(BENCH_BACKEND_DENSITIES)" pipeline/bench.sh $(OUT) backends
# make bench-steps: section 3d alone (every step strategy at BENCH_STEP_DENSITIES, clipped and
# periodic; an hour or more at 1e5 fibres); make bench-threads: section 6b alone (the thread rule).
bench-steps: $(TOOLS) $(PLUGIN) $(BENCH_STEP_NETS)
	@mkdir -p $(OUT)/bench/solves
	BENCH_STEP_DENSITIES="$(BENCH_STEP_DENSITIES)" pipeline/bench.sh $(OUT) steps | tee $(OUT)/bench/steps.txt
bench-threads: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_THREAD_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_THREAD_DENSITIES="$(BENCH_THREAD_DENSITIES)" pipeline/bench.sh $(OUT) threads | tee $(OUT)/bench/threads.txt
# make bench-million: section 7 alone (one HiAg solve at BENCH_MILLION_DENSITY, ~1e6 fibres: its
# network's generation and prestretch, and the solve's time and peak memory; not in make bench).
bench-million: $(TOOLS) $(PLUGIN) $(OUT)/rve/s1_d$(BENCH_MILLION_DENSITY)_p$(PRESTRETCH).net
	@mkdir -p $(OUT)/bench/solves
	BENCH_MILLION_DENSITY=$(BENCH_MILLION_DENSITY) pipeline/bench.sh $(OUT) million >$(OUT)/bench/million.txt.tmp && mv $(OUT)/bench/million.txt.tmp $(OUT)/bench/million.txt
	cat $(OUT)/bench/million.txt
$(TAB)/bench-million.md: $(OUT)/bench/million.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += bench-million:$(OUT)/bench/million.txt
# make bench-reuse: section 3b alone (every step factorised against the kept factor, at
# BENCH_REUSE_DENSITIES; at 1e5 fibres NoAg's pair takes ~15 minutes).
bench-reuse: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_REUSE_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_REUSE_DENSITIES="$(BENCH_REUSE_DENSITIES)" pipeline/bench.sh $(OUT) reuse | tee $(OUT)/bench/reuse.txt
# make bench-noag: section 3c alone (NoAg by a continuation in G and by load steps against one
# load step, at BENCH_NOAG_DENSITIES, by the methods BENCH_NOAG_METHODS: pipeline/bench.sh), ~20
# minutes; its own block in doc/performance.md.
bench-noag: $(TOOLS) $(PLUGIN) $(foreach d,$(BENCH_NOAG_DENSITIES),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	@mkdir -p $(OUT)/bench/solves
	BENCH_NOAG_DENSITIES="$(BENCH_NOAG_DENSITIES)" BENCH_NOAG_METHODS="$(BENCH_NOAG_METHODS)" pipeline/bench.sh $(OUT) noag >$(OUT)/bench/noag.txt.tmp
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
# (what pipeline/bench.sh and the tests ask of the study: print-groups is "label:G ..." in order of G)
print-solve-flags:
	@echo $(SOLVE_FLAGS)
print-net:
	@echo $(NET)
print-seeds:
	@echo $(SEEDS)
print-prestretch:
	@echo $(PRESTRETCH)
print-groups:
	@echo $(foreach g,$(GROUPS),$(g):$(group_G.$(g)))
print-group-labels:
	@echo $(GROUPS)
print-nu-m:
	@echo $(NU_M)

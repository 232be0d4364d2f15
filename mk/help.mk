# ---- make help: every target and variable the documentation names ----------------------------------
# A target's line: its name, what it makes, and how long it last took here ($(OUT)/times/NAME,
# written by its closing line: mk/progress.mk). tests/pipeline/targets.sh checks that every
# `make NAME` and every VARIABLE= of README.md and doc/*.md is listed here.
.PHONY: help
# $(call help_line,NAME,WHAT): one target.
help_line = printf '  %-22s %s%s\n' '$(1)' "$(strip $(subst (make $(1)),,$(2)))" "$$(f=$(OUT)/times/$(1); [ -f $$f ] && awk '{ t = $$1; u = t < 90 ? sprintf("%.0f s", t) : t < 5400 ? sprintf("%.0f min", t / 60) : sprintf("%.1f h", t / 3600); printf "  [last here: %s, %d runs, %s]", u, $$2, $$3 }' $$f)";
help_var = printf '  %-22s %s (now: %s)\n' '$(1)' "$(2)" '$(subst ','\'',$($(1)))';
help:
	@echo 'The paper (the two commands of the README, then its parts):'
	@$(call help_line,all,every figure and table of the paper: $(words $(GROUP_SOLS) $(SWEEP_SOLS)) solves)
	@$(call help_line,test,unit tests$(comma) pipeline checks and a reduced reproduction (CTest))
	@$(call help_line,groups,the $(words $(GROUP_SOLS)) group solves and their statistics)
	@$(call help_line,sweep,the $(words $(SWEEP_SOLS)) sweep solves over (G$(comma) nu_m) and their statistics)
	@$(call help_line,solves,every solve of make all$(comma) nothing else)
	@$(call help_line,tables,the tables of make all (out/tables/*.md))
	@$(call help_line,figures,the figures of make all)
	@echo 'Each figure (make $(FIG)/NAME.png computes only what it needs):'
	@$(foreach f,$(FIGURES) $(STUDY_FIGURES),echo "  $(FIG)/$(f).png: $(help.$(f))";)
	@echo 'Studies beyond the paper (doc/studies.md):'
	@$(call help_line,calibrate,$(help.calibration))
	@$(call help_line,sensitivity,$(help.sensitivity))
	@$(call help_line,strain-path,$(help.strain-path))
	@$(call help_line,minima,$(help.minima))
	@$(call help_line,minima BC=periodic,$(help.minima-periodic))
	@$(call help_line,rve-size,$(help.rve-size))
	@$(call help_line,rve-size BC=periodic,$(help.rve-size-periodic))
	@$(call help_line,periodic,the paper's study on periodic RVEs: $(words $(sort $(PER_GROUP_SOLS) $(PER_SWEEP_SOLS))) solves)
	@$(call help_line,accuracy,$(help.accuracy))
	@$(call help_line,stability,stiff and extreme cases: $(words $(STAB_CASES)) solves$(comma) each converged or failed with why)
	@$(call help_line,variant,a study with changed parameters into $(VARIANTS)/NAME (VARIANT=NAME SET='KEY=VALUE ...' [STUDY=all]: doc/variants.md))
	@$(call help_line,readings-control,the study again under each reading of the paper (data/readings.txt): which verdicts depend on the reading)
	@$(call help_line,compression-control,the study again with fibres that carry COMPRESSION of Eq. 1 in compression (a variant; doc/results.md))
	@$(call help_line,connectivity-control,the study again on the Delaunay networks of the same seeds (higher connectivity; doc/results.md))
	@echo 'Checks:'
	@$(call help_line,verify,make all again from the raw seeds into $(VERIFY_DIR)$(comma) compared with the committed data)
	@$(call help_line,verify-bytes,the same$(comma) the figures compared byte for byte)
	@$(call help_line,test-slurm,the reduced study through a one-host Slurm cluster (doc/cluster.md))
	@$(call help_line,fuzz,every reader under libFuzzer + AddressSanitizer$(comma) FUZZ_SECONDS each)
	@$(call help_line,fuzz-merge,each fuzz corpus minimised)
	@$(call help_line,reference,record the reduced study's key numbers that make test checks (on purpose only))
	@echo 'Speed (doc/performance.md; BENCH_BASE=REV times that revision beside):'
	@$(call help_line,bench,every section below and more: some hours)
	@$(foreach b,process load backends reuse noag steps amg ranks threads million answers packages,$(call help_line,bench-$(b),$(help.bench-$(b))))
	@echo 'The cluster (doc/cluster.md): make -j64 RUN="srun -N1 -n1 -c1" all, or'
	@$(call help_line,array,the solves as one Slurm job array of ARRAY_CHUNK per task)
	@echo 'The repository:'
	@$(call help_line,help,this list)
	@$(call help_line,deps,install what the build needs (apt-get; pipeline/install-deps.sh))
	@$(call help_line,tools,build the tools into $(BIN))
	@$(call help_line,readme,regenerate the generated blocks of README.md and doc/*.md)
	@$(call help_line,figure-data,copy the figures' tables into figures/data (what make verify compares))
	@$(call help_line,clean,remove $(OUT) and $(BUILD))
	@$(call help_line,clean-figures,remove every figure make all and the studies draw from $(FIG))
	@echo 'Variables (make VAR=value TARGET; now):'
	@$(foreach v,$(HELP_VARIABLES),$(call help_var,$(v),$(help.var.$(v))))
	@echo 'make prints a line per tool run and a closing line; V=1 prints every command instead.'

HELP_VARIABLES := OUT FIG BUILD MODEL GROUPS_FILE GROUPS VARIANT SET STUDY VARIANTS COMPRESSION TESSELLATION SEEDS DENSITY PRESTRETCH SWEEP_G SWEEP_NU SWEEP_CHAIN BC RVE_PER_CAL_D RUN JOBS ARRAY_CHUNK BENCH_BASE V SOLVE_VERBOSE
help.var.OUT = where the intermediate files go (kept for inspection)
help.var.FIG = where the figures go
help.var.BUILD = the build directory (the tools in BUILD/bin)
help.var.COMPRESSION = make compression-control: the fraction of Eq. 1 the fibres carry in compression
help.var.TESSELLATION = the networks: voronoi (the paper's) or delaunay (make connectivity-control's)
help.var.MODEL = the model's parameters (a config file; make variant writes one)
help.var.GROUPS_FILE = the groups: each one's G and nu_m (a file like data/groups.txt)
help.var.GROUPS = the groups run, a subset of GROUPS_FILE's (e.g. GROUPS=HiAg)
help.var.VARIANT = make variant: the variant's name (its folder VARIANTS/NAME)
help.var.SET = make variant: the parameters changed, KEY=VALUE ... (fn-report parameters lists the keys)
help.var.STUDY = make variant: what it runs, all, groups or sweep
help.var.VARIANTS = where make variant puts each variant (NAME/model.txt, out/, figures/)
help.var.SEEDS = the networks' RNG seeds (data/seeds.txt)
help.var.DENSITY = the seed density: the RVE's size (data/calibration.txt)
help.var.PRESTRETCH = the prestretch that aligns the network (data/calibration.txt)
help.var.SWEEP_G = the sweep's matrix shear moduli, Pa (data/sweep.txt)
help.var.SWEEP_NU = the sweep's matrix Poisson's ratios (data/sweep.txt)
help.var.SWEEP_CHAIN = 1: the sweep's solves chained along nu_m (fewer iterations)
help.var.BC = make rve-size's and make minima's boundary: affine or periodic
help.var.RVE_PER_CAL_D = make rve-size BC=periodic: the seed densities it recalibrates at (RVE_CAL_D but 5000, where two NoAg solves end in a saddle: doc/studies.md)
help.var.RUN = a prefix for every solve (e.g. srun -N1 -n1 -c1)
help.var.JOBS = the build's parallel jobs
help.var.ARRAY_CHUNK = make array: solves per Slurm task
help.var.BENCH_BASE = make bench: a git revision timed beside this one
help.var.V = 1: every command as make runs it, instead of the running count
help.var.SOLVE_VERBOSE = 1: each solve prints its Newton iterations

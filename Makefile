# fibnet: Lake, Hadi, Lai & Barocas (2012), from raw seeds to every table and figure.
#
# The pipeline, as in the paper's Methods (every name carries the parameters that made it):
#   seed S, density D  --fn-generate-->   out/points/sS_dD.pts, out/raw/sS_dD.net   (Voronoi, Qhull)
#   raw network        --fn-prestretch--> out/rve/sS_dD_pP.net                      (align, clip, prune)
#   RVE, G, nu_m       --fn-solve------>  out/sol/sS_dD_pP_GG_nuN.sol               (lambda_1 = 1.1)
#                                         out/fib/....sol + .fib                    (with per-fibre data)
#   solutions          --fn-summarize-->  out/tables/*.tsv
#   tables             --fn-stats------>  out/tables/*-stats.txt, *-grid.txt
#   tables, fibres     --gnuplot------->  figures/*.png, figures/*.svg
# Parameters: data/model.txt, data/calibration.txt, data/seeds.txt, data/groups.txt, data/sweep.txt.
#
#   make all          every figure and table          make test        unit, pipeline, reproduction
#   make groups       the 15 group solves, tables     make sweep       the 330 sweep solves, tables
#   make calibrate    the seed-density/prestretch calibration
#   make readme       the README's tables from out/tables
#   make clean        out/ and build/                 make clean-figures   the figures only
# Solves run through $(RUN), empty by default: make -j200 RUN='srun -N1 -n1' runs them on Slurm.
# A reduced study: make OUT=out-small FIG=out-small/figures SEEDS='1 2' SWEEP_G='1 110' ...

SHELL := /bin/bash
.DELETE_ON_ERROR:
.SECONDEXPANSION:
.SUFFIXES:
.SECONDARY:

BUILD ?= build
BIN := $(BUILD)/bin
OUT ?= out
FIG ?= figures
TAB := $(OUT)/tables
RUN ?=
JOBS ?= 2
GNUPLOT ?= gnuplot

# ---- parameters from data/ ------------------------------------------------------------------
# The model parameters go to the tools as they are (--config data/model.txt, which the command
# line overrides); what the Makefile itself needs from data/ is read once into one generated
# makefile of ':=' definitions (pipeline/data-mk.sh), remade when a data file changes.
DATA := data/calibration.txt data/seeds.txt data/groups.txt data/sweep.txt data/paper.txt
include $(BUILD)/data.mk
$(BUILD)/data.mk: $(DATA) pipeline/data-mk.sh
	@mkdir -p $(@D)
	pipeline/data-mk.sh >$@.tmp.$$$$ && mv $@.tmp.$$$$ $@
MODEL := data/model.txt
DENSITY ?= $(data.seed_density)
PRESTRETCH ?= $(data.prestretch)
SEEDS ?= $(data.seeds)
GROUPS := $(data.groups)
SWEEP_G ?= $(data.sweep_G)
SWEEP_NU ?= $(data.sweep_nu_m)
group_G = $(group_G.$(1))
# The groups' matrix Poisson's ratio (data/groups.txt: the same in the three).
NU_M := $(group_nu.NoAg)
NET := d$(DENSITY)_p$(PRESTRETCH)
FIRST := $(firstword $(SEEDS))

# (recursive: in a solve's recipe, a field E of its stem overrides E_f; make sensitivity)
SOLVE_FLAGS = --config $(MODEL) $(if $(call field,E,$*),--fibre-modulus $(call field,E,$*))

# Field f of a run's stem: $(call field,G,s1_d100_p2.5_G110_nu0.1) = 110.
field = $(patsubst $(1)%,%,$(filter $(1)%,$(subst _, ,$(2))))
# The RVE network a run's stem names.
rve_of = $(OUT)/rve/$(subst $(eval) ,_,$(filter s% d% p%,$(subst _, ,$(1)))).net
# $(call inputs,NAME,FILES): a manifest, $(OUT)/manifests/NAME, holding the list FILES and
# rewritten (when the makefile is read) only when that list changes. A table or figure made
# from a set of runs depends on its manifest, so that it is remade, and its missing runs made,
# when the set changes (more seeds, another sweep value). .SECONDARY below makes every target
# an intermediate, and make does not remake a missing intermediate for a target that is
# otherwise up to date: without the manifest such a table would silently stay stale.
$(shell mkdir -p $(OUT)/manifests)
manifest_write = $(if $(filter-out $(2),$(3))$(filter-out $(3),$(2)),$(file >$(1),$(2)))
inputs = $(call manifest_write,$(OUT)/manifests/$(1),$(strip $(2)),$(strip $(file <$(OUT)/manifests/$(1))))$(OUT)/manifests/$(1)
# The stem of a run of network S of the study with the given G and nu_m.
run_stem = s$(1)_$(NET)_G$(2)_nu$(3)
# The label a solution carries: its group's name if (G, nu_m) is a group's, else "-".
label_of = $(or $(label.$(1).$(2)),-)
# A solve of the run named by the stem $*; fields B (fibre B), L (lambda_1), t (tolerance) and
# k (initial load steps) are optional, with data/model.txt's values (and 1 step) otherwise, and
# so is E (E_f, in SOLVE_FLAGS); r, if given, perturbs the start with that seed (fn-solve
# --perturb, make minima).
override_if = $(if $(call field,$(1),$*),--$(2) $(call field,$(1),$*))
solve_args = --network $< $(SOLVE_FLAGS) --G $(call field,G,$*) --nu-m $(call field,nu,$*) \
  $(call override_if,L,lambda1) $(call override_if,B,B) $(call override_if,t,tol) --load-steps $(or $(call field,k,$*),1) \
  --label $(call label_of,$(call field,G,$*),$(call field,nu,$*)) \
  $(if $(call field,r,$*),--perturb $(MINIMA_PERTURB) --perturb-seed $(call field,r,$*))
solve = $(RUN) $(BIN)/fn-solve $(solve_args)
REPORT = $(BIN)/fn-report

TOOL_NAMES := fn-generate fn-prestretch fn-solve fn-summarize fn-stats fn-report
TOOLS := $(addprefix $(BIN)/,$(TOOL_NAMES))
# fn-solve's CHOLMOD backend, a plugin beside it (loaded for large systems only)
PLUGIN := $(BIN)/libfibnet_cholmod.so
SOLVER := $(BIN)/fn-solve $(PLUGIN)
SOURCES := CMakeLists.txt cmake/build-record.cmake $(wildcard src/*.hpp src/*.cpp src/tools/*.cpp)

.PHONY: rve-size bench-process bench-load verify help print-solve-flags print-net print-seeds print-prestretch fuzz solves array test-slurm strain-path minima sensitivity all tools deps test clean clean-figures groups sweep figures tables calibrate readme reference stability accuracy bench

# ---- make help: the targets and the variables a user may set ---------------------------------
help:
	@echo 'make all            every figure and table of the paper (groups, sweep, figures, tables)'
	@echo 'make test           unit tests, pipeline checks and a reduced reproduction (CTest)'
	@echo 'make groups | sweep the 15 group solves | the 330 sweep solves, with their tables'
	@echo 'make figures/NAME.png   one figure, computing only what it needs'
	@echo 'make calibrate | accuracy | stability | bench [BENCH_BASE=REV] | fuzz'
	@echo 'make sensitivity | strain-path | minima | rve-size   the studies behind the paper'"'"'s numbers'
	@echo 'make array | test-slurm                    on a Slurm cluster (README, "On a cluster")'
	@echo 'make verify         regenerate make all into build/verify and compare with the committed figures and README tables'
	@echo 'make readme | reference | clean | clean-figures'
	@echo 'variables: OUT=$(OUT) FIG=$(FIG) SEEDS="$(SEEDS)" SWEEP_G="$(SWEEP_G)"'
	@echo '           SWEEP_NU="$(SWEEP_NU)" RUN="$(RUN)" JOBS=$(JOBS) ARRAY_CHUNK=$(ARRAY_CHUNK)'

# ---- build ------------------------------------------------------------------------------------
deps: $(BUILD)/deps.stamp
$(BUILD)/deps.stamp: pipeline/install-deps.sh
	@mkdir -p $(BUILD)
	pipeline/install-deps.sh
	@touch $@

# CMake builds into $(BUILD)/stage; each tool is installed into $(BIN) only when its bytes
# change, so that a solution is remade only when the solver that made it changed (a comment
# edited in the library rebuilds it, and reruns nothing; make -n, which cannot run the tools'
# empty recipe, still lists the solves it would then find up to date).
tools: $(TOOLS) $(PLUGIN)
$(if $(filter-out $(wildcard $(TOOLS) $(PLUGIN)),$(TOOLS) $(PLUGIN)),$(shell rm -f $(BUILD)/tools.stamp))
$(TOOLS) $(PLUGIN): $(BUILD)/tools.stamp ;
$(BUILD)/tools.stamp: $(SOURCES) tests/CMakeLists.txt $(BUILD)/deps.stamp
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j$(JOBS)
	@mkdir -p $(BIN)
	@for t in $(TOOL_NAMES) $(notdir $(PLUGIN)); do cmp -s $(BUILD)/stage/$$t $(BIN)/$$t || { cp $(BUILD)/stage/$$t $(BIN)/$$t.tmp && mv $(BIN)/$$t.tmp $(BIN)/$$t && echo "installed $(BIN)/$$t"; }; done
	@cp $(BUILD)/stage/fibnet-build.txt $(BIN)/fibnet-build.txt.tmp && mv $(BIN)/fibnet-build.txt.tmp $(BIN)/fibnet-build.txt
	@touch $@

# ---- networks: seed -> points -> raw Voronoi network -> RVE -------------------------------------
$(OUT)/points/%.pts $(OUT)/raw/%.net &: $(BIN)/fn-generate
	@mkdir -p $(OUT)/points $(OUT)/raw
	$(BIN)/fn-generate --seed $(call field,s,$*) --density $(call field,d,$*) \
	  --points $(OUT)/points/$*.pts --output $(OUT)/raw/$*.net

$(OUT)/rve/%.net: $(OUT)/raw/$$(word 1,$$(subst _p, ,$$*)).net $(BIN)/fn-prestretch $(MODEL)
	@mkdir -p $(@D)
	$(BIN)/fn-prestretch --input $< --stretch $(call field,p,$*) --config $(MODEL) --output $@

# ---- solves: out/sol without, out/fib with per-fibre output -----------------------------------
# A solve's recipe is the solve alone (its directory made once, order-only): at ~20 ms a solve,
# a shell or a mkdir per recipe is a measurable part of make all.
$(OUT)/sol/%.sol: $$(call rve_of,$$*) $(SOLVER) data/model.txt data/groups.txt | $(OUT)/sol
	$(solve) --output $@

$(OUT)/fib/%.sol $(OUT)/fib/%.fib &: $$(call rve_of,$$*) $(SOLVER) data/model.txt data/groups.txt | $(OUT)/fib
	$(solve) --output $(OUT)/fib/$*.sol --fibres $(OUT)/fib/$*.fib

$(OUT)/sol $(OUT)/fib:
	mkdir -p $@

# ---- the three groups (Figs. 3-5): n networks x NoAg/LoAg/HiAg -------------------------------
group_stem = s$(2)_$(NET)_G$(call group_G,$(1))_nu$(group_nu.$(1))
GROUP_SOLS := $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(OUT)/fib/$(call group_stem,$(g),$(s)).sol))
GROUP_FIBS := $(GROUP_SOLS:.sol=.fib)
groups: $(TAB)/groups.tsv $(TAB)/groups-stats.txt

$(TAB)/groups.tsv: $(GROUP_SOLS) $(call inputs,groups,$(GROUP_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(GROUP_SOLS)
$(TAB)/groups-stats.txt: $(TAB)/groups.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --group-by label --pair-by network --test mean_fibre_stretch

# ---- the sweep (Figs. 6-7): every network x G x nu_m ---------------------------------------------
# SWEEP_CHAIN=1 chains the sweep's solves along nu_m: each (network, G) is solved at the first
# nu_m from the stress-free reference, and at each next nu_m from the previous one's equilibrium
# (fn-solve --initial). Measured with make -j2 (README, "Speed"): 1883 Newton iterations instead
# of 5512, the sweep in 8.4-10.1 s instead of 15.5-16.4 s; the same answer to 1e-10 at G >= 110
# Pa, but at G = 1 and 10 Pa 7 of the 110 runs end in another minimum (sigma_11^tot up to
# 1.4e-3 apart): with so weak a matrix the minimum is not unique. The default is therefore the
# paper's, every point from the reference (tests/pipeline/sweep_chain.sh).
SWEEP_CHAIN ?= 0
NU_PREV := - $(wordlist 1,$(words $(wordlist 2,$(words $(SWEEP_NU)),$(SWEEP_NU))),$(SWEEP_NU))
$(foreach pair,$(join $(SWEEP_NU),$(addprefix =,$(NU_PREV))),$(eval nu_prev.$(pair)))
chain_from = $(if $(filter-out -,$(nu_prev.$(call field,nu,$(1)))),$(OUT)/chain/$(patsubst %_nu$(call field,nu,$(1)),%_nu$(nu_prev.$(call field,nu,$(1))),$(1)).state)
$(OUT)/chain/%.sol $(OUT)/chain/%.state &: $$(call rve_of,$$*) $$(call chain_from,$$*) $(SOLVER) data/model.txt data/groups.txt
	@mkdir -p $(@D)
	$(solve) $(if $(call chain_from,$*),--initial $(call chain_from,$*)) --output $(OUT)/chain/$*.sol --state $(OUT)/chain/$*.state
SWEEP_DIR := $(if $(filter 1,$(SWEEP_CHAIN)),chain,sol)
SWEEP_SOLS := $(foreach s,$(SEEDS),$(foreach G,$(SWEEP_G),$(foreach nu,$(SWEEP_NU),$(OUT)/$(SWEEP_DIR)/s$(s)_$(NET)_G$(G)_nu$(nu).sol)))
SWEEP_COLUMNS := sigma_nfm_11_Pa,sigma_col_11_Pa,sigma_tot_11_Pa,poisson,mean_fibre_stretch,J
sweep: $(TAB)/sweep.tsv $(TAB)/sweep-grid.txt $(TAB)/sweep-stats.txt

$(TAB)/sweep.tsv: $(SWEEP_SOLS) $(call inputs,sweep,$(SWEEP_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(SWEEP_SOLS)
$(TAB)/sweep-grid.txt: $(TAB)/sweep.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid G_Pa,nu_m --columns $(SWEEP_COLUMNS)
$(TAB)/sweep-stats.txt: $(TAB)/sweep.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --group-by G_Pa --pair-by none --test poisson \
	  --columns poisson,mean_fibre_stretch --correlate poisson,mean_fibre_stretch

# ---- figures (gnuplot; PNG for the README, SVG as the vector format) ---------------------------
FIGURES := fig1b fig3 fig4 fig5 fig6 fig7
figures: $(foreach f,$(FIGURES),$(FIG)/$(f).png)
# plot SCRIPT, NAME, VARIABLES: run gnuplot to temporary names, then rename both outputs. The
# temporaries carry the shell's pid ($$$$), so that two makes into one FIG never share one.
plot = mkdir -p $(FIG) && t=$(FIG)/.$(2).tmp.$$$$ && $(GNUPLOT) -e "out='$$t'; $(3)" figures/$(1).gp && \
  mv $$t.png $(FIG)/$(2).png && mv $$t.svg $(FIG)/$(2).svg

$(FIG)/fig1b.png $(FIG)/fig1b.svg &: figures/fig1b.gp figures/common.gp $$(word 1,$$(FIG4_FIBS)) $$(call inputs,fig1b,$$(word 1,$$(FIG4_FIBS)))
	$(call plot,fig1b,fig1b,fib='$(word 1,$(FIG4_FIBS))')

$(FIG)/fig3.png $(FIG)/fig3.svg &: figures/fig3.gp figures/common.gp $(TAB)/groups-stats.txt
	$(call plot,fig3,fig3,stats='$(TAB)/groups-stats.txt')

FIG4_FIBS := $(foreach g,$(GROUPS),$(OUT)/fib/$(call group_stem,$(g),$(FIRST)).fib)
$(FIG)/fig4.png $(FIG)/fig4.svg &: figures/fig4.gp figures/common.gp $(FIG4_FIBS) $(call inputs,fig4,$(FIG4_FIBS))
	$(call plot,fig4,fig4,f1='$(word 1,$(FIG4_FIBS))'; f2='$(word 2,$(FIG4_FIBS))'; f3='$(word 3,$(FIG4_FIBS))'; seed='$(FIRST)')

fibs_of = $(foreach s,$(SEEDS),$(OUT)/fib/$(call group_stem,$(1),$(s)).fib)
$(FIG)/fig5.png $(FIG)/fig5.svg &: figures/fig5.gp figures/common.gp $(GROUP_FIBS) $(call inputs,fig5,$(GROUP_FIBS)) $(TAB)/groups-stats.txt
	$(call plot,fig5,fig5,stats='$(TAB)/groups-stats.txt'; noag='$(call fibs_of,NoAg)'; loag='$(call fibs_of,LoAg)'; hiag='$(call fibs_of,HiAg)')

$(FIG)/fig6.png $(FIG)/fig6.svg &: figures/fig6.gp figures/common.gp $(TAB)/sweep-grid.txt
	$(call plot,fig6,fig6,grid='$(TAB)/sweep-grid.txt'; zoom=110)

$(FIG)/fig7.png $(FIG)/fig7.svg &: figures/fig7.gp figures/common.gp $(TAB)/sweep-grid.txt $(TAB)/sweep.tsv $(TAB)/sweep-stats.txt
	$(call plot,fig7,fig7,grid='$(TAB)/sweep-grid.txt'; zoom=110; runs='$(TAB)/sweep.tsv'; sstats='$(TAB)/sweep-stats.txt')

# ---- tables for the README ---------------------------------------------------------------------
TABLES := $(TAB)/groups.md $(TAB)/stats.md $(TAB)/sweep.md $(TAB)/comparison.md
tables: $(TABLES)
$(TAB)/groups.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(REPORT) groups $< --output $@
$(TAB)/stats.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(REPORT) tests $< --output $@
$(TAB)/sweep.md: $(TAB)/sweep-grid.txt $(BIN)/fn-report
	$(REPORT) sweep $< --output $@
$(TAB)/comparison.md: $(TAB)/groups.tsv $(TAB)/groups-stats.txt $(TAB)/sweep-grid.txt $(TAB)/sweep-stats.txt data/paper.txt $(BIN)/fn-report
	$(REPORT) compare $(wordlist 1,4,$^) --paper data/paper.txt --output $@

# The README's tables: the paper's always; accuracy, stability and bench where they were run.
readme: $(TABLES)
	if [ -f $(ACC)/tolerance.txt ]; then $(REPORT) table $(ACC)/tolerance.txt --output $(TAB)/accuracy-tolerance.md; fi
	if [ -f $(ACC)/load-steps.txt ]; then $(REPORT) table $(ACC)/load-steps.txt --output $(TAB)/accuracy-load-steps.md; fi
	if [ -f $(ACC)/size.txt ]; then $(REPORT) size $(ACC)/size.txt --output $(TAB)/accuracy-size.md; fi
	if [ -f $(TAB)/sens-E-grid.txt ]; then $(REPORT) sensitivity $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) --output $(TAB)/sensitivity.md; fi
	if [ -f $(TAB)/rve-size-grid.txt ]; then $(REPORT) size $(TAB)/rve-size-grid.txt --output $(TAB)/rve-size.md; fi
	if [ -f $(TAB)/rve-size-fit.txt ]; then $(REPORT) size-trend $(TAB)/rve-size-fit.txt --output $(TAB)/rve-size-fit.md; fi
	if [ -f $(TAB)/rve-size-cal-grid.txt ]; then $(REPORT) size-calibration $(TAB)/rve-size-cal-grid.txt --output $(TAB)/rve-size-calibration.md; fi
	if [ -f $(TAB)/strain-path-grid.txt ]; then $(REPORT) path $(TAB)/strain-path-grid.txt --output $(TAB)/strain-path.md; fi
	if [ -f $(TAB)/stability.tsv ]; then $(REPORT) stability $(TAB)/stability.tsv --output $(TAB)/stability.md; fi
	if [ -f $(TAB)/stability-collapse.tsv ]; then $(REPORT) table $(TAB)/stability-collapse.tsv --output $(TAB)/stability-collapse.md; fi
	if [ -f $(OUT)/bench/bench.txt ]; then $(REPORT) text $(OUT)/bench/bench.txt --output $(TAB)/bench.md; fi
	pipeline/update-readme.sh README.md $(TAB)

all: groups sweep figures tables

# ---- calibration (make calibrate): NoAg over seed density x prestretch ------------------------------
CAL_D ?= 60 80 100 120 150
CAL_P ?= 1.5 2 2.5 3
CAL_SOLS := $(foreach d,$(CAL_D),$(foreach p,$(CAL_P),$(foreach s,$(SEEDS),$(OUT)/sol/s$(s)_d$(d)_p$(p)_G0_nu$(NU_M).sol)))
calibrate: $(OUT)/calibrate/verdict.txt $(FIG)/calibration.png
	@cat $<
$(OUT)/calibrate/runs.tsv: $(CAL_SOLS) $(call inputs,calibrate,$(CAL_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(CAL_SOLS)
$(OUT)/calibrate/grid.txt: $(OUT)/calibrate/runs.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid seed_density,prestretch --columns fibres,poisson,side_um,omega_11
$(OUT)/calibrate/verdict.txt: $(OUT)/calibrate/grid.txt data/calibration.txt $(BIN)/fn-report
	$(REPORT) calibration $< --recorded data/calibration.txt --output $@
$(FIG)/calibration.png $(FIG)/calibration.svg &: figures/calibration.gp figures/common.gp $(OUT)/calibrate/grid.txt data/calibration.txt
	$(call plot,calibration,calibration,grid='$(OUT)/calibrate/grid.txt'; density=$(DENSITY); prestretch=$(PRESTRETCH); densities='$(CAL_D)'; \
	  fibres=$(paper.fibres_per_network); nu=$(paper.noag_poisson))

# ---- stability (make stability): stiff and extreme cases, each converged or failed with why ---------
STAB_B ?= 0 0.01 3.8 10 30
STAB_L ?= 1.001 1.1 1.5 2.0 0.9
STAB_NU ?= 0 0.1 0.45 0.49 0.499
STAB_G ?= 0 1 110 1310 1e4 1e5
STAB_SEEDS ?= $(SEEDS)
# nu_m is irrelevant without a matrix: G = 0 is run once per (B, lambda_1), with nu_m = 0.1.
STAB_CASES := $(foreach s,$(STAB_SEEDS),$(foreach B,$(STAB_B),$(foreach L,$(STAB_L),$(foreach G,$(STAB_G),\
  $(foreach nu,$(if $(filter 0,$(G)),0.1,$(STAB_NU)),$(OUT)/stability/s$(s)_$(NET)_B$(B)_L$(L)_G$(G)_nu$(nu).case)))))
stability: $(TAB)/stability.tsv $(TAB)/stability.md $(TAB)/stability-collapse.md
	@head -n 1 $(TAB)/stability.md
$(OUT)/stability/%.case: $$(call rve_of,$$*) $(SOLVER) pipeline/case.sh data/model.txt
	@mkdir -p $(@D)
	pipeline/case.sh $@ -- $(RUN) $(BIN)/fn-solve $(solve_args)
	@echo "stability: $$(ls $(@D) | grep -c '\.case$$')/$(words $(STAB_CASES)) cases done" >&2
$(TAB)/stability.tsv: $(STAB_CASES) $(call inputs,stability,$(STAB_CASES)) $(BIN)/fn-report
	@mkdir -p $(@D)
	$(file >$(OUT)/stability/cases.list,$(STAB_CASES))
	$(REPORT) cases --list $(OUT)/stability/cases.list --output $@
$(TAB)/stability.md: $(TAB)/stability.tsv $(BIN)/fn-report
	$(REPORT) stability $< --output $@
# The cases that collapsed without matrix, again with a weak one (G = 100, 10, 1 Pa).
$(TAB)/stability-collapse.tsv: $(TAB)/stability.tsv pipeline/collapse-evidence.sh $(SOLVER) $(BIN)/fn-summarize $(BIN)/fn-report
	pipeline/collapse-evidence.sh $< $(OUT)/rve $(NET) $@ $(BIN) -- $(RUN) $(BIN)/fn-solve $(SOLVE_FLAGS) --nu-m $(NU_M)
$(TAB)/stability-collapse.md: $(TAB)/stability-collapse.tsv $(BIN)/fn-report
	$(REPORT) table $< --output $@

# ---- accuracy (make accuracy): error against run time -----------------------------------------
# 1. solver tolerance: the groups at tolerances 1e-2 .. 1e-11 against a tight reference (5e-12,
#    near the floor that double precision allows for these networks);
# 2. network size: ~100 to ~10,000 fibres, n networks each, NoAg and HiAg;
# 3. load steps: 1, 2, 4 for the groups (with 8, NoAg network 2 fails: README, "Accuracy").
ACC_TOL ?= 1e-2 1e-3 1e-4 1e-5 1e-6 1e-7 1e-8 1e-9 1e-10 1e-11
ACC_REF := 5e-12
ACC_D ?= 16 40 120 400 1700
ACC_K ?= 1 2 4
group_runs = $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(call run_stem,$(s),$(call group_G,$(g)),$(NU_M))))
ACC_TOL_SOLS := $(foreach t,$(ACC_TOL) $(ACC_REF),$(foreach r,$(group_runs),$(OUT)/sol/$(r)_t$(t).sol))
ACC_SIZE_SOLS := $(foreach d,$(ACC_D),$(foreach s,$(SEEDS),$(foreach G,0 720,$(OUT)/sol/s$(s)_d$(d)_p$(PRESTRETCH)_G$(G)_nu$(NU_M).sol)))
ACC_K_SOLS := $(foreach k,$(ACC_K),$(foreach r,$(group_runs),$(OUT)/sol/$(r)_k$(k).sol))
ACC := $(OUT)/accuracy
accuracy: $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt $(FIG)/accuracy.png
	@cat $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt | grep -v '^# [a-z]* = '
$(ACC)/tolerance.tsv: $(ACC_TOL_SOLS) $(call inputs,accuracy-tolerance,$(ACC_TOL_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(ACC_TOL_SOLS)
$(ACC)/tolerance.txt: $(ACC)/tolerance.tsv $(BIN)/fn-report
	$(REPORT) accuracy $< --reference $(ACC_REF) --output $@
$(ACC)/size.tsv: $(ACC_SIZE_SOLS) $(call inputs,accuracy-size,$(ACC_SIZE_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(ACC_SIZE_SOLS)
$(ACC)/size.txt: $(ACC)/size.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid seed_density,G_Pa --columns fibres,poisson,sigma_tot_11_Pa,time_solve_s,iterations
$(ACC)/load-steps.tsv: $(ACC_K_SOLS) $(call inputs,accuracy-load-steps,$(ACC_K_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(ACC_K_SOLS)
$(ACC)/load-steps.txt: $(ACC)/load-steps.tsv $(BIN)/fn-report
	$(REPORT) accuracy $< --reference 1 --output $@
$(FIG)/accuracy.png $(FIG)/accuracy.svg &: figures/accuracy.gp figures/common.gp $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt
	$(call plot,accuracy,accuracy,tol='$(ACC)/tolerance.txt'; size='$(ACC)/size.txt'; steps='$(ACC)/load-steps.txt')

# ---- bench (make bench): speed tables, README "Speed" ------------------------------------------
# BENCH_BASE=REV: that git revision's fn-solve is built and timed beside this one (before/after).
BENCH_DENSITIES ?= 170 1700 17000
BENCH_LOAD_DENSITY ?= 1000
bench: $(TOOLS) $(PLUGIN) $(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_$(NET).net) $(foreach d,$(BENCH_DENSITIES) $(BENCH_LOAD_DENSITY),$(OUT)/rve/s1_d$(d)_p$(PRESTRETCH).net)
	BENCH_DENSITIES="$(BENCH_DENSITIES)" BENCH_LOAD_DENSITY=$(BENCH_LOAD_DENSITY) BENCH_BASE="$(BENCH_BASE)" pipeline/bench.sh $(OUT)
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
print-solve-flags:
	@echo $(SOLVE_FLAGS)
print-net:
	@echo $(NET)
print-seeds:
	@echo $(SEEDS)
print-prestretch:
	@echo $(PRESTRETCH)

# ---- fuzzing (make fuzz): every reader under libFuzzer + AddressSanitizer, FUZZ_SECONDS each ----
# The library itself is instrumented (CMakeLists.txt), so the edges counted are the readers'.
# Grown corpora land in tests/fuzz/<reader>/corpus (replayed by make test), crashes in crashers/.
FUZZ_SECONDS ?= 60
FUZZ_READERS := points network solution state summary stats report
fuzz: $(BUILD)/deps.stamp
	pipeline/install-deps.sh fuzz
	CC=clang CXX=clang++ cmake -S . -B $(BUILD)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIBNET_FUZZ=ON >/dev/null
	cmake --build $(BUILD)-fuzz -j$(JOBS) $(foreach r,$(FUZZ_READERS),--target fuzz_$(r))
	@mkdir -p $(OUT)/fuzz
	for r in $(FUZZ_READERS); do \
	  mkdir -p tests/fuzz/$$r/corpus tests/fuzz/$$r/crashers && \
	  $(BUILD)-fuzz/stage/fuzz_$$r -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -print_final_stats=1 \
	    -artifact_prefix=tests/fuzz/$$r/crashers/ tests/fuzz/$$r/corpus >$(OUT)/fuzz/$$r.log 2>&1 || exit 1; \
	  printf '%-9s %s\n' $$r "$$(grep -E '^#[0-9]+.*(DONE|pulse)' $(OUT)/fuzz/$$r.log | tail -n 1)"; \
	done | tee $(OUT)/fuzz/summary.txt

# ---- the strain path (make strain-path): the experiment's four steps, quasi-statically -----
# Every group network through lambda_1 = 1.025, 1.05, 1.075, 1.1, each step started from the
# previous step's equilibrium (fn-solve --initial), as a slow test loads the co-gel; then the
# final state against the one-step solve of the group runs (out/fib).
PATH_L ?= 1.025 1.05 1.075 1.1
PATH_PREV := - $(wordlist 1,$(words $(wordlist 2,$(words $(PATH_L)),$(PATH_L))),$(PATH_L))
$(foreach pair,$(join $(PATH_L),$(addprefix =,$(PATH_PREV))),$(eval path_prev.$(pair)))
# The state the step of stem $(1) starts from (none for the first step).
path_from = $(if $(filter-out -,$(path_prev.$(call field,L,$(1)))),$(OUT)/path/$(subst _L$(call field,L,$(1)),_L$(path_prev.$(call field,L,$(1))),$(1)).state)
PATH_SOLS := $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(foreach l,$(PATH_L),$(OUT)/path/$(call group_stem,$(g),$(s))_L$(l).sol)))
strain-path: $(TAB)/strain-path.md $(TAB)/strain-path-final.md $(FIG)/strain-path.png
$(OUT)/path/%.sol $(OUT)/path/%.state &: $$(call rve_of,$$*) $$(call path_from,$$*) $(SOLVER) data/model.txt data/groups.txt
	@mkdir -p $(@D)
	$(solve) $(if $(call path_from,$*),--initial $(call path_from,$*)) --output $(OUT)/path/$*.sol --state $(OUT)/path/$*.state
$(TAB)/strain-path.tsv: $(PATH_SOLS) $(call inputs,strain-path,$(PATH_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(PATH_SOLS)
$(TAB)/strain-path-grid.txt: $(TAB)/strain-path.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid G_Pa,lambda1 --columns poisson,sigma_tot_11_Pa,sigma_col_11_Pa,sigma_nfm_11_Pa,mean_fibre_stretch
$(TAB)/strain-path-final.tsv: $(TAB)/strain-path.tsv $(TAB)/groups.tsv $(BIN)/fn-report
	$(REPORT) path-vs-one-step $(TAB)/strain-path.tsv $(TAB)/groups.tsv --lambda1 $(lastword $(PATH_L)) --output $@
$(TAB)/strain-path.md: $(TAB)/strain-path-grid.txt data/groups.txt $(BIN)/fn-report
	$(REPORT) path $< --groups data/groups.txt --output $@
$(TAB)/strain-path-final.md: $(TAB)/strain-path-final.tsv $(BIN)/fn-report
	$(REPORT) table $< --output $@
$(FIG)/strain-path.png $(FIG)/strain-path.svg &: figures/strain-path.gp figures/common.gp $(TAB)/strain-path-grid.txt
	$(call plot,strain-path,strain-path,grid='$(TAB)/strain-path-grid.txt'; groups='$(foreach g,$(GROUPS),$(g)=$(group_G.$(g)))')

# ---- how unique is a NoAg answer (make minima): the same network from several starts -----------
# Per network, NoAg at lambda_1 = 1.1, from: the one-step cold start (the paper's tables), 2 and 4
# load steps, the strain path, MINIMA_SEEDS random perturbations of the reference state (each
# interior node by up to MINIMA_PERTURB of its shortest fibre), and a continuation in G
# (CONT_G, each solve started from the previous one's state, down to G = 0). Every certified
# minimum is kept; the table gives per network their spread and the lowest energy.
MINIMA_PERTURB ?= 0.2
MINIMA_SEEDS ?= 1 2 3
CONT_G ?= 10 1 0.1 0
CONT_PREV := - $(wordlist 1,$(words $(wordlist 2,$(words $(CONT_G)),$(CONT_G))),$(CONT_G))
$(foreach pair,$(join $(CONT_G),$(addprefix =,$(CONT_PREV))),$(eval cont_prev.$(pair)))
cont_from = $(if $(filter-out -,$(cont_prev.$(call field,G,$(1)))),$(OUT)/cont/$(subst _G$(call field,G,$(1))_,_G$(cont_prev.$(call field,G,$(1)))_,$(1)).state)
# (continuation runs are named <stem>_cont)
$(OUT)/cont/%.sol $(OUT)/cont/%.state &: $$(call rve_of,$$*) $$(call cont_from,$$*) $(SOLVER) data/model.txt data/groups.txt
	@mkdir -p $(@D)
	$(solve) $(if $(call cont_from,$*),--initial $(call cont_from,$*)) --output $(OUT)/cont/$*.sol --state $(OUT)/cont/$*.state
noag_stem = $(call group_stem,NoAg,$(1))
MINIMA_SOLS := $(foreach s,$(SEEDS),$(OUT)/fib/$(call noag_stem,$(s)).sol $(foreach k,2 4,$(OUT)/sol/$(call noag_stem,$(s))_k$(k).sol) \
  $(OUT)/path/$(call noag_stem,$(s))_L1.1.sol $(foreach r,$(MINIMA_SEEDS),$(OUT)/sol/$(call noag_stem,$(s))_r$(r).sol) \
  $(OUT)/cont/s$(s)_$(NET)_G0_nu$(NU_M)_cont.sol)
minima: $(TAB)/minima.md $(FIG)/minima.png
	@cat $<
$(FIG)/minima.png $(FIG)/minima.svg &: figures/minima.gp figures/common.gp $(TAB)/minima.tsv $(TAB)/groups-stats.txt
	$(call plot,minima,minima,runs='$(TAB)/minima.tsv'; stats='$(TAB)/groups-stats.txt')
# The continuation's steps, named first so that make builds each from its predecessor.
CONT_CHAIN := $(foreach s,$(SEEDS),$(foreach G,$(CONT_G),$(OUT)/cont/s$(s)_$(NET)_G$(G)_nu$(NU_M)_cont.sol))
$(TAB)/minima.tsv: $(CONT_CHAIN) $(MINIMA_SOLS) $(call inputs,minima,$(CONT_CHAIN) $(MINIMA_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(MINIMA_SOLS)
$(TAB)/minima.md: $(TAB)/minima.tsv $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(REPORT) minima $(TAB)/minima.tsv $(TAB)/groups-stats.txt --output $@

# ---- which single change reconciles the paper (make sensitivity) -----------------------------
# One input at a time, the three groups on every network: E_f, B, the prestretch p and the seed
# density. For each value, the NoAg Poisson's ratio and the matrix's share of sigma_11 in LoAg
# and HiAg, against the paper's 3, 3.8 % and 18.6 % (data/paper.txt). The default study is
# untouched: these are runs of their own (fields E, B of the stem; other networks for p and d).
SENS_E ?= 3.25e6 6.5e6 9.75e6 13e6 14e6 15e6 16e6 17e6 19.5e6
SENS_B ?= 1 2 3.8 6 10
SENS_P ?= 1.5 2 2.5 3
SENS_D ?= 60 90 120 150
group_runs_at = $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(OUT)/sol/s$(s)_$(1)_G$(call group_G,$(g))_nu$(NU_M)$(2).sol))
SENS_E_SOLS := $(foreach v,$(SENS_E),$(call group_runs_at,$(NET),_E$(v)))
SENS_B_SOLS := $(foreach v,$(SENS_B),$(call group_runs_at,$(NET),_B$(v)))
SENS_P_SOLS := $(foreach v,$(SENS_P),$(call group_runs_at,d$(DENSITY)_p$(v),))
SENS_D_SOLS := $(foreach v,$(SENS_D),$(call group_runs_at,d$(v)_p$(PRESTRETCH),))
SENS_COLUMN_E := E_f_Pa
SENS_COLUMN_B := B
SENS_COLUMN_P := prestretch
SENS_COLUMN_D := seed_density
SENS_PARAMS := E B P D
sensitivity: $(TAB)/sensitivity.md $(FIG)/sensitivity.png
	@cat $<
# (each scan's inputs named here with its manifest)
$(foreach p,$(SENS_PARAMS),$(eval $(TAB)/sens-$(p).tsv: $(SENS_$(p)_SOLS) $(call inputs,sens-$(p),$(SENS_$(p)_SOLS))))
$(TAB)/sens-%.tsv: $$(SENS_$$*_SOLS) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(SENS_$*_SOLS)
$(TAB)/sens-%-grid.txt: $(TAB)/sens-%.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid G_Pa,$(SENS_COLUMN_$*) --columns poisson,nfm_share,sigma_col_11_Pa
$(TAB)/sensitivity.md: $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) data/paper.txt data/groups.txt $(BIN)/fn-report
	$(REPORT) sensitivity $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) --paper data/paper.txt --groups data/groups.txt --output $@
$(FIG)/sensitivity.png $(FIG)/sensitivity.svg &: figures/sensitivity.gp figures/common.gp $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) data/paper.txt
	$(call plot,sensitivity,sensitivity,e='$(TAB)/sens-E-grid.txt'; b='$(TAB)/sens-B-grid.txt'; p='$(TAB)/sens-P-grid.txt'; d='$(TAB)/sens-D-grid.txt'; \
	  lo=$(paper.nfm_share_loag_pct); hi=$(paper.nfm_share_hiag_pct); nu=$(paper.noag_poisson); \
	  G_lo=$(group_G.LoAg); G_hi=$(group_G.HiAg); params='$(foreach p,$(SENS_PARAMS),$(SENS_COLUMN_$(p)))')

# ---- is ~700 fibres enough (make rve-size) ---------------------------------------------------
# In this model the seed density sets the size of the RVE, not the fineness of the network: the
# physical side follows from the collagen volume fraction (doc/model.md 3), s ~ D^(1/3), so the
# cells keep their physical size and a denser network is a larger piece of the same gel.
# 1. The three groups on every network at each density of RVE_D (~120 to ~1e5 fibres), the trend
#    in the fibre count fitted per group (fn-report size-fit: a limit a + b n^(-1/3), and a drift
#    a + b ln n).
# 2. The calibration redone at larger sizes (RVE_CAL_D): the three groups over the prestretches
#    RVE_CAL_P, the prestretch at which the NoAg Poisson's ratio is ~3 there and the matrix
#    groups' shares at it (fn-report size-calibration).
# Not part of make all: the 1e5-fibre NoAg solves take minutes each (README, "Speed").
RVE_D ?= 16 40 120 400 1700 5000 17000
RVE_CAL_D ?= 120 1700 5000
RVE_CAL_P ?= 1.75 2 2.25 2.5
RVE_SIZE_SOLS := $(foreach d,$(RVE_D),$(call group_runs_at,d$(d)_p$(PRESTRETCH),))
RVE_CAL_SOLS := $(foreach d,$(RVE_CAL_D),$(foreach p,$(RVE_CAL_P),$(call group_runs_at,d$(d)_p$(p),)))
RVE_COLUMNS := fibres,poisson,sigma_tot_11_Pa,nfm_share,time_solve_s,iterations
rve-size: $(TAB)/rve-size.md $(TAB)/rve-size-fit.md $(TAB)/rve-size-calibration.md $(FIG)/rve-size.png
	@cat $(TAB)/rve-size-fit.md $(TAB)/rve-size-calibration.md
$(TAB)/rve-size.tsv: $(RVE_SIZE_SOLS) $(call inputs,rve-size,$(RVE_SIZE_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(RVE_SIZE_SOLS)
$(TAB)/rve-size-grid.txt: $(TAB)/rve-size.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid seed_density,G_Pa --columns $(RVE_COLUMNS)
$(TAB)/rve-size-fit.txt: $(TAB)/rve-size-grid.txt data/groups.txt $(BIN)/fn-report
	$(REPORT) size-fit $< --groups data/groups.txt --output $@
$(TAB)/rve-size.md: $(TAB)/rve-size-grid.txt data/groups.txt $(BIN)/fn-report
	$(REPORT) size $< --groups data/groups.txt --output $@
$(TAB)/rve-size-fit.md: $(TAB)/rve-size-fit.txt $(BIN)/fn-report
	$(REPORT) size-trend $< --output $@
$(TAB)/rve-size-cal.tsv: $(RVE_CAL_SOLS) $(call inputs,rve-size-cal,$(RVE_CAL_SOLS)) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(RVE_CAL_SOLS)
$(TAB)/rve-size-cal-grid.txt: $(TAB)/rve-size-cal.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid G_Pa,seed_density,prestretch --columns fibres,poisson,nfm_share
$(TAB)/rve-size-calibration.md: $(TAB)/rve-size-cal-grid.txt data/groups.txt data/calibration.txt $(BIN)/fn-report
	$(REPORT) size-calibration $< --groups data/groups.txt --recorded data/calibration.txt --output $@
$(FIG)/rve-size.png $(FIG)/rve-size.svg &: figures/rve-size.gp figures/common.gp $(TAB)/rve-size-grid.txt $(TAB)/rve-size-fit.txt $(TAB)/rve-size-cal-grid.txt data/groups.txt
	$(call plot,rve-size,rve-size,grid='$(TAB)/rve-size-grid.txt'; fits='$(TAB)/rve-size-fit.txt'; cal='$(TAB)/rve-size-cal-grid.txt'; densities='$(RVE_CAL_D)'; \
	  G_lo=$(group_G.LoAg); G_hi=$(group_G.HiAg); nu=$(data.calibration.poisson_target); paper_fibres=$(paper.fibres_per_network); \
	  lo=$(paper.nfm_share_loag_pct); hi=$(paper.nfm_share_hiag_pct))

# ---- on a Slurm cluster (README, "On a cluster") -----------------------------------------------
# make -j64 RUN='srun -N1 -n1 -c1' all: every solve an srun step (large solves, few of them).
# make array: the study's solves collected (enqueue.sh as RUN) and run as one Slurm job array of
# ARRAY_CHUNK solves per task (slurm-array.sh, sbatch --wait), then the tables and figures
# locally: for many small solves, where an srun step costs more than the solve. The array's
# tasks run in no order, so its sweep is solved cold (SWEEP_CHAIN=0).
SOLVES := $(GROUP_SOLS) $(SWEEP_SOLS)
solves: $(SOLVES)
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

# ---- tests ------------------------------------------------------------------------------------
test: $(TOOLS)
	cmake --build $(BUILD) -j$(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)
	@echo "make test: unit and pipeline tests passed"

# The reduced study's key numbers, which make test checks: update them only on purpose.
reference: $(TOOLS)
	rm -rf $(OUT)/reduced
	$(MAKE) -s OUT=$(OUT)/reduced FIG=$(OUT)/reduced/figures SEEDS="1 2" SWEEP_G="1 110 1310" SWEEP_NU="0 0.25 0.49" groups sweep tables
	@mkdir -p tests/reference
	$(REPORT) key-numbers $(addprefix $(OUT)/reduced/tables/,groups-stats.txt sweep-grid.txt sweep-stats.txt) --output tests/reference/reduced.txt

# make verify: the whole study regenerated from raw seeds into a scratch folder and compared
# with the committed figures and README tables (pipeline/verify.sh), as a user's CI runs it.
VERIFY_DIR ?= $(BUILD)/verify
verify: $(TOOLS)
	pipeline/verify.sh $(VERIFY_DIR)

clean:
	rm -rf $(OUT) $(BUILD)
clean-figures:
	rm -f $(foreach f,$(FIGURES) calibration accuracy bench-scaling work-precision,$(FIG)/$(f).png $(FIG)/$(f).svg)

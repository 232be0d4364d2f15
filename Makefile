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
# Parameters: data/model.txt, data/calibration.txt, data/seeds.txt, data/groups.txt, data/sweep.txt,
# data/paper.txt, data/readings.txt. The study is mk/paper.mk (make all); each further study, the
# build and the tests are an include of their own in mk/. make help lists the targets.
# Solves run through $(RUN), empty by default: make -j64 RUN='srun -N1 -n1 -c1' runs them on Slurm.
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
include mk/variables.mk

.PHONY: all clean clean-figures

# ---- parameters from data/ ------------------------------------------------------------------
# The model parameters go to the tools as they are (--config data/model.txt, which the command
# line overrides); what the Makefile itself needs from data/ is read once, by the tools' own
# parser (fn-report make-data, src/io/values.hpp), into one generated makefile of ':='
# definitions, remade when a data file changes (the tools are built first for it; make clean and
# make deps need no data).
# MODEL and GROUPS_FILE, the model's parameters and the groups, are data/'s unless given (make
# variant gives them); another groups file has its own data.mk.
MODEL := data/model.txt
GROUPS_FILE := data/groups.txt
$(foreach v,MODEL GROUPS_FILE,$(call check_path,$(v))$(if $(wildcard $($(v))),,$(call refuse,$(v),no such file)))
DATA := data/calibration.txt data/seeds.txt $(GROUPS_FILE) data/sweep.txt data/paper.txt data/readings.txt
DATA_MK := $(BUILD)/data$(if $(filter-out data/groups.txt,$(GROUPS_FILE)),-$(subst /,_,$(abspath $(GROUPS_FILE)))).mk
ifeq ($(filter-out clean clean-figures deps,$(or $(MAKECMDGOALS),all)),)
else
include $(DATA_MK)
endif
# Empty in make's first pass in a new build directory, which makes data.mk and reads the
# makefiles again: that pass judges no number and writes nothing (mk/runs.mk's manifests).
DATA_READ := $(wildcard $(DATA_MK))
$(DATA_MK): $(DATA) $(BUILD)/bin/fn-report
	@mkdir -p $(@D)
	$(BUILD)/bin/fn-report make-data $(DATA) --output $@
DENSITY ?= $(data.seed_density)
PRESTRETCH ?= $(data.prestretch)
SEEDS ?= $(data.seeds)
# The groups in order of G (fn-report make-data refuses another order): the first without a
# matrix (G = 0, the paper's NoAg), the last the stiffest matrix.
GROUPS := $(data.groups)
BARE := $(firstword $(GROUPS))
STIFFEST := $(lastword $(GROUPS))
SWEEP_G ?= $(data.sweep_G)
SWEEP_NU ?= $(data.sweep_nu_m)
group_G = $(group_G.$(1))
# The groups' matrix Poisson's ratio (data/groups.txt: one value, make-data checks it).
NU_M := $(group_nu.$(BARE))
ifneq ($(filter-out clean clean-figures deps,$(or $(MAKECMDGOALS),all)),)
ifneq ($(DATA_READ),)
$(foreach v,SEEDS SWEEP_G SWEEP_NU,$(call check_numbers,$(v)))
$(foreach v,DENSITY PRESTRETCH,$(call check_number,$(v)))
# The paper's tables are statistics over the networks: one network has no interval, no test, no verdict.
$(if $(and $(filter all tables readme,$(or $(MAKECMDGOALS),all)),$(filter 1,$(words $(SEEDS)))),$(call refuse,SEEDS,one network: the tables of make all (between-network intervals$(comma) tests$(comma) the claims' verdicts) need two or more (make groups figures SEEDS=$(SEEDS) runs one)))
endif
endif
# The networks' tessellation: voronoi (the paper's) or delaunay (make connectivity-control), the
# latter named by the field _Cdelaunay of every run.
TESSELLATION ?= voronoi
$(call check_choice,TESSELLATION,voronoi delaunay)
NET := d$(DENSITY)_p$(PRESTRETCH)$(if $(filter delaunay,$(TESSELLATION)),_Cdelaunay)
FIRST := $(firstword $(SEEDS))

include mk/build.mk
include mk/progress.mk
include mk/runs.mk
include mk/paper.mk
include mk/calibrate.mk
include mk/strain-path.mk
include mk/minima.mk
include mk/sensitivity.mk
include mk/rve-size.mk
include mk/periodic.mk
include mk/accuracy.mk
include mk/stability.mk
include mk/bench.mk
include mk/cluster.mk
include mk/variant.mk
include mk/compression.mk
include mk/connectivity.mk
include mk/readings-control.mk
include mk/test.mk
include mk/readme.mk
include mk/help.mk

clean:
	rm -rf $(OUT) $(BUILD)
clean-figures:
	rm -f $(foreach f,$(FIGURES) $(STUDY_FIGURES),$(FIG)/$(f).png $(FIG)/$(f).svg)

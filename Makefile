# fibnet: Lake, Hadi, Lai & Barocas (2012), from raw seeds to every table and figure.
#
# The pipeline, as in the paper's Methods:
#   seed   --fn-generate-->   out/points/sS_dD.pts + out/raw/sS_dD.net  (Voronoi, Qhull)
#   raw    --fn-prestretch--> out/rve/sS_dD_pP.net                      (align, clip, prune)
#   rve    --fn-solve------>  out/sol/sS_dD_pP_GG_nuN.sol               (lambda_1 = 1.1, free sides)
#   sols   --fn-summarize-->  out/tables/*.tsv
#   table  --fn-stats------>  out/tables/*-stats.txt
# Every file's name carries the parameters that made it, so a result leads back to its inputs.
# Parameters come from data/ (model.txt, seeds.txt, groups.txt, sweep.txt).
#
#   make all        the paper's study     make test    unit and pipeline tests
#   make clean      remove out/ and build/
# Solves run through $(RUN), empty by default: make -j200 RUN='srun -N1 -n1' runs them on Slurm.

SHELL := /bin/bash
.DELETE_ON_ERROR:
.SECONDEXPANSION:
.SUFFIXES:

BUILD ?= build
BIN := $(BUILD)/bin
OUT ?= out
RUN ?=
JOBS ?= 2

param = $(shell awk '$$1 == "$(1)" { print $$2 }' data/model.txt)
DENSITY := $(call param,seed_density)
PRESTRETCH := $(call param,prestretch)
NU_M := $(call param,nu_m)
SEEDS := $(shell awk '!/^#/ && NF { print $$1 }' data/seeds.txt)
GROUPS := $(shell awk '!/^#/ && NF { print $$1 }' data/groups.txt)
group_G = $(shell awk '$$1 == "$(1)" { print $$2 }' data/groups.txt)

# The physical and fibre parameters every solve gets (from data/model.txt).
SOLVE_FLAGS := --lambda1 $(call param,lambda1) --B $(call param,fibre_B) \
  --fibre-modulus $(call param,fibre_modulus) --fibre-radius $(call param,fibre_radius) \
  --concentration $(call param,concentration) --collagen-density $(call param,collagen_density) \
  --tol $(call param,tolerance)

# Field f of a run's stem, e.g. $(call field,G,s1_d100_p2.5_G110_nu0.1) = 110.
field = $(patsubst $(1)%,%,$(filter $(1)%,$(subst _, ,$(2))))
NET := d$(DENSITY)_p$(PRESTRETCH)
# The label a solution carries: its group's name if (G, nu_m) is a group's, else "-".
label_of = $(or $(shell awk '!/^#/ && $$2 == "$(1)" && $$3 == "$(2)" { print $$1 }' data/groups.txt),-)

TOOLS := $(addprefix $(BIN)/,fn-generate fn-prestretch fn-solve fn-summarize fn-stats)
SOURCES := CMakeLists.txt $(wildcard src/*.hpp src/*.cpp src/tools/*.cpp)

.PHONY: all tools deps test check clean clean-figures groups
.SECONDARY:

all: groups

# ---- build ---------------------------------------------------------------------------------
deps: $(BUILD)/deps.stamp
$(BUILD)/deps.stamp: pipeline/install-deps.sh
	@mkdir -p $(BUILD)
	pipeline/install-deps.sh
	@touch $@

tools: $(TOOLS)
$(TOOLS) &: $(SOURCES) tests/CMakeLists.txt $(BUILD)/deps.stamp
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j$(JOBS)
	@touch $(TOOLS)

# ---- networks: seeds -> points -> raw Voronoi network -> RVE ---------------------------------
$(OUT)/points/%.pts $(OUT)/raw/%.net: $(BIN)/fn-generate
	@mkdir -p $(OUT)/points $(OUT)/raw
	$(BIN)/fn-generate --seed $(call field,s,$*) --density $(call field,d,$*) \
	  --points $(OUT)/points/$*.pts --output $(OUT)/raw/$*.net

$(OUT)/rve/%.net: $(OUT)/raw/$$(word 1,$$(subst _p, ,$$*)).net $(BIN)/fn-prestretch
	@mkdir -p $(@D)
	$(BIN)/fn-prestretch --input $< --stretch $(call field,p,$*) --output $@

# ---- solves ----------------------------------------------------------------------------------
rve_of = $(OUT)/rve/$(subst $(eval) ,_,$(filter s% d% p%,$(subst _, ,$(1)))).net
$(OUT)/sol/%.sol: $$(call rve_of,$$*) $(BIN)/fn-solve
	@mkdir -p $(@D)
	$(RUN) $(BIN)/fn-solve --network $< --output $@ $(SOLVE_FLAGS) \
	  --G $(call field,G,$*) --nu-m $(call field,nu,$*) \
	  --label $(call label_of,$(call field,G,$*),$(call field,nu,$*))

# ---- the three groups (Figs. 3-5): 5 networks x NoAg/LoAg/HiAg --------------------------------
GROUP_SOLS := $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(OUT)/sol/s$(s)_$(NET)_G$(call group_G,$(g))_nu$(NU_M).sol))
groups: $(OUT)/tables/groups.tsv $(OUT)/tables/groups-stats.txt
$(OUT)/tables/groups.tsv: $(GROUP_SOLS) $(BIN)/fn-summarize
	@mkdir -p $(@D)
	$(BIN)/fn-summarize --output $@ $(GROUP_SOLS)
$(OUT)/tables/groups-stats.txt: $(OUT)/tables/groups.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --group-by label --pair-by network

# ---- tests -----------------------------------------------------------------------------------
test: $(TOOLS)
	cmake --build $(BUILD) -j$(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)
	@echo "make test: unit and pipeline tests passed"

clean:
	rm -rf $(OUT) $(BUILD)

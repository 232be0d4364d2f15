# ---- runs: how a file's name says what made it, the rules that make networks and solutions, and
# the three macros every study uses (summarize, chain, plot) ------------------------------------

# Field f of a run's stem: $(call field,G,s1_d100_p2.5_G110_nu0.1) = 110.
field = $(patsubst $(1)%,%,$(filter $(1)%,$(subst _, ,$(2))))
# The stem with field f's value replaced: $(call with_field,G,1,s1_d100_p2.5_G110_nu0.1) = s1_d100_p2.5_G1_nu0.1.
with_field = $(subst $(eval) ,_,$(patsubst $(1)$(call field,$(1),$(3)),$(1)$(2),$(subst _, ,$(3))))
# The RVE network a run's stem names (bcper: its periodic equivalent, doc/model.md 2; T and N: the
# same cell translated and renumbered, make minima; C: the tessellation, Cdelaunay).
rve_of = $(OUT)/rve/$(subst $(eval) ,_,$(filter s% d% p% bc% T% N% C%,$(subst _, ,$(1)))).net
# $(call inputs,NAME,FILES): a manifest, $(OUT)/manifests/NAME, holding the list FILES and
# rewritten (when the makefile is read) only when that list changes. A table or figure made
# from a set of runs depends on its manifest, so that it is remade, and its missing runs made,
# when the set changes (more seeds, another sweep value). .SECONDARY makes every target an
# intermediate, and make does not remake a missing intermediate for a target that is otherwise
# up to date: without the manifest such a table would silently stay stale.
# A manifest holds one path per line (fn-report --list reads it: more than a command line holds).
$(if $(DATA_READ),$(shell mkdir -p $(OUT)/manifests))
define newline


endef
# Goals that make nothing of this study themselves write none: make variant's (and the controls')
# variables are the variant's, whose sub-makes write their own OUT's, and this OUT's manifests
# must keep this study's lists.
NO_MANIFEST_GOALS := variant compression-control readings-control connectivity-control help print-% clean clean-figures
write_manifests := $(if $(filter-out $(NO_MANIFEST_GOALS),$(or $(MAKECMDGOALS),all)),$(DATA_READ))
manifest_write = $(if $(write_manifests),$(if $(filter-out $(2),$(3))$(filter-out $(3),$(2)),$(file >$(1),$(subst $(eval) ,$(newline),$(2)))))
inputs = $(call manifest_write,$(OUT)/manifests/$(1),$(strip $(2)),$(strip $(file <$(OUT)/manifests/$(1))))$(OUT)/manifests/$(1)
# The stem of a run of network S of the study with the given G and nu_m.
run_stem = s$(1)_$(NET)_G$(2)_nu$(3)
# The label a solution carries: its group's name if (G, nu_m) is a group's, else "-".
label_of = $(or $(label.$(1).$(2)),-)

# A solve of the run named by the stem $*: fn-solve reads what the run is from its name (--run;
# src/io/run_key.cpp declares the fields: G and nu the matrix, and the optional overrides of
# data/model.txt and the solver's defaults, E B L R S t k a r; fn-solve --help lists them), as
# fn-generate and fn-prestretch read the network's. Make reads of a name the files a run needs
# (its network: rve_of, raw_of; a chain's previous step) and, for --label, its G and nu: the
# group's name for that matrix (data/groups.txt), which is no field of the run.
SOLVE_FLAGS = --config $(MODEL)
solve_args = --network $< $(SOLVE_FLAGS) --run $* --label $(call label_of,$(call field,G,$*),$(call field,nu,$*)) $(if $(SOLVE_VERBOSE),--verbose)
# The tools as the recipes run them: each run is a line of make's progress (mk/progress.mk;
# $(call step,TOOL) prints it as the recipe starts, and is empty otherwise).
solve = $(call step,fn-solve)$(RUN) $(BIN)/fn-solve $(solve_args)
$(foreach t,fn-generate fn-prestretch fn-summarize fn-stats fn-report,$(eval $(t) = $$(call step,$(t))$$(BIN)/$(t)))

# ---- networks: seed -> points -> raw Voronoi network -> RVE -------------------------------------
# A raw network is named by its seed and density (sS_dD, and its tessellation if not Voronoi's:
# sS_dD_Cdelaunay); its periodic equivalent (doc/model.md 2)
# by the RVE's whole stem (sS_dD_pP_bcper), since the periodic box (1/P, 1, 1) that is
# tessellated, at the same seed density, depends on P; fn-prestretch stretches it by P.
periodic_stem = $(filter per,$(call field,bc,$(1)))
raw_of = $(OUT)/raw/$(subst $(eval) ,_,$(filter s% d% $(if $(call periodic_stem,$(1)),p% bc%) C%,$(subst _, ,$(1)))).net
$(OUT)/points/%.pts $(OUT)/raw/%.net &: $(BIN)/fn-generate
	@mkdir -p $(OUT)/points $(OUT)/raw
	$(fn-generate) --run $* \
	  --points $(OUT)/points/$*.pts --output $(OUT)/raw/$*.net

$(OUT)/rve/%.net: $$(call raw_of,$$*) $(BIN)/fn-prestretch $(MODEL)
	@mkdir -p $(@D)
	$(fn-prestretch) --input $< --run $* --config $(MODEL) --output $@

# ---- solves: out/sol without, out/fib with per-fibre output -----------------------------------
# A solve's recipe is the solve alone (its directory made once, order-only): at ~20 ms a solve,
# a shell or a mkdir per recipe is a measurable part of make all.
$(OUT)/sol/%.sol: $$(call rve_of,$$*) $(SOLVER) $(MODEL) $(GROUPS_FILE) | $(OUT)/sol
	$(solve) --output $@

$(OUT)/fib/%.sol $(OUT)/fib/%.fib &: $$(call rve_of,$$*) $(SOLVER) $(MODEL) $(GROUPS_FILE) | $(OUT)/fib
	$(solve) --output $(OUT)/fib/$*.sol --fibres $(OUT)/fib/$*.fib

$(OUT)/sol $(OUT)/fib:
	mkdir -p $@

# ---- the macros ------------------------------------------------------------------------------
# $(eval $(call summarize,FILE,RUNS)): the table FILE (a path), a row per solution of RUNS
# (fn-summarize), remade when one of them or their set (its manifest) changes.
define summarize
$(1): $(2) $(call inputs,$(subst /,-,$(patsubst $(OUT)/%,%,$(1))),$(2)) $(BIN)/fn-summarize
	@mkdir -p $$(@D)
	$$(fn-summarize) --output $$@ $(2)
endef

# $(eval $(call chain,DIR,FIELD,VALUES)): the solves $(OUT)/DIR/<stem>.sol and .state, each started
# from the equilibrium (--initial) of the same stem with FIELD at the previous of VALUES, the first
# from the stress-free reference. Make does not chain a pattern rule through itself: every step a
# study needs, its state included, must be named as a prerequisite (chain_steps), not only the
# last solution (a state that is named "ought to exist", and its own rule is then found for it).
define chain
$(foreach pair,$(join $(3),$(addprefix =,- $(wordlist 1,$(words $(wordlist 2,$(words $(3)),$(3))),$(3)))),$(eval prev.$(1).$(pair)))
$(OUT)/$(1)/%.sol $(OUT)/$(1)/%.state &: $$$$(call rve_of,$$$$*) $$$$(call chain_from,$(1),$(2),$$$$*) $(SOLVER) $(MODEL) $(GROUPS_FILE)
	@mkdir -p $$(@D)
	$$(solve) $$(if $$(call chain_from,$(1),$(2),$$*),--initial $$(call chain_from,$(1),$(2),$$*)) --output $(OUT)/$(1)/$$*.sol --state $(OUT)/$(1)/$$*.state
endef
# The state the step of stem $(3) in chain $(1) (along field $(2)) starts from; none for the first.
chain_from = $(if $(filter-out -,$(prev.$(1).$(call field,$(2),$(3)))),$(OUT)/$(1)/$(call with_field,$(2),$(prev.$(1).$(call field,$(2),$(3))),$(3)).state)
# Every step of chain DIR along FIELD through VALUES for the stem STEM (whose FIELD is any value):
# its solution and its state.
chain_steps = $(foreach v,$(3),$(addprefix $(OUT)/$(1)/$(call with_field,$(2),$(v),$(4)),.sol .state))

# $(call plot,SCRIPT,NAME,VARIABLES): run gnuplot to temporary names, then rename both outputs.
# The temporaries carry the shell's pid ($$$$), so that two makes into one FIG never share one.
plot = $(call step,gnuplot)mkdir -p $(FIG) && t=$(FIG)/.$(2).tmp.$$$$ && $(GNUPLOT) -e "out='$$t'; groups='$(GROUPS)'; groups_G='$(foreach g,$(GROUPS),$(group_G.$(g)))'; $(3)" figures/$(1).gp && \
  mv $$t.png $(FIG)/$(2).png && mv $$t.svg $(FIG)/$(2).svg

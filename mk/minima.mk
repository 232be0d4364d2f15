# ---- how unique is a NoAg answer (make minima): the same network from several starts -----------
# Per network, NoAg at lambda_1 = 1.1, from: the one-step cold start (the paper's tables), 2 and 4
# load steps, the strain path, MINIMA_SEEDS random perturbations of the reference state at each
# amplitude of MINIMA_PERTURB (each interior node by up to that fraction of its shortest fibre
# along each axis: 0.5, the largest fn-solve --perturb allows, keeps every fibre from being turned
# inside out), and a continuation in G (CONT_G, each solve started from the previous one's state,
# down to G = 0). Every certified minimum is kept (src/analysis/minima.hpp): per network the distinct
# minima, their spread and the lowest energy; per amplitude, the starts that left the one-step
# solve's minimum.
.PHONY: minima
MINIMA_PERTURB ?= 0.1 0.2 0.3 0.4 0.5
MINIMA_SEEDS ?= 1 2 3 4 5 6
CONT_G ?= 10 1 0.1 0
# (continuation runs are named <stem>_cont)
$(eval $(call chain,cont,G,$(CONT_G)))
noag_stem = $(call group_stem,$(BARE),$(1))
MINIMA_SOLS := $(foreach s,$(SEEDS),$(OUT)/fib/$(call noag_stem,$(s)).sol $(foreach k,2 4,$(OUT)/sol/$(call noag_stem,$(s))_k$(k).sol) \
  $(OUT)/path/$(call noag_stem,$(s))_L$(lastword $(PATH_L)).sol \
  $(foreach a,$(MINIMA_PERTURB),$(foreach r,$(MINIMA_SEEDS),$(OUT)/sol/$(call noag_stem,$(s))_a$(a)_r$(r).sol)) \
  $(OUT)/cont/s$(s)_$(NET)_G$(call group_G,$(BARE))_nu$(NU_M)_cont.sol)
# The continuation's and the strain path's every step (make does not chain a rule through itself).
MINIMA_CHAINS := $(foreach s,$(SEEDS),$(call chain_steps,cont,G,$(CONT_G),s$(s)_$(NET)_G$(call group_G,$(BARE))_nu$(NU_M)_cont) \
  $(call chain_steps,path,L,$(PATH_L),$(call noag_stem,$(s))_L$(lastword $(PATH_L))))
STUDY_FIGURES += minima
help.minima = the NoAg minima: $(words $(sort $(MINIMA_SOLS) $(MINIMA_CHAINS))) solves (make minima)
minima: $(TAB)/minima.md $(FIG)/minima.png
	@cat $<
	$(progress_end)
$(FIG)/minima.png $(FIG)/minima.svg &: figures/minima.gp figures/common.gp $(TAB)/minima.tsv $(TAB)/groups-stats.txt
	$(call plot,minima,minima,runs='$(TAB)/minima.tsv'; stats='$(TAB)/groups-stats.txt')
$(TAB)/minima.tsv: $(MINIMA_CHAINS)
$(eval $(call summarize,$(TAB)/minima.tsv,$(MINIMA_SOLS)))
$(TAB)/minima.md: $(TAB)/minima.tsv $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(fn-report) minima $(TAB)/minima.tsv $(TAB)/groups-stats.txt --output $@
README_BLOCKS += minima:$(TAB)/minima.tsv

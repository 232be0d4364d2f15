# ---- how unique is a NoAg answer (make minima [BC=periodic]): the same network from several starts
# Per network, NoAg at lambda_1 = 1.1, from: the one-step cold start (the paper's tables), 2 and 4
# load steps, the strain path (affine boundary), MINIMA_SEEDS random perturbations of the reference state at each
# amplitude of MINIMA_PERTURB (each interior node by up to that fraction of its shortest fibre
# along each axis: 0.5, the largest fn-solve --perturb allows, keeps every fibre from being turned
# inside out), and a continuation in G (CONT_G, each solve started from the previous one's state,
# down to G = 0), and the same RVE renumbered for each seed of CELL_SEEDS (RVEs named _N<seed>:
# fn-prestretch --renumber-seed; geometry/cell.hpp). With BC=periodic, on the periodic RVEs (make
# periodic's), with the cell also translated by a random vector, and both (_T<seed>, _T<seed>_N<seed>:
# --translate-seed), and without the strain path. Every certified minimum is kept (src/analysis/minima.hpp): per network the
# distinct minima, their spread beside the spread between networks, and the lowest energy; per
# amplitude, the starts that left the one-step solve's minimum.
.PHONY: minima
MINIMA_PERTURB ?= 0.1 0.2 0.3 0.4 0.5
MINIMA_SEEDS ?= 1 2 3 4 5 6
CELL_SEEDS ?= 1 2 3
CONT_G ?= 10 1 0.1 0
# (continuation runs are named <stem>_cont)
$(eval $(call chain,cont,G,$(CONT_G)))
# $(eval $(call minima_study,TAG,NET,CELLS,GROUP_STATS,PATH)): the study on the networks s<seed>_NET
# (NET: the study's clipped $(NET) or its periodic $(NET)_bcper), with the cells CELLS
# (suffixes of NET: _T1 _N1 _T1_N1 ...) as further starts, and the strain path if PATH is
# non-empty; its table, figure and block named minima$(TAG), the spread between networks from
# GROUP_STATS. (The periodic study has no strain path: on network 1 its first step, lambda_1 =
# 1.025, leaves the lateral stretches undetermined -- fn-solve refuses it: the lateral stiffness
# vanishes to the certificate's resolution -- and a chain needs every step.)
define minima_study
minima_stem$(1) = s$$(1)_$(2)$$(2)_G$$(call group_G,$$(BARE))_nu$$(NU_M)
# The starts that must converge (the tables' one-step run; the chains, whose every step is the
# next one's start) are solutions; the others are outcomes, each with its solution beside it when
# it found a minimum (the rule below).
MINIMA_SOLS$(1) := $$(foreach s,$$(SEEDS),$(if $(1),$$(OUT)/sol,$$(OUT)/fib)/$$(call minima_stem$(1),$$(s)).sol \
  $(if $(5),$$(OUT)/path/$$(call minima_stem$(1),$$(s))_L$$(lastword $$(PATH_L)).sol) \
  $$(OUT)/cont/$$(call minima_stem$(1),$$(s))_cont.sol)
MINIMA_STARTS$(1) := $$(foreach s,$$(SEEDS),$$(foreach k,2 4,$$(OUT)/starts/$$(call minima_stem$(1),$$(s))_k$$(k).out) \
  $$(foreach a,$$(MINIMA_PERTURB),$$(foreach r,$$(MINIMA_SEEDS),$$(OUT)/starts/$$(call minima_stem$(1),$$(s))_a$$(a)_r$$(r).out)) \
  $$(foreach c,$(3),$$(OUT)/starts/$$(call minima_stem$(1),$$(s),$$(c)).out))
# The continuation's and the strain path's every step (make does not chain a rule through itself).
MINIMA_CHAINS$(1) := $$(foreach s,$$(SEEDS),$$(call chain_steps,cont,G,$$(CONT_G),$$(call minima_stem$(1),$$(s))_cont) \
  $(if $(5),$$(call chain_steps,path,L,$$(PATH_L),$$(call minima_stem$(1),$$(s))_L$$(lastword $$(PATH_L)))))
help.minima$(1) = the NoAg minima$(if $(1), on periodic RVEs): $$(words $$(sort $$(MINIMA_SOLS$(1)) $$(MINIMA_STARTS$(1)) $$(MINIMA_CHAINS$(1)))) solves (make minima$(if $(1), BC=periodic))
$$(FIG)/minima$(1).png $$(FIG)/minima$(1).svg &: figures/minima.gp figures/common.gp $$(TAB)/minima$(1).tsv $(4)
	$$(call plot,minima,minima$(1),runs='$$(TAB)/minima$(1).tsv'; stats='$(4)'; boundary='$(if $(1),periodic RVEs,affine boundary)')
# (The solved starts are known when the recipe runs, after every start: $$(wildcard) then.)
$$(TAB)/minima$(1).tsv: $$(MINIMA_SOLS$(1)) $$(MINIMA_STARTS$(1)) $$(MINIMA_CHAINS$(1)) $$(call inputs,minima$(1),$$(MINIMA_SOLS$(1)) $$(MINIMA_STARTS$(1))) $$(BIN)/fn-summarize
	@mkdir -p $$(@D)
	$$(fn-summarize) --output $$@ $$(MINIMA_SOLS$(1)) $$(wildcard $$(MINIMA_STARTS$(1):.out=.sol))
$$(TAB)/minima$(1).md: $$(TAB)/minima$(1).tsv $(4) $$(BIN)/fn-report
	$$(fn-report) minima $$(TAB)/minima$(1).tsv $(4) $$(foreach o,$$(MINIMA_STARTS$(1)),$$(if $$(wildcard $$(o:.out=.sol)),,$$(o))) --output $$@
README_BLOCKS += minima$(1):$$(TAB)/minima$(1).tsv
minima.$(if $(1),periodic,affine) := $$(TAB)/minima$(1).md $$(FIG)/minima$(1).png
endef
# A start that may end in no minimum: its outcome (fn-solve --outcome: the status), and its
# solution when it found one (a solution of an earlier make that this one does not find is
# removed first). Exit 1 with its outcome written is the solver's "no minimum"; anything else
# (bad usage or input, exit 2; an exit 1 that wrote no outcome) is an error.
$(OUT)/starts/%.out: $$(call rve_of,$$*) $(SOLVER) $(MODEL) $(GROUPS_FILE)
	@mkdir -p $(@D) && rm -f $(OUT)/starts/$*.sol
	$(solve) --output $(OUT)/starts/$*.sol --outcome $@ 2>$@.err || { s=$$?; [ $$s -eq 1 ] && [ -f $@ ] || { cat $@.err >&2; rm -f $@.err; exit $$(( s > 1 ? s : 2 )); }; }; rm -f $@.err
cell_starts = $(foreach c,$(CELL_SEEDS),_T$(c) _N$(c) _T$(c)_N$(c))
$(eval $(call minima_study,,$$(NET),$$(foreach c,$$(CELL_SEEDS),_N$$(c)),$$(TAB)/groups-stats.txt,path))
$(eval $(call minima_study,-periodic,$$(NET)_bcper,$$(cell_starts),$$(TAB)/periodic-groups-stats.txt,))
STUDY_FIGURES += minima minima-periodic
# (the README's: what each boundary's minima say, a sentence each)
$(TAB)/minima-brief.md: $(TAB)/minima.md $(TAB)/minima-periodic.md
	{ printf -- '- **Affine boundary.** '; grep '^Of the ' $(TAB)/minima.md; printf -- '- **Periodic RVEs.** '; grep '^Of the ' $(TAB)/minima-periodic.md; } >$@.tmp && mv $@.tmp $@
README_BLOCKS += minima-brief:$(TAB)/minima-periodic.tsv
minima: $(minima.$(BC))
	@cat $<
	$(progress_end)

# ---- the strain path (make strain-path): the experiment's four steps, quasi-statically -----------
# Every group network through lambda_1 = PATH_L, each step started from the previous step's
# equilibrium (fn-solve --initial), as a slow test loads the co-gel; between the steps the
# tangent stiffness and the incremental Poisson's ratio (src/analysis/strain_path.hpp); then the final
# state against the one-step solve of the group runs (out/fib).
.PHONY: strain-path
PATH_L ?= 1.025 1.05 1.075 1.1
$(eval $(call chain,path,L,$(PATH_L)))
PATH_SOLS := $(filter %.sol,$(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(call chain_steps,path,L,$(PATH_L),$(call group_stem,$(g),$(s))_L$(firstword $(PATH_L))))))
$(TAB)/strain-path.tsv: $(PATH_SOLS:.sol=.state)
STUDY_FIGURES += strain-path
help.strain-path = the strain path: $(words $(PATH_SOLS)) solves, $(words $(PATH_L)) steps of each group run (make strain-path)
strain-path: $(TAB)/strain-path.md $(TAB)/strain-path-increments.md $(TAB)/strain-path-final.md $(FIG)/strain-path.png
	$(progress_end)
$(eval $(call summarize,$(TAB)/strain-path.tsv,$(PATH_SOLS)))
$(TAB)/strain-path-grid.txt: $(TAB)/strain-path.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid G_Pa,lambda1 --columns poisson,sigma_tot_11_Pa,sigma_col_11_Pa,sigma_nfm_11_Pa,mean_fibre_stretch
$(TAB)/strain-path-final.tsv: $(TAB)/strain-path.tsv $(TAB)/groups.tsv $(BIN)/fn-report
	$(fn-report) path-vs-one-step $(TAB)/strain-path.tsv $(TAB)/groups.tsv --lambda1 $(lastword $(PATH_L)) --output $@
$(TAB)/strain-path.md: $(TAB)/strain-path-grid.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) path $< --groups $(GROUPS_FILE) --output $@
$(TAB)/strain-path-increments.tsv: $(TAB)/strain-path.tsv $(BIN)/fn-report
	$(fn-report) path-increments $< --output $@
$(TAB)/strain-path-increments-grid.txt: $(TAB)/strain-path-increments.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid G_Pa,lambda_to --columns lambda_from,tangent_tot_Pa,tangent_col_Pa,tangent_nfm_Pa,poisson_incremental
$(TAB)/strain-path-increments.md: $(TAB)/strain-path-increments-grid.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) increments $< --groups $(GROUPS_FILE) --output $@
$(TAB)/strain-path-final.md: $(TAB)/strain-path-final.tsv $(BIN)/fn-report
	$(fn-report) table $< --output $@
$(FIG)/strain-path.png $(FIG)/strain-path.svg &: figures/strain-path.gp figures/common.gp $(TAB)/strain-path-grid.txt $(TAB)/strain-path-increments-grid.txt
	$(call plot,strain-path,strain-path,grid='$(TAB)/strain-path-grid.txt'; inc='$(TAB)/strain-path-increments-grid.txt')
README_BLOCKS += strain-path:$(TAB)/strain-path-grid.txt strain-path-increments:$(TAB)/strain-path-increments-grid.txt \
  strain-path-final:$(TAB)/strain-path-final.tsv

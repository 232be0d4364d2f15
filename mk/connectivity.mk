# ---- the connectivity control (make connectivity-control; doc/results.md, "The connectivity control")
# The Discussion puts NoAg's high Poisson's ratio down to the Voronoi network's few crosslinks, its
# low connectivity (every interior node joins 4 fibres). The whole study again on the Delaunay
# networks of the same seed points, at the same seed density and prestretch (TESSELLATION=delaunay:
# a node per seed and a fibre per edge of the Delaunay tetrahedra, fn-generate --tessellation; a
# mean interior degree near 15), into $(OUT)/variants/delaunay: the paper's claims judged on both
# networks side by side, and the groups (their interior degree among the variables), as make
# variant does for a parameter (mk/variant.mk).
.PHONY: connectivity-control
connectivity_dir = $(OUT)/variants/delaunay
connectivity-control: $(TOOLS) $(MODEL) $(GROUPS_FILE)
	@echo "make connectivity-control: the study on Delaunay networks, into $(connectivity_dir)"
	@+$(variant_make) TESSELLATION=delaunay OUT=$(connectivity_dir)/out FIG=$(connectivity_dir)/figures all
	@echo "make connectivity-control: this study's all, into $(OUT) (made where missing)"
	@+$(variant_make) all
	@$(fn-report) variant $(call variant_tables,$(TAB)) $(call variant_tables,$(connectivity_dir)/out/tables) --groups $(GROUPS_FILE) --variant-groups $(GROUPS_FILE) \
	  --names "Voronoi networks (this study),Delaunay networks" --output $(connectivity_dir)/changes.md
	@grep -E '^(No verdict|[0-9]+ verdicts? differ)' $(connectivity_dir)/changes.md
	@echo "make connectivity-control: the comparison in $(connectivity_dir)/changes.md"
# (the README's brief: the verdicts that differ, and each group's connectivity and Poisson's ratio on both networks)
$(eval $(call control_blocks,connectivity-control,$$(connectivity_dir)/changes.md,mean interior degree|Poisson's ratio|σ11 tot \[Pa\]))

# ---- the compression control (make compression-control; doc/results.md, "The compression control") --
# Eq. 1 gives a fibre the same law in compression as in tension (doc/model.md 4); real fibres
# buckle. The whole study again, as a variant (mk/variant.mk), with fibres that carry the fraction
# COMPRESSION of Eq. 1's force in compression (the parameter compression): the paper's claims
# judged under both laws side by side, into $(OUT)/variants/compression-COMPRESSION/changes.md.
.PHONY: compression-control
COMPRESSION ?= 0.1
ifneq ($(filter compression-control,$(MAKECMDGOALS)),)
$(call check_number,COMPRESSION)
endif
compression_dir = $(OUT)/variants/compression-$(COMPRESSION)
compression-control: $(TOOLS)
	+$(MAKE) --no-print-directory variant VARIANTS=$(OUT)/variants VARIANT=compression-$(COMPRESSION) SET='compression=$(COMPRESSION)'
# (the README's brief: the verdicts that differ, and each group's Poisson's ratio under both laws)
$(eval $(call control_blocks,compression-control,$$(compression_dir)/changes.md,Poisson's ratio|σ11 tot \[Pa\]))

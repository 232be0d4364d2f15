# ---- the variables the Makefile can honour: refused before anything is made -----------------
# A path is one word without make's own syntax (a space splits it into two targets, and a ':' or
# '%' in a target is a rule or a pattern); a choice is one of its values; a list of numbers has
# numbers' characters only (the tools check each number itself). Read where make reads the
# makefile, so that nothing, not even a directory, is made first.
empty :=
space := $(empty) $(empty)
# $(call refuse,VAR,WHAT): stop with VAR's value and what it must be.
refuse = $(error $(1)='$($(1))': $(2))
check_path = $(if $(filter-out 1,$(words $($(1)))),$(call refuse,$(1),a path is one word (make splits white space into names; accepted: a path without spaces, ':' or '%')))$(if $(or $(findstring :,$($(1))),$(findstring %,$($(1)))),$(call refuse,$(1),':' and '%' are make's rule and pattern characters (accepted: a path without spaces$(comma) ':' or '%')))
comma := ,
check_choice = $(if $(or $(filter-out 1,$(words $($(1)))),$(filter-out $(2),$($(1)))),$(call refuse,$(1),one of: $(2)))
number_chars := 0 1 2 3 4 5 6 7 8 9 . e E + -
strip_chars = $(if $(2),$(call strip_chars,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
check_numbers = $(if $(strip $($(1))),,$(call refuse,$(1),an empty list (accepted: one or more numbers))) \
  $(if $(strip $(call strip_chars,$($(1)),$(number_chars))),$(call refuse,$(1),not a list of numbers separated by spaces))
check_number = $(call check_numbers,$(1))$(if $(filter-out 1,$(words $($(1)))),$(call refuse,$(1),one number))
check_count = $(if $(or $(filter-out 1,$(words $($(1)))),$(strip $(call strip_chars,$($(1)),0 1 2 3 4 5 6 7 8 9)),$(filter 0,$($(1)))),$(call refuse,$(1),a positive whole number))
$(foreach v,BUILD OUT FIG,$(call check_path,$(v)))
$(call check_count,JOBS)
# make rve-size's boundary (mk/rve-size.mk)
BC ?= affine
$(call check_choice,BC,affine periodic)

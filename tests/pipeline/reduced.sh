# The reduced study (sourced by reproduction.sh, targets.sh, columns.sh, sweep_chain.sh and make
# reference): its variables, once,
# so that the checks that reproduction.sh runs on its study check that study. A study folder S
# holds its OUT and its FIG side by side, as the repository holds out/ and figures/ (FIG outside
# OUT, so that a rule that writes a figure under $(OUT) instead of $(FIG) is caught).
# study_args S: the make variables of the study in S.
study_args() { REDUCED=(OUT="$1/out" FIG="$1/figures" SEEDS="1 2" SWEEP_G="1 110 1310" SWEEP_NU="0 0.25 0.49"); }
# Waits for the clock to pass where the filesystem keeps modification times to the second only
# (make compares them: a file made in the same second as the one it was made from is not newer).
coarse_clock_pause() { case $(stat -c %.9Y "$1") in *.000000000) sleep 1 ;; esac; }

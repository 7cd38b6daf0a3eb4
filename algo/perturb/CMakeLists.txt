# perturb module: the perturbations of `cdt3 perturb`.
cdt3_module(perturb DEPS plc SOURCES ptb_apply.c ptb_rotate.c ptb_jitter.c ptb_round.c)
cdt3_test(test_perturb SOURCES tests/test_perturb.c)
cdt3_script_test(perturb_cli algo/perturb/tests/test_perturb_cli.sh)

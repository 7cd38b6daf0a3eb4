# predicates module: exact geometric predicates (filter, exact, symbolic).
cdt3_module(predicates DEPS core SOURCES predicates.c exact.c exact_dd.c exact_diff.c exact_raw.c exact_big.c expansion.c bigint.c
                            sos.c classify.c)

# Exactness against GMP: 100k randomized near-degenerate cases (seconds), and
# the long run of 10^6 cases (100000 per generator) labelled slow.
cdt3_test(test_predicates SOURCES tests/test_predicates.c LIBS gmp)
cdt3_test(test_predicates_long SOURCES tests/test_predicates.c LIBS gmp
          ARGS --cases 100000 --seed 7 LABELS slow)

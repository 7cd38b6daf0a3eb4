# ct module: the constrained tetrahedralization every phase works on (ct.h).
cdt3_module(ct DEPS delaunay cdt2d SOURCES ct.c ct_check.c)
cdt3_test(test_ct_hash SOURCES tests/test_ct_hash.c)

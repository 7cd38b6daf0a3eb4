# cdt2d module: the facet triangulations (2D constrained Delaunay triangulation of
# each merged facet), used by phases 2 and 3 and by classic.
cdt3_module(cdt2d DEPS core predicates plc SOURCES cdt2d.c fctset.c)
cdt3_test(test_cdt2d SOURCES tests/test_cdt2d.c)

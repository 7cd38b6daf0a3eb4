# ct module: the constrained tetrahedralization every phase works on (ct.h).
cdt3_module(ct DEPS delaunay cdt2d SOURCES ct.c ct_check.c)

# facets module: phase 3, facet recovery.
cdt3_module(facets DEPS segments SOURCES fr_surf.c fr_segs.c fr_insert.c fr_region.c fr_cross.c
                            fr_cavity.c fr_remesh.c fr_refine.c fr_queue.c)
cdt3_script_test(facets_fuzz_repro algo/facets/tests/test_fuzz_repro.sh)

# pipeline module: cdt3_tetrahedralize, the phases in order.
cdt3_module(pipeline DEPS classic facets carve io SOURCES pipeline.c)

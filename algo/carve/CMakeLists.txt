# carve module: the domain (exterior, volume holes, regions) and the output mesh.
cdt3_module(carve DEPS ct SOURCES cv_carve.c cv_output.c)

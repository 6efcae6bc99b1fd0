poise_module(stability SOURCES equilibrium_region.cpp DEPS poise_geom)

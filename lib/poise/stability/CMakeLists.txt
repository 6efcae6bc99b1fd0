poise_module(stability
  SOURCES equilibrium_region.cpp kinematic_disturbance.cpp inflection_circle.cpp stability_at.cpp
          stability_region.cpp
  DEPS poise_geom)

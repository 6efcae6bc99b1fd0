poise_module(stability
  SOURCES lp2.cpp loads.cpp equilibrium_region.cpp classifiers.cpp analysis.cpp kinematic_disturbance.cpp inflection_circle.cpp
          twist_model.cpp mode_enumeration.cpp second_order.cpp stability_at.cpp
          exact_simplex.cpp stability_region.cpp translated_scene.cpp certify.cpp dynamic_realizability.cpp dynamic_region.cpp
  DEPS poise_geom)
# Catch2 matchers for users' tests (header-only; Catch2 is the user's): installed beside the module headers
install(FILES ${PROJECT_SOURCE_DIR}/lib/poise/testing.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poise)

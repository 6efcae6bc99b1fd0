# viz: Cairo figures of stances and their regions (doubles only here; geom::to_double is the door)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
poise_module(viz SOURCES plot.cpp sweep.cpp DEPS poise_io poise_stability poise_geom PkgConfig::CAIRO
  Threads::Threads)

find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM_T REQUIRED IMPORTED_TARGET urdfdom)
poise_test(dyn DEPS PkgConfig::URDFDOM_T)

# find_package(popsim CONFIG) for programs built on an installed popsim: the layer libraries as
# popsim::core ... popsim::io, and popsim::popsim for all of them. Their dependencies are Debian's
# packages, found the same way popsim's own build finds them.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Boost 1.74)
find_dependency(TBB CONFIG)
find_dependency(fmt CONFIG)
find_dependency(nlohmann_json 3.10 CONFIG)
find_dependency(PkgConfig)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
include("${CMAKE_CURRENT_LIST_DIR}/popsimTargets.cmake")

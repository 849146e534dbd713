# star_hull.cpp is the one file here that includes the exact kernel.
partfeed_add_module(trap
  SOURCES
    star_hull.cpp
    support_cones.cpp
    safe_width.cpp
    safe_function.cpp
    safety_sweep.cpp
    trap_design.cpp
    trap_check.cpp
  MODULES core
  COMPILE_WITH CGAL::CGAL
  LINK_WITH PkgConfig::MPFR)

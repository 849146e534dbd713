partfeed_add_module(core
  SOURCES
    version.cpp
    direction.cpp
    arc.cpp
    convex_hull.cpp
    outline_checks.cpp
    part.cpp
    push_function.cpp
  COMPILE_WITH CGAL::CGAL
  LINK_WITH PkgConfig::MPFR)

partfeed_add_module(fence
  SOURCES
    belt_model.cpp
    arc_geometry.cpp
    fence_search.cpp
    fence_design.cpp
    fence_verifier.cpp
    fence_noise.cpp
  MODULES core)

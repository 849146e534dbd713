# The brute-force sweep (src/trap/safety_sweep.cpp, written from MODEL.md
# section 4 alone) on hand-computed cases.
partfeed_add_test(test_safety_sweep SOURCES test_safety_sweep.cpp LIBRARIES partfeed_trap)
target_include_directories(test_safety_sweep PRIVATE ${PROJECT_SOURCE_DIR}/src)

# passes_trap's extents shortcut against the whole test, where its rounding
# room is thinnest.
partfeed_add_test(test_extent_shortcut SOURCES test_extent_shortcut.cpp LIBRARIES partfeed_trap)
target_include_directories(test_extent_shortcut PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The bounds over a range of orientations that let F_safe leave cones out,
# against sampled and exact cosines.
partfeed_add_test(test_orientation_range SOURCES test_orientation_range.cpp trap_test_parts.cpp LIBRARIES partfeed_trap)
target_include_directories(test_orientation_range PRIVATE ${PROJECT_SOURCE_DIR}/src)

# F_safe from the support cones against the sweep on seeded random parts,
# convex and not; designs against brute force; the check against traps made
# wrong on purpose.
partfeed_add_test(test_trap_properties SOURCES test_safe_function_properties.cpp test_trap_design_properties.cpp
  trap_test_parts.cpp LIBRARIES partfeed_trap partfeed_io)
target_include_directories(test_trap_properties PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Unit tests on known parts: safe widths by hand, the example parts' designs.
partfeed_add_test(test_trap SOURCES test_safe_function.cpp test_guillotine_trap.cpp LIBRARIES partfeed_trap partfeed_io)

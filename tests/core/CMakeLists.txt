# Property tests: the push function against an independent brute-force oracle
# (push_oracle.cpp, written from MODEL.md section 2 only) on seeded random parts,
# plus exact checks of Direction, Arc and convex_hull against brute force.
partfeed_add_test(test_core_properties SOURCES test_push_function_properties.cpp push_oracle.cpp LIBRARIES partfeed_core)

# Unit tests: Part validation messages, the push function on known parts.
partfeed_add_test(test_core SOURCES test_part.cpp test_push_function.cpp LIBRARIES partfeed_core)

# Property tests: the fence designer against an independent brute-force
# oracle (fence_oracle.cpp: a breadth-first search over resting sets with push
# directions on a fine grid; belt_simulation.cpp: a sampled belt simulation
# with perturbed fences), written from MODEL.md sections 2, 3 and 5 only.
partfeed_add_test(test_fence_properties SOURCES test_fence_properties.cpp fence_oracle.cpp belt_simulation.cpp LIBRARIES partfeed_fence)

# Unit tests on known parts: the seed's example and published design,
# symmetric parts, constraints, tails, push plans, noise.
partfeed_add_test(test_fence SOURCES test_fence_design.cpp LIBRARIES partfeed_fence partfeed_io)

# Paper p01 stable planes and 0-order affordances (Sec. II, IV-C/D); owned by the p01 experiment helper.
target_sources(pb_methods PRIVATE affordances.cpp stable_planes.cpp)

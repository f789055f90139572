target_sources(experiments_test PRIVATE tabletop_recognition_test.cpp tabletop_own_data_test.cpp
                 tabletop_symmetry_test.cpp)

target_sources(experiments_test PRIVATE
  textured_retrieval_test.cpp
)

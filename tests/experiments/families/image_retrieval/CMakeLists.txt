target_sources(experiments_test PRIVATE
  retrieval_database_test.cpp
  textured_retrieval_test.cpp
)

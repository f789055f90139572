# Image retrieval over textured products (issue 15's sanity experiment; the set-up of p07 and p11):
# the image_retrieval family (params, database, trials, report).
target_sources(pb_experiments PRIVATE
  retrieval_aggregate.cpp
  retrieval_database.cpp
  retrieval_params.cpp
  textured_retrieval.cpp
)

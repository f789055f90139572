# Paper p07 (ODUfinder): the p07_retrieval family (Mode A kitchen scenes; params, trials, report) and the
# p07_database family (Table I, adding without a rebuild) and the p07_shelf family (Fig. 7).
target_sources(pb_experiments PRIVATE
  p07_aggregate.cpp
  p07_cluster_purity.cpp
  p07_database.cpp
  p07_database_aggregate.cpp
  p07_database_params.cpp
  p07_kitchen.cpp
  p07_params.cpp
  p07_photo_database.cpp
  p07_roi_geometry.cpp
  p07_shelf.cpp
  p07_shelf_aggregate.cpp
  p07_shelf_params.cpp
)

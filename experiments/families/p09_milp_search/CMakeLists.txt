# Paper p09 (time-limited object search, MILP.7 and Alg. 1): the p09_milp_search family (params,
# trials, report, maps).
target_sources(pb_experiments PRIVATE
  search_aggregate.cpp
  search_map.cpp
  search_params.cpp
  search_planning.cpp
)
target_link_libraries(pb_experiments PUBLIC pb_search_worlds)

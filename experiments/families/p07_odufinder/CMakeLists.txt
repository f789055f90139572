# Paper p07 (ODUfinder): the p07_retrieval family (Mode A kitchen scenes; params, trials, report).
target_sources(pb_experiments PRIVATE
  p07_aggregate.cpp
  p07_kitchen.cpp
  p07_params.cpp
)

# Paper p14 GNG tests (the engine, the graph read-outs, the two registered methods).
target_sources(methods_test PRIVATE
  graph_tools_test.cpp
  growing_neural_gas_test.cpp
  p14_gng_test.cpp
)

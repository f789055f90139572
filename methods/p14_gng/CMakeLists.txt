# Paper p14: Fritzke's GNG and the modified GNG of Mueller, Hochgeschwender, Ploeger (2011).
target_sources(pb_methods PRIVATE
  growing_neural_gas.cpp
  graph_tools.cpp
  p14_gng.cpp
)

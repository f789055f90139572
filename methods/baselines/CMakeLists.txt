# Baseline methods, one folder each.
foreach(sub greedy_projection vfh_nn)
  add_subdirectory(${sub})
endforeach()

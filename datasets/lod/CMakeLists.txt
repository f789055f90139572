# pb_lod: levels of detail for object meshes (issue 14, "Speed"): quadric edge-collapse decimation
# (VTK's vtkQuadricDecimation), the surface deviation of each level, and the pick by projected size.
# VTK stays inside this library (PRIVATE); its header uses only perceptbench types.
add_library(pb_lod STATIC lod_chain.cpp)
target_link_libraries(pb_lod PUBLIC pb_datasets PRIVATE VTK::FiltersCore VTK::CommonDataModel VTK::CommonCore)

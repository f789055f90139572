# Mesh import through assimp (validated, pre-screened) and PLY export.
target_sources(pb_datasets PRIVATE
  isolated_call.cpp
  mesh_loader.cpp
  ply_ascii.cpp
  prescreen.cpp
)
target_link_libraries(pb_datasets PRIVATE assimp::assimp opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)

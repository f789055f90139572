// GLSL 3.30 sources of the rasterizer's shader variants (internal to renderers/osmesa).
#pragma once

namespace perceptbench::gl {

// Shaders run in the OpenCV camera frame (x right, y down, z forward, metres); the projection maps
// image rows top-down onto GL rows bottom-up, so glReadPixels returns rows already in image order.
// One source, specialised by #defines (see ProgramKey): SHADE (rgb or normals wanted), MESH_NORMALS,
// COLOR_MODE (0 flat, 1 vertex colours, 2 texture), OUT_RGB, OUT_NORMALS, TINTED (a light colour other
// than white; a white light compiles without the multiplication, so its shading is bit-exact albedo * shade).
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_cam_obj;
uniform mat4 u_proj;
#if SHADE && MESH_NORMALS
layout(location = 1) in vec3 a_normal;
uniform mat3 u_normal_cam_obj;
out vec3 v_normal_cam;
#endif
#if OUT_RGB && COLOR_MODE == 1
layout(location = 2) in vec3 a_color;
out vec3 v_color;
#elif OUT_RGB && COLOR_MODE == 2
layout(location = 3) in vec2 a_uv;
out vec2 v_uv;
#endif
void main() {
  vec4 p = u_cam_obj * vec4(a_position, 1.0);
#if SHADE && MESH_NORMALS
  v_normal_cam = u_normal_cam_obj * a_normal;
#endif
#if OUT_RGB && COLOR_MODE == 1
  v_color = a_color;
#elif OUT_RGB && COLOR_MODE == 2
  v_uv = a_uv;
#endif
  gl_Position = u_proj * p;
}
)";

// Depth: w_clip = z_cam, and gl_FragCoord.w = 1 / w_clip is interpolated linearly in screen space,
// so 1 / gl_FragCoord.w is the exact eye-space z of the ray/triangle intersection at the pixel
// centre (float precision); no 16/24-bit depth buffer is involved.
// Normals: interpolated vertex normals, or the exact face normal from screen-space derivatives of the
// pixel's 3D point when the mesh has none; always turned to face the camera (two-sided shading).
// Texture: uvs follow the OBJ/OpenGL convention (v = 0 at the image's bottom row).
constexpr const char* kFragmentShader = R"(
uniform uint u_instance_id;
uniform vec4 u_pixel_to_ray;  // (1 / fx, 1 / fy, cx + 0.5, cy + 0.5): window coordinates -> ray
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_mask;
#if SHADE && MESH_NORMALS
in vec3 v_normal_cam;
#endif
#if OUT_RGB
uniform vec3 u_light_dir_cam;
uniform float u_ambient;
uniform vec3 u_flat_color;
#if TINTED
uniform vec3 u_light_rgb;
#endif
layout(location = 0) out vec4 o_rgb;
#if COLOR_MODE == 1
in vec3 v_color;
#elif COLOR_MODE == 2
in vec2 v_uv;
uniform sampler2D u_texture;
#endif
#endif
#if OUT_NORMALS
layout(location = 3) out vec4 o_normal;
#endif
void main() {
  float z = 1.0 / gl_FragCoord.w;
  o_depth = z;
  o_mask = u_instance_id;
#if SHADE
  vec3 ray = vec3((gl_FragCoord.xy - u_pixel_to_ray.zw) * u_pixel_to_ray.xy, 1.0);
  vec3 position = ray * z;
  vec3 face = cross(dFdx(position), dFdy(position));
#if MESH_NORMALS
  vec3 n = v_normal_cam;
#else
  vec3 n = face;
#endif
  float len = length(n);
  n = len > 0.0 ? n / len : -normalize(ray);
  if (dot(n, ray) > 0.0) n = -n;
#endif
#if OUT_RGB
#if COLOR_MODE == 1
  vec3 albedo = v_color;
#elif COLOR_MODE == 2
  vec3 albedo = texture(u_texture, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
#else
  vec3 albedo = u_flat_color;
#endif
  float shade = u_ambient + (1.0 - u_ambient) * max(0.0, dot(n, -u_light_dir_cam));
#if TINTED
  o_rgb = vec4(clamp(albedo * shade * u_light_rgb, 0.0, 1.0), 1.0);
#else
  o_rgb = vec4(clamp(albedo * shade, 0.0, 1.0), 1.0);
#endif
#endif
#if OUT_NORMALS
  o_normal = vec4(n, 0.0);
#endif
}
)";

// Instanced depth views (depth_views.h, kInstanced): instance i of a draw is view u_first + i of the
// atlas, a u_tiles.x x u_tiles.y grid of tiles. Its camera's clip coordinates c are squeezed into the
// tile (window x = tile column * width + the view's own window x, likewise y), and the four clip
// distances are the view's own side planes (c.w +- c.x, c.w +- c.y), so nothing leaves the tile. w is
// the view's own, so the fragment shader's 1 / gl_FragCoord.w is the view's eye z. Compiled with
// kFragmentShader at SHADE 0, OUT_RGB 0, OUT_NORMALS 0; MAX_VIEWS is the uniform block's length.
constexpr const char* kInstancedDepthVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(std140) uniform Views { mat4 u_cam_obj_views[MAX_VIEWS]; };
uniform mat4 u_proj;
uniform int u_first;
uniform ivec2 u_tiles;
void main() {
  vec4 c = u_proj * (u_cam_obj_views[gl_InstanceID] * vec4(a_position, 1.0));
  gl_ClipDistance[0] = c.w + c.x;
  gl_ClipDistance[1] = c.w - c.x;
  gl_ClipDistance[2] = c.w + c.y;
  gl_ClipDistance[3] = c.w - c.y;
  int t = u_first + gl_InstanceID;
  vec2 scale = 1.0 / vec2(u_tiles);
  vec2 tile = vec2(float(t % u_tiles.x), float(t / u_tiles.x));
  gl_Position = vec4(c.xy * scale + ((2.0 * tile + 1.0) * scale - 1.0) * c.w, c.z, c.w);
}
)";

}  // namespace perceptbench::gl

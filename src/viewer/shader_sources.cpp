#include "shader_sources.hpp"

namespace telenano::viewer::shaders {
namespace {

constexpr const char* kVersion = "#version 330 core\n";

// The height's colour: the 256-entry palette read at (255 t + 0.5) / 256, so
// that t = i / 255 lands on entry i exactly.
constexpr const char* kPaletteColour = R"(
uniform sampler1D u_palette;          // 256 entries
uniform vec2 u_range;                 // heights at palette ends [m]
vec3 palette_colour(float h) {
  float c = clamp((h - u_range.x) / (u_range.y - u_range.x), 0.0, 1.0);
  return texture(u_palette, (c * 255.0 + 0.5) / 256.0).rgb;
}
)";

// The surface's light: Blinn-Phong, two-sided (ambient 0.32, diffuse 0.68, specular 0.18).
constexpr const char* kLitSurface = R"(
uniform vec3 u_eye;                   // [G]
uniform vec3 u_light;                 // unit vector toward the light
vec4 lit_surface(vec3 base, vec3 normal, vec3 pos) {
  vec3 n = normalize(normal);
  vec3 to_eye = normalize(u_eye - pos);
  if (dot(n, to_eye) < 0.0) n = -n;   // seen from below: light the side facing the eye
  float diffuse = max(dot(n, u_light), 0.0);
  float specular = pow(max(dot(n, normalize(u_light + to_eye)), 0.0), 48.0);
  return vec4(base * (0.32 + 0.68 * diffuse) + vec3(0.18 * specular), 1.0);
}
)";

constexpr const char* kGridVertex = R"(
layout(location = 0) in vec2 a_cell;  // grid vertex (column, row) [cells]
uniform sampler2D u_height;           // z - z_ref [m], mip pyramid
uniform vec2 u_first;                 // pixel-centre coordinates of vertex (0, 0) [scan px]
uniform float u_step;                 // cell size [scan px]
uniform vec2 u_size;                  // scan pixels along x and y
uniform float u_lod;                  // mip level whose bilinear footprint is one cell
uniform vec2 u_half;                  // half extents of the scan [G]
uniform float u_zscale;               // [G per m]
uniform mat4 u_mvp;
out vec2 v_uv;
out vec3 v_pos;
out vec3 v_normal;
void main() {
  // The last row and column stop at the scan's last pixel centre.
  vec2 p = min(u_first + a_cell * u_step, u_size - 1.0);
  vec2 uv = (p + 0.5) / u_size;
  float h = textureLod(u_height, uv, u_lod).r;
  // Normal from the heights one cell away on each side, at the same level:
  // per vertex, because per-fragment reads cost llvmpipe twice the frame time.
  vec2 du = vec2(u_step / u_size.x, 0.0);
  vec2 dv = vec2(0.0, u_step / u_size.y);
  float sx = (textureLod(u_height, uv + du, u_lod).r - textureLod(u_height, uv - du, u_lod).r)
           / (2.0 * du.x * 2.0 * u_half.x);   // dh/dx_G [m per G]
  float sy = (textureLod(u_height, uv + dv, u_lod).r - textureLod(u_height, uv - dv, u_lod).r)
           / (2.0 * dv.y * 2.0 * u_half.y);
  v_normal = vec3(-sx * u_zscale, -sy * u_zscale, 1.0);
  v_uv = uv;
  v_pos = vec3((2.0 * uv - 1.0) * u_half, h * u_zscale);
  gl_Position = u_mvp * vec4(v_pos, 1.0);
}
)";

constexpr const char* kGridFragment = R"(
in vec2 v_uv;
in vec3 v_pos;
in vec3 v_normal;
uniform sampler2D u_height;
out vec4 o_colour;
void main() {
  // Colour from the texture at this pixel's own footprint (trilinear): detail
  // finer than a grid cell still shows in the colour.
  o_colour = lit_surface(palette_colour(texture(u_height, v_uv).r), v_normal, v_pos);
}
)";

constexpr const char* kFullMeshVertex = R"(
layout(location = 0) in vec3 a_pos;    // x_G, y_G, z - z_ref [m]
layout(location = 1) in vec2 a_slope;  // dh/dx_G, dh/dy_G [m per G]
uniform float u_zscale;
uniform mat4 u_mvp;
out float v_h;
out vec3 v_normal;
out vec3 v_pos;
void main() {
  v_h = a_pos.z;
  v_normal = vec3(-a_slope * u_zscale, 1.0);
  v_pos = vec3(a_pos.xy, a_pos.z * u_zscale);
  gl_Position = u_mvp * vec4(v_pos, 1.0);
}
)";

constexpr const char* kFullMeshFragment = R"(
in float v_h;
in vec3 v_normal;
in vec3 v_pos;
out vec4 o_colour;
void main() {
  o_colour = lit_surface(palette_colour(v_h), v_normal, v_pos);
}
)";

constexpr const char* kImageVertex = R"(
layout(location = 0) in vec2 a_uv;  // quad corner in texture coordinates
uniform vec2 u_half;
uniform float u_z;                  // height of the image plane [G]
uniform mat4 u_mvp;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = u_mvp * vec4((2.0 * a_uv - 1.0) * u_half, u_z, 1.0);
}
)";

constexpr const char* kImageFragment = R"(
in vec2 v_uv;
uniform sampler2D u_height;         // nearest when magnified: one scan pixel, one flat colour
out vec4 o_colour;
void main() {
  o_colour = vec4(palette_colour(texture(u_height, v_uv).r), 1.0);
}
)";

constexpr const char* kMarkerVertex = R"(
layout(location = 0) in vec3 a_pos;     // model space
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;                   // model -> G
uniform mat3 u_normal_matrix;
uniform mat4 u_mvp;                     // G -> clip
out vec3 v_normal;
out vec3 v_pos;
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  v_pos = p.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_mvp * p;
}
)";

constexpr const char* kMarkerFragment = R"(
in vec3 v_normal;
in vec3 v_pos;
uniform vec3 u_colour;
uniform float u_alpha;                  // 1, or less for the parts behind the surface
uniform vec3 u_eye;
uniform vec3 u_light;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_pos);
  float diffuse = max(dot(n, u_light), 0.0);
  float specular = pow(max(dot(n, normalize(u_light + to_eye)), 0.0), 32.0);
  o_colour = vec4(u_colour * (0.45 + 0.55 * diffuse) + vec3(0.25 * specular), u_alpha);
}
)";

constexpr const char* kLineVertex = R"(
layout(location = 0) in vec3 a_pos;   // [G]
layout(location = 1) in float a_dist; // distance from the segment's start [G]
uniform mat4 u_mvp;
out float v_dist;
void main() {
  v_dist = a_dist;
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

constexpr const char* kLineFragment = R"(
in float v_dist;
uniform vec3 u_colour;
uniform float u_dash;                 // dot period [G]
out vec4 o_colour;
void main() {
  if (fract(v_dist / u_dash) > 0.5) discard;
  o_colour = vec4(u_colour, 1.0);
}
)";

// Each stage's pieces, in the order glShaderSource joins them.
constexpr const char* kGridVertexParts[] = {kVersion, kGridVertex};
constexpr const char* kGridFragmentParts[] = {kVersion, kPaletteColour, kLitSurface, kGridFragment};
constexpr const char* kFullMeshVertexParts[] = {kVersion, kFullMeshVertex};
constexpr const char* kFullMeshFragmentParts[] = {kVersion, kPaletteColour, kLitSurface, kFullMeshFragment};
constexpr const char* kImageVertexParts[] = {kVersion, kImageVertex};
constexpr const char* kImageFragmentParts[] = {kVersion, kPaletteColour, kImageFragment};
constexpr const char* kMarkerVertexParts[] = {kVersion, kMarkerVertex};
constexpr const char* kMarkerFragmentParts[] = {kVersion, kMarkerFragment};
constexpr const char* kLineVertexParts[] = {kVersion, kLineVertex};
constexpr const char* kLineFragmentParts[] = {kVersion, kLineFragment};

}  // namespace

const gl::ProgramSource kSurfaceGrid{"surface grid", kGridVertexParts, kGridFragmentParts};
const gl::ProgramSource kFullMesh{"full mesh", kFullMeshVertexParts, kFullMeshFragmentParts};
const gl::ProgramSource kImage{"image", kImageVertexParts, kImageFragmentParts};
const gl::ProgramSource kMarker{"marker", kMarkerVertexParts, kMarkerFragmentParts};
const gl::ProgramSource kDottedLine{"dotted line", kLineVertexParts, kLineFragmentParts};

}  // namespace telenano::viewer::shaders

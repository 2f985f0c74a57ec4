// GLSL sources and program building (see shaders.hpp).
#include "shaders.hpp"

#include <vector>

namespace dqanim::shaders {

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // body
layout(location = 1) in vec3 a_normal;    // body
layout(location = 2) in vec3 a_colour;    // sRGB
uniform mat4 u_world_from_body;
uniform mat3 u_normal_matrix;             // inverse transpose of the upper 3x3
uniform mat4 u_clip_from_world;
uniform vec3 u_colour;                    // sRGB
out vec3 v_position;                      // world
out vec3 v_normal;                        // world
out vec3 v_albedo;                        // linear; per vertex (pow is costly per fragment)
void main() {
  vec4 world = u_world_from_body * vec4(a_position, 1.0);
  v_position = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_albedo = pow(clamp(u_colour * a_colour, 0.0, 1.0), vec3(2.2));
  gl_Position = u_clip_from_world * world;
}
)";

std::string meshFragmentSource(int light_count, bool exact_specular) {
  // The lights are unrolled with constant indices: on llvmpipe a loop over a uniform count with
  // indexed uniform arrays cost ~15% more per fragment (measured; docs/performance.md).
  std::string lights;
  for (int i = 0; i < light_count; ++i) {
    const std::string k = std::to_string(i);
    lights += "  lit += light(n, to_eye, albedo, u_light_direction[" + k + "], u_light_colour[" +
              k + "]);\n";
  }
  // Specular c^s: pow() is exp2(s·log2 c), two of llvmpipe's costliest functions per fragment.
  // For s ≥ kMinFastShininess, log c is taken from its series in u = (c − 1)/(c + 1),
  // ln c = 2(u + u³/3 + …), with two terms: the error of c^s stays below 0.2/255 over c ∈ [0, 1]
  // (it is largest where c^s is small; for s = 48 it is below 1e-4/255).
  const std::string specular =
      exact_specular ? "pow(c, u_shininess)"
                     : "exp2(u_shininess * 2.8853900817779268 * (u + u * u * u / 3.0))";
  return R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec3 v_albedo;
uniform float u_opacity;
uniform vec3 u_light_direction[4]; // world, unit, the way the light travels
uniform vec3 u_light_colour[4];    // linear, times intensity
uniform vec3 u_ambient;            // linear
uniform vec3 u_eye;                // world
uniform vec3 u_view_direction;     // world, unit
uniform bool u_orthographic;
uniform float u_specular;
uniform float u_shininess;
out vec4 f_colour;
// x^(1/2.2) on [0, 1] as a combination of x^(1/4), x^(1/2), x^(3/4) and x (two square roots
// instead of a pow per channel), fitted for the smallest largest error: 0.11/255.
vec3 encodeGamma(vec3 x) {
  vec3 r2 = sqrt(x);
  vec3 r4 = sqrt(r2);
  return 0.03350848 * r4 + (1.24076255 - 0.41480529 * r4) * r2 + 0.14095778 * x;
}
vec3 light(vec3 n, vec3 to_eye, vec3 albedo, vec3 direction, vec3 colour) {
  vec3 l = -direction;
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + to_eye);
  float c = max(dot(n, h), 0.0);
  float u = (c - 1.0) / (c + 1.0);
  float specular = diffuse > 0.0 ? )" +
         specular + R"( : 0.0;
  return colour * (diffuse * albedo + u_specular * specular);
}
void main() {
  vec3 albedo = v_albedo;
  vec3 n = normalize(v_normal);
  vec3 to_eye = u_orthographic ? -u_view_direction : normalize(u_eye - v_position);
  if (dot(n, to_eye) < 0.0) n = -n;  // two-sided: open meshes show their back faces lit
  vec3 lit = u_ambient * albedo;
)" + lights +
         R"(  f_colour = vec4(encodeGamma(clamp(lit, 0.0, 1.0)), u_opacity);
}
)";
}

// The line program's quad corner of a segment from clip c0 to clip c1.
#define DQANIM_SEGMENT_QUAD                                                              \
  "uniform vec2 u_viewport;  // pixels\n"                                                \
  "vec4 segmentCorner(vec4 c0, vec4 c1, float width) {\n"                                \
  "  // Clip against the near plane z = -w so both ends are in front of the eye.\n"      \
  "  float d0 = c0.z + c0.w, d1 = c1.z + c1.w;\n"                                        \
  "  if (d0 < 0.0 && d1 < 0.0) return vec4(2.0, 2.0, 2.0, 1.0);\n"                       \
  "  if (d0 < 0.0) c0 = mix(c0, c1, d0 / (d0 - d1));\n"                                  \
  "  if (d1 < 0.0) c1 = mix(c1, c0, d1 / (d1 - d0));\n"                                  \
  "  vec2 s0 = c0.xy / c0.w * 0.5 * u_viewport, s1 = c1.xy / c1.w * 0.5 * u_viewport;\n" \
  "  vec2 d = s1 - s0;\n"                                                                \
  "  d = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);\n"                           \
  "  vec2 across = vec2(-d.y, d.x);\n"                                                   \
  "  int corner = gl_VertexID;  // triangle strip 0..3: (end, side)\n"                   \
  "  bool at_end = corner >= 2;\n"                                                       \
  "  float side = (corner == 0 || corner == 2) ? -1.0 : 1.0;\n"                          \
  "  vec4 c = at_end ? c1 : c0;\n"                                                       \
  "  vec2 offset = 0.5 * width * (side * across + (at_end ? d : -d));  // square caps\n" \
  "  c.xy += offset * 2.0 / u_viewport * c.w;\n"                                         \
  "  return c;\n"                                                                        \
  "}\n"

const char* const kLineVertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 a_p0;  // world, per instance\n"
    "layout(location = 1) in vec3 a_p1;\n"
    "layout(location = 2) in vec4 a_colour;  // sRGB + alpha\n"
    "layout(location = 3) in float a_width;  // pixels\n"
    "uniform mat4 u_clip_from_world;\n"
    "out vec4 v_colour;\n" DQANIM_SEGMENT_QUAD
    "void main() {\n"
    "  v_colour = a_colour;\n"
    "  gl_Position = segmentCorner(u_clip_from_world * vec4(a_p0, 1.0),\n"
    "                              u_clip_from_world * vec4(a_p1, 1.0), a_width);\n"
    "}\n";

// Lines pass their colour per instance (u_use_vertex_colour = true); u_colour is the alternative
// for a single-coloured batch.
const char* const kFlatFragment = R"(#version 330 core
in vec4 v_colour;
uniform vec4 u_colour;
uniform bool u_use_vertex_colour;
out vec4 f_colour;
void main() { f_colour = u_use_vertex_colour ? v_colour : u_colour; }
)";

namespace {

Result<GLuint> compile(const GladGLContext& gl, const char* name, GLenum stage,
                       const char* source) {
  const GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    return Error{std::string(name) + (stage == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                 " shader does not compile: " + log.data()};
  }
  return shader;
}

}  // namespace

Result<GLuint> buildProgram(const GladGLContext& gl, const char* name, const char* vertex,
                            const char* fragment) {
  auto vs = compile(gl, name, GL_VERTEX_SHADER, vertex);
  if (!vs) return vs.error();
  auto fs = compile(gl, name, GL_FRAGMENT_SHADER, fragment);
  if (!fs) {
    gl.DeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, *vs);
  gl.AttachShader(program, *fs);
  gl.LinkProgram(program);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(program);
    return Error{std::string(name) + " shader program does not link: " + log.data()};
  }
  return program;
}

}  // namespace dqanim::shaders

#include "toile/render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "toile/error.hpp"
#include "toile/render/gl.hpp"

namespace toile::render {
namespace {

constexpr const char* vertex_shader_source = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_color;
uniform mat4 u_view_projection;
out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_color;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

// Lighting in linear RGB, then the sRGB encoding. Back faces reach this
// shader only for two-sided meshes (the others are culled).
constexpr const char* fragment_shader_source = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_color;
uniform vec3 u_eye;
uniform vec3 u_base_color;
uniform float u_shininess;
uniform float u_specular;
uniform bool u_textured;
uniform sampler2D u_texture;
uniform vec3 u_light_direction[3];  // world, unit, toward the light
uniform vec3 u_light_color[3];
uniform vec3 u_sky;
uniform vec3 u_ground;
uniform float u_floor_y;
uniform float u_contact_height;  // 0: no contact shading
uniform float u_back_face_dim;
out vec4 o_color;

vec3 encode_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec3 n = normalize(v_normal);
  float dim = 1.0;
  if (!gl_FrontFacing) {
    n = -n;
    dim = u_back_face_dim;
  }
  vec3 v = normalize(u_eye - v_position);
  vec3 albedo = u_base_color * v_color;
  if (u_textured) albedo *= texture(u_texture, v_uv).rgb;

  // Hemisphere ambient: sky above, bounce from the floor below.
  vec3 ambient = mix(u_ground, u_sky, 0.5 + 0.5 * n.y);
  if (u_contact_height > 0.0) {
    ambient *= mix(0.35, 1.0, smoothstep(0.0, u_contact_height, v_position.y - u_floor_y));
  }
  vec3 diffuse = ambient;
  vec3 highlight = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    vec3 l = u_light_direction[i];
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) continue;
    diffuse += u_light_color[i] * n_dot_l;
    vec3 h = normalize(l + v);
    highlight += u_light_color[i] * pow(max(dot(n, h), 0.0), u_shininess) * n_dot_l;
  }
  vec3 linear = dim * (albedo * diffuse + u_specular * highlight);
  o_color = vec4(encode_srgb(linear), 1.0);
}
)";

// The studio rig, in camera coordinates (x right, y up, z toward the
// viewer): a warm key from the upper left in front, a cool fill from the
// right, a rim from behind and above that outlines the silhouette.
struct Light {
  Eigen::Vector3f direction;
  Eigen::Vector3f color;
};
const std::array<Light, 3> camera_lights = {{
    {Eigen::Vector3f(-0.55f, 0.6f, 0.6f).normalized(), Eigen::Vector3f(0.78f, 0.75f, 0.70f)},
    {Eigen::Vector3f(0.8f, 0.05f, 0.45f).normalized(), Eigen::Vector3f(0.18f, 0.20f, 0.23f)},
    {Eigen::Vector3f(0.25f, 0.55f, -0.8f).normalized(), Eigen::Vector3f(0.45f, 0.45f, 0.45f)},
}};
const Eigen::Vector3f sky_color(0.30f, 0.32f, 0.36f);
const Eigen::Vector3f ground_color(0.13f, 0.12f, 0.11f);
constexpr float back_face_dim = 0.78f;
// Contact shading reaches up 4 % of the scene's height from its lowest point.
constexpr float contact_height_fraction = 0.04f;

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.c_str();
}

GLuint compile_shader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = shader_log(shader);
    glDeleteShader(shader);
    throw OutputError(std::string("renderer: the ") + name + " shader does not compile: " + log);
  }
  return shader;
}

GLuint link_program() {
  const GLuint vertex = compile_shader(GL_VERTEX_SHADER, vertex_shader_source, "vertex");
  GLuint fragment = 0;
  try {
    fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_shader_source, "fragment");
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(program);
    glDeleteProgram(program);
    throw OutputError("renderer: the shaders do not link: " + log);
  }
  return program;
}

std::string mesh_place(std::size_t index) {
  return "scene mesh " + std::to_string(index);
}

}  // namespace

void check_gl(const std::string& what) {
  std::ostringstream errors;
  int count = 0;
  // A lost context reports errors forever: stop after a few.
  for (GLenum error = glGetError(); error != GL_NO_ERROR && count < 8; error = glGetError()) {
    errors << (count++ ? ", " : "") << "0x" << std::hex << error;
  }
  if (count > 0) throw OutputError("OpenGL error " + errors.str() + " while " + what);
}

std::uint8_t encode_srgb8(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

void validate_scene(const Scene& scene) {
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    const std::string place = mesh_place(m);
    if (mesh.positions.size() % 3 != 0) {
      throw InputError(place + ": " + std::to_string(mesh.positions.size()) +
                       " position floats is not a multiple of 3");
    }
    const std::size_t vertices = mesh.positions.size() / 3;
    if (vertices > std::numeric_limits<std::uint32_t>::max()) {
      throw InputError(place + ": more vertices than 32-bit indices reach");
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      if (!std::isfinite(mesh.positions[i])) {
        throw InputError(place + ": vertex " + std::to_string(i / 3) + " is not finite");
      }
    }
    if (mesh.normals.size() != mesh.positions.size()) {
      throw InputError(place + ": " + std::to_string(mesh.normals.size() / 3) + " normals for " +
                       std::to_string(vertices) + " vertices");
    }
    if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size()) {
      throw InputError(place + ": " + std::to_string(mesh.colors.size() / 3) + " colours for " +
                       std::to_string(vertices) + " vertices");
    }
    for (const float c : mesh.colors) {
      if (!std::isfinite(c)) throw InputError(place + ": a vertex colour is not finite");
    }
    if (!mesh.uvs.empty() && mesh.uvs.size() != 2 * vertices) {
      throw InputError(place + ": " + std::to_string(mesh.uvs.size() / 2) + " uvs for " +
                       std::to_string(vertices) + " vertices");
    }
    if (mesh.indices.size() % 3 != 0) {
      throw InputError(place + ": " + std::to_string(mesh.indices.size()) +
                       " indices is not a multiple of 3");
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= vertices) {
        throw InputError(place + ": triangle " + std::to_string(i / 3) + " names vertex " +
                         std::to_string(mesh.indices[i]) + " of " + std::to_string(vertices));
      }
    }
    const RenderImage& texture = mesh.texture;
    const bool has_texture = texture.width != 0 || texture.height != 0 || !texture.rgba.empty();
    if (has_texture) {
      if (texture.width <= 0 || texture.height <= 0 ||
          texture.rgba.size() != 4 * static_cast<std::size_t>(texture.width) *
                                     static_cast<std::size_t>(texture.height)) {
        throw InputError(place + ": the texture's " + std::to_string(texture.rgba.size()) +
                         " bytes are not " + std::to_string(texture.width) + " × " +
                         std::to_string(texture.height) + " RGBA pixels");
      }
      if (mesh.uvs.empty()) throw InputError(place + ": a texture without uvs");
    }
    if (!mesh.base_color.allFinite() || !std::isfinite(mesh.shininess) ||
        !std::isfinite(mesh.specular) || mesh.shininess < 0.0f) {
      throw InputError(place + ": base colour, shininess or specular is not finite");
    }
  }
  if (!scene.background.allFinite()) throw InputError("scene: background is not finite");
}

struct SceneRenderer::Gpu {
  struct Mesh {
    GLuint vertex_array = 0;
    std::array<GLuint, 5> buffers{};  // positions, normals, uvs, indices, colours
    GLsizei vertex_count = 0;
    GLuint texture = 0;
    GLsizei index_count = 0;
    Eigen::Vector3f base_color;
    float shininess = 0;
    float specular = 0;
    bool two_sided = false;
  };

  GLuint program = 0;
  std::vector<Mesh> meshes;
  Eigen::Vector3f background = Eigen::Vector3f::Zero();
  float floor_y = 0;
  float contact_height = 0;
  float max_anisotropy = 1;

  GLint location(const char* name) const { return glGetUniformLocation(program, name); }

  void free_meshes() {
    for (Mesh& mesh : meshes) {
      glDeleteVertexArrays(1, &mesh.vertex_array);
      glDeleteBuffers(static_cast<GLsizei>(mesh.buffers.size()), mesh.buffers.data());
      if (mesh.texture != 0) glDeleteTextures(1, &mesh.texture);
    }
    meshes.clear();
  }
};

SceneRenderer::SceneRenderer() : gpu_(std::make_unique<Gpu>()) {
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw OutputError("renderer: needs OpenGL 3.3, the current context has " +
                      std::to_string(major) + "." + std::to_string(minor));
  }
  gpu_->program = link_program();
  // Anisotropic filtering (core in 4.6, an extension everywhere before) keeps
  // fabric weaves sharp on surfaces seen at a grazing angle.
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint i = 0; i < extensions; ++i) {
    const auto* name =
        reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (name != nullptr && (std::string(name) == "GL_EXT_texture_filter_anisotropic" ||
                            std::string(name) == "GL_ARB_texture_filter_anisotropic")) {
      glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &gpu_->max_anisotropy);
    }
  }
  try {
    check_gl("compiling the renderer's shaders");
  } catch (...) {
    glDeleteProgram(gpu_->program);
    throw;
  }
}

SceneRenderer::~SceneRenderer() {
  gpu_->free_meshes();
  glDeleteProgram(gpu_->program);
}

void SceneRenderer::set_scene(const Scene& scene) {
  validate_scene(scene);
  gpu_->free_meshes();
  gpu_->background = scene.background;

  float low = std::numeric_limits<float>::infinity();
  float high = -std::numeric_limits<float>::infinity();
  for (const SceneMesh& mesh : scene.meshes) {
    for (std::size_t i = 1; i < mesh.positions.size(); i += 3) {
      low = std::min(low, mesh.positions[i]);
      high = std::max(high, mesh.positions[i]);
    }
  }
  gpu_->floor_y = low;
  gpu_->contact_height =
      scene.contact_shading && high > low ? contact_height_fraction * (high - low) : 0.0f;

  const auto upload = [](GLenum target, GLuint buffer, const auto& data) {
    glBindBuffer(target, buffer);
    glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(data[0])), data.data(),
                 GL_STATIC_DRAW);
  };
  for (const SceneMesh& mesh : scene.meshes) {
    Gpu::Mesh& gpu_mesh = gpu_->meshes.emplace_back();
    gpu_mesh.index_count = static_cast<GLsizei>(mesh.indices.size());
    gpu_mesh.vertex_count = static_cast<GLsizei>(mesh.positions.size() / 3);
    gpu_mesh.base_color = mesh.base_color;
    gpu_mesh.shininess = mesh.shininess;
    gpu_mesh.specular = mesh.specular;
    gpu_mesh.two_sided = mesh.two_sided;
    glGenVertexArrays(1, &gpu_mesh.vertex_array);
    glBindVertexArray(gpu_mesh.vertex_array);
    glGenBuffers(static_cast<GLsizei>(gpu_mesh.buffers.size()), gpu_mesh.buffers.data());
    upload(GL_ARRAY_BUFFER, gpu_mesh.buffers[0], mesh.positions);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    upload(GL_ARRAY_BUFFER, gpu_mesh.buffers[1], mesh.normals);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    if (!mesh.uvs.empty()) {
      upload(GL_ARRAY_BUFFER, gpu_mesh.buffers[2], mesh.uvs);
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    } else {
      glDisableVertexAttribArray(2);
      glVertexAttrib2f(2, 0.0f, 0.0f);
    }
    if (!mesh.colors.empty()) {
      upload(GL_ARRAY_BUFFER, gpu_mesh.buffers[4], mesh.colors);
      glEnableVertexAttribArray(3);
      glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    } else {
      glDisableVertexAttribArray(3);
      glVertexAttrib3f(3, 1.0f, 1.0f, 1.0f);
    }
    upload(GL_ELEMENT_ARRAY_BUFFER, gpu_mesh.buffers[3], mesh.indices);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    if (!mesh.texture.rgba.empty()) {
      glGenTextures(1, &gpu_mesh.texture);
      glBindTexture(GL_TEXTURE_2D, gpu_mesh.texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      // sRGB storage: the sampler returns linear values to light.
      glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, mesh.texture.width, mesh.texture.height, 0,
                   GL_RGBA, GL_UNSIGNED_BYTE, mesh.texture.rgba.data());
      glGenerateMipmap(GL_TEXTURE_2D);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      if (gpu_->max_anisotropy > 1.0f) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY,
                        std::min(8.0f, gpu_->max_anisotropy));
      }
      glBindTexture(GL_TEXTURE_2D, 0);
    }
  }
  check_gl("uploading the scene");
}

void SceneRenderer::update_vertices(std::size_t mesh, const std::vector<float>& positions,
                                    const std::vector<float>& normals) {
  if (mesh >= gpu_->meshes.size()) {
    throw InputError("renderer: no mesh " + std::to_string(mesh) + " in a scene of " +
                     std::to_string(gpu_->meshes.size()));
  }
  const Gpu::Mesh& m = gpu_->meshes[mesh];
  const std::size_t floats = 3 * static_cast<std::size_t>(m.vertex_count);
  if (positions.size() != floats || normals.size() != floats) {
    throw InputError("renderer: mesh " + std::to_string(mesh) + " has " +
                     std::to_string(m.vertex_count) + " vertices, not " +
                     std::to_string(positions.size() / 3) + " positions and " +
                     std::to_string(normals.size() / 3) + " normals");
  }
  for (const float v : positions) {
    if (!std::isfinite(v)) throw InputError("renderer: a vertex is not finite");
  }
  const auto replace = [](GLuint buffer, const std::vector<float>& data) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                    data.data());
  };
  replace(m.buffers[0], positions);
  replace(m.buffers[1], normals);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("updating vertices");
}

void SceneRenderer::draw(const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) {
    throw InputError("renderer: image size " + std::to_string(width) + " × " +
                     std::to_string(height) + " px is not positive");
  }
  const Eigen::Matrix4d view = view_matrix(camera);
  const Eigen::Matrix4f view_projection =
      (projection_matrix(camera, static_cast<double>(width) / static_cast<double>(height)) * view)
          .cast<float>();
  // Camera axes in world coordinates: the rows of the view rotation.
  const Eigen::Matrix3f camera_to_world = view.block<3, 3>(0, 0).transpose().cast<float>();

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glClearColor(static_cast<float>(encode_srgb8(gpu_->background.x())) / 255.0f,
               static_cast<float>(encode_srgb8(gpu_->background.y())) / 255.0f,
               static_cast<float>(encode_srgb8(gpu_->background.z())) / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glUseProgram(gpu_->program);
  glUniformMatrix4fv(gpu_->location("u_view_projection"), 1, GL_FALSE, view_projection.data());
  const Eigen::Vector3f eye = camera.eye.cast<float>();
  glUniform3fv(gpu_->location("u_eye"), 1, eye.data());
  std::array<float, 9> directions{};
  std::array<float, 9> colors{};
  for (std::size_t i = 0; i < camera_lights.size(); ++i) {
    const Eigen::Vector3f direction = camera_to_world * camera_lights[i].direction;
    for (std::size_t k = 0; k < 3; ++k) {
      directions[3 * i + k] = direction[static_cast<Eigen::Index>(k)];
      colors[3 * i + k] = camera_lights[i].color[static_cast<Eigen::Index>(k)];
    }
  }
  glUniform3fv(gpu_->location("u_light_direction"), 3, directions.data());
  glUniform3fv(gpu_->location("u_light_color"), 3, colors.data());
  glUniform3fv(gpu_->location("u_sky"), 1, sky_color.data());
  glUniform3fv(gpu_->location("u_ground"), 1, ground_color.data());
  glUniform1f(gpu_->location("u_floor_y"), gpu_->floor_y);
  glUniform1f(gpu_->location("u_contact_height"), gpu_->contact_height);
  glUniform1f(gpu_->location("u_back_face_dim"), back_face_dim);
  glUniform1i(gpu_->location("u_texture"), 0);

  for (const Gpu::Mesh& mesh : gpu_->meshes) {
    if (mesh.two_sided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
    }
    glUniform3fv(gpu_->location("u_base_color"), 1, mesh.base_color.data());
    glUniform1f(gpu_->location("u_shininess"), mesh.shininess);
    glUniform1f(gpu_->location("u_specular"), mesh.specular);
    glUniform1i(gpu_->location("u_textured"), mesh.texture != 0 ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, mesh.texture);
    glBindVertexArray(mesh.vertex_array);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  check_gl("drawing the scene");
}

}  // namespace toile::render

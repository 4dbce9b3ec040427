// The floor for `lightlab render` latency: the slides' point-lighted cube at
// 1920×1080 with raw EGL and GL calls, the same shader files and the same PNG
// writer, and nothing else (no CLI parsing, no scene validation, no mesh
// library, no renderer object). bench/render_latency.sh times both.
//
//   lightlab_minimal_render OUT.png

#include "gl/gl.hpp"
#include "image/png_file.hpp"
#include "render/lighting_variant.hpp"
#include "render/shader_source.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene_json.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace lightlab;

namespace {
GLuint compile(GLenum kind, const std::string& text) {
  const GLuint s = glCreateShader(kind);
  const char* p = text.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return 2;
  }
  constexpr int kW = 1920, kH = 1080;
  auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay dpy = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  eglInitialize(dpy, nullptr, nullptr);
  eglBindAPI(EGL_OPENGL_API);
  const EGLint cfgAttr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  eglChooseConfig(dpy, cfgAttr, &cfg, 1, &n);
  const EGLint ctxAttr[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctxAttr);
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    std::fprintf(stderr, "no EGL context\n");
    return 1;
  }

  GLuint rb[2], fbo;
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kW, kH);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kW, kH);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);

  const ShaderFileSource shaders;
  LightingVariant variant;  // one point light, Phong, as the scene below
  variant.shading = ShadingMode::Vertex;
  const std::vector<std::string> defines = lightingDefines(variant);
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, assembleStage(shaders, "phong.vert", defines, nullptr)->text));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, assembleStage(shaders, "phong.frag", defines, nullptr)->text));
  glBindAttribLocation(program, 0, "a_Position");
  glBindAttribLocation(program, 1, "a_Normal");
  glLinkProgram(program);
  glUseProgram(program);

  const Scene scene = *findBuiltinScene("slides-point-lighted-cube");
  const TriangleMesh cube = makeCube();
  std::vector<float> vertices;
  for (std::size_t i = 0; i < cube.positions.size(); ++i) {
    vertices.insert(vertices.end(), {cube.positions[i].x, cube.positions[i].y, cube.positions[i].z, cube.normals[i].x,
                                     cube.normals[i].y, cube.normals[i].z});
  }
  GLuint vao, buffers[2];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(cube.indices.size() * 4), cube.indices.data(),
               GL_STATIC_DRAW);

  const SceneObject& object = scene.objects[0];
  const Light& light = scene.lights[0];
  const glm::mat4 model = object.modelMatrix();
  const glm::mat4 vp = projectionMatrix(scene.camera, float(kW) / float(kH)) * viewMatrix(scene.camera);
  const glm::mat3 normal = normalMatrixOf(model)->m;
  const auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
  glUniformMatrix4fv(loc("u_ModelMatrix"), 1, GL_FALSE, glm::value_ptr(model));
  glUniformMatrix4fv(loc("u_ViewProjectionMatrix"), 1, GL_FALSE, glm::value_ptr(vp));
  glUniformMatrix3fv(loc("u_NormalMatrix"), 1, GL_FALSE, glm::value_ptr(normal));
  glUniform3f(loc("u_NormalOffset"), 0, 0, 0);
  glUniform3fv(loc("u_EyePosition"), 1, glm::value_ptr(scene.camera.eye));
  glUniform3fv(loc("u_PointLights[0].position"), 1, glm::value_ptr(light.position));
  glUniform3fv(loc("u_PointLights[0].ambient"), 1, glm::value_ptr(light.ambient));
  glUniform3fv(loc("u_PointLights[0].diffuse"), 1, glm::value_ptr(light.diffuse));
  glUniform3fv(loc("u_PointLights[0].specular"), 1, glm::value_ptr(light.specular));
  glUniform3fv(loc("u_PointLights[0].attenuation"), 1, glm::value_ptr(light.attenuation));
  glUniform3fv(loc("u_Ka"), 1, glm::value_ptr(object.material.ka));
  glUniform3fv(loc("u_Kd"), 1, glm::value_ptr(object.material.kd));
  glUniform3fv(loc("u_Ks"), 1, glm::value_ptr(object.material.ks));
  glUniform1f(loc("u_Shininess"), object.material.shininess);

  glViewport(0, 0, kW, kH);
  glClearColor(0, 0, 0, 1);
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cube.indices.size()), GL_UNSIGNED_INT, nullptr);

  RgbaImage image{kW, kH, std::vector<std::uint8_t>(std::size_t{kW} * kH * 4)};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> upsideDown(image.pixels.size());
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, upsideDown.data());
  for (int y = 0; y < kH; ++y) {
    std::copy_n(upsideDown.data() + std::size_t(kH - 1 - y) * kW * 4, kW * 4,
                image.pixels.data() + std::size_t(y) * kW * 4);
  }
  if (auto problem = writePngAtomically(argv[1], image, sceneToJson(scene))) {
    std::fprintf(stderr, "%s\n", problem->c_str());
    return 1;
  }
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, ctx);
  eglTerminate(dpy);
  return 0;
}

// Proves third_party/web's targets compile, link and work under Emscripten:
// libpng writes a PNG with an iTXt chunk into MEMFS (through zlib) the way
// app/image does, reads it back, and fails cleanly (longjmp) on a truncated
// one; stb_image decodes the same file, also through tinygltf; ImGui builds
// its font atlas (Debian-style, with stb_truetype) and renders a frame; C++
// exceptions are caught; glm, nlohmann and CLI11 headers resolve. Prints one
// line per check and exits non-zero if any of them failed.
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <png.h>
#include <stb/stb_truetype.h>
#include <stb_image.h>
#include <tiny_gltf.h>
#include <zlib.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#ifdef SMOKE_HAVE_CLI11
#include <CLI/CLI.hpp>
#endif

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef IMGUI_IMPL_OPENGL_ES3
#error "LightLab::ImGui must hand IMGUI_IMPL_OPENGL_ES3 to its users"
#endif

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) {
    ++failures;
  }
}

constexpr int kWidth = 7;
constexpr int kHeight = 5;
const char* const kPath = "/tmp/smoke.png";
const char* const kKey = "lightlab:scene";
const std::string kScene = R"({"objects":[{"shape":"sphere","material":{"shininess":32}}]})";

std::uint8_t pixel(int x, int y, int c) {
  return static_cast<std::uint8_t>((x * 37 + y * 11 + c * 70) & 0xff);
}

void onError(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}

bool writePng() {
  std::FILE* file = std::fopen(kPath, "wb");
  if (file == nullptr) {
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<std::uint8_t> data(static_cast<std::size_t>(kWidth * kHeight * 4));
  std::vector<png_bytep> rows(kHeight);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return false;
  }
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      for (int c = 0; c < 4; ++c) {
        data[static_cast<std::size_t>((y * kWidth + x) * 4 + c)] = pixel(x, y, c);
      }
    }
    rows[static_cast<std::size_t>(y)] = data.data() + y * kWidth * 4;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, kWidth, kHeight, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_text text{};
  text.compression = PNG_ITXT_COMPRESSION_zTXt;  // deflated: exercises zlib
  text.key = const_cast<char*>(kKey);
  text.text = const_cast<char*>(kScene.c_str());
  text.itxt_length = kScene.size();
  png_set_text(png, info, &text, 1);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0;
}

struct ReadResult {
  bool ok = false;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  std::string scene;
};

ReadResult readPng(const char* path) {
  ReadResult result;
  std::FILE* file = std::fopen(path, "rb");
  if (file == nullptr) {
    return result;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  std::vector<png_bytep> rows;
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    result.ok = false;
    return result;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  png_textp texts = nullptr;
  int count = 0;
  png_get_text(png, info, &texts, &count);
  for (int i = 0; i < count; ++i) {
    if (std::strcmp(texts[i].key, kKey) == 0) {
      result.scene.assign(texts[i].text, texts[i].itxt_length);
    }
  }
  result.width = static_cast<int>(png_get_image_width(png, info));
  result.height = static_cast<int>(png_get_image_height(png, info));
  result.rgba.resize(static_cast<std::size_t>(result.width * result.height * 4));
  rows.resize(static_cast<std::size_t>(result.height));
  for (int y = 0; y < result.height; ++y) {
    rows[static_cast<std::size_t>(y)] = result.rgba.data() + y * result.width * 4;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  result.ok = true;
  return result;
}

bool samePixels(const std::uint8_t* rgba, int width, int height) {
  if (width != kWidth || height != kHeight) {
    return false;
  }
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      for (int c = 0; c < 4; ++c) {
        if (rgba[(y * kWidth + x) * 4 + c] != pixel(x, y, c)) {
          return false;
        }
      }
    }
  }
  return true;
}

std::vector<unsigned char> readFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* const table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (bytes[i] << 16u) | ((i + 1 < bytes.size() ? bytes[i + 1] : 0u) << 8u) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0u);
    out += table[(n >> 18u) & 63u];
    out += table[(n >> 12u) & 63u];
    out += i + 1 < bytes.size() ? table[(n >> 6u) & 63u] : '=';
    out += i + 2 < bytes.size() ? table[n & 63u] : '=';
  }
  return out;
}

}  // namespace

int main() {
  // zlib
  check(std::strcmp(zlibVersion(), "1.2.13") == 0, std::string("zlib version ") + zlibVersion());
  {
    const std::string input(1000, 'L');
    std::vector<Bytef> packed(compressBound(static_cast<uLong>(input.size())));
    uLongf packedSize = static_cast<uLongf>(packed.size());
    std::vector<Bytef> unpacked(input.size());
    uLongf unpackedSize = static_cast<uLongf>(unpacked.size());
    const bool ok =
        compress(packed.data(), &packedSize, reinterpret_cast<const Bytef*>(input.data()), input.size()) == Z_OK &&
        uncompress(unpacked.data(), &unpackedSize, packed.data(), packedSize) == Z_OK && unpackedSize == input.size() &&
        std::memcmp(unpacked.data(), input.data(), input.size()) == 0;
    check(ok && packedSize < input.size(), "zlib compress/uncompress round trip");
  }

  // libpng: write into MEMFS, read back, reject a truncated file
  check(std::strcmp(png_get_libpng_ver(nullptr), "1.6.39") == 0,
        std::string("libpng version ") + png_get_libpng_ver(nullptr));
  check(writePng(), std::string("libpng writes ") + kPath);
  const std::vector<unsigned char> pngBytes = readFile(kPath);
  {
    const ReadResult back = readPng(kPath);
    check(back.ok && samePixels(back.rgba.data(), back.width, back.height), "libpng reads the pixels back");
    check(back.scene == kScene, "libpng reads the iTXt scene chunk back");
  }
  {
    const std::vector<unsigned char> half(pngBytes.begin(), pngBytes.begin() + static_cast<long>(pngBytes.size() / 2));
    std::ofstream("/tmp/truncated.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(half.data()), static_cast<std::streamsize>(half.size()));
    check(!readPng("/tmp/truncated.png").ok, "libpng reports a truncated file (longjmp back to setjmp)");
  }

  // stb_image on the same bytes
  {
    int w = 0;
    int h = 0;
    int channels = 0;
    stbi_uc* rgba = stbi_load_from_memory(pngBytes.data(), static_cast<int>(pngBytes.size()), &w, &h, &channels, 4);
    check(rgba != nullptr && samePixels(rgba, w, h), "stb_image decodes the PNG");
    stbi_image_free(rgba);
  }

  // tinygltf (+ nlohmann, + stb_image for the embedded image)
  {
    const std::string gltf = R"({"asset":{"version":"2.0"},)"
                             R"("buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAECAw=="}],)"
                             R"("images":[{"uri":"data:image/png;base64,)" +
                             base64(pngBytes) + R"("}]})";
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err;
    std::string warn;
    const bool ok =
        loader.LoadASCIIFromString(&model, &err, &warn, gltf.c_str(), static_cast<unsigned>(gltf.size()), "");
    check(ok && model.buffers.size() == 1 && model.buffers[0].data.size() == 4 && model.buffers[0].data[3] == 3,
          "tinygltf loads a glTF with a data-URI buffer " + err);
    check(ok && model.images.size() == 1 && model.images[0].width == kWidth && model.images[0].height == kHeight,
          "tinygltf decodes its embedded PNG through stb_image");
    tinygltf::Model broken;
    check(!loader.LoadASCIIFromString(&broken, &err, &warn, "{\"asset\":", 9, ""),
          "tinygltf reports a broken file instead of aborting");
  }

  // exceptions: thrown by nlohmann, caught here
  {
    bool caught = false;
    try {
      (void)nlohmann::json::parse("{\"key\": [1, 2,");
    } catch (const nlohmann::json::parse_error& e) {
      caught = e.id == 101;
    }
    check(caught, "a C++ exception (nlohmann parse_error) is caught");
    check(nlohmann::json::parse(kScene)["objects"][0]["material"]["shininess"] == 32, "nlohmann parses a scene");
  }

  // glm
  check(glm::dot(glm::vec3(1, 2, 3), glm::vec3(4, 5, 6)) == 32.0f, "glm dot product");

#ifdef SMOKE_HAVE_CLI11
  {
    CLI::App app{"smoke"};
    int width = 0;
    app.add_option("--width", width);
    const char* argv[] = {"smoke", "--width", "1920"};
    app.parse(3, const_cast<char**>(argv));
    check(width == 1920, "CLI11 parses a command line");
  }
#endif

  // ImGui: context, version, font atlas (stb_truetype), one frame without a GL backend
  {
    IMGUI_CHECKVERSION();
    ImGuiContext* context = ImGui::CreateContext();
    check(context != nullptr && std::strcmp(ImGui::GetVersion(), "1.86") == 0,
          std::string("ImGui::CreateContext, GetVersion ") + ImGui::GetVersion());
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0;
    int h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    check(pixels != nullptr && w > 0 && h > 0, "ImGui builds its font atlas with stb_truetype");
    io.DisplaySize = ImVec2(640, 480);
    io.DeltaTime = 1.0f / 60.0f;
    std::string field = "scene.json";
    // Two frames: a new window is measured, not drawn, on its first frame.
    for (int frame = 0; frame < 2; ++frame) {
      ImGui::NewFrame();
      ImGui::Begin("smoke");
      ImGui::Text("alpha = %d", 32);
      ImGui::InputText("file", &field);  // imgui_stdlib
      ImGui::End();
      ImGui::Render();
    }
    check(ImGui::GetDrawData() != nullptr && ImGui::GetDrawData()->TotalVtxCount > 0, "ImGui renders a frame");
    ImGui::DestroyContext(context);
  }

  // The backends are linked (so -sUSE_GLFW=3 and the WebGL library resolve)
  // but not called: node has no canvas.
  {
    volatile auto glfwInit = &ImGui_ImplGlfw_InitForOpenGL;
    volatile auto glInit = &ImGui_ImplOpenGL3_Init;
    check(glfwInit != nullptr && glInit != nullptr, "ImGui's GLFW and OpenGL3 backends link");
  }

  if (failures != 0) {
    std::printf("smoke: %d check(s) failed\n", failures);
    return 1;
  }
  std::printf("smoke: all checks passed\n");
  return 0;
}

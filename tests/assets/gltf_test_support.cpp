#include "gltf_test_support.hpp"

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace lightlab::testing {

namespace fs = std::filesystem;

fs::path testDataDir() {
  return fs::path(LIGHTLAB_TEST_DATA_DIR);
}
fs::path samplesDir() {
  return testDataDir() / "gltf-samples";
}
fs::path invalidDir() {
  return testDataDir() / "gltf-invalid";
}

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  m_path = fs::temp_directory_path() / ("lightlab-" + tag + "-" + std::to_string(rd()));
  fs::create_directories(m_path);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(m_path, ec);
}

fs::path TempDir::write(const std::string& name, const std::string& contents) const {
  fs::path p = m_path / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << contents;
  return p;
}

fs::path TempDir::write(const std::string& name, const std::vector<std::uint8_t>& contents) const {
  return write(name, std::string(contents.begin(), contents.end()));
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t v = bytes[i] << 16;
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::vector<std::uint8_t> unbase64(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    if (v < 0) {
      continue;
    }
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<std::uint8_t>((bits >> count) & 0xFF));
    }
  }
  return out;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::uint8_t> embeddedBuffer(const nlohmann::json& doc, std::size_t index) {
  const std::string uri = doc["buffers"][index]["uri"].get<std::string>();
  return unbase64(uri.substr(uri.find(',') + 1));
}

TriangleModel triangleModel() {
  TriangleModel m;
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[3] = {0, 1, 2};
  m.bin.resize(44, 0);
  std::memcpy(m.bin.data(), positions, sizeof positions);
  std::memcpy(m.bin.data() + 36, indices, sizeof indices);
  m.doc = nlohmann::json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],
    "accessors": [
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]}
    ],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 36},
      {"buffer": 0, "byteOffset": 36, "byteLength": 6}
    ],
    "buffers": [{"byteLength": 44}]
  })");
  m.embed();
  return m;
}

std::vector<std::uint8_t> makeGlb(const std::string& json, const std::vector<std::uint8_t>& bin) {
  auto u32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  std::string j = json;
  while (j.size() % 4 != 0)
    j += ' ';
  std::vector<std::uint8_t> b = bin;
  while (b.size() % 4 != 0)
    b.push_back(0);
  const auto total = static_cast<std::uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size()));
  std::vector<std::uint8_t> out{'g', 'l', 'T', 'F'};
  u32(out, 2);
  u32(out, total);
  u32(out, static_cast<std::uint32_t>(j.size()));
  u32(out, 0x4E4F534A);
  out.insert(out.end(), j.begin(), j.end());
  if (!b.empty()) {
    u32(out, static_cast<std::uint32_t>(b.size()));
    u32(out, 0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

}  // namespace lightlab::testing

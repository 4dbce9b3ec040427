#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lightlab::testing {

std::filesystem::path testDataDir();
std::filesystem::path samplesDir();
std::filesystem::path invalidDir();

/// A fresh, empty folder under the system's temp folder, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path write(const std::string& name, const std::string& contents) const;
  std::filesystem::path write(const std::string& name, const std::vector<std::uint8_t>& contents) const;

 private:
  std::filesystem::path m_path;
};

std::string base64(const std::vector<std::uint8_t>& bytes);
std::vector<std::uint8_t> unbase64(const std::string& text);
std::string readText(const std::filesystem::path& path);

/// The bytes behind buffer `index` of a glTF JSON whose buffers are data URIs.
std::vector<std::uint8_t> embeddedBuffer(const nlohmann::json& doc, std::size_t index);

/// A one-triangle model with float positions and u16 indices, buffer as a
/// data URI: the starting point that each hostile case breaks in one place.
struct TriangleModel {
  std::vector<std::uint8_t> bin;  ///< 36 bytes of positions, 6 of indices, 2 of padding
  nlohmann::json doc;
  std::string dataUri() const { return "data:application/octet-stream;base64," + base64(bin); }
  void embed() {
    doc["buffers"][0]["uri"] = dataUri();
    doc["buffers"][0]["byteLength"] = bin.size();
  }
};
TriangleModel triangleModel();

/// A .glb file of `json` and `bin` (BIN chunk omitted when empty).
std::vector<std::uint8_t> makeGlb(const std::string& json, const std::vector<std::uint8_t>& bin);

}  // namespace lightlab::testing
